r"""The gains Theorem 1 would need: the smallest K_v, I_D, kappa with a non-empty annulus.

With the constants of the task region (:func:`nnosc.verify.lyapunov.constants`:
M_m, B_x,M, xd_M, zeta_f, w_M, xi_M, Z_M, measured for the config's gains)
held fixed, Theorem 1 certifies a gain set when some ||y|| = r satisfies

    g(r) = Psi_m(p(r)) r^2 - zeta r - kappa Z_M^2 / 4 > 0,      (73), (74)
    p(r) = B_x,M (sqrt(2) r + 2 xd_M),  c2 = M_m l_D,m - K_v,M > 0     (64), (72), (51)

(:func:`nnosc.verify.lyapunov.theorem1_bounds`). The search minimizes
sum_i log K_v,i + log I_D (the relative size of the gains, so that the
metres-and-radians mix of K_v does not weight one axis by its units) over
K_v per axis, a common I_D (only l_D,m = min I_D enters), kappa and r, by
IPOPT through CasADi on these scalar expressions. Theorem 1 sees K_v only
through its smallest and largest entries (K_v,m, K_v,M: auxiliary variables
with K_v,m <= K_v,i <= K_v,M), so the optimum has equal entries. b_y shrinks
with kappa, so kappa goes to its lower bound; the bounds are a parameter.

The result is recomputed from scratch at the point found (a failed solve
can only under-report), then re-checked on the robot with the found gains
(:func:`nnosc.verify.lyapunov.lyapunov_theorem1`: constants re-sampled, and
whether they still bound the states of the annulus).

Realizable at the control rate h means: I_D h <= 1 (the observer is
integrated by backward Euler, stable for any I_D h, but its discrete pole
1/(1 + I_D h) follows the continuous -I_D of (30) only while I_D h is
small) and K_v,i h / M_x,ii <= 1 on every axis (the rate at which the
law (17) with an exact model makes s decay, M_x,ii the smallest diagonal
along the path), i.e. no bandwidth above one radian per sample.
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from nnosc.verify import VerifyError
from nnosc.verify import lyapunov as lyap
from nnosc.verify.results import result

N = lyap.N


def certifying_gains(c: dict, r_max: float, kappa_bounds=(1e-3, 1e-2), x0=None, max_iter: int = 500) -> dict:
    r"""Smallest gains (K_v per axis, I_D, kappa) for which Theorem 1 gives an annulus.

    Parameters
    ----------
    c : constants of :func:`nnosc.verify.lyapunov.constants` (the gain
        entries K_vm, K_vM, l_Dm, kappa are ignored).
    r_max : largest admissible r [(m/s, rad/s) mixed]: b_y <= r <= r_max,
        so the ball the theorem promises lies in the task region. Without
        it the problem is unbounded (with the constants held fixed, I_D ~ r^2
        and K_v ~ 1/r let the annulus move out to any radius with ever
        smaller K_v).
    kappa_bounds : admissible sigma-modification kappa [1/s].
    x0 : optional start (K_v [N s/m mixed], I_D [1/s], kappa [1/s], r).

    Returns
    -------
    dict: ``K_v`` (per axis), ``I_D``, ``kappa``, ``r`` (a radius where
    (73) is negative for every Z_tilde), ``bounds`` (:func:`theorem1_bounds`
    recomputed at the gains found), ``found`` (the annulus is non-empty
    there), ``solver`` (IPOPT's return status).
    """
    if not r_max > 0:
        raise VerifyError(f"r_max must be positive, got {r_max}")
    zeta = lyap.zeta_y(c["zeta_friction"], c["w_M"], c["xi_M"])
    lk = ca.SX.sym("log_k", N)
    llo, lhi, lid, lkap, lr = (ca.SX.sym(s) for s in ("log_k_lo", "log_k_hi", "log_i_d", "log_kappa", "log_r"))
    k, K_lo, K_hi, I_D, kap, r = ca.exp(lk), ca.exp(llo), ca.exp(lhi), ca.exp(lid), ca.exp(lkap), ca.exp(lr)
    c2 = c["M_m"] * I_D - K_hi  # (51)
    p = c["B_xM"] * (np.sqrt(2.0) * r + 2.0 * c["xd_M"])  # (64), p of (71)-(72) on the shell ||y|| = r
    kz = kap * c["Z_M"] ** 2 / 4.0
    # (73) < 0 for every Z_tilde at ||y|| = r  <=>  Psi_m(p(r)) > t = (zeta r + kappa Z_M^2 / 4) / r^2,
    # and for the 2 x 2 Psi of (72): Psi_m > t  <=>  K_v,m > t, c2 > t, (K_v,m - t)(c2 - t) > p^2 / 4,
    # smooth (no square root of the closed-form eigenvalue), each scaled to order one
    t = (zeta * r + kz) / r**2
    cons = ca.vertcat(lk - llo, lhi - lk, K_lo / t - 1.0, c2 / t - 1.0, (K_lo - t) * (c2 - t) / (p**2 / 4.0) - 1.0)
    x = ca.vertcat(lk, llo, lhi, lid, lkap, lr)
    f = ca.sum1(lk) + lid
    solver = ca.nlpsol("nnosc_certify", "ipopt", {"x": x, "f": f, "g": cons},
                       {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
                        "ipopt.max_iter": max_iter, "ipopt.tol": 1e-10})
    if x0 is None:  # a feasible start: at r = r_max, K_v r^2 = 4 (zeta r + kappa Z_M^2 / 4), c2 >> p^2 / K_v
        p_r = c["B_xM"] * (np.sqrt(2.0) * r_max + 2.0 * c["xd_M"])
        K0 = 4.0 * (zeta * r_max + kappa_bounds[0] * c["Z_M"] ** 2 / 4.0) / r_max**2
        x0 = (K0, (K0 + 4.0 * max(K0, p_r**2 / K0)) / c["M_m"], kappa_bounds[0], r_max)
    K0, I0, kap0, r0 = (float(v) for v in x0)
    start = np.r_[np.full(N, np.log(K0)), np.log(K0), np.log(K0), np.log(I0), np.log(kap0), np.log(r0)]
    big = np.log(1e12)
    lbx = np.r_[np.full(N + 3, -big), np.log(kappa_bounds[0]), -big]
    ubx = np.r_[np.full(N + 3, big), np.log(kappa_bounds[1]), np.log(r_max)]
    eps = 1e-6  # strict inequalities, by a relative margin
    sol = solver(x0=start, lbx=lbx, ubx=ubx, lbg=np.r_[np.zeros(2 * N), eps, eps, eps], ubg=np.full(2 * N + 3, np.inf))
    xs = np.exp(np.array(sol["x"]).ravel())
    K_v, I_found, kappa, r_found = xs[:N], xs[N + 2], xs[N + 3], xs[N + 4]
    cc = dict(c, K_vm=float(K_v.min()), K_vM=float(K_v.max()), l_Dm=float(I_found), kappa=float(kappa))
    b = lyap.theorem1_bounds(cc)
    return {"K_v": K_v, "I_D": float(I_found), "kappa": float(kappa), "r": float(r_found), "bounds": b,
            "found": bool(b["annulus"]), "solver": solver.stats()["return_status"]}


def lyapunov_certifying_gains(robot, cfg: dict, constants: dict, r_max: float, ideal=None, samples: int = 100,
                              seed: int = 0, kappa_bounds=None) -> dict:
    r"""The certifying gains of :func:`certifying_gains`, their realizability and a re-check.

    Parameters
    ----------
    robot, cfg : the robot and experiment config whose constants were measured.
    constants : :func:`nnosc.verify.lyapunov.constants` of the config.
    r_max : the largest b_y accepted [(m/s, rad/s) mixed]; :func:`nnosc.verify.report.run`
        passes the largest ||y|| of the simulated paper run.
    kappa_bounds : default (kappa / 10, kappa) of the config [1/s].

    Returns
    -------
    Result ``lyapunov_certifying_gains``: ``value`` I_D h, ``bound`` 1;
    passed when a gain set with a non-empty annulus was found *and* is
    realizable at the control rate; otherwise expected-to-fail with the
    reason (it is a design figure, not a property of the shipped
    controller). Extras: ``K_v``, ``I_D``, ``kappa``, ``I_D_h``,
    ``s_bandwidth_h`` (K_v,i h / M_x,ii), ``realizable_at_control_rate``,
    ``b_y``, ``y_max``, ``y_upper`` at the gains found, ``recheck`` (the
    robot-based :func:`~nnosc.verify.lyapunov.lyapunov_theorem1` with them:
    ``certified``, ``breaking_inequality``).
    """
    kap = float(cfg["nn"]["kappa"])
    kb = (kap / 10.0, kap) if kappa_bounds is None else kappa_bounds
    sol = certifying_gains(constants, r_max, kb)
    h = 1.0 / float(cfg["simulation"]["control_rate_hz"])
    # smallest diagonal of M_x along the path: the fastest s-decay K_v,i / M_x,ii
    _, _, qs = lyap.path(robot, cfg)
    m_diag = np.min([np.diag(robot.Mx(q)) for q in qs], axis=0)
    I_D_h = sol["I_D"] * h
    bw_h = sol["K_v"] * h / m_diag
    realizable = bool(I_D_h <= 1.0 and np.all(bw_h <= 1.0))
    recheck = None
    if sol["found"]:
        over = {"gains": {"k_v": sol["K_v"].tolist()}, "nn": {"i_d": [sol["I_D"]] * N, "kappa": sol["kappa"]}}
        r = lyap.lyapunov_theorem1(robot, _override(cfg, over), samples=samples, seed=seed, ideal=ideal)
        recheck = {"certified": r["certified"], "breaking_inequality": r["breaking_inequality"],
                   "b_y": r["b_y"], "y_upper": r["y_upper"]}
    b = sol["bounds"]
    passed = sol["found"] and realizable
    detail = (f"K_v = {sol['K_v'].min():.4g} (all axes), I_D = {sol['I_D']:.4g} 1/s, kappa = {sol['kappa']:.3g}: "
              f"b_y = {b['b_y']:.4g} < y_upper = {b['y_upper']:.4g}; I_D h = {I_D_h:.3g}, "
              f"max K_v,i h / M_x,ii = {bw_h.max():.3g}" if sol["found"] else
              f"IPOPT found no gain set with an annulus ({sol['solver']})")
    reason = None if passed else ("no certifying gains found" if not sol["found"] else
                                  f"the gains Theorem 1 needs are not realizable at {1 / h:g} Hz "
                                  f"(I_D h = {I_D_h:.3g}, max K_v,i h / M_x,ii = {bw_h.max():.3g})")
    return result("lyapunov_certifying_gains", passed, I_D_h, 1.0, detail, expected_to_fail=not passed,
                  reason=reason, K_v=sol["K_v"], I_D=sol["I_D"], kappa=sol["kappa"], I_D_h=I_D_h,
                  s_bandwidth_h=bw_h, realizable_at_control_rate=realizable, b_y=b["b_y"], y_max=b["y_max"],
                  y_upper=b["y_upper"], bounds=b, found=sol["found"], solver=sol["solver"],
                  r_max=r_max, recheck=recheck)


def _override(cfg: dict, over: dict) -> dict:
    """A copy of cfg with the entries of ``over`` (two levels) replaced."""
    out = {k: dict(v) if isinstance(v, dict) else v for k, v in cfg.items()}
    for sec, vals in over.items():
        out[sec].update(vals)
    return out


# ---------------------------------------------------------------- a length scale for the rotations

def scaled_constants(robot, cfg: dict, ideal, region, L: float, rng: np.random.Generator) -> dict:
    r"""The constants of Theorem 1 in coordinates x' = S x, S = diag(1, 1, 1, L, L, L).

    x_rot' = L phi [m] for a length L [m]: the same controller and plant, so
    every physical quantity is unchanged (V (61) included) and only the
    norms the proof takes change. Velocities scale by S (xdot' = S xdot,
    y' = S y), forces by S^-1 (power invariant: F' = S^-1 F), inertia and
    Coriolis matrices as M_x' = S^-1 M_x S^-1, B_x'(q, v') = S^-1
    B_x(q, S^-1 v') S^-1, the gains as K_v' = S^-1 K_v S^-1 (I_D, kappa
    [1/s] unchanged), and the ideal output weights of M_x, B_x by
    1 / (s_i s_k), of g_x, f_x by 1 / s_i (the first layers unchanged).
    Maxima and minima over the same ``region`` states as
    :func:`nnosc.verify.lyapunov.constants` (which is L = 1).
    """
    s = np.r_[np.ones(3), np.full(N - 3, L)]
    Si = 1.0 / s
    g = lyap.config_gains(cfg)
    kv = g.nn[4 * N:5 * N] / s**2
    M_m, B_xM, xd_M, zf, w_M, xi_M = np.inf, 0.0, 0.0, 0.0, 0.0, 0.0
    for st in region:
        e = lyap.errors(robot, st, g.nn)
        M_m = min(M_m, np.linalg.eigvalsh(Si[:, None] * robot.Mx(st.q) * Si[None, :])[0])
        for u in (e["xd_r"], e["xd_0"], rng.normal(0.0, 1.0, N)):
            B = Si[:, None] * robot.Bx(st.q, u) * Si[None, :]
            B_xM = max(B_xM, np.linalg.norm(B, 2) / np.linalg.norm(s * u))
        v = lyap.rate_terms(robot, st, ideal.w, g.nn, g.tune)["vectors"]
        xd_M = max(xd_M, np.linalg.norm(s * e["xdot"]))
        zf, w_M, xi_M = (max(zf, np.linalg.norm(Si * v["df"])), max(w_M, np.linalg.norm(Si * v["w"])),
                         max(xi_M, np.linalg.norm(Si * v["xi"])))
    layout = robot.manifest["nn_layout"]
    blk = lyap.blocks(ideal.w, layout)
    j = np.arange(N * N)
    for name in ("W_M", "W_B"):
        blk[name] = blk[name] * (Si[j % N] * Si[j // N])[None, :]
    for name in ("W_g", "W_f"):
        blk[name] = blk[name] * Si[None, :]
    Z_M = float(np.sqrt(sum(np.sum(b**2) for b in blk.values())))
    return {"K_vm": float(kv.min()), "K_vM": float(kv.max()), "l_Dm": float(g.nn[3 * N:4 * N].min()),
            "M_m": float(M_m), "B_xM": float(B_xM), "xd_M": float(xd_M), "zeta_friction": float(zf),
            "w_M": float(w_M), "xi_M": float(xi_M), "Z_M": Z_M, "kappa": float(g.tune[-1]), "L": float(L)}


def gain_factor(c: dict, top: float = 1e8, iters: int = 60) -> float:
    r"""Smallest lambda >= 1 such that K_v -> lambda K_v, I_D -> lambda I_D gives an annulus.

    Scaling both multiplies K_v,m and c2 = M_m l_D,m - K_v,M by lambda, so
    Psi_m (72) grows with lambda at every p and the annulus, once non-empty,
    stays so: bisection on log lambda. 1 when the gains certify already,
    inf when (51) fails (lambda does not change its sign) or beyond ``top``.
    A figure in the gains' own terms, comparable across coordinate scalings.
    """
    def ok(lam):
        scaled = dict(c, K_vm=lam * c["K_vm"], K_vM=lam * c["K_vM"], l_Dm=lam * c["l_Dm"])
        return lyap.theorem1_bounds(scaled)["annulus"]

    if not c["M_m"] * c["l_Dm"] - c["K_vM"] > 0 or not ok(top):
        return float("inf")
    if ok(1.0):
        return 1.0
    lo, hi = 0.0, np.log(top)
    for _ in range(iters):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if ok(np.exp(mid)) else (mid, hi)
    return float(np.exp(hi))


def lyapunov_length_scale(robot, cfg: dict, ideal=None, lengths=None, samples: int = 100, seed: int = 0) -> dict:
    r"""Theorem 1's conditions against a length scale L for the rotational coordinates.

    For each L of ``lengths`` [m] (default 0.01 ... 10 m, 4 per decade) the
    constants of :func:`scaled_constants` over the same task-region states,
    then :func:`nnosc.verify.lyapunov.theorem1_bounds`. The figure of merit
    is :func:`gain_factor`, the common factor on K_v and I_D a certificate
    would need (1: certified as is); ``best_L`` minimizes it.

    Returns
    -------
    Result ``lyapunov_length_scale``: ``value`` the gain factor at
    ``best_L``, ``bound`` 1; passed when some L gives a certificate (an annulus),
    otherwise expected-to-fail (a design figure). Extras: ``lengths``,
    ``gain_factor``, ``breaking`` (the breaking inequality per L at the
    config's gains), ``best_L``, ``gain_factor_L1`` (L = 1 m: the unscaled
    coordinates), ``certified_L``.
    """
    lengths = np.geomspace(0.01, 10.0, 13) if lengths is None else np.asarray(lengths, float)
    rng = np.random.default_rng(seed)
    ideal = lyap.fit_ideal(robot, cfg, seed=seed) if ideal is None else ideal
    region = lyap.sample_states(robot, cfg, ideal, samples, rng)
    merit, breaking, certified = [], [], []
    for L in lengths:
        c = scaled_constants(robot, cfg, ideal, region, L, rng)
        b = lyap.theorem1_bounds(c)
        merit.append(gain_factor(c))
        breaking.append(b["breaking_inequality"]["inequality"] if b["breaking_inequality"] else None)
        if b["annulus"]:
            certified.append(float(L))
    i = int(np.argmin(merit))
    one = gain_factor(scaled_constants(robot, cfg, ideal, region, 1.0, rng))
    passed = bool(certified)
    detail = (f"best L = {lengths[i]:.3g} m: K_v and I_D x {merit[i]:.3g} would certify "
              f"({breaking[i] or 'certified'} at the config's gains), against x {one:.3g} at L = 1 m; " +
              (f"certified for L in {certified}" if passed else "no L gives a certificate"))
    return result("lyapunov_length_scale", passed, merit[i], 1.0, detail, expected_to_fail=not passed,
                  reason=None if passed else detail, lengths=lengths, gain_factor=merit, breaking=breaking,
                  best_L=float(lengths[i]), gain_factor_L1=one, certified_L=certified)

r"""Theorem 1: the Lyapunov function (61) decreases outside the ball b_y (74).

Closed loop (plant (1) in joint space, controller (17), observer (28)-(32),
tuning laws (52)-(59) integrated as estimates, NOTES section 3):

    q'' = fd(q, q', tau),  tau = J_a^T F(q, obs, w_hat, ref)        (17)
    obs' = (xhat', z', e),  w_hat' = tuning(q, obs, w_hat, ref)     (28)-(29), (52)-(59)
    ref' = (xd_d, xdd_d, xddd_d)                                    (circle at full speed)

with q measured exactly (no encoder quantization) and tau unsaturated.

Lyapunov function (61), y = (r_1, r_2) [m/s, rad/s mixed]:

    V = 1/2 r_1^T M_x r_1 + 1/2 r_2^T M_x r_2 + 1/2 Z_tilde^T Gamma^-1 Z_tilde,
    r_1 = xd_r - xdot (20),  r_2 = xdot - xd_0 (22),  Z_tilde = Z - Z_hat,

Gamma the diagonal of the tuning rates (F_i per output row i for the W
blocks, the scalar G for the V blocks). Z are *ideal weights*: V fixed
(the seeded initial first layer) and W fitted offline by ridge regression
to the true M_x(q), B_x(q, xd_0), g_x(q), f_x(q, qhat') over the region the
circle visits; the fit's residual is the approximation error epsilon
(39)-(42).

Its rate is evaluated exactly, dV/dt = grad V . f, by the chain rule through
the generated Jacobians (Mdot_x = (d vec M_x / dq) q', xdd = J_a q'' +
Jdot_a q'); the split (62)+(67) of the same number into the terms the proof
bounds is :func:`rate_terms`.

Units are mixed throughout (x = (p [m], phi [rad])): ||y||, K_v,m, M_m and
B_x,M are figures of this choice of coordinates only.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from nnosc.verify import VerifyError
from nnosc.verify.results import result

N = 6
PATH_POINTS = 36  # configurations on one full-speed period of the circle
SCALES = {  # perturbations that define the region the task visits (SI units)
    "q": 0.005,  # rad, joint angles about the path's IK solution
    "v": 0.05,  # m/s, rad/s: operational velocity about xd_d (ideal-weight fit)
    "xt": 2e-4,  # m, rad: observer position error x_tilde
    "ie": 0.05,  # m/s, rad/s: the integral term Lambda_i int e of (19)
    "y": 0.05,  # m/s, rad/s: components of r_1, r_2
    "V": 0.03,  # first-layer weight error (per entry)
}


# ---------------------------------------------------------------- networks

def _act(u, kind):
    """Activation sigma(u) and its derivative sigma'(u), elementwise."""
    if kind == "sigmoid":
        s = 0.5 * (1.0 + np.tanh(0.5 * u))  # = 1 / (1 + exp(-u)), without overflow
        return s, s * (1.0 - s)
    t = np.tanh(u)
    return t, 1.0 - t * t


def blocks(w: np.ndarray, layout: dict) -> dict[str, np.ndarray]:
    """Weight blocks W_M, V_M, ..., V_f of a flat vector (column-major storage)."""
    out, i = {}, 0
    for name, (r, c) in layout["blocks"]:
        out[name] = np.asarray(w[i:i + r * c]).reshape((r, c), order="F")
        i += r * c
    return out


def rates(tune: np.ndarray, layout: dict) -> np.ndarray:
    r"""Diagonal Gamma of the tuning rates, one per weight of w [1].

    W blocks: column j of W_M, W_B (output (j mod n, j div n)) and of W_g, W_f
    (output j) takes F_i of its output row i = j mod n; V blocks take the
    scalar G of their network. Layout of ``tune``: F_M, F_B, F_g, F_f (n
    each), G_M, G_B, G_g, G_f, kappa.
    """
    n = layout["n"]
    F = {tag: tune[i * n:(i + 1) * n] for i, tag in enumerate("MBgf")}
    G = {tag: tune[4 * n + i] for i, tag in enumerate("MBgf")}
    out = []
    for name, (r, c) in layout["blocks"]:
        tag = name[-1]
        if name.startswith("W_"):
            out.append(np.repeat(F[tag][np.arange(c) % n], r))
        else:
            out.append(np.full(r * c, G[tag]))
    return np.concatenate(out)


def net_inputs(q, xd_0, qhat_dot) -> dict[str, np.ndarray]:
    """Inputs z of the four networks (bias first): M, g: (1, q); B: (1, q, xd_0); f: (1, q, qhat')."""
    one = np.ones(1)
    return {"M": np.r_[one, q], "B": np.r_[one, q, xd_0], "g": np.r_[one, q], "f": np.r_[one, q, qhat_dot]}


def features(V: np.ndarray, Z_in: np.ndarray, kind: str) -> np.ndarray:
    """Hidden-layer outputs sigma(V^T z) of (37) for rows z of Z_in, (m, k)."""
    return _act(Z_in @ V, kind)[0]


# ---------------------------------------------------------------- the path

def path(robot, cfg: dict, points: int = PATH_POINTS):
    """Reference and IK configurations on one full-speed period of the circle.

    Returns
    -------
    t : (points,) times after the ramp [s]; ref : (points, 18) (x_d, xd_d,
    xdd_d); qs : (points, n) joint solutions [rad], followed continuously from
    the configured centre.
    """
    from nnosc.runtime import experiment

    tr = cfg["trajectory"]
    t = tr["ramp_time"] + tr["period"] * np.arange(points) / points
    ref = experiment.reference(robot, cfg, t)
    q = experiment.ik(robot, ref[0, :N], np.asarray(tr["center_q"], float))
    qs = []
    for r in ref:
        q = experiment.ik(robot, r[:N], q)
        qs.append(q)
    return t, ref, np.array(qs)


# ---------------------------------------------------------------- ideal weights

@dataclasses.dataclass(frozen=True)
class Ideal:
    """Ideal weights Z of (39)-(42) and their approximation error.

    Attributes
    ----------
    w : flat ideal weights (layout of ``nn_layout``).
    epsilon : per network, ``max`` and ``rms`` of ||L(z) - true(z)||_F on
        held-out samples, and ``baseline_rms``, the same with W = 0.
    ridge : relative ridge factor used.
    """

    w: np.ndarray
    epsilon: dict
    ridge: float


def _fit_data(robot, cfg, m, rng, path_data):
    """Inputs and true terms at m samples of the task region (see :func:`fit_ideal`)."""
    _, ref, qs = path_data
    Z = {t: [] for t in "MBgf"}
    Y = {t: [] for t in "MBgf"}
    for _ in range(m):
        k = rng.integers(len(qs))
        q = qs[k] + rng.normal(0.0, SCALES["q"] * 4, N)
        xd_0 = ref[k, N:2 * N] + rng.normal(0.0, SCALES["v"], N)
        qhd = np.linalg.solve(robot.J(q), ref[k, N:2 * N] + rng.normal(0.0, SCALES["v"], N))
        z = net_inputs(q, xd_0, qhd)
        for tag, y in (("M", robot.Mx(q).ravel(order="F")), ("B", robot.Bx(q, xd_0).ravel(order="F")),
                       ("g", robot.gx(q)), ("f", robot.fx(q, qhd))):
            Z[tag].append(z[tag])
            Y[tag].append(y)
    return {t: np.array(Z[t]) for t in Z}, {t: np.array(Y[t]) for t in Y}


def fit_ideal(robot, cfg: dict, samples: int = 400, seed: int = 0, ridge: float = 1e-6) -> Ideal:
    r"""Ideal weights by ridge regression of W with V fixed, and epsilon (39)-(42).

    V of every network is the seeded initial first layer
    (:func:`nnosc.runtime.experiment.initial_weights`: N(0, init_v_std^2),
    hidden units centred on the path's centre). With Phi = sigma(V^T z) at
    ``samples`` inputs of the task region (q within 4 x 5 mrad of the path's
    IK solutions, xd_0 and qhat' = J_a^-1 (xd_d + dv) with dv ~ N(0, 0.05^2)),
    W = (Phi^T Phi + lambda I)^-1 Phi^T Y, lambda = ridge tr(Phi^T Phi) / k,
    for Y = vec M_x(q), vec B_x(q, xd_0), g_x(q), f_x(q, qhat'). epsilon is
    measured on as many held-out samples.
    """
    from nnosc.runtime import experiment

    layout = robot.manifest["nn_layout"]
    rng = np.random.default_rng(seed)
    pd = path(robot, cfg)
    Zf, Yf = _fit_data(robot, cfg, samples, rng, pd)
    Zt, Yt = _fit_data(robot, cfg, samples, rng, pd)
    blk = blocks(experiment.initial_weights(robot, cfg), layout)
    eps = {}
    for tag in "MBgf":
        Phi = features(blk[f"V_{tag}"], Zf[tag], layout["activation"])
        A = Phi.T @ Phi
        lam = ridge * np.trace(A) / A.shape[0]
        blk[f"W_{tag}"] = np.linalg.solve(A + lam * np.eye(A.shape[0]), Phi.T @ Yf[tag])
        res = features(blk[f"V_{tag}"], Zt[tag], layout["activation"]) @ blk[f"W_{tag}"] - Yt[tag]
        err, base = np.linalg.norm(res, axis=1), np.linalg.norm(Yt[tag], axis=1)
        eps[tag] = {"max": float(err.max()), "rms": float(np.sqrt(np.mean(err**2))),
                    "baseline_rms": float(np.sqrt(np.mean(base**2)))}
    if not all(np.isfinite(e["max"]) for e in eps.values()):
        raise VerifyError("ideal-weight fit is not finite; raise ridge")
    w = np.concatenate([blk[name].ravel(order="F") for name, _ in layout["blocks"]])
    return Ideal(w, eps, ridge)


# ---------------------------------------------------------------- states and V

@dataclasses.dataclass(frozen=True)
class State:
    """A closed-loop state: plant, observer, weight estimates, reference.

    q [rad], qd [rad/s], obs = (xhat, z, int e) [m, m/s, m s], w (estimates),
    ref = (x_d, xd_d, xdd_d), ref_dot = d/dt ref (with the circle's jerk).
    """

    q: np.ndarray
    qd: np.ndarray
    obs: np.ndarray
    w: np.ndarray
    ref: np.ndarray
    ref_dot: np.ndarray

    def step(self, d: "State", h: float) -> "State":
        """self + h d, componentwise (``d`` holds derivatives; its ref_dot is unused)."""
        return State(self.q + h * d.q, self.qd + h * d.qd, self.obs + h * d.obs, self.w + h * d.w,
                     self.ref + h * self.ref_dot, self.ref_dot)


def _split_gain(gain):
    return (gain[k * N:(k + 1) * N] for k in range(5))  # Lambda_1, Lambda_i, Lambda_2, I_D, K_v


def errors(robot, s: State, gain: np.ndarray) -> dict:
    r"""r_1 (20), r_2 (22) and the signals they use, at state s.

    x = fk(q), xdot = J_a q', x_tilde = x - xhat, xhat' = z + L_D x_tilde (28),
    xd_r = xd_d + Lambda_1 (x_d - xhat) + Lambda_i int e (19),
    xd_0 = xhat' - Lambda_2 x_tilde (21) [m/s, rad/s].
    """
    lam1, lami, lam2, i_d, _ = _split_gain(gain)
    xhat, z, ie = s.obs[:N], s.obs[N:2 * N], s.obs[2 * N:]
    x, J = robot.fk(s.q), robot.J(s.q)
    xdot, xt = J @ s.qd, x - xhat
    xhat_dot = z + (i_d + lam2) * xt
    xd_r = s.ref[N:2 * N] + lam1 * (s.ref[:N] - xhat) + lami * ie
    xd_0 = xhat_dot - lam2 * xt
    return {"x": x, "J": J, "xdot": xdot, "xt": xt, "xhat_dot": xhat_dot, "xd_r": xd_r, "xd_0": xd_0,
            "r1": xd_r - xdot, "r2": xdot - xd_0}


def lyapunov(robot, s: State, ideal_w: np.ndarray, gain: np.ndarray, tune: np.ndarray) -> float:
    r"""V of (61) at state s [J-like, mixed units].

    V = 1/2 r_1^T M_x(q) r_1 + 1/2 r_2^T M_x(q) r_2 + 1/2 sum Z_tilde^2 / Gamma,
    Z_tilde = ideal_w - s.w, Gamma = :func:`rates` (tune).
    """
    e = errors(robot, s, gain)
    Mx = robot.Mx(s.q)
    Zt = ideal_w - s.w
    g = rates(tune, robot.manifest["nn_layout"])
    return float(0.5 * (e["r1"] @ Mx @ e["r1"] + e["r2"] @ Mx @ e["r2"]) + 0.5 * np.sum(Zt * Zt / g))


def vector_field(robot, s: State, gain: np.ndarray, tune: np.ndarray) -> State:
    r"""d/dt of every state component under the closed loop.

    q' = qd, qd' = fd(q, qd, tau) with tau from ``nn_control`` at q_m = q,
    obs' from ``nn_observer``, w' from ``nn_tuning``; ref' = s.ref_dot.
    """
    tau = robot.call("nn_control", s.q, s.obs, s.w, s.ref, gain)[0]
    return State(s.qd, robot.fd(s.q, s.qd, tau), robot.call("nn_observer", s.q, s.obs, s.ref, gain),
                 robot.call("nn_tuning", s.q, s.obs, s.w, s.ref, gain, tune), s.ref_dot, s.ref_dot)


def lyapunov_rate(robot, s: State, ideal_w: np.ndarray, gain: np.ndarray, tune: np.ndarray,
                  loop_gain: np.ndarray | None = None, loop_tune: np.ndarray | None = None) -> float:
    r"""dV/dt = grad V . f at state s, exactly (chain rule, no finite differences).

    With xdd = J_a q'' + Jdot_a(q, q') q', obs' = (xhat', z', e):

        xd_r' = xdd_d + Lambda_1 (xd_d - xhat') + Lambda_i e,   (derivative of (19))
        xd_0' = z' + I_D (xdot - xhat'),                       (derivative of (21), (28))
        r_1' = xd_r' - xdd,  r_2' = xdd - xd_0',  Mdot_x = (d vec M_x / dq) q',
        dV/dt = r_1^T M_x r_1' + r_2^T M_x r_2' + 1/2 r_1^T Mdot_x r_1
                + 1/2 r_2^T Mdot_x r_2 - Z_tilde^T Gamma^-1 w_hat'.

    V's gains are ``gain``, ``tune``; the closed loop f runs with
    ``loop_gain``, ``loop_tune`` (default the same), so a broken controller
    can be evaluated against the V of the intended one.
    """
    lg = gain if loop_gain is None else loop_gain
    lt = tune if loop_tune is None else loop_tune
    lam1, lami, _, i_d, _ = _split_gain(gain)
    e = errors(robot, s, gain)
    f = vector_field(robot, s, lg, lt)
    xdd = e["J"] @ f.qd + robot.Jdot_qd(s.q, s.qd)
    xhat_d, z_d, ie_d = f.obs[:N], f.obs[N:2 * N], f.obs[2 * N:]
    xd_d, xdd_d = s.ref[N:2 * N], s.ref[2 * N:]
    r1d = xdd_d + lam1 * (xd_d - xhat_d) + lami * ie_d - xdd
    r2d = xdd - (z_d + i_d * (e["xdot"] - xhat_d))
    Mx = robot.Mx(s.q)
    Md = (robot.call("Mx_jac_q", s.q) @ s.qd).reshape((N, N), order="F")
    r1, r2 = e["r1"], e["r2"]
    Zt = ideal_w - s.w
    g = rates(tune, robot.manifest["nn_layout"])
    return float(r1 @ Mx @ r1d + r2 @ Mx @ r2d + 0.5 * (r1 @ Md @ r1 + r2 @ Md @ r2) - np.sum(Zt * f.w / g))


def rate_terms(robot, s: State, ideal_w: np.ndarray, gain: np.ndarray, tune: np.ndarray) -> dict:
    r"""The terms of (62) with nu of (67), evaluated exactly at state s.

    With s_ = r_1 + r_2, Delta f = f_x(q, q') - f_x(q, qhat'), the
    uncertainty eta (25) = sum_i (L_i - L_hat_i) a_i (true terms M_x(q),
    B_x(q, xd_0), g_x(q), f_x(q, qhat'); a_M = xdd_r, a_B = xd_r, a_g = a_f =
    1), its cancellable part xi (49) = sum_i [W_tilde^T sigma_hat +
    W_hat^T (sigma_hat' o V_tilde^T z)] a_i and w = eta - xi (50):

        quad     = -r_1^T K_v r_1 - r_2^T (M_x I_D - K_v) r_2
        coriolis = r_1^T B_x(q, xd_r) r_2 + r_2^T B_x(q, xd_0) r_1
        friction = (r_1 - r_2)^T Delta f
        w        = (r_1 - r_2)^T w
        xi       = -2 r_2^T xi
        kappa    = kappa <Z_tilde, Z_hat>

    Their sum equals :func:`lyapunov_rate` when the loop runs V's gains.
    Also returned: the norms ||Delta f||, ||w||, ||xi|| [N, N m mixed].
    """
    layout = robot.manifest["nn_layout"]
    kind = layout["activation"]
    lam1, lami, _, i_d, kv = _split_gain(gain)
    e = errors(robot, s, gain)
    r1, r2, q = e["r1"], e["r2"], s.q
    xhat_dot = e["xhat_dot"]
    qhd = np.linalg.solve(e["J"], xhat_dot)
    xdd_r = s.ref[2 * N:] + lam1 * (s.ref[N:2 * N] - xhat_dot) + lami * (s.ref[:N] - e["x"])
    a = {"M": xdd_r, "B": e["xd_r"], "g": None, "f": None}
    true = {"M": robot.Mx(q), "B": robot.Bx(q, e["xd_0"]), "g": robot.gx(q), "f": robot.fx(q, qhd)}
    zin = net_inputs(q, e["xd_0"], qhd)
    Zb, Hb = blocks(ideal_w, layout), blocks(s.w, layout)
    eta, xi = np.zeros(N), np.zeros(N)
    for tag in "MBgf":
        Wh, Vh, z = Hb[f"W_{tag}"], Hb[f"V_{tag}"], zin[tag]
        sig, dsig = _act(Vh.T @ z, kind)
        Wt, Vt = Zb[f"W_{tag}"] - Wh, Zb[f"V_{tag}"] - Vh
        parts = (true[tag].ravel(order="F") - Wh.T @ sig, Wt.T @ sig + Wh.T @ (dsig * (Vt.T @ z)))
        if a[tag] is not None:
            parts = tuple(p.reshape((N, N), order="F") @ a[tag] for p in parts)
        eta, xi = eta + parts[0], xi + parts[1]
    df = robot.fx(q, s.qd) - robot.fx(q, qhd)
    Mx = robot.Mx(q)
    Zt = ideal_w - s.w
    d = r1 - r2
    return {
        "quad": float(-r1 @ (kv * r1) - r2 @ (Mx @ (i_d * r2) - kv * r2)),
        "coriolis": float(r1 @ robot.Bx(q, e["xd_r"]) @ r2 + r2 @ robot.Bx(q, e["xd_0"]) @ r1),
        "friction": float(d @ df),
        "w": float(d @ (eta - xi)),
        "xi": float(-2.0 * r2 @ xi),
        "kappa": float(tune[-1] * Zt @ s.w),
        "df_norm": float(np.linalg.norm(df)),
        "w_norm": float(np.linalg.norm(eta - xi)),
        "xi_norm": float(np.linalg.norm(xi)),
    }


# ---------------------------------------------------------------- sampling

def sample_states(robot, cfg: dict, ideal: Ideal, n: int, rng: np.random.Generator,
                  y_norm: np.ndarray | None = None, path_data=None) -> list[State]:
    r"""Closed-loop states near the circle, parametrized by y = (r_1, r_2).

    Per state: a point of the full-speed circle (time, x_d, xd_d, xdd_d,
    jerk = -omega^2 xd_d, omega = 2 pi / period); q = its IK solution +
    N(0, 5 mrad^2); x_tilde ~ N(0, (0.2 mm)^2), Lambda_i int e ~ N(0, 0.05^2); then
    y, either ~ N(0, 0.05^2) per component (``y_norm`` None: the task region)
    or scaled to ||y|| = y_norm[i] with ||r_1|| = ||y|| cos phi, ||r_2|| =
    ||y|| sin phi, phi ~ U(0, pi/2) (from r_1 to r_2 dominated; directions
    uniform). The velocities follow
    from (19)-(22): xdot = xd_r - r_1, q' = J_a^-1 xdot, xhat' = xdot - r_2
    + Lambda_2 x_tilde, z = xhat' - L_D x_tilde. Weight errors: W_tilde =
    beta W (beta ~ U(0, 1): from the zero start, beta = 1, to learned),
    V_tilde ~ N(0, 0.03^2).
    """
    _, ref, qs = path_data if path_data is not None else path(robot, cfg)
    lam1, lami, lam2, i_d, _ = _split_gain(config_gains(cfg).nn)
    layout = robot.manifest["nn_layout"]
    is_w = np.concatenate([np.full(r * c, name.startswith("W_")) for name, (r, c) in layout["blocks"]])
    omega = 2 * np.pi / cfg["trajectory"]["period"]
    out = []
    for i in range(n):
        k = rng.integers(len(qs))
        rf = ref[k]
        q = qs[k] + rng.normal(0.0, SCALES["q"], N)
        xt, ie = rng.normal(0.0, SCALES["xt"], N), rng.normal(0.0, SCALES["ie"], N) / lami
        y = rng.normal(0.0, SCALES["y"], 2 * N)
        if y_norm is not None:  # ||r_1|| = ||y|| cos phi, ||r_2|| = ||y|| sin phi
            phi = rng.uniform(0.0, np.pi / 2)
            y[:N] *= y_norm[i] * np.cos(phi) / np.linalg.norm(y[:N])
            y[N:] *= y_norm[i] * np.sin(phi) / np.linalg.norm(y[N:])
        x = robot.fk(q)
        xhat = x - xt
        xdot = rf[N:2 * N] + lam1 * (rf[:N] - xhat) + lami * ie - y[:N]
        xhat_dot = xdot - y[N:] + lam2 * xt
        obs = np.concatenate([xhat, xhat_dot - (i_d + lam2) * xt, ie])
        Zt = np.where(is_w, rng.uniform() * ideal.w, rng.normal(0.0, SCALES["V"], ideal.w.size))
        ref_dot = np.concatenate([rf[N:], -omega**2 * rf[N:2 * N]])
        out.append(State(q, np.linalg.solve(robot.J(q), xdot), obs, ideal.w - Zt, rf, ref_dot))
    return out


def config_gains(cfg):
    """The controller's gain vectors of a config (:func:`nnosc.runtime.config.gains`)."""
    from nnosc.runtime import config as config_mod

    return config_mod.gains(cfg)


# ---------------------------------------------------------------- constants and b_y

def psi_min(K_vm: float, c2: float, p: float) -> float:
    r"""Smallest eigenvalue of Psi (72) = [[K_v,m, -p/2], [-p/2, c2]], c2 = M_m l_D,m - K_v,M."""
    return float(np.linalg.eigvalsh(np.array([[K_vm, -0.5 * p], [-0.5 * p, c2]]))[0])


def bounds(K_vm: float, c2: float, B_xM: float, xd_M: float, zeta_M: float, kappa: float, Z_M: float) -> dict:
    r"""Psi_m (72), b_y (74) and b_Z (75) from the constants of Theorem 1.

    p = B_x,M (||r_1|| + ||r_2|| + 2 xd_M) grows with y; its smallest value,
    p_0 = 2 B_x,M xd_M (y -> 0), gives the largest Psi_m, so Psi_m(p_0) is
    used (b_y below is then a lower estimate of the paper's). Psi is
    positive definite only for p < p_lim = 2 sqrt(K_v,m c2). If Psi(p_0) is
    indefinite the theorem gives no ball (``psi_pd`` False) and b_y is
    reported with Psi at p = 0, the radius the gains would give without the
    Coriolis coupling of (64):

        b_y = sqrt(zeta_M^2 / (4 Psi_m^2) + kappa Z_M^2 / (4 Psi_m)) + zeta_M / (2 Psi_m)   (74)
        b_Z = sqrt(zeta_M^2 / (4 kappa Psi_m) + Z_M^2 / 4) + Z_M / 2                        (75)
    """
    p0 = 2.0 * B_xM * xd_M
    p_lim = 2.0 * np.sqrt(K_vm * c2) if c2 > 0 else 0.0
    psi0 = psi_min(K_vm, c2, p0)
    pd = psi0 > 0
    psi = psi0 if pd else psi_min(K_vm, c2, 0.0)
    if not psi > 0:
        raise VerifyError(f"Psi (72) is indefinite even at p = 0: M_m l_D,m - K_v,M = {c2:.4g} (condition (51))")
    b_y = np.sqrt(zeta_M**2 / (4 * psi**2) + kappa * Z_M**2 / (4 * psi)) + zeta_M / (2 * psi)
    b_Z = (np.sqrt(zeta_M**2 / (4 * kappa * psi) + Z_M**2 / 4) if kappa > 0 else np.inf) + Z_M / 2
    return {"p_0": p0, "p_lim": p_lim, "psi_m_p0": psi0, "psi_m": psi, "psi_pd": bool(pd),
            "b_y": float(b_y), "b_Z": float(b_Z)}


def constants(robot, cfg: dict, ideal: Ideal, region: list[State], rng: np.random.Generator) -> dict:
    r"""The constants of Theorem 1, estimated over sampled task-region states.

    * K_v,m, K_v,M: min, max of K_v; l_D,m = min I_D; kappa (config).
    * M_m (7): min eigenvalue of M_x(q) over the region's q.
    * B_x,M (15): max ||B_x(q, u)||_2 / ||u|| over the region's q, u in
      {xd_r, xd_0, a random N(0, I) direction} of each state.
    * xd_M: max ||xdot||; zeta_friction (65): max ||f_x(q, q') - f_x(q, qhat')||;
      w_M, xi_M: max ||w||, ||xi|| of (48)-(50) (:func:`rate_terms`).
    * zeta_M = zeta_friction + w_M + 2 xi_M; Z_M = ||Z||_F of the ideal weights.

    All maxima and minima are over the samples, not worst cases.
    """
    g = config_gains(cfg)
    _, _, _, i_d, kv = _split_gain(g.nn)
    M_m, B_xM, xd_M, zf, w_M, xi_M = np.inf, 0.0, 0.0, 0.0, 0.0, 0.0
    for s in region:
        e = errors(robot, s, g.nn)
        M_m = min(M_m, np.linalg.eigvalsh(robot.Mx(s.q))[0])
        for u in (e["xd_r"], e["xd_0"], rng.normal(0.0, 1.0, N)):
            B_xM = max(B_xM, np.linalg.norm(robot.Bx(s.q, u), 2) / np.linalg.norm(u))
        t = rate_terms(robot, s, ideal.w, g.nn, g.tune)
        xd_M, zf = max(xd_M, np.linalg.norm(e["xdot"])), max(zf, t["df_norm"])
        w_M, xi_M = max(w_M, t["w_norm"]), max(xi_M, t["xi_norm"])
    c = {"K_vm": float(kv.min()), "K_vM": float(kv.max()), "l_Dm": float(i_d.min()), "M_m": float(M_m),
         "B_xM": float(B_xM), "xd_M": float(xd_M), "zeta_friction": float(zf), "w_M": float(w_M),
         "xi_M": float(xi_M), "zeta_M": float(zf + w_M + 2 * xi_M), "Z_M": float(np.linalg.norm(ideal.w)),
         "kappa": float(g.tune[-1])}
    c["margin_51"] = c["l_Dm"] - c["K_vM"] / c["M_m"]
    return c


# ---------------------------------------------------------------- the check

TERMS = ("quad", "coriolis", "friction", "w", "xi", "kappa")  # of (62) + (67), :func:`rate_terms`
REASONS = ("psi_indefinite", "xd_M_exceeded", "zeta_friction_exceeded", "friction_sign_mismatch",
           "w_M_exceeded", "xi_M_exceeded", "Z_tilde_below_b_Z")


def _reasons(robot, s: State, t: dict, c: dict, b: dict, gain, ideal_w) -> dict:
    """Which assumption of the proof fails at one state (flags of :data:`REASONS`)."""
    e = errors(robot, s, gain)
    p = c["B_xM"] * (np.linalg.norm(e["r1"]) + np.linalg.norm(e["r2"]) + 2 * np.linalg.norm(e["xdot"]))
    qhd = np.linalg.solve(e["J"], e["xhat_dot"])
    return {
        "psi_indefinite": psi_min(c["K_vm"], c["M_m"] * c["l_Dm"] - c["K_vM"], p) <= 0,
        "xd_M_exceeded": np.linalg.norm(e["xdot"]) > c["xd_M"],
        "zeta_friction_exceeded": t["df_norm"] > c["zeta_friction"],
        "friction_sign_mismatch": bool(np.any(np.sign(s.qd) != np.sign(qhd))),
        "w_M_exceeded": t["w_norm"] > c["w_M"],
        "xi_M_exceeded": t["xi_norm"] > c["xi_M"],
        "Z_tilde_below_b_Z": np.linalg.norm(ideal_w - s.w) < b["b_Z"],
    }


def lyapunov_decrease(robot, cfg: dict, samples: int = 200, seed: int = 0, ideal: Ideal | None = None,
                      gain: np.ndarray | None = None, tune: np.ndarray | None = None) -> dict:
    r"""Theorem 1: is dV/dt < 0 at sampled states with ||y|| > b_y?

    1. Ideal weights (:func:`fit_ideal`) unless given.
    2. ``samples`` task-region states (:func:`sample_states`, y ~ N(0, 0.05^2))
       give the constants (:func:`constants`), then Psi_m, b_y, b_Z
       (:func:`bounds`).
    3. ``samples`` states with ||y|| = b_y (1 + u), u ~ U(0, 1), and dV/dt
       evaluated exactly (:func:`lyapunov_rate`).

    Parameters
    ----------
    robot : loaded robot (``nnosc.load``); cfg : experiment config.
    gain, tune : closed-loop gain (30) and tune (29) vectors, default the
        config's; V, its rates and the constants always use the config's.

    Returns
    -------
    Result ``lyapunov_decrease``: ``value`` the fraction of states with
    dV/dt < 0, ``bound`` b_y; passed if Psi (72) is positive definite at
    p_0, (51) holds and every state decreases. Extras: ``constants``,
    ``bounds``, ``epsilon``, ``terms_at_failures`` (mean of each term of
    (62)+(67) where dV/dt >= 0), ``dominant_term`` (how often each is the
    largest there), ``reasons`` (how many of the failing and of the
    decreasing states break each assumption of the proof: Psi(p) indefinite
    at the state's p, a constant of :func:`constants` exceeded, a sign
    mismatch of q' and qhat' (Coulomb friction), ||Z_tilde|| < b_Z),
    ``region_fraction`` (dV/dt < 0 among the task-region states, inside
    b_y, where the theorem allows growth), ``worst`` (largest dV/dt / V
    and that state's ||y||).
    """
    if samples < 1:
        raise VerifyError("samples must be at least 1")
    rng = np.random.default_rng(seed)
    ideal = fit_ideal(robot, cfg, seed=seed) if ideal is None else ideal
    g = config_gains(cfg)
    lg = g.nn if gain is None else np.asarray(gain, float)
    lt = g.tune if tune is None else np.asarray(tune, float)
    pd = path(robot, cfg)
    region = sample_states(robot, cfg, ideal, samples, rng, path_data=pd)
    c = constants(robot, cfg, ideal, region, rng)
    b = bounds(c["K_vm"], c["M_m"] * c["l_Dm"] - c["K_vM"], c["B_xM"], c["xd_M"], c["zeta_M"],
               c["kappa"], c["Z_M"])
    states = sample_states(robot, cfg, ideal, samples, rng, b["b_y"] * (1 + rng.uniform(size=samples)), pd)
    vdot = np.array([lyapunov_rate(robot, s, ideal.w, g.nn, g.tune, lg, lt) for s in states])
    V = np.array([lyapunov(robot, s, ideal.w, g.nn, g.tune) for s in states])
    down = vdot < 0
    frac = float(down.mean())
    counts = {k: [0, 0] for k in REASONS}  # [among V' >= 0, among V' < 0]
    terms, dominant = [], {k: 0 for k in TERMS}
    for s, d in zip(states, down):
        t = rate_terms(robot, s, ideal.w, g.nn, g.tune)
        for k, v in _reasons(robot, s, t, c, b, g.nn, ideal.w).items():
            counts[k][int(d)] += int(v)
        if not d:
            terms.append([t[k] for k in TERMS])
            dominant[max(TERMS, key=t.get)] += 1
    mean_terms = dict(zip(TERMS, np.mean(terms, axis=0) if terms else np.zeros(len(TERMS))))
    region_frac = float(np.mean([lyapunov_rate(robot, s, ideal.w, g.nn, g.tune, lg, lt) < 0 for s in region]))
    i = int(np.argmax(vdot / V))
    ok = b["psi_pd"] and c["margin_51"] > 0 and frac == 1.0
    top = max(dominant, key=dominant.get)
    detail = (f"{frac:.3f} of {samples} states with ||y|| in (b_y, 2 b_y] decrease; b_y = {b['b_y']:.4g}"
              f"{'' if b['psi_pd'] else ' (Psi at p = 0)'}; Psi_m(p_0) = {b['psi_m_p0']:.4g} "
              f"(p_0 = {b['p_0']:.4g} vs p_lim = {b['p_lim']:.4g}"
              f"{': (72) indefinite for every y' if not b['psi_pd'] else ''})"
              + (f"; largest positive term at {dominant[top]} of {len(terms)} failures: {top}" if terms else ""))
    e_w = errors(robot, states[i], g.nn)
    return result("lyapunov_decrease", ok, frac, b["b_y"], detail, constants=c, bounds=b,
                  epsilon=ideal.epsilon, region_fraction=region_frac, failing=len(terms),
                  reasons={k: {"failing": v[0], "decreasing": v[1]} for k, v in counts.items()},
                  terms_at_failures=mean_terms, dominant_term=dominant,
                  worst={"vdot_over_V": float(vdot[i] / V[i]),
                         "y_norm": float(np.linalg.norm(np.r_[e_w["r1"], e_w["r2"]]))})

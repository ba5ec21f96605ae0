r"""Theorem 1: the Lyapunov function (61), its exact rate, the certificate b_y (74) < y_max (72), and
the decrease region measured.

Checks: :func:`lyapunov_theorem1` (the theorem's condition, with the
corrections of NOTES section 3) and :func:`lyapunov_empirical` (dV/dt < 0
on shells of ||y||, measured).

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
    Also returned: the norms ||Delta f||, ||w||, ||xi|| [N, N m mixed] and,
    under ``vectors``, the vectors themselves.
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
        "vectors": {"df": df, "w": eta - xi, "xi": xi},  # for a change of coordinates (rescaled norms)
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


# ---------------------------------------------------------------- constants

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


# ---------------------------------------------------------------- Theorem 1: b_y (74) and y_max (72)

TERMS = ("quad", "coriolis", "friction", "w", "xi", "kappa")  # of (62) + (67), :func:`rate_terms`

SQRT2 = float(np.sqrt(2.0))


def psi_min(K_vm: float, c2, p):
    r"""Smallest eigenvalue of Psi (72) = [[K_v,m, -p/2], [-p/2, c2]], c2 = M_m l_D,m - K_v,M.

    Closed form of a symmetric 2 x 2 matrix, vectorized over p [1/s-like,
    mixed units].
    """
    p = np.asarray(p, float)
    out = 0.5 * (K_vm + c2) - np.sqrt(0.25 * (K_vm - c2) ** 2 + 0.25 * p**2)
    return float(out) if out.ndim == 0 else out


def coupling(B_xM: float, xd_M: float, y_norm):
    r"""p of (71)-(72) at ||y||: p = B_x,M (||r_1|| + ||r_2|| + 2 xd_M) <= B_x,M (sqrt(2) ||y|| + 2 xd_M).

    (64) multiplies ||r_1|| ||r_2|| by B_x,M (||r_1|| + ||r_2|| + 2 xd_M);
    over a shell ||y|| = const the sum ||r_1|| + ||r_2|| reaches sqrt(2) ||y||
    (r_1, r_2 of equal norm), so that is the p Psi must tolerate there.
    """
    return B_xM * (SQRT2 * np.asarray(y_norm, float) + 2.0 * xd_M)


def zeta_y(zeta_friction: float, w_M: float, xi_M: float) -> float:
    r"""The constant of the linear term of (71), corrected.

    (66) + (67) give (zeta_f + w_M) ||r_1|| + (zeta_f + w_M + 2 xi_M) ||r_2||.
    (71) and (73) bound this by zeta_M ||y|| with zeta_M = zeta_f + w_M +
    2 xi_M, which is false in general (r_1, r_2 of equal norm); Cauchy-Schwarz
    gives the tight constant sqrt(a^2 + b^2) <= sqrt(2) zeta_M (NOTES section 3:
    the misprint of (71)/(73) needs a factor up to sqrt(2)).
    """
    a = zeta_friction + w_M
    return float(np.hypot(a, a + 2.0 * xi_M))


def b_y_74(psi_m: float, zeta: float, kappa: float, Z_M: float) -> float:
    r"""b_y of (74) for a given Psi_m > 0 (inf otherwise).

    b_y = sqrt(zeta^2 / (4 Psi_m^2) + kappa Z_M^2 / (4 Psi_m)) + zeta / (2 Psi_m)   (74)

    with zeta the corrected constant of :func:`zeta_y`. It is the radius
    beyond which (73) is negative *whatever* ||Z_tilde|| is: (74) and (75)
    are alternatives (each alone makes (73) negative), so the "and" printed
    between them is an "or" (NOTES section 3), and b_y needs no assumption on
    ||Z_tilde||.
    """
    if not psi_m > 0:
        return float("inf")
    return float(np.sqrt(zeta**2 / (4 * psi_m**2) + kappa * Z_M**2 / (4 * psi_m)) + zeta / (2 * psi_m))


def _breaking(name, lhs, rhs, text):
    return {"inequality": name, "lhs": float(lhs), "rhs": float(rhs), "shortfall": float(lhs - rhs), "detail": text}


def theorem1_bounds(c: dict, grid: int = 4000) -> dict:
    r"""The annulus in which Theorem 1 proves dV/dt < 0, from its constants.

    With c2 = M_m l_D,m - K_v,M, p(||y||) of :func:`coupling` and zeta of
    :func:`zeta_y`, (71)-(73) give, for every Z_tilde,

        dV/dt <= -Psi_m(p(||y||)) ||y||^2 + zeta ||y|| + kappa Z_M^2 / 4 =: -g(||y||),

    so dV/dt < 0 wherever g > 0. Psi of (72) is positive definite only while
    p(||y||) < p_lim = 2 sqrt(K_v,m c2), i.e. for ||y|| < y_max =
    sqrt(2) (sqrt(K_v,m c2) / B_x,M - xd_M): p grows with ||y||, so checking
    Psi at p_0 = p(0) alone is not enough. b_y is the smallest ||y|| with g > 0
    (the fixed point of (74) with Psi_m taken at p(b_y)); y_upper the end of
    that interval (<= y_max). The annulus (b_y, y_upper) is non-empty exactly
    when (74) holds with a Psi that is still positive definite there.

    Parameters
    ----------
    c : constants (:func:`constants` keys): K_vm, K_vM [N s/m mixed],
        l_Dm [1/s], M_m [kg mixed], B_xM, xd_M [m/s mixed], zeta_friction,
        w_M, xi_M [N mixed], kappa [1/s], Z_M [1].
    grid : points of the search for g > 0 on (0, y_max).

    Returns
    -------
    dict: ``c2``, ``p_0``, ``p_lim``, ``psi_m_p0``, ``zeta`` (corrected),
    ``zeta_M_printed`` (zeta_f + w_M + 2 xi_M), ``b_y_p0`` ((74) with Psi at
    p_0, a lower bound of any b_y), ``b_y``, ``y_max``, ``y_upper``
    [(m/s, rad/s) mixed], ``b_Z`` (75), ``annulus`` (bool) and
    ``breaking_inequality`` (None or the first of (51), (72), (74) that
    fails: ``inequality``, ``lhs``, ``rhs``, ``shortfall`` = lhs - rhs > 0,
    ``detail``): (51) K_v,M / M_m against l_D,m [1/s]; (72) p_0 against
    p_lim; (74) kappa Z_M^2 / 4 against the largest Psi_m(p(||y||)) ||y||^2
    - zeta ||y|| over ||y|| < y_max [W-like, mixed units].
    """
    K, B, xd = c["K_vm"], c["B_xM"], c["xd_M"]
    c2 = c["M_m"] * c["l_Dm"] - c["K_vM"]
    zeta = zeta_y(c["zeta_friction"], c["w_M"], c["xi_M"])
    kz = c["kappa"] * c["Z_M"] ** 2 / 4.0
    p0 = float(coupling(B, xd, 0.0))
    p_lim = 2.0 * np.sqrt(K * c2) if c2 > 0 else 0.0
    psi0 = psi_min(K, c2, p0)
    y_max = max(0.0, SQRT2 * (np.sqrt(K * max(c2, 0.0)) / B - xd)) if B > 0 else np.inf
    out = {"c2": c2, "p_0": p0, "p_lim": p_lim, "psi_m_p0": psi0, "zeta": zeta,
           "zeta_M_printed": c["zeta_friction"] + c["w_M"] + 2 * c["xi_M"],
           "b_y_p0": b_y_74(psi0, zeta, c["kappa"], c["Z_M"]), "y_max": float(y_max),
           "b_y": float("inf"), "y_upper": 0.0, "annulus": False, "breaking_inequality": None}
    psi_b = psi0 if psi0 > 0 else 0.0
    out["b_Z"] = (float(np.sqrt(zeta**2 / (4 * c["kappa"] * psi_b) + c["Z_M"] ** 2 / 4) + c["Z_M"] / 2)
                  if psi_b > 0 and c["kappa"] > 0 else float("inf"))  # (75)
    if not c2 > 0:
        out["breaking_inequality"] = _breaking(
            "(51)", c["K_vM"] / c["M_m"], c["l_Dm"], "l_D,m > K_v,M / M_m fails: M_m l_D,m - K_v,M "
            f"= {c2:.4g}; Psi (72) is indefinite for every y")
        return out
    if not psi0 > 0:
        out["breaking_inequality"] = _breaking(
            "(72)", p0, p_lim, f"Psi indefinite already at y -> 0: p_0 = 2 B_x,M xd_M = {p0:.4g} >= "
            f"2 sqrt(K_v,m (M_m l_D,m - K_v,M)) = {p_lim:.4g}")
        return out
    r = np.geomspace(y_max * 1e-9, y_max * (1 - 1e-12), grid) if np.isfinite(y_max) else np.geomspace(1e-9, 1e9, grid)

    def g(x):
        return psi_min(K, c2, coupling(B, xd, x)) * x**2 - zeta * x - kz

    pos = np.flatnonzero(g(r) > 0)
    if pos.size == 0:
        i = int(np.argmax(g(r)))
        out["breaking_inequality"] = _breaking(  # (73) needs Psi_m y^2 - zeta y > kappa Z_M^2 / 4
            "(74)", kz, g(r[i]) + kz,
            f"no ||y|| < y_max = {y_max:.4g} satisfies (74) with Psi at p(||y||); even with Psi at p_0, "
            f"b_y = {out['b_y_p0']:.4g}; best margin of (73): {g(r[i]):.4g} at ||y|| = {r[i]:.4g}")
        return out
    from scipy.optimize import brentq

    i0 = pos[0]
    i1 = i0 + int(np.argmin(np.diff(pos) == 1)) if np.any(np.diff(pos) != 1) else pos[-1]
    b_y = brentq(g, r[i0 - 1], r[i0]) if i0 > 0 else r[0]
    y_up = brentq(g, r[i1], r[i1 + 1]) if i1 + 1 < r.size else float(y_max)
    out.update(b_y=float(b_y), y_upper=float(y_up), annulus=bool(b_y < y_up))
    return out


def _constant_excess(robot, states, c, gain, tune, ideal_w) -> dict:
    """Largest ratio, over states, of each state's value to its constant (> 1: the bound fails there)."""
    worst = {"xd_M": 0.0, "zeta_friction": 0.0, "w_M": 0.0, "xi_M": 0.0, "M_m": 0.0}
    for s in states:
        e = errors(robot, s, gain)
        t = rate_terms(robot, s, ideal_w, gain, tune)
        vals = {"xd_M": np.linalg.norm(e["xdot"]), "zeta_friction": t["df_norm"], "w_M": t["w_norm"],
                "xi_M": t["xi_norm"]}
        for k, v in vals.items():
            worst[k] = max(worst[k], v / c[k] if c[k] > 0 else np.inf)
        worst["M_m"] = max(worst["M_m"], c["M_m"] / np.linalg.eigvalsh(robot.Mx(s.q))[0])
    return {k: float(v) for k, v in worst.items()}


def _task_box(qs, margin: float = 4 * SCALES["q"]):
    """Joint box enclosing the path's configurations and the sampled perturbations [rad]."""
    return qs.min(axis=0) - margin, qs.max(axis=0) + margin


def lyapunov_theorem1(robot, cfg: dict, samples: int = 200, seed: int = 0, ideal: Ideal | None = None,
                      optimize: bool = False, starts: int = 2, require_certificate: bool = False) -> dict:
    r"""Theorem 1 checked as stated: is the annulus b_y < ||y|| < y_upper non-empty?

    1. Constants (:func:`constants`) over ``samples`` task-region states.
       With ``optimize``, M_m (7) and B_x,M (15) are also searched by IPOPT
       (:mod:`nnosc.verify.worst_case`) over the joint box enclosing the
       task region and the bounds recomputed with the worse of sample and
       search (``worst_case``). The box holds configurations the task never
       visits, so it is reported beside the sampled figures, not instead.
    2. b_y, y_max, y_upper (:func:`theorem1_bounds`, with the sqrt(2) and
       "or" corrections of (71), (73), (74)).
    3. If the annulus is non-empty, ``samples`` states with ||y|| uniform
       in it check that the constants still bound what they stand for there
       (||xdot|| <= xd_M, ||Delta f|| <= zeta_f, ||w|| <= w_M,
       ||xi|| <= xi_M, lambda_min M_x >= M_m): the proof needs them over the
       region it is applied to, not only near the path.

    Returns
    -------
    Result ``lyapunov_theorem1``: ``value`` b_y, ``bound`` y_max [(m/s,
    rad/s) mixed], passed = ``certified``. Extras: ``b_y`` (inf: no ball),
    ``b_y_p0`` ((74) with Psi at p_0, the radius a check at p_0 alone would give), ``y_max``,
    ``y_upper``, ``certified``, ``breaking_inequality`` (None when
    certified), ``constants``, ``bounds``, ``sources`` (where each
    constant came from), ``excess`` (step 3's ratios), ``worst_case``
    (None, or the constants, bounds and annulus with the IPOPT figures).
    ``expected_to_fail`` unless ``require_certificate``: the absence of a
    certificate is reported, not counted as a failure.
    """
    if samples < 1:
        raise VerifyError("samples must be at least 1")
    rng = np.random.default_rng(seed)
    ideal = fit_ideal(robot, cfg, seed=seed) if ideal is None else ideal
    g = config_gains(cfg)
    pd = path(robot, cfg)
    region = sample_states(robot, cfg, ideal, samples, rng, path_data=pd)
    c = constants(robot, cfg, ideal, region, rng)
    sources = {k: "samples" for k in ("M_m", "B_xM", "xd_M", "zeta_friction", "w_M", "xi_M")}
    sources.update(Z_M="ideal-weight fit", K_vm="config", K_vM="config", l_Dm="config", kappa="config")
    worst = None
    if optimize:  # the same theorem with M_m, B_x,M at their IPOPT worst cases over the task box
        from nnosc.verify import properties as props
        from nnosc.verify import worst_case

        m, d = props.model(robot, "analytic"), worst_case.derivs(robot, "analytic")
        lo, hi = _task_box(pd[2])
        qs = [s.q for s in region]
        xds = [errors(robot, s, g.nn)["xd_r"] for s in region]
        kw = dict(starts=starts, cond_max=cfg["trajectory"]["cond_max"])
        cw = dict(c)
        cw["M_m"] = min(c["M_m"], worst_case.eig_extreme(m, d, qs, lo, hi, "min", **kw)["value"])
        cw["B_xM"] = max(c["B_xM"], worst_case.bx_norm_max(m, d, qs, xds, lo, hi, **kw)["value"])
        cw["margin_51"] = cw["l_Dm"] - cw["K_vM"] / cw["M_m"]
        bw = theorem1_bounds(cw)
        worst = {"constants": cw, "bounds": bw, "box": [lo, hi],
                 "sources": {"M_m": "IPOPT over the task box", "B_xM": "IPOPT over the task box"},
                 "annulus": bw["annulus"], "breaking_inequality": bw["breaking_inequality"]}
    b = theorem1_bounds(c)
    excess = {}
    if b["annulus"]:
        radii = b["b_y"] + (b["y_upper"] - b["b_y"]) * rng.uniform(size=samples)
        excess = _constant_excess(robot, sample_states(robot, cfg, ideal, samples, rng, radii, pd), c,
                                  g.nn, g.tune, ideal.w)
        k = max(excess, key=excess.get)
        if excess[k] > 1.0:
            b["breaking_inequality"] = _breaking(
                "constants", excess[k], 1.0, f"{k} does not bound the states of the annulus: "
                f"{excess[k]:.4g} x the constant measured near the path")
    certified = b["annulus"] and b["breaking_inequality"] is None
    br = b["breaking_inequality"]
    detail = (f"b_y = {b['b_y']:.4g}, y_max = {b['y_max']:.4g}, y_upper = {b['y_upper']:.4g}: "
              + ("certified" if certified else f"no certificate, {br['inequality']} breaks: {br['detail']}"))
    return result("lyapunov_theorem1", certified, b["b_y"] if np.isfinite(b["b_y"]) else b["b_y_p0"],
                  b["y_max"], detail, expected_to_fail=not require_certificate,
                  reason=None if certified else detail, b_y=b["b_y"], b_y_p0=b["b_y_p0"], y_max=b["y_max"],
                  y_upper=b["y_upper"],
                  certified=certified, breaking_inequality=br, constants=c, bounds=b, sources=sources,
                  excess=excess, worst_case=worst, epsilon=ideal.epsilon)


# ---------------------------------------------------------------- the decrease, measured

def run_y_norms(robot, cfg: dict, seconds: float | None = None) -> np.ndarray:
    r"""||y|| = ||(r_1, r_2)|| along a simulated run of the NN controller [(m/s, rad/s) mixed].

    Runs :func:`nnosc.runtime.experiment.run` (encoders, zero-order hold,
    weights from zero) and rebuilds, per logged control step, r_1 = xd_r -
    xdot (20) and r_2 = xdot - xd_0 (22) with xdot = J_a(q) q' (true),
    xd_r = xd_d + Lambda_1 (x_d - xhat) + Lambda_i int e (19) and xd_0 =
    xhat' - Lambda_2 (x - xhat) (21); int e of e = x_d - x by the rectangle
    rule at the log's step (the controller integrates the measured x).
    """
    from nnosc.runtime import experiment

    log, _ = experiment.run(robot, cfg, "nn", seconds=seconds)
    lam1, lami, lam2, _, _ = _split_gain(config_gains(cfg).nn)
    t = log["t"]
    h = float(t[1] - t[0])
    ref = experiment.reference(robot, cfg, t)
    e = log["x_d"] - log["x"]
    ie = np.cumsum(e, axis=0) * h
    xdot = np.array([robot.J(q) @ qd for q, qd in zip(log["q"], log["qd"])])
    xd_r = ref[:, N:2 * N] + lam1 * (log["x_d"] - log["x_est"]) + lami * ie
    xd_0 = log["xd_est"] - lam2 * (log["x"] - log["x_est"])
    return np.linalg.norm(np.hstack([xd_r - xdot, xdot - xd_0]), axis=1)


def decrease_annulus(fractions) -> tuple[int, int, int]:
    """The longest run of consecutive shells on which every state decreases.

    Parameters
    ----------
    fractions : per shell (increasing radius), the fraction of sampled
        states with dV/dt < 0.

    Returns
    -------
    (length, first, last): shell count and indices of the run (the first
    such run on ties); (0, -1, -1) if no shell decreases everywhere.
    """
    best, start = (0, -1, -1), None
    for i, o in enumerate(np.r_[np.asarray(fractions) == 1.0, False]):
        if o and start is None:
            start = i
        elif not o and start is not None:
            if i - start > best[0]:
                best = (i - start, start, i - 1)
            start = None
    return best


DEFAULT_RADII = np.geomspace(1e-3, 1e3, 25)  # (m/s, rad/s) mixed, 4 shells per decade


def lyapunov_empirical(robot, cfg: dict, radii=DEFAULT_RADII, samples_per_shell: int = 40, seed: int = 0,
                       ideal: Ideal | None = None, run_seconds: float | None = None, tune=None,
                       y_run: np.ndarray | None = None) -> dict:
    r"""The decrease annulus of V (61), measured with the exact dV/dt.

    On each shell ||y|| = r of ``radii``, ``samples_per_shell`` states
    (:func:`sample_states`, directions and the r_1 / r_2 split random,
    weight errors from the zero start to learned) and dV/dt
    (:func:`lyapunov_rate`, ideal weights of :func:`fit_ideal`). The
    annulus is the longest run of consecutive shells on which every
    sampled state decreases: r_in its first shell (the shell before it, if
    any, has a growing state: ``r_in_lower``), r_out its last;
    ``grows_far`` says whether some shell beyond r_out has a growing state
    again (the cubic Coriolis term of (64)).

    The paper run's ||y|| comes from a simulation (:func:`run_y_norms`,
    ``run_seconds`` default: the config's ramp and periods) unless
    ``y_run`` is given. The check passes when the annulus is non-empty
    (r_in < r_out) and the run's largest ||y|| lies below r_out: V then
    decreases on every shell between the run's states and r_out, outside
    r_in.

    Parameters
    ----------
    radii : shell radii [(m/s, rad/s) mixed], increasing.
    tune : tuning rates of the closed loop (default the config's; V always
        uses the config's), to evaluate a broken tuning law against V.

    Returns
    -------
    Result ``lyapunov_empirical``: ``value`` r_in, ``bound`` r_out. Extras:
    ``r_in``, ``r_in_lower``, ``r_out``, ``grows_far``, ``samples_per_shell``,
    ``seed``, ``radii``, ``decreasing`` (fraction per shell), ``vdot_max``
    (largest dV/dt per shell), ``dominant_term`` (per shell, how often each
    term of :func:`rate_terms` is the largest at a growing state; with the
    loop's ``tune`` differing from V's, the terms are V's split only),
    ``y_run`` (max, 99th percentile, median).
    """
    radii = np.asarray(radii, float)
    if samples_per_shell < 1 or radii.size < 2 or np.any(np.diff(radii) <= 0):
        raise VerifyError("need samples_per_shell >= 1 and at least two increasing radii")
    rng = np.random.default_rng(seed)
    ideal = fit_ideal(robot, cfg, seed=seed) if ideal is None else ideal
    g = config_gains(cfg)
    lt = g.tune if tune is None else np.asarray(tune, float)
    pd = path(robot, cfg)
    frac, vmax, dominant = [], [], []
    for r in radii:
        states = sample_states(robot, cfg, ideal, samples_per_shell, rng, np.full(samples_per_shell, r), pd)
        vd = np.array([lyapunov_rate(robot, s, ideal.w, g.nn, g.tune, g.nn, lt) for s in states])
        frac.append(float(np.mean(vd < 0)))
        vmax.append(float(vd.max()))
        count = {k: 0 for k in TERMS}  # the largest term of (62) + (67) at each growing state
        for s in (s for s, v in zip(states, vd) if v >= 0):
            t = rate_terms(robot, s, ideal.w, g.nn, g.tune)
            count[max(TERMS, key=t.get)] += 1
        dominant.append(count)
    n_run, i0, i1 = decrease_annulus(frac)
    ok = np.array(frac) == 1.0
    y = run_y_norms(robot, cfg, run_seconds) if y_run is None else np.asarray(y_run, float)
    y_stats = {"max": float(y.max()), "p99": float(np.percentile(y, 99)), "median": float(np.median(y))}
    nan = float("nan")
    r_in = float(radii[i0]) if n_run else nan
    r_out = float(radii[i1]) if n_run else nan
    passed = n_run >= 2 and y_stats["max"] < r_out
    grows_far = bool(n_run and np.any(~ok[i1 + 1:]))
    detail = (f"{samples_per_shell} states on each of {radii.size} shells {radii[0]:.3g}..{radii[-1]:.3g}: "
              + (f"every state decreases for r_in = {r_in:.4g} <= ||y|| <= r_out = {r_out:.4g}"
                 + (" (a single shell: no annulus)" if n_run == 1 else "")
                 + ("; V grows again beyond r_out" if grows_far else "") if n_run else "no shell decreases")
              + f"; the run's ||y|| <= {y_stats['max']:.4g} (median {y_stats['median']:.3g})")
    return result("lyapunov_empirical", passed, r_in, r_out, detail, r_in=r_in,
                  r_in_lower=float(radii[i0 - 1]) if n_run and i0 > 0 else 0.0, r_out=r_out,
                  grows_far=grows_far, samples_per_shell=samples_per_shell, seed=seed, radii=radii,
                  decreasing=frac, vdot_max=vmax, dominant_term=dominant, y_run=y_stats, epsilon=ideal.epsilon)

r"""The neuro-adaptive controller with velocity observer, and its baselines.

Symbols (n = 6; every gain matrix of the paper is diagonal and passed as the
vector of its diagonal, in 1/s or 1/s^2 as noted):

=============  ===========================================================
q_m            measured joint angles [rad] (encoders; no velocity sensor)
ref            desired trajectory (x_d [m, rad], xd_d, xdd_d), 3n
gain           (Lambda_1 [1/s], Lambda_i [1/s^2], Lambda_2 [1/s], I_D [1/s],
               K_v [N s/m, N m s/rad]), 5n
obs            observer state (xhat, z, integral of e), 3n
w              network weights, layout :class:`NNLayout`
tune           (F_M, F_B, F_g, F_f) [n each: rate of the outputs of row i],
               (G_M, G_B, G_g, G_f, kappa) [scalars], 4n + 5
=============  ===========================================================

Equations, with the errata of NOTES section 3:

* x = fk(q_m), xtilde = x - xhat, e = x_d - x.
* (28) xhat' = z + L_D xtilde;  (29) z' = xdd_r + L_P xtilde;
  L_D = I_D + Lambda_2 (31), L_P = I_D Lambda_2 (32).
* (19) xd_r = xd_d + Lambda_1 (x_d - xhat) + Lambda_i int e.
* (18) xdd_r = xdd_d + Lambda_1 (xd_d - xhat') + Lambda_i e  (the time
  derivative of (19); as printed (18) would need the unmeasured xdot).
* (21) xd_0 = xhat' - Lambda_2 xtilde;  (23) s = r_1 + r_2 = xd_r - xd_0.
* (35)-(37) networks Y = W^T sigma(V^T z_in), bias as the first input:
  M_x: z = (1, q), B_x: z = (1, q, xd_0), g_x: z = (1, q),
  f_x: z = (1, q, qhat') with qhat' = J_a^-1 xhat'.
* (17) F = K_v s + M_x^ xdd_r + B_x^ xd_r + g_x^ + f_x^;  tau = J_a^T F.
* (52)-(59), integrated as estimates (W_tilde' = -W_hat'):
  W_M,ij' = F_M,i (sigma_M s_i xdd_r,j - kappa W_M,ij),
  V_M' = G_M (z_M (sigma_M' o sum_ij W_M,ij s_i xdd_r,j)^T - kappa V_M), and
  likewise B_x with xd_r in place of xdd_r, g_x and f_x without the j factor.
"""

from __future__ import annotations

import dataclasses

import casadi as ca

from nnosc.codegen.term import Term

ACTIVATIONS = ("sigmoid", "tanh")
# Output-layer rates per output row i (n each), then first-layer rates and kappa.
TUNE_NAMES = ("F_M", "F_B", "F_g", "F_f", "G_M", "G_B", "G_g", "G_f", "kappa")


@dataclasses.dataclass(frozen=True)
class NNLayout:
    """Sizes of the four networks and the layout of the weight vector w.

    Each network has an output weight matrix W (hidden x outputs) and an
    input weight matrix V (inputs x hidden); w concatenates, column-major,
    W_M, V_M, W_B, V_B, W_g, V_g, W_f, V_f. Output j of a matrix network
    (n x n) is element (j mod n, j div n), column-major.
    """

    n: int = 6
    hidden: tuple[int, int, int, int] = (10, 10, 10, 10)  # k_M, k_B, k_g, k_f
    activation: str = "sigmoid"

    def inputs(self) -> tuple[int, int, int, int]:
        n = self.n
        return (1 + n, 1 + 2 * n, 1 + n, 1 + 2 * n)

    def outputs(self) -> tuple[int, int, int, int]:
        n = self.n
        return (n * n, n * n, n, n)

    def blocks(self) -> list[tuple[str, tuple[int, int]]]:
        """(name, shape) of each weight block, in storage order."""
        out = []
        for tag, k, l, m in zip("MBgf", self.hidden, self.inputs(), self.outputs()):
            out += [(f"W_{tag}", (k, m)), (f"V_{tag}", (l, k))]
        return out

    def size(self) -> int:
        return sum(r * c for _, (r, c) in self.blocks())

    def split(self, w: ca.SX) -> dict[str, ca.SX]:
        """The weight blocks of a flat vector w, as matrices."""
        out, i = {}, 0
        for name, (r, c) in self.blocks():
            out[name] = ca.reshape(w[i:i + r * c], r, c)
            i += r * c
        return out

    def as_dict(self) -> dict:
        return {"n": self.n, "hidden": list(self.hidden), "activation": self.activation,
                "blocks": [[name, list(shape)] for name, shape in self.blocks()], "size": self.size()}


def _act(u: ca.SX, kind: str) -> tuple[ca.SX, ca.SX]:
    """Activation and its derivative, elementwise."""
    if kind == "sigmoid":
        s = 1.0 / (1.0 + ca.exp(-u))
        return s, s * (1.0 - s)
    if kind == "tanh":
        t = ca.tanh(u)
        return t, 1.0 - t * t
    raise ValueError(f"unknown activation '{kind}' (choose from {', '.join(ACTIVATIONS)})")


def _net(W: ca.SX, V: ca.SX, z: ca.SX, kind: str):
    """(37): y = W^T sigma(V^T z); returns y, sigma, sigma'."""
    sig, dsig = _act(V.T @ z, kind)
    return W.T @ sig, sig, dsig


def _tune(W, V, z, sig, dsig, g_out, F, G, kappa):
    """One network's tuning laws (52)-(59) as estimate derivatives.

    g_out is the gradient of s^T y w.r.t. the output y: vec(s a^T) for a
    matrix network driven by the vector a, s for a vector network. F holds
    one rate per output (the diagonal F_ij of the paper), G is a scalar.
    """
    W_dot = (sig @ g_out.T - kappa * W) @ ca.diag(F)  # (52), (54), (56), (58)
    back = dsig * (W @ g_out)  # sigma' o sum_i W_i g_i
    V_dot = G * (z @ back.T - kappa * V)  # (53), (55), (57), (59)
    return W_dot, V_dot


@dataclasses.dataclass(frozen=True)
class Signals:
    """Intermediate signals of one controller evaluation."""

    x: ca.SX
    xhat_dot: ca.SX
    xd_r: ca.SX
    xdd_r: ca.SX
    xd_0: ca.SX
    s: ca.SX
    e: ca.SX
    obs_dot: ca.SX


def signals(x: ca.SX, obs: ca.SX, ref: ca.SX, gain: ca.SX, n: int) -> Signals:
    """Reference signals (18)-(23) and the observer (28)-(32)."""
    xhat, z, ie = obs[:n], obs[n:2 * n], obs[2 * n:]
    x_d, xd_d, xdd_d = ref[:n], ref[n:2 * n], ref[2 * n:]
    lam1, lami, lam2, i_d = gain[:n], gain[n:2 * n], gain[2 * n:3 * n], gain[3 * n:4 * n]
    L_D = i_d + lam2  # (31)
    L_P = i_d * lam2  # (32)
    xt = x - xhat
    e = x_d - x
    xhat_dot = z + L_D * xt  # (28)
    xdd_r = xdd_d + lam1 * (xd_d - xhat_dot) + lami * e  # (18), derivative of (19)
    z_dot = xdd_r + L_P * xt  # (29)
    xd_r = xd_d + lam1 * (x_d - xhat) + lami * ie  # (19)
    xd_0 = xhat_dot - lam2 * xt  # (21)
    s = xd_r - xd_0  # (23)
    return Signals(x, xhat_dot, xd_r, xdd_r, xd_0, s, e, ca.vertcat(xhat_dot, z_dot, e))


def observer_step(sg: Signals, obs: ca.SX, h: ca.SX, inputs: ca.SX) -> ca.SX:
    """The observer state one sample later: obs + h (I - h A)^-1 f(obs).

    f = d/dt (xhat, z, int e) of (28)-(29) is affine in obs with A = df/dobs
    depending on the gains only (checked here), so this linearly implicit
    (Rosenbrock-Euler) step is backward Euler, stable for any I_D h. A is
    2x2 block-diagonal per coordinate; the sparse symbolic solve expands to
    a closed form, so no matrix is factored at run time. ``inputs``: the
    measurement and reference symbols A must not depend on.
    """
    A = ca.jacobian(sg.obs_dot, obs)
    if ca.depends_on(A, ca.vertcat(obs, inputs)):
        raise ValueError("observer Jacobian depends on the state; the fused step needs an affine observer")
    return obs + h * ca.solve(ca.SX.eye(obs.numel()) - h * A, sg.obs_dot)


def build(fk: ca.Function, J: ca.Function, layout: NNLayout) -> list[Term]:
    """Controller terms for one robot.

    Parameters
    ----------
    fk, J : the robot's operational coordinates x(q) and analytic Jacobian.
    layout : network sizes.
    """
    n = layout.n
    q = ca.SX.sym("q_m", n)
    obs = ca.SX.sym("obs", 3 * n)
    ref = ca.SX.sym("ref", 3 * n)
    gain = ca.SX.sym("gain", 5 * n)
    w = ca.SX.sym("w", layout.size())
    tune = ca.SX.sym("tune", 4 * n + 5)

    x = fk(q)
    Ja = J(q)
    sg = signals(x, obs, ref, gain, n)
    kv = gain[4 * n:]
    qhat_dot = ca.solve(Ja, sg.xhat_dot)

    blk = layout.split(w)
    one = ca.DM.ones(1)
    z_in = {"M": ca.vertcat(one, q), "B": ca.vertcat(one, q, sg.xd_0),
            "g": ca.vertcat(one, q), "f": ca.vertcat(one, q, qhat_dot)}
    out, sig, dsig = {}, {}, {}
    for tag in "MBgf":
        out[tag], sig[tag], dsig[tag] = _net(blk[f"W_{tag}"], blk[f"V_{tag}"], z_in[tag], layout.activation)
    M_hat = ca.reshape(out["M"], n, n)
    B_hat = ca.reshape(out["B"], n, n)
    F = kv * sg.s + M_hat @ sg.xdd_r + B_hat @ sg.xd_r + out["g"] + out["f"]  # (17)
    tau = Ja.T @ F

    T = {name: tune[i * n:(i + 1) * n] for i, name in enumerate(TUNE_NAMES[:4])}
    T.update({name: tune[4 * n + i] for i, name in enumerate(TUNE_NAMES[4:])})
    for tag in "MB":  # matrix outputs (i, j) at i + n j take row i's rate
        T[f"F_{tag}"] = ca.repmat(T[f"F_{tag}"], n, 1)
    grads = {"M": ca.vec(sg.s @ sg.xdd_r.T), "B": ca.vec(sg.s @ sg.xd_r.T), "g": sg.s, "f": sg.s}
    w_dot = []
    for tag in "MBgf":
        Wd, Vd = _tune(blk[f"W_{tag}"], blk[f"V_{tag}"], z_in[tag], sig[tag], dsig[tag], grads[tag],
                       T[f"F_{tag}"], T[f"G_{tag}"], T["kappa"])
        w_dot += [ca.vec(Wd), ca.vec(Vd)]
    w_dot = ca.vertcat(*w_dot)

    Q, OBS, REF, GAIN, W, TUNE = ("q_m", q), ("obs", obs), ("ref", ref), ("gain", gain), ("w", w), ("tune", tune)
    u_gain = "1/s, 1/s^2, 1/s, 1/s, N s/m"
    h = ca.SX.sym("h")
    obs_next = observer_step(sg, obs, h, ca.vertcat(q, ref))
    return [
        Term("nn_signals", (Q, OBS, REF, GAIN, ("h", h)),
             (("x", x), ("J", Ja), ("xhat_dot", sg.xhat_dot), ("xd_r", sg.xd_r), ("xdd_r", sg.xdd_r),
              ("xd_0", sg.xd_0), ("s", sg.s), ("qhat_dot", qhat_dot), ("obs_next", obs_next)),
             "front of the fused NN step: x, J_a, signals (18)-(23), qhat' = J_a^-1 xhat', "
             "and the observer state one sample h later",
             {"q_m": "rad", "obs": "m, m/s, m s", "ref": "m, m/s, m/s^2", "gain": u_gain, "h": "s",
              "x": "m, rad", "J": "m/rad, 1", "xhat_dot": "m/s, rad/s", "xd_r": "m/s, rad/s",
              "xdd_r": "m/s^2, rad/s^2", "xd_0": "m/s, rad/s", "s": "m/s, rad/s", "qhat_dot": "rad/s",
              "obs_next": "m, m/s, m s"},
             jac=()),
        Term("nn_observer", (Q, OBS, REF, GAIN), (("obs_dot", sg.obs_dot),),
             "observer (28)-(29) and integral of e: d/dt (xhat, z, int e)",
             {"q_m": "rad", "obs": "m, m/s, m s", "ref": "m, m/s, m/s^2", "gain": u_gain, "obs_dot": "m/s, m/s^2, m"},
             jac=("obs",)),
        Term("nn_control", (Q, OBS, W, REF, GAIN),
             (("tau", tau), ("F", F), ("s", sg.s), ("x", x), ("xhat_dot", sg.xhat_dot)),
             "control law (17), tau = J_a^T F; s = r1 + r2 (23)",
             {"q_m": "rad", "obs": "m, m/s, m s", "w": "1", "ref": "m, m/s, m/s^2", "gain": u_gain,
              "tau": "N m", "F": "N, N m", "s": "m/s, rad/s", "x": "m, rad", "xhat_dot": "m/s, rad/s"},
             jac=("obs", "w")),
        Term("nn_tuning", (Q, OBS, W, REF, GAIN, TUNE), (("w_dot", w_dot),),
             "tuning laws (52)-(59): d/dt of the weight estimates",
             {"q_m": "rad", "obs": "m, m/s, m s", "w": "1", "ref": "m, m/s, m/s^2", "gain": u_gain,
              "tune": "1", "w_dot": "1/s"},
             jac=("obs",)),
    ]

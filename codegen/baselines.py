r"""The two controllers the paper compares against, in operational space.

Both receive velocity the way a PUMA without tachometers does: xd_est, a
backward difference of encoder-derived x (filtered or not, by the runtime).

* Inverse dynamics (Khatib 1987), true rigid-body model with armature, no
  friction compensation:
  F = M_x(q) (xdd_d + K_D edot + K_P e + K_I int e) + B_x(q, xd_est) xd_est + g_x(q),
  edot = xd_d - xd_est; gains are accelerations per unit error
  (K_P [1/s^2], K_D [1/s], K_I [1/s^3]).
* PD plus gravity: F = K_P e + K_D edot + g_x(q), gains as forces per unit
  error (K_P [N/m, N m/rad], K_D [N s/m, N m s/rad]).

tau = J_a^T F in both.
"""

from __future__ import annotations

import casadi as ca

from nnosc.codegen.term import Term


def build(model: dict[str, ca.Function], n: int = 6) -> list[Term]:
    """Baseline terms from the robot's ``fk``, ``J``, ``Mx``, ``Bx``, ``gx`` Functions."""
    q = ca.SX.sym("q_m", n)
    xd = ca.SX.sym("xd_est", n)
    ie = ca.SX.sym("int_e", n)
    ref = ca.SX.sym("ref", 3 * n)
    id_gain = ca.SX.sym("gain", 3 * n)
    pd_gain = ca.SX.sym("gain", 2 * n)
    x_d, xd_d, xdd_d = ref[:n], ref[n:2 * n], ref[2 * n:]
    x = model["fk"](q)
    Ja = model["J"](q)
    e, edot = x_d - x, xd_d - xd

    kp, kd, ki = id_gain[:n], id_gain[n:2 * n], id_gain[2 * n:]
    a_star = xdd_d + kd * edot + kp * e + ki * ie
    F_id = model["Mx"](q) @ a_star + model["Bx"](q, xd) @ xd + model["gx"](q)
    F_pd = pd_gain[:n] * e + pd_gain[n:] * edot + model["gx"](q)

    units = {"q_m": "rad", "xd_est": "m/s, rad/s", "int_e": "m s, rad s", "ref": "m, m/s, m/s^2",
             "tau": "N m", "F": "N, N m", "x": "m, rad"}
    return [
        Term("id_control", (("q_m", q), ("xd_est", xd), ("int_e", ie), ("ref", ref), ("gain", id_gain)),
             (("tau", Ja.T @ F_id), ("F", F_id), ("x", x)),
             "operational-space inverse dynamics (Khatib 1987), no friction compensation; gain = (K_P, K_D, K_I)",
             units | {"gain": "1/s^2, 1/s, 1/s^3"}, jac=("xd_est", "int_e")),
        Term("pd_control", (("q_m", q), ("xd_est", xd), ("ref", ref), ("gain", pd_gain)),
             (("tau", Ja.T @ F_pd), ("F", F_pd), ("x", x)),
             "PD plus gravity compensation; gain = (K_P, K_D)",
             units | {"gain": "N/m, N s/m"}, jac=("xd_est",)),
    ]

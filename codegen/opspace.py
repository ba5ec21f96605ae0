r"""Operational-space terms (1)-(6) as CasADi SX Functions.

Operational coordinates
-----------------------
x = (p, phi) in R^6: p [m] the tip position in the world frame; phi =
(roll, pitch, yaw) [rad] the ZYX Euler angles of R_ref^T R, i.e.
R_ref^T R = Rz(yaw) Ry(pitch) Rx(roll) (the URDF ``rpy`` convention), with
R_ref a constant task reference orientation fixed at generation time.
The coordinates are singular at pitch = +-pi/2 and wrap at roll, yaw = +-pi;
choosing R_ref equal to the task orientation keeps a task near phi = 0.

Jacobians
---------
J_a = dx/dq (the *analytic* Jacobian) is obtained by differentiating x(q), so
xdot = J_a qdot holds exactly and every row of J_a is a gradient:
dJ_ij/dq_k = dJ_ik/dq_j, which Property 7 needs. The *basic* Jacobian J_b
maps qdot to the tip twist (v, omega) in world axes; its angular rows are not
gradients. Every operational-space term exists in both variants (suffix
``_basic``; there xdot means the twist).

Joint-space B
-------------
B(q, qdot) is built in Christoffel form from M(q) alone,
B_ij = sum_k c_ijk qdot_k, c_ijk = 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i),
so that B(q, y) z = B(q, z) y and Mdot - 2B is skew-symmetric.
"""

from __future__ import annotations

import casadi as ca
import numpy as np

from nnosc.codegen.term import Term
from nnosc.codegen.urdf import JointParams


def euler_zyx(R: ca.SX) -> ca.SX:
    """(roll, pitch, yaw) [rad] of R = Rz(yaw) Ry(pitch) Rx(roll)."""
    roll = ca.atan2(R[2, 1], R[2, 2])
    pitch = ca.atan2(-R[2, 0], ca.sqrt(R[2, 1] ** 2 + R[2, 2] ** 2))
    yaw = ca.atan2(R[1, 0], R[0, 0])
    return ca.vertcat(roll, pitch, yaw)


def friction(qd: ca.SX, p: JointParams) -> ca.SX:
    """tau_f(qdot) of (6) [N m]: viscous + (Coulomb + Stribeck stiction) sgn(qdot)."""
    vis, cou, sti, dec = (ca.DM(getattr(p, k)) for k in ("viscous", "coulomb", "stiction", "stribeck"))
    return vis * qd + (cou + sti * ca.exp(-dec * qd**2)) * ca.sign(qd)  # (6)


def christoffel_B(M: ca.SX, q: ca.SX, qd: ca.SX) -> ca.SX:
    """Joint-space B(q, qdot) in Christoffel form from the symbolic M(q)."""
    Mdot = ca.jtimes(M, q, qd)  # sum_k dM_ij/dq_k qd_k
    dMqd = ca.jacobian(M @ qd, q)  # [i, j] = sum_k dM_ik/dq_j qd_k
    return 0.5 * (Mdot + dMqd - dMqd.T)


def _opspace(J, Jdot_of, M, B_of, g, tauf, xd):
    """Mx (2), Bx (14), gx (4), fx (5) for one Jacobian variant."""
    n = J.shape[1]
    Jinv = ca.solve(J, ca.SX.eye(n))
    JinvT = Jinv.T
    Mx = JinvT @ M @ Jinv  # (2)
    Mx = 0.5 * (Mx + Mx.T)  # exact symmetry in floating point
    qd_x = Jinv @ xd  # Property 5: qdot = J^-1 xdot
    Bx = (JinvT @ B_of(qd_x) - Mx @ Jdot_of(qd_x)) @ Jinv  # (3), (14)
    gx = JinvT @ g  # (4)
    fx = JinvT @ tauf  # (5)
    return Mx, Bx, gx, fx


def build(prims: dict[str, ca.Function], params: JointParams, R_ref: np.ndarray) -> list[Term]:
    """All terms to emit for one robot.

    Parameters
    ----------
    prims : joint-space Functions from :func:`nnosc.codegen.bridge.joint_space`.
    params : drive parameters (friction (6), armature).
    R_ref : (3, 3) task reference orientation in the world frame.
    """
    n = prims["M"].size1_out(0)
    q, qd, xd, tau = (ca.SX.sym(s, n) for s in ("q", "qd", "xd", "tau"))
    p, R = prims["pose"](q)
    phi = euler_zyx(ca.DM(R_ref).T @ R)
    x = ca.vertcat(p, phi)
    J = ca.jacobian(x, q)
    Jdot = ca.jtimes(J, q, qd)
    Jb = prims["J_basic"](q)
    Jbdot = prims["Jdot_basic"](q, qd)
    M = prims["M"](q)
    B = christoffel_B(M, q, qd)
    g = prims["g"](q)
    tauf = friction(qd, params)
    qdd = prims["aba"](q, qd, tau - tauf)

    def jdot_a(v):
        return ca.substitute(Jdot, qd, v)

    def jdot_b(v):
        return ca.substitute(Jbdot, qd, v)

    def b_of(v):
        return ca.substitute(B, qd, v)

    Mx, Bx, gx, fx = _opspace(J, jdot_a, M, b_of, g, tauf, xd)
    Mxb, Bxb, gxb, fxb = _opspace(Jb, jdot_b, M, b_of, g, tauf, xd)

    rad, m = "rad (m for prismatic joints)", "m, rad"
    Q, QD = ("q", q), ("qd", qd)
    XD = ("xd", xd)
    op_units = {"q": rad, "qd": "rad/s", "xd": "m/s, rad/s"}
    terms = [
        Term("pose", (Q,), (("p", p), ("R", R)), "tip position p [m] and rotation R in the world frame", {"q": rad, "p": "m", "R": "1"}),
        Term("fk", (Q,), (("x", x),), "operational coordinates x = (p, roll, pitch, yaw of R_ref^T R)", {"q": rad, "x": m}),
        Term("J", (Q,), (("J", J),), "analytic Jacobian J_a = dx/dq", {"q": rad, "J": "m/rad, 1"}),
        Term("Jdot", (Q, QD), (("Jdot", Jdot),), "dJ_a/dt along qd", {"q": rad, "qd": "rad/s", "Jdot": "m/(rad s), 1/s"}),
        Term("Jdot_qd", (Q, QD), (("Jdot_qd", Jdot @ qd),), "Jdot_a qd: xddot at zero joint acceleration", {"q": rad, "qd": "rad/s", "Jdot_qd": "m/s^2, rad/s^2"}),
        Term("J_basic", (Q,), (("J", Jb),), "basic Jacobian: qd -> (v, omega) at the tip, world axes", {"q": rad, "J": "m/rad, 1"}),
        Term("Jdot_basic", (Q, QD), (("Jdot", Jbdot),), "dJ_basic/dt along qd", {"q": rad, "qd": "rad/s", "Jdot": "m/(rad s), 1/s"}),
        Term("Jdot_qd_basic", (Q, QD), (("Jdot_qd", Jbdot @ qd),), "Jdot_basic qd: tip spatial acceleration at zero joint acceleration", {"q": rad, "qd": "rad/s", "Jdot_qd": "m/s^2, rad/s^2"}),
        Term("M", (Q,), (("M", M),), "joint-space inertia matrix with armature", {"q": rad, "M": "kg m^2"}),
        Term("C", (Q, QD), (("C", B),), "joint-space Coriolis/centrifugal matrix B(q, qd), Christoffel form", {"q": rad, "qd": "rad/s", "C": "kg m^2/s"}),
        Term("g", (Q,), (("g", g),), "joint-space gravity torque", {"q": rad, "g": "N m"}),
        Term("friction", (QD,), (("tau_f", tauf),), "joint friction tau_f(qd) of (6)", {"qd": "rad/s", "tau_f": "N m"}),
        Term("fd", (Q, QD, ("tau", tau)), (("qdd", qdd),), "forward dynamics (ABA) with armature and friction (6): M qdd + C qd + g + tau_f = tau", {"q": rad, "qd": "rad/s", "tau": "N m", "qdd": "rad/s^2"}),
        Term("Mx", (Q,), (("Mx", Mx),), "operational-space kinetic energy matrix (2)", {"q": rad, "Mx": "kg, kg m, kg m^2"}),
        Term("Bx", (Q, XD), (("Bx", Bx),), "operational-space Coriolis/centrifugal matrix B_x(q, xd) (3), (14)", op_units | {"Bx": "kg/s, kg m/s, kg m^2/s"}),
        Term("gx", (Q,), (("gx", gx),), "operational-space gravity force (4)", {"q": rad, "gx": "N, N m"}),
        Term("fx", (Q, QD), (("fx", fx),), "operational-space friction force (5)", {"q": rad, "qd": "rad/s", "fx": "N, N m"}),
        Term("Mx_basic", (Q,), (("Mx", Mxb),), "(2) with the basic Jacobian", {"q": rad, "Mx": "kg, kg m, kg m^2"}),
        Term("Bx_basic", (Q, XD), (("Bx", Bxb),), "(3) with the basic Jacobian; xd = tip twist (v, omega)", op_units | {"Bx": "kg/s, kg m/s, kg m^2/s"}),
        Term("gx_basic", (Q,), (("gx", gxb),), "(4) with the basic Jacobian", {"q": rad, "gx": "N, N m"}),
        Term("fx_basic", (Q, QD), (("fx", fxb),), "(5) with the basic Jacobian", {"q": rad, "qd": "rad/s", "fx": "N, N m"}),
    ]
    return terms

r"""An independent model of the PUMA 560 by Euler-Lagrange in sympy.

Shares no computation with the Pinocchio path: it reads only the numbers of
the parameter table in ``codegen/robots/puma560/make_urdf.py`` (DH_A, DH_D,
DH_ALPHA, MASS, COM, INERTIA, JM, GEAR) and derives, symbolically in q,

* standard DH link transforms A_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i),
  T_i = A_1 ... A_i (frame i after joint i; world = frame 0);
* COM positions p_ci = T_i c_i [m] and their Jacobians J_vi = dp_ci/dq;
  angular Jacobians J_wi = [z_0 ... z_{i-1}, 0 ...] (revolute joints);
* M(q) = sum_i m_i J_vi^T J_vi + J_wi^T R_i I_i R_i^T J_wi + diag(J_m G^2)
  [kg m^2], with I_i the inertia about the COM in DH frame i;
* g(q) = dV/dq, V = sum_i m_i g_0 e_z . p_ci, g_0 = 9.81 m/s^2 along -z of
  frame 0 [N m];
* the partial derivatives dM_ij/dq_k by ``sympy.diff`` (product rule on the
  factors of M, see :func:`derive`).

The Christoffel-form Coriolis matrix is then assembled numerically from the
lambdified derivatives,
C_ij = sum_k c_ijk qd_k, c_ijk = 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i),
which avoids a symbolic expression in qd while keeping every derivative
exact. Expressions are lambdified with common-subexpression elimination
(numpy backend); the derivation (a few seconds) is cached per process.
"""

from __future__ import annotations

import functools
import importlib.util

import numpy as np

from nnosc.verify.results import result

G0 = 9.81  # [m/s^2]


def table() -> dict:
    """The PUMA 560 parameter table (module constants of make_urdf.py)."""
    from nnosc import codegen

    path = codegen.PUMA560_URDF.with_name("make_urdf.py")
    spec = importlib.util.spec_from_file_location("_nnosc_puma560_table", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    keys = ("DH_A", "DH_D", "DH_ALPHA", "MASS", "COM", "INERTIA", "JM", "GEAR")
    return {k: getattr(mod, k) for k in keys}


def _dh(sp, theta, d, a, alpha):
    """Rz(theta) Tz(d) Tx(a) Rx(alpha) as a 4x4 sympy matrix."""
    ct, st = sp.cos(theta), sp.sin(theta)
    ca_, sa = sp.cos(alpha), sp.sin(alpha)
    return sp.Matrix([
        [ct, -st * ca_, st * sa, a * ct],
        [st, ct * ca_, -ct * sa, a * st],
        [0, sa, ca_, d],
        [0, 0, 0, 1],
    ])


def derive(tab: dict):
    """Symbolic q, M(q), g(q) and dM/dq (list over k of n x n matrices).

    With A_i = [J_vi; R_i^T J_wi] (6 x n) and D_i = diag(m_i, m_i, m_i, I_i),
    M = sum_i A_i^T D_i A_i + diag(J_m G^2), and by the product rule
    dM/dq_k = sum_i S_ik + S_ik^T with S_ik = (dA_i/dq_k)^T D_i A_i: sympy
    differentiates the small factors A_i instead of the large entries of M
    (same result, several times faster).
    """
    import sympy as sp

    n = len(tab["DH_A"])
    q = sp.symbols(f"q0:{n}")
    T = sp.eye(4)
    z_axes = []
    M = sp.diag(*[jm * gr * gr for jm, gr in zip(tab["JM"], tab["GEAR"])])  # armature J_m G^2
    dM = [sp.zeros(n, n) for _ in range(n)]
    V = 0
    for i in range(n):
        z_axes.append(T[:3, 2])
        alpha = sp.nsimplify(tab["DH_ALPHA"][i] / np.pi) * sp.pi  # exact cos/sin of +-pi/2
        T = T * _dh(sp, q[i], tab["DH_D"][i], tab["DH_A"][i], alpha)
        pc = (T * sp.Matrix([*tab["COM"][i], 1]))[:3, 0]
        Jw = sp.Matrix.hstack(*z_axes, sp.zeros(3, n - i - 1))
        A = sp.Matrix.vstack(pc.jacobian(q), T[:3, :3].T * Jw)  # [J_v; body-axes J_w]
        DA = sp.diag(*([tab["MASS"][i]] * 3), *tab["INERTIA"][i]) * A
        M += A.T * DA
        for k in range(i + 1):  # link i moves with q_0 .. q_i only
            S = A.diff(q[k]).T * DA
            dM[k] += S + S.T
        V += tab["MASS"][i] * G0 * pc[2]
    g = sp.Matrix([sp.diff(V, qi) for qi in q])
    return q, M, g, dM


@functools.lru_cache(maxsize=1)
def puma560():
    """Lambdified oracle (M, g, dM) of the PUMA 560; see :class:`Oracle`."""
    import sympy as sp

    q, M, g, dM = derive(table())
    f = sp.lambdify([q], [M, g, *dM], modules="numpy", cse=True)
    return Oracle(f)


class Oracle:
    """Numeric view of the symbolic model: M(q), C(q, qd), g(q)."""

    def __init__(self, f):
        self._f = f  # q -> [M, g, dM/dq_0, ..., dM/dq_{n-1}]

    def _eval(self, q):
        return self._f(np.asarray(q, dtype=float))

    def M(self, q):
        """Joint-space inertia with armature [kg m^2], (n, n)."""
        return np.array(self._eval(q)[0], dtype=float)

    def g(self, q):
        """Gravity torque [N m], (n,)."""
        return np.array(self._eval(q)[1], dtype=float).ravel()

    def dM(self, q):
        """dM/dq, (n, n, n) with [i, j, k] = dM_ij/dq_k."""
        return np.stack([np.array(m, dtype=float) for m in self._eval(q)[2:]], axis=2)

    def C(self, q, qd):
        """Christoffel-form Coriolis matrix [kg m^2/s], (n, n)."""
        D = self.dM(q)
        c = 0.5 * (D + D.transpose(0, 2, 1) - D.transpose(2, 0, 1))  # [i,j,k]: D_ijk + D_ikj - D_jki
        return c @ np.asarray(qd, dtype=float)


def _rel(a, b):
    """max |a - b| / max |b|."""
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1e-300))


def compare(robot, oracle, qs, qds, tol: float = 1e-9) -> dict:
    r"""Relative error of a robot's M, C, g against an oracle at samples.

    Error of each term: max |A_robot - A_oracle| / max |A_oracle| per sample;
    ``value`` is the worst over terms and samples, pass if below ``tol``.
    ``robot`` needs ``M(q)``, ``C(q, qd)``, ``g(q)``.
    """
    errs = {"M": 0.0, "C": 0.0, "g": 0.0}
    for q, qd in zip(qs, qds):
        errs["M"] = max(errs["M"], _rel(robot.M(q), oracle.M(q)))
        errs["C"] = max(errs["C"], _rel(robot.C(q, qd), oracle.C(q, qd)))
        errs["g"] = max(errs["g"], _rel(robot.g(q), oracle.g(q)))
    worst = max(errs.values())
    return result("sympy_oracle", worst < tol, worst, tol,
                  f"M {errs['M']:.2g}, C {errs['C']:.2g}, g {errs['g']:.2g} relative error over {len(qs)} samples",
                  errors=errs)

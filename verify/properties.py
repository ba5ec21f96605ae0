r"""Properties 1, 2, 4, 6 and 7 of the effector dynamics (1), on samples.

Every check takes a :class:`Model`: plain callables on numpy arrays, so a
generated robot (:func:`model`) and a deliberately altered one can be checked
the same way. Norms: ``||v||`` is the Euclidean norm, ``||A||_2`` the spectral
norm (largest singular value) and ``||A||_F`` the Frobenius norm. The paper
(after (8)) says "2-norm (Frobenius norm)"; the bounds are reported with the
spectral norm, which is the smaller of the two (||A||_2 <= ||A||_F).

Units are mixed by construction: x = (p [m], phi [rad]), so M_x has blocks in
kg, kg m and kg m^2, and its eigenvalues (7) are figures of a mixed-unit
matrix, meaningful only for this choice of coordinates.
"""

from __future__ import annotations

import dataclasses
from typing import Callable

import numpy as np

from nnosc.verify.results import result

Array = np.ndarray


@dataclasses.dataclass(frozen=True)
class Model:
    """Operational-space terms of one Jacobian variant, as callables.

    Attributes
    ----------
    name : variant label ("analytic" or "basic").
    Mx : q -> (n, n) kinetic energy matrix M_x(q) (2).
    Bx : (q, xd) -> (n, n) Coriolis/centrifugal matrix B_x(q, xd) (14).
    J : q -> (n, n) the Jacobian with xd = J(q) qd.
    gx : q -> (n,) gravity force g_x(q) (4).
    Mx_jac_q : q -> (n*n, n) d vec(M_x)/dq, vec column-major.
    fk : q -> (n,) operational coordinates (for the admissible region).
    J_a : q -> (n, n) analytic Jacobian (for the admissible region).
    """

    name: str
    Mx: Callable[[Array], Array]
    Bx: Callable[[Array, Array], Array]
    J: Callable[[Array], Array]
    gx: Callable[[Array], Array]
    Mx_jac_q: Callable[[Array], Array]
    fk: Callable[[Array], Array]
    J_a: Callable[[Array], Array]

    def Mdot(self, q: Array, qd: Array) -> Array:
        """dM_x/dt = sum_k dM_x/dq_k qd_k from the analytic derivative, (n, n)."""
        n = len(q)
        return (self.Mx_jac_q(q) @ qd).reshape((n, n), order="F")


def check_name(base: str, m) -> str:
    """Check name: the analytic formulation is the default, others get a suffix."""
    return base if m.name == "analytic" else f"{base}_{m.name}"


def model(robot, variant: str = "analytic") -> Model:
    """The :class:`Model` of a loaded robot (``nnosc.load``).

    ``variant="analytic"`` uses J_a = dx/dq and the functions ``Mx``, ``Bx``,
    ``gx``; ``"basic"`` the basic Jacobian (xd = tip twist) and ``Mx_basic``,
    ``Bx_basic``, ``gx_basic``.
    """
    from nnosc.verify import VerifyError

    suffix = {"analytic": "", "basic": "_basic"}.get(variant)
    if suffix is None:
        raise VerifyError(f"unknown Jacobian variant '{variant}' (analytic or basic)")
    fn = robot.call
    return Model(
        name=variant,
        Mx=lambda q: fn("Mx" + suffix, q),
        Bx=lambda q, xd: fn("Bx" + suffix, q, xd),
        J=lambda q: fn("J" + suffix, q),
        gx=lambda q: fn("gx" + suffix, q),
        Mx_jac_q=lambda q: fn(f"Mx{suffix}_jac_q", q),
        fk=lambda q: fn("fk", q),
        J_a=lambda q: fn("J", q),
    )


def _worst(values):
    """Index and value of the largest entry."""
    i = int(np.argmax(values))
    return i, float(values[i])


def property1_Mx_pd(m: Model, qs: Array, sym_tol: float = 1e-12) -> dict:
    r"""Property 1: M_x(q) symmetric positive definite; extremes M_m, M_M of (7).

    Over the samples: asymmetry ||M_x - M_x^T||_F / ||M_x||_F <= sym_tol and
    M_m = min_q lambda_min(M_x(q)) > 0, M_M = max_q lambda_max(M_x(q)).
    ``value`` is M_m; ``bound`` 0.
    """
    asym, lo, hi = [], [], []
    for q in qs:
        Mx = m.Mx(q)
        asym.append(np.linalg.norm(Mx - Mx.T) / np.linalg.norm(Mx))
        ev = np.linalg.eigvalsh(0.5 * (Mx + Mx.T))  # (7)
        lo.append(ev[0])
        hi.append(ev[-1])
    i_min = int(np.argmin(lo))
    i_max, M_M = _worst(hi)
    M_m, worst_asym = float(lo[i_min]), max(asym)
    return result(
        check_name("property1_Mx_pd", m), M_m > 0 and worst_asym <= sym_tol, M_m, 0.0,
        f"M_m={M_m:.4g}, M_M={M_M:.4g} over {len(qs)} samples; max asymmetry {worst_asym:.2g}",
        M_m=M_m, M_M=M_M, asymmetry=worst_asym, q_min=qs[i_min], q_max=qs[i_max],
    )


def skew_residual(m: Model, q: Array, qd: Array) -> float:
    r"""||S + S^T||_F / (||Mdot_x||_F + 2 ||B_x||_F), S = Mdot_x - 2 B_x(q, J qd) (9)."""
    xd = m.J(q) @ qd
    Md, Bx = m.Mdot(q, qd), m.Bx(q, xd)
    S = Md - 2.0 * Bx  # (9): skew-symmetric
    return float(np.linalg.norm(S + S.T) / (np.linalg.norm(Md) + 2.0 * np.linalg.norm(Bx) + 1e-300))


def property2_skew(m: Model, qs: Array, qds: Array, tol: float = 1e-9) -> dict:
    r"""Property 2: Mdot_x - 2 B_x(q, xd) is skew-symmetric (9).

    xd = J(q) qd; Mdot_x is the analytic derivative (d vec M_x/dq) qd, no
    finite differences. ``value`` is the worst :func:`skew_residual` over the
    pairs (q, qd); pass if below ``tol``.
    """
    res = [skew_residual(m, q, qd) for q, qd in zip(qs, qds)]
    i, worst = _worst(res)
    return result(
        check_name("property2_skew", m), worst < tol, worst, tol,
        f"max ||S+S^T||/(||Mdot_x||+2||B_x||) over {len(res)} samples",
        q=qs[i], qd=qds[i],
    )


def property4_gx_bound(m: Model, qs: Array) -> dict:
    r"""Property 4: g_M = max_q ||g_x(q)|| (13) [N, N m mixed], Euclidean norm."""
    norms = [np.linalg.norm(m.gx(q)) for q in qs]
    i, g_M = _worst(norms)
    return result(check_name("property4_gx_bound", m), np.isfinite(g_M), g_M, None,
                  f"g_M = max ||g_x|| over {len(qs)} samples", q=qs[i])


def bx_ratio(m: Model, q: Array, xd: Array) -> float:
    r"""||B_x(q, xd)||_2 / ||xd||: the constant of (15) at one sample."""
    return float(np.linalg.norm(m.Bx(q, xd), 2) / np.linalg.norm(xd))


def property6_Bx_bound(m: Model, qs: Array, xds: Array, tol: float = 1e-9) -> dict:
    r"""Property 6: B_x,M = max ||B_x(q, xd)||_2 / ||xd|| (15).

    The ratio is a constant only if B_x is linear in xd (Property 5); the check
    also requires ||B_x(q, 2 xd) - 2 B_x(q, xd)||_F / ||2 B_x(q, xd)||_F < tol.
    ``value`` is B_x,M (spectral norm); Frobenius figure in ``frobenius``.
    """
    ratios, frob, lin = [], [], []
    for q, xd in zip(qs, xds):
        B1, B2 = m.Bx(q, xd), m.Bx(q, 2.0 * xd)
        ratios.append(np.linalg.norm(B1, 2) / np.linalg.norm(xd))
        frob.append(np.linalg.norm(B1) / np.linalg.norm(xd))
        lin.append(np.linalg.norm(B2 - 2.0 * B1) / (2.0 * np.linalg.norm(B1) + 1e-300))
    i, B_M = _worst(ratios)
    worst_lin = max(lin)
    return result(
        check_name("property6_Bx_bound", m), worst_lin < tol, B_M, None,
        f"B_x,M = max ||B_x||_2/||xd|| over {len(ratios)} samples; linearity residual {worst_lin:.2g}",
        frobenius=max(frob), linearity=worst_lin, q=qs[i], xd=xds[i],
    )


def symmetry_residual(m: Model, q: Array, y: Array, z: Array) -> float:
    r"""||B_x(q,y) z - B_x(q,z) y|| / (||B_x(q,y) z|| + ||B_x(q,z) y||) (16)."""
    a, b = m.Bx(q, y) @ z, m.Bx(q, z) @ y
    return float(np.linalg.norm(a - b) / (np.linalg.norm(a) + np.linalg.norm(b) + 1e-300))


def property7(m: Model, qs: Array, ys: Array, zs: Array, tol: float = 1e-9,
              expected_to_fail: bool = False) -> dict:
    r"""Property 7: B_x(q, y) z = B_x(q, z) y for all y, z (16).

    ``value`` is the worst :func:`symmetry_residual`; pass if below ``tol``.
    It holds with the analytic Jacobian and the Christoffel-form B; with the
    basic Jacobian it does not (its angular rows are not gradients, so
    Jdot(q, y) z != Jdot(q, z) y): call that variant with
    ``expected_to_fail=True``.
    """
    res = [symmetry_residual(m, q, y, z) for q, y, z in zip(qs, ys, zs)]
    i, worst = _worst(res)
    return result(
        f"property7_{m.name}", worst < tol, worst, tol,
        f"max ||B_x(q,y)z - B_x(q,z)y|| / (||B_x(q,y)z|| + ||B_x(q,z)y||) over {len(res)} samples",
        expected_to_fail=expected_to_fail, q=qs[i], y=ys[i], z=zs[i],
    )

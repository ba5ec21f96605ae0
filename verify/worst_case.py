r"""Worst cases of the property constants by optimization.

Method
------
The functions under test are the generated C, not CasADi expressions. Rather
than re-deriving a symbolic twin of the model (which would verify the twin),
the searches run IPOPT (``casadi.nlpsol(..., "ipopt")``) on the compiled
functions themselves, wrapped as ``casadi.Callback`` objects whose exact first
derivatives come from the generated Jacobians (``Mx_jac_q``, ``Bx_jac_q``,
``Bx_jac_xd``, ``gx_jac_q``, ``J_jac_q``, ``fk_jac_q``). Second derivatives are
approximated by IPOPT's limited-memory BFGS. Each search starts from the worst
random samples and keeps the best *feasible* point; its figure is recomputed
from scratch at that point (eigenvalues, spectral norm), so a failed or
inaccurate solve can only under-report, never report a wrong value.

Admissible region (as in :mod:`nnosc.verify.sampling`): joint limits as
variable bounds, and the smooth constraints

    log cond_2(J_a(q)) <= log cond_max,   pitch(q)^2 <= (pi/2 - margin)^2,

with d sigma_i/dq_k = u_i^T (dJ_a/dq_k) v_i from the SVD J_a = U S V^T.
IPOPT gets both bounds tightened by 1e-3 so that its solution (feasible
only to a tolerance) still lies in the region. The objectives grow steeply
toward the cond(J_a) bound, where IPOPT may stop at an infeasible point;
the search then backs off along the segment from the start to that point,
by bisection, to the last admissible point.

Eigenvalue extremes (7) use the Rayleigh quotient: min / max over (q, z) of
z^T M_x(q) z subject to z^T z = 1. B_x,M (15) is the max over (q, xd, u, w)
of u^T B_x(q, xd) w with unit xd, u, w (the spectral norm is the max of that
bilinear form). g_M (13) maximizes ||g_x(q)||^2.

Identity residuals (Properties 2 and 7) are rounding-level numbers when the
identity holds; they are not smooth functions worth a gradient. Their worst
case is sought by a derivative-free random local search around the worst
samples (:func:`refine_max`).
"""

from __future__ import annotations

import dataclasses
from typing import Callable

import casadi as ca
import numpy as np

from nnosc.verify import sampling
from nnosc.verify.properties import Model, check_name
from nnosc.verify.results import result


@dataclasses.dataclass(frozen=True)
class Derivs:
    """Generated first derivatives a search needs (column-major vec).

    J_jac_q : q -> d vec(J_a)/dq (n*n, n);  fk_jac_q : q -> dx/dq (n, n);
    Mx_jac_q : q -> d vec(M_x)/dq;  Bx_jac_q, Bx_jac_xd : (q, xd) -> d vec(B_x)/d.;
    gx_jac_q : q -> dg_x/dq (n, n).
    """

    J_jac_q: Callable
    fk_jac_q: Callable
    Mx_jac_q: Callable
    Bx_jac_q: Callable
    Bx_jac_xd: Callable
    gx_jac_q: Callable


def derivs(robot, variant: str = "analytic") -> Derivs:
    """The :class:`Derivs` of a loaded robot for one Jacobian variant."""
    s = "" if variant == "analytic" else "_basic"
    f = robot.call
    return Derivs(
        J_jac_q=lambda q: f("J_jac_q", q),
        fk_jac_q=lambda q: f("fk_jac_q", q),
        Mx_jac_q=lambda q: f(f"Mx{s}_jac_q", q),
        Bx_jac_q=lambda q, xd: f(f"Bx{s}_jac_q", q, xd),
        Bx_jac_xd=lambda q, xd: f(f"Bx{s}_jac_xd", q, xd),
        gx_jac_q=lambda q: f(f"gx{s}_jac_q", q),
    )


class _Jacobian(ca.Callback):
    """d fun/dx of a :class:`_Numpy` callback (inputs x and the nominal output)."""

    def __init__(self, name, nx, nf, jac):
        ca.Callback.__init__(self)
        self._nx, self._nf, self._jac = nx, nf, jac
        self.construct(name, {})

    def get_n_in(self):
        return 2

    def get_n_out(self):
        return 1

    def get_sparsity_in(self, i):
        return ca.Sparsity.dense(self._nx, 1) if i == 0 else ca.Sparsity.dense(self._nf, 1)

    def get_sparsity_out(self, i):
        return ca.Sparsity.dense(self._nf, self._nx)

    def eval(self, arg):
        return [ca.DM(self._jac(np.array(arg[0]).ravel()))]


class _Numpy(ca.Callback):
    """A numpy function x (nx,) -> (nf,) with its Jacobian, for IPOPT."""

    def __init__(self, name, nx, nf, fun, jac):
        ca.Callback.__init__(self)
        self._nx, self._nf, self._fun = nx, nf, fun
        self._jcb = _Jacobian(name + "_jac", nx, nf, jac)
        self.construct(name, {})

    def get_n_in(self):
        return 1

    def get_n_out(self):
        return 1

    def get_sparsity_in(self, i):
        return ca.Sparsity.dense(self._nx, 1)

    def get_sparsity_out(self, i):
        return ca.Sparsity.dense(self._nf, 1)

    def eval(self, arg):
        return [ca.DM(self._fun(np.array(arg[0]).ravel()))]

    def has_jacobian(self, *args):
        return True

    def get_jacobian(self, name, inames, onames, opts):
        return self._jcb


def _region(m: Model, d: Derivs, q, cond_max, pitch_margin):
    """Constraint values c(q) <= 0 of the admissible region and dc/dq (2, n)."""
    n = len(q)
    U, s, Vt = np.linalg.svd(m.J_a(q))
    dJ = d.J_jac_q(q)  # (n*n, n), column-major vec
    ds_max = np.kron(Vt[0], U[:, 0]) @ dJ  # u^T dJ v = (v kron u) . vec dJ
    ds_min = np.kron(Vt[-1], U[:, -1]) @ dJ
    pitch = m.fk(q)[4]
    c = np.array([np.log(s[0] / s[-1]) - np.log(cond_max), pitch**2 - (np.pi / 2 - pitch_margin) ** 2])
    dc = np.vstack([ds_max / s[0] - ds_min / s[-1], 2.0 * pitch * d.fk_jac_q(q)[4]])
    assert dc.shape == (2, n)
    return c, dc


def _solve(fun, jac, x0, lbx, ubx, lbg, ubg, max_iter):
    """One IPOPT run on callbacks: min f(x) s.t. lbg <= c(x) <= ubg, fun -> [f; c]."""
    nx, nf = len(x0), 1 + len(lbg)
    cb = _Numpy("nnosc_verify_fg", nx, nf, fun, jac)
    x = ca.MX.sym("x", nx)
    fg = cb(x)
    opts = {
        "ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
        "ipopt.hessian_approximation": "limited-memory", "ipopt.max_iter": max_iter,
        "ipopt.tol": 1e-8, "ipopt.acceptable_tol": 1e-5, "ipopt.mu_strategy": "adaptive",
        "ipopt.bound_push": 1e-6, "ipopt.bound_frac": 1e-6,
    }
    solver = ca.nlpsol("nnosc_verify", "ipopt", {"x": x, "f": fg[0], "g": fg[1:]}, opts)
    sol = solver(x0=x0, lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg)
    return np.array(sol["x"]).ravel()


def _search(objective, q0s, extra0s, lower, upper, n_extra, unit_blocks, m, d, cond_max, pitch_margin,
            figure, max_iter):
    """Minimize objective(q, e) -> (f, df/dq, df/de) from each start; keep the best figure.

    e are the extra variables, split into ``unit_blocks`` equal blocks of unit
    norm. ``figure(q, e)`` recomputes the figure (larger is worse) at a point.
    """
    n = len(lower)
    nb = len(unit_blocks)
    big = 1e3  # bounds on the unit-norm blocks, never active

    def fun(x):
        q, e = x[:n], x[n:]
        f, _, _ = objective(q, e)
        c, _ = _region(m, d, q, cond_max, pitch_margin)
        units = [e[a:b] @ e[a:b] - 1.0 for a, b in unit_blocks]
        return np.concatenate([[f], c, units])

    def jac(x):
        q, e = x[:n], x[n:]
        _, fq, fe = objective(q, e)
        _, dc = _region(m, d, q, cond_max, pitch_margin)
        rows = [np.concatenate([fq, fe]), *np.hstack([dc, np.zeros((2, n_extra))])]
        for a, b in unit_blocks:
            r = np.zeros(n + n_extra)
            r[n + a:n + b] = 2.0 * e[a:b]
            rows.append(r)
        return np.vstack(rows)

    lbx = np.concatenate([lower, -big * np.ones(n_extra)])
    ubx = np.concatenate([upper, big * np.ones(n_extra)])
    lbg = np.concatenate([[-np.inf, -np.inf], np.zeros(nb)])
    ubg = np.concatenate([[-1e-3, -1e-3], np.zeros(nb)])  # region slightly tightened: IPOPT ends feasible
    best = (-np.inf, None, None)
    for q0, e0 in zip(q0s, extra0s):
        x0 = np.concatenate([q0, e0])
        x = _solve(fun, jac, x0, lbx, ubx, lbg, ubg, max_iter)
        q_end = np.clip(x[:n], lower, upper)
        t = _back_off(lambda q: sampling.admissible(m.J_a, m.fk, q, cond_max, pitch_margin), q0, q_end)
        for tc in {t, 0.0}:  # the start is admissible: never worse than the samples
            q, e = q0 + tc * (q_end - q0), e0 + tc * (x[n:] - e0)
            val = figure(q, e)
            if val > best[0]:
                best = (val, q, e)
    return best


def _back_off(ok, q0, q1, steps: int = 30) -> float:
    """Largest t in [0, 1] found by bisection with q0 + t (q1 - q0) admissible (q0 is)."""
    if ok(q1):
        return 1.0
    lo, hi = 0.0, 1.0
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ok(q0 + mid * (q1 - q0)) else (lo, mid)
    return lo


def _unit(v):
    return v / np.linalg.norm(v)


def _top(values, k):
    return list(np.argsort(values)[::-1][:k])


def eig_extreme(m: Model, d: Derivs, qs, lower, upper, sense: str, starts: int = 3,
                cond_max: float = sampling.COND_MAX, pitch_margin: float = sampling.PITCH_MARGIN,
                max_iter: int = 100) -> dict:
    r"""Worst M_m (``sense="min"``) or M_M (``"max"``) of (7) over the admissible region.

    Minimizes lambda_min(M_x(q)) (maximizes lambda_max) over q. For a simple
    eigenvalue with unit eigenvector v the gradient is the Rayleigh quotient's,
    d lambda/dq_k = v^T (dM_x/dq_k) v = (v kron v) . d vec(M_x)/dq_k; this
    form (v eliminated) is better conditioned for IPOPT than carrying z with
    z^T z = 1 as extra variables. Started from the ``starts`` samples with the
    smallest (largest) eigenvalue. ``value`` is lambda_min or lambda_max of
    M_x at the configuration found.
    """
    sign = 1.0 if sense == "min" else -1.0
    k = 0 if sense == "min" else -1
    key = [-sign * np.linalg.eigvalsh(m.Mx(q))[k] for q in qs]
    idx = _top(key, starts)

    def objective(q, e):
        w, V = np.linalg.eigh(m.Mx(q))
        v = V[:, k]
        return sign * w[k], sign * np.kron(v, v) @ m.Mx_jac_q(q), np.zeros(0)

    def figure(q, e):
        return -sign * np.linalg.eigvalsh(m.Mx(q))[k]

    val, q, _ = _search(objective, [qs[i] for i in idx], [np.zeros(0)] * len(idx), lower, upper, 0, [], m, d,
                        cond_max, pitch_margin, figure, max_iter)
    label = "M_m" if sense == "min" else "M_M"
    value = -sign * val
    passed = value > 0 if sense == "min" else np.isfinite(value)
    return result(check_name(f"worst_{label}", m), passed, value, 0.0 if sense == "min" else None,
                  f"{label} of (7) by IPOPT from {starts} starts, cond(J_a) <= {cond_max:g}",
                  sample_value=-sign * key[idx[0]], q=q)


def bx_norm_max(m: Model, d: Derivs, qs, xds, lower, upper, starts: int = 3,
                cond_max: float = sampling.COND_MAX, pitch_margin: float = sampling.PITCH_MARGIN,
                max_iter: int = 100) -> dict:
    r"""Worst B_x,M of (15): max ||B_x(q, xd)||_2 over unit xd, admissible q.

    max u^T B_x(q, xd) w over (q, xd, u, w), all three unit vectors; B_x is
    linear in xd so this is max ||B_x||_2/||xd||. Gradients:
    d/dq = (w kron u) . d vec B_x/dq, d/dxd = (w kron u) . d vec B_x/dxd,
    d/du = B_x w, d/dw = B_x^T u. ``value`` is the spectral norm recomputed
    at the point found.
    """
    n = len(lower)
    ratios = [np.linalg.norm(m.Bx(q, xd), 2) / np.linalg.norm(xd) for q, xd in zip(qs, xds)]
    idx = _top(ratios, starts)
    e0s = []
    for i in idx:
        xd = _unit(xds[i])
        U, _, Vt = np.linalg.svd(m.Bx(qs[i], xd))
        e0s.append(np.concatenate([xd, U[:, 0], Vt[0]]))

    def objective(q, e):
        xd, u, w = e[:n], e[n:2 * n], e[2 * n:]
        B = m.Bx(q, xd)
        k = np.kron(w, u)
        return -u @ B @ w, -k @ d.Bx_jac_q(q, xd), -np.concatenate([k @ d.Bx_jac_xd(q, xd), B @ w, B.T @ u])

    def figure(q, e):
        return float(np.linalg.norm(m.Bx(q, _unit(e[:n])), 2))

    blocks = [(0, n), (n, 2 * n), (2 * n, 3 * n)]
    val, q, e = _search(objective, [qs[i] for i in idx], e0s, lower, upper, 3 * n, blocks, m, d,
                        cond_max, pitch_margin, figure, max_iter)
    return result(check_name("worst_Bx_M", m), np.isfinite(val), val, None,
                  f"B_x,M of (15), spectral norm, by IPOPT from {starts} starts, cond(J_a) <= {cond_max:g}",
                  sample_value=ratios[idx[0]], q=q, xd=_unit(e[:n]))


def gx_norm_max(m: Model, d: Derivs, qs, lower, upper, starts: int = 3,
                cond_max: float = sampling.COND_MAX, pitch_margin: float = sampling.PITCH_MARGIN,
                max_iter: int = 100) -> dict:
    r"""Worst g_M of (13): max ||g_x(q)|| over the admissible region.

    Minimizes -||g_x||^2, gradient -2 (dg_x/dq)^T g_x.
    """
    norms = [np.linalg.norm(m.gx(q)) for q in qs]
    idx = _top(norms, starts)

    def objective(q, e):
        g = m.gx(q)
        return -g @ g, -2.0 * g @ d.gx_jac_q(q), np.zeros(0)

    def figure(q, e):
        return float(np.linalg.norm(m.gx(q)))

    val, q, _ = _search(objective, [qs[i] for i in idx], [np.zeros(0)] * len(idx), lower, upper, 0, [],
                        m, d, cond_max, pitch_margin, figure, max_iter)
    return result(check_name("worst_g_M", m), np.isfinite(val), val, None,
                  f"g_M of (13) by IPOPT from {starts} starts, cond(J_a) <= {cond_max:g}",
                  sample_value=norms[idx[0]], q=q)


def refine_max(fun, x0, admissible, rng: np.random.Generator, step: float = 0.05, iters: int = 100):
    """Derivative-free local search: the largest fun(x) found near x0.

    Random Gaussian steps (std ``step``, halved after 10 misses in a row),
    accepted when ``admissible(x)`` and fun does not decrease.

    Returns
    -------
    (best value, best x).
    """
    x, f = np.array(x0, dtype=float), fun(x0)
    misses = 0
    for _ in range(iters):
        cand = x + rng.normal(0.0, step, x.shape)
        if admissible(cand):
            fc = fun(cand)
            if fc >= f:
                x, f, misses = cand, fc, 0
                continue
        misses += 1
        if misses >= 10:
            step, misses = 0.5 * step, 0
    return f, x


def residual_max(check: dict, residual, m: Model, lower, upper, rng: np.random.Generator,
                 cond_max: float = sampling.COND_MAX, pitch_margin: float = sampling.PITCH_MARGIN,
                 iters: int = 100) -> dict:
    r"""Refine the worst sample of an identity check by :func:`refine_max`.

    ``check`` is a result of :func:`~nnosc.verify.properties.property2_skew`
    or :func:`~nnosc.verify.properties.property7`; ``residual(m, q, *vs)`` its
    per-sample residual, with the velocity vectors ``vs`` taken from the
    result (keys after ``q``). The search moves q only (joint box and
    admissible region enforced). Returns the check with ``value``, ``passed``
    and ``q`` updated and the sample figure kept in ``sample_value``.
    """
    vkeys = [k for k in ("qd", "y", "z") if k in check]
    vs = [np.asarray(check[k]) for k in vkeys]

    def ok(q):
        return bool(np.all(q >= lower) and np.all(q <= upper)) and sampling.admissible(
            m.J_a, m.fk, q, cond_max, pitch_margin)

    f, q = refine_max(lambda q: residual(m, q, *vs), np.asarray(check["q"]), ok, rng, iters=iters)
    out = dict(check)
    out.update(name=check["name"] + "_searched", value=float(f), sample_value=check["value"], q=q.tolist(),
               passed=bool(f < check["bound"]), detail=check["detail"] + f"; then {iters} local search steps")
    return out

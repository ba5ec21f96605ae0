"""Sampling, Properties 1-7 and worst-case searches on the PUMA, and on broken models."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from conftest import rng
from nnosc import codegen
from nnosc.verify import VerifyError, sampling, worst_case
from nnosc.verify import properties as props

N = 30


@pytest.fixture(scope="module")
def limits():
    return sampling.joint_limits(codegen.PUMA560_URDF)


@pytest.fixture(scope="module")
def data(puma, limits):
    gen = rng(3)
    qs = sampling.configurations(puma.J, puma.fk, *limits, N, gen)
    qds, ys, zs = (sampling.velocities(N, 6, gen) for _ in range(3))
    return qs, qds, ys, zs


@pytest.fixture(scope="module")
def analytic(puma):
    return props.model(puma, "analytic")


@pytest.fixture(scope="module")
def basic(puma):
    return props.model(puma, "basic")


def test_samples_are_admissible(puma, limits, data):
    qs = data[0]
    lo, hi = limits
    assert qs.shape == (N, 6)
    assert np.all(qs >= lo) and np.all(qs <= hi)
    assert max(np.linalg.cond(puma.J(q)) for q in qs) <= sampling.COND_MAX
    assert max(abs(puma.fk(q)[4]) for q in qs) <= np.pi / 2 - sampling.PITCH_MARGIN
    assert len({tuple(q) for q in qs}) == N


def test_sampling_rejects_singular_configurations(puma, limits):
    q_wrist = np.array([0.3, 0.5, -1.0, 0.2, 0.0, 0.1])  # q5 = 0: wrist singularity
    assert not sampling.admissible(puma.J, puma.fk, q_wrist)
    with pytest.raises(VerifyError):
        sampling.configurations(puma.J, puma.fk, *limits, 5, rng(0), cond_max=1.0, max_tries=50)


def test_property1_holds(analytic, data):
    r = props.property1_Mx_pd(analytic, data[0])
    assert r["passed"] and 0 < r["M_m"] == r["value"] < r["M_M"]


def test_property1_fails_for_indefinite_or_asymmetric_Mx(analytic, data):
    shift = props.property1_Mx_pd(analytic, data[0])["M_m"] * 2
    indefinite = dataclasses.replace(analytic, Mx=lambda q: analytic.Mx(q) - shift * np.eye(6))
    assert not props.property1_Mx_pd(indefinite, data[0])["passed"]
    E = np.zeros((6, 6))
    E[0, 1] = 1e-6
    asym = dataclasses.replace(analytic, Mx=lambda q: analytic.Mx(q) + E)
    assert not props.property1_Mx_pd(asym, data[0])["passed"]


@pytest.mark.parametrize("variant", ["analytic", "basic"])
def test_property2_holds_for_both_jacobians(request, variant, data):
    m = request.getfixturevalue(variant)
    r = props.property2_skew(m, data[0], data[1])
    assert r["passed"] and r["value"] < 1e-11


def test_property2_fails_with_non_skew_B_or_wrong_Mdot(analytic, data):
    K = np.diag(np.arange(1.0, 7.0))  # symmetric: S + S^T = -4 K != 0
    bad_B = dataclasses.replace(analytic, Bx=lambda q, xd: analytic.Bx(q, xd) + np.linalg.norm(xd) * K)
    assert not props.property2_skew(bad_B, data[0], data[1])["passed"]
    bad_Mdot = dataclasses.replace(analytic, Mx_jac_q=lambda q: 1.01 * analytic.Mx_jac_q(q))
    assert props.property2_skew(bad_Mdot, data[0], data[1])["value"] > 1e-4


def test_property4_and_6_bounds(analytic, data):
    g = props.property4_gx_bound(analytic, data[0])
    assert g["passed"] and g["value"] == pytest.approx(max(np.linalg.norm(analytic.gx(q)) for q in data[0]))
    b = props.property6_Bx_bound(analytic, data[0], data[1])
    assert b["passed"] and 0 < b["value"] <= b["frobenius"]
    q, xd = np.array(b["q"]), np.array(b["xd"])
    assert b["value"] == pytest.approx(np.linalg.norm(analytic.Bx(q, xd), 2) / np.linalg.norm(xd))


def test_property6_fails_for_B_not_linear_in_xd(analytic, data):
    bad = dataclasses.replace(analytic, Bx=lambda q, xd: analytic.Bx(q, xd) * np.linalg.norm(xd))
    assert not props.property6_Bx_bound(bad, data[0], data[1])["passed"]


def test_property4_fails_for_non_finite_gravity(analytic, data):
    bad = dataclasses.replace(analytic, gx=lambda q: analytic.gx(q) / 0.0 if q[0] > 0 else analytic.gx(q))
    with np.errstate(divide="ignore", invalid="ignore"):
        assert not props.property4_gx_bound(bad, data[0])["passed"]


def test_property7_holds_with_analytic_jacobian(analytic, data):
    r = props.property7(analytic, data[0], data[2], data[3])
    assert r["passed"] and r["value"] < 1e-12 and not r["expected_to_fail"]


def test_property7_fails_with_basic_jacobian(basic, data):
    r = props.property7(basic, data[0], data[2], data[3], expected_to_fail=True)
    assert not r["passed"] and r["expected_to_fail"] and r["value"] > 1e-3


def test_skew_perturbation_keeps_property2_but_breaks_property7(analytic, data):
    """B_x + K(xd), K = xd a^T - a xd^T: still Mdot_x - 2B skew, no longer (16)."""
    a = np.ones(6)
    bad = dataclasses.replace(analytic, Bx=lambda q, xd: analytic.Bx(q, xd) + np.outer(xd, a) - np.outer(a, xd))
    assert props.property2_skew(bad, data[0], data[1])["passed"]
    r = props.property7(bad, data[0], data[2], data[3])
    assert not r["passed"] and r["value"] > 1e-6


def test_region_gradient_matches_finite_differences(puma, analytic, data):
    d = worst_case.derivs(puma)
    q = data[0][0]
    _, dc = worst_case._region(analytic, d, q, 100.0, 0.1)
    h = 1e-6
    fd = np.column_stack([
        (worst_case._region(analytic, d, q + h * e, 100.0, 0.1)[0] - worst_case._region(analytic, d, q - h * e, 100.0, 0.1)[0]) / (2 * h)
        for e in np.eye(6)
    ])
    assert np.allclose(dc, fd, rtol=1e-5, atol=1e-6)


def _admissible_in(q, limits, m):
    lo, hi = limits
    return np.all(q >= lo) and np.all(q <= hi) and sampling.admissible(m.J_a, m.fk, q, 100.0 * (1 + 1e-6), 0.1 * (1 - 1e-6))


def test_worst_eigenvalues_improve_on_samples(puma, analytic, data, limits):
    d = worst_case.derivs(puma)
    p1 = props.property1_Mx_pd(analytic, data[0])
    lo = worst_case.eig_extreme(analytic, d, data[0], *limits, "min", starts=1)
    hi = worst_case.eig_extreme(analytic, d, data[0], *limits, "max", starts=1)
    assert lo["passed"] and 0 < lo["value"] <= p1["M_m"]
    assert hi["passed"] and hi["value"] >= p1["M_M"]
    for r, k in ((lo, 0), (hi, -1)):
        q = np.array(r["q"])
        assert _admissible_in(q, limits, analytic)
        assert r["value"] == pytest.approx(np.linalg.eigvalsh(analytic.Mx(q))[k], rel=1e-12)


def test_worst_M_m_fails_for_indefinite_model(puma, analytic, data, limits):
    shift = props.property1_Mx_pd(analytic, data[0])["M_m"] * 0.9  # PD on the samples only
    bad = dataclasses.replace(analytic, Mx=lambda q: analytic.Mx(q) - shift * np.eye(6))
    assert props.property1_Mx_pd(bad, data[0])["passed"]
    r = worst_case.eig_extreme(bad, worst_case.derivs(puma), data[0], *limits, "min", starts=2)
    assert not r["passed"] and r["value"] < 0


def test_worst_gravity_and_Bx_improve_on_samples(puma, analytic, data, limits):
    d = worst_case.derivs(puma)
    g = worst_case.gx_norm_max(analytic, d, data[0], *limits, starts=1)
    assert g["value"] >= props.property4_gx_bound(analytic, data[0])["value"]
    assert _admissible_in(np.array(g["q"]), limits, analytic)
    b = worst_case.bx_norm_max(analytic, d, data[0], data[1], *limits, starts=1)
    assert b["value"] >= props.property6_Bx_bound(analytic, data[0], data[1])["value"]
    q, xd = np.array(b["q"]), np.array(b["xd"])
    assert np.linalg.norm(xd) == pytest.approx(1.0)
    assert b["value"] == pytest.approx(np.linalg.norm(analytic.Bx(q, xd), 2), rel=1e-12)


def test_residual_search_keeps_outcomes(analytic, basic, data, limits):
    gen = rng(5)
    good = props.property7(analytic, data[0], data[2], data[3])
    r = worst_case.residual_max(good, props.symmetry_residual, analytic, *limits, gen, iters=20)
    assert r["passed"] and r["value"] >= good["value"]
    bad = props.property7(basic, data[0], data[2], data[3], expected_to_fail=True)
    r = worst_case.residual_max(bad, props.symmetry_residual, basic, *limits, gen, iters=20)
    assert not r["passed"] and r["expected_to_fail"] and r["value"] >= bad["value"]


def test_unknown_variant_is_an_error(puma):
    with pytest.raises(VerifyError):
        props.model(puma, "geometric")

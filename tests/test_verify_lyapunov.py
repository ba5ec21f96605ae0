"""Theorem 1 on the PUMA: V (61), its exact rate, b_y (74) against y_max (72), the measured decrease."""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import rng
from nnosc.runtime import config
from nnosc.verify import VerifyError
from nnosc.verify import lyapunov as lyap

SAMPLES = 60
STIFF = {"gains": {"k_v": [80.0] * 6}, "nn": {"i_d": [8000.0] * 6}}  # (72) positive definite at p_0
# Constants of a small, strongly damped plant (K_v = 50, I_D = 1e4 1/s, M_m = 1,
# weak Coriolis coupling): synthetic, fed to the bounds directly, because no
# PUMA gain set cheap enough for a test has a non-empty annulus.
DAMPED = {"K_vm": 50.0, "K_vM": 50.0, "l_Dm": 1e4, "M_m": 1.0, "B_xM": 1.0, "xd_M": 0.5,
          "zeta_friction": 1.0, "w_M": 1.0, "xi_M": 0.5, "kappa": 0.01, "Z_M": 10.0}


@pytest.fixture(scope="module")
def cfg():
    return config.load()


@pytest.fixture(scope="module")
def gains(cfg):
    return config.gains(cfg)


@pytest.fixture(scope="module")
def ideal(puma, cfg):
    return lyap.fit_ideal(puma, cfg)


@pytest.fixture(scope="module")
def states(puma, cfg, ideal):
    gen = rng(5)
    near = lyap.sample_states(puma, cfg, ideal, 3, gen)
    far = lyap.sample_states(puma, cfg, ideal, 3, gen, y_norm=np.array([0.5, 5.0, 50.0]))
    return near + far


@pytest.fixture(scope="module")
def shipped(puma, cfg, ideal):
    return lyap.lyapunov_theorem1(puma, cfg, samples=SAMPLES, ideal=ideal)


def test_rate_matches_central_difference_along_the_closed_loop(puma, states, ideal, gains):
    h = 1e-6
    for s in states:
        f = lyap.vector_field(puma, s, gains.nn, gains.tune)
        up = lyap.lyapunov(puma, s.step(f, h), ideal.w, gains.nn, gains.tune)
        down = lyap.lyapunov(puma, s.step(f, -h), ideal.w, gains.nn, gains.tune)
        fd = (up - down) / (2 * h)
        exact = lyap.lyapunov_rate(puma, s, ideal.w, gains.nn, gains.tune)
        assert abs(fd - exact) <= 1e-5 * abs(exact)


def test_rate_terms_of_62_and_67_sum_to_the_exact_rate(puma, states, ideal, gains):
    for s in states:
        t = lyap.rate_terms(puma, s, ideal.w, gains.nn, gains.tune)
        total = sum(t[k] for k in lyap.TERMS)
        exact = lyap.lyapunov_rate(puma, s, ideal.w, gains.nn, gains.tune)
        assert abs(total - exact) <= 1e-9 * (abs(exact) + abs(t["quad"]) + abs(t["kappa"]))


def test_weight_term_uses_the_per_row_rates(puma, gains):
    layout = puma.manifest["nn_layout"]
    g = lyap.rates(gains.tune, layout)
    assert g.size == layout["size"] and np.all(g > 0)
    blk = lyap.blocks(g, layout)
    k = layout["hidden"][0]
    assert np.all(blk["W_M"][:, 3] == gains.tune[3]) and np.all(blk["W_M"][:, 6 + 4] == gains.tune[4])
    assert np.all(blk["W_f"][:, 2] == gains.tune[18 + 2]) and blk["W_M"].shape == (k, 36)
    assert np.all(blk["V_B"] == gains.tune[25])


def test_ideal_fit_has_finite_epsilon_and_beats_zero_weights(ideal):
    assert set(ideal.epsilon) == set("MBgf")
    for tag, e in ideal.epsilon.items():
        assert math.isfinite(e["max"]) and 0 < e["rms"] <= e["max"]
        assert e["rms"] < e["baseline_rms"], tag
    assert np.all(np.isfinite(ideal.w))


# ---------------------------------------------------------------- the bounds of (71)-(75)

def test_corrected_linear_constant_bounds_71_where_the_printed_one_fails():
    a, b = DAMPED["zeta_friction"] + DAMPED["w_M"], DAMPED["zeta_friction"] + DAMPED["w_M"] + 2 * DAMPED["xi_M"]
    zeta = lyap.zeta_y(DAMPED["zeta_friction"], DAMPED["w_M"], DAMPED["xi_M"])
    printed = b
    gen = rng(3)
    worst = 0.0
    for ang in np.r_[gen.uniform(0, np.pi / 2, 200), np.arctan2(b, a)]:
        n1, n2 = np.cos(ang), np.sin(ang)  # ||y|| = 1
        lin = a * n1 + b * n2
        assert lin <= zeta * (1 + 1e-12)
        worst = max(worst, lin)
    assert worst > printed  # zeta_M ||y|| of (71) is exceeded: the correction is needed
    assert zeta <= math.sqrt(2) * printed


def test_damped_plant_has_a_nonempty_annulus_where_73_is_negative():
    b = lyap.theorem1_bounds(DAMPED)
    assert b["annulus"] and b["breaking_inequality"] is None
    assert 0 < b["b_y_p0"] <= b["b_y"] < b["y_upper"] <= b["y_max"]
    c2 = DAMPED["M_m"] * DAMPED["l_Dm"] - DAMPED["K_vM"]
    y_max = math.sqrt(2) * (math.sqrt(DAMPED["K_vm"] * c2) / DAMPED["B_xM"] - DAMPED["xd_M"])
    assert b["y_max"] == pytest.approx(y_max)
    # b_y is the fixed point of (74) with Psi taken at p(b_y)
    psi_b = lyap.psi_min(DAMPED["K_vm"], c2, lyap.coupling(DAMPED["B_xM"], DAMPED["xd_M"], b["b_y"]))
    assert b["b_y"] == pytest.approx(lyap.b_y_74(psi_b, b["zeta"], DAMPED["kappa"], DAMPED["Z_M"]), rel=1e-9)
    # (73), for any ||Z_tilde|| ("or" of (74)/(75)): negative inside the annulus, not below b_y
    gen = rng(4)
    Zt = np.r_[0.0, DAMPED["Z_M"] / 2, gen.uniform(0, 3 * DAMPED["Z_M"], 50)]
    k, Z = DAMPED["kappa"], DAMPED["Z_M"]

    def rhs73(y):
        psi = lyap.psi_min(DAMPED["K_vm"], c2, lyap.coupling(DAMPED["B_xM"], DAMPED["xd_M"], y))
        return -psi * y**2 + b["zeta"] * y - k * Zt**2 + k * Zt * Z

    for y in np.geomspace(b["b_y"] * 1.0001, b["y_upper"] * 0.9999, 40):
        assert np.all(rhs73(y) < 0), y
    assert np.max(rhs73(0.999 * b["b_y"])) > 0  # at ||Z_tilde|| = Z_M / 2 the bound allows growth
    assert np.max(rhs73(min(1.001 * b["y_upper"], b["y_max"]))) > 0 or b["y_upper"] == pytest.approx(b["y_max"])


def test_weaker_damping_breaks_74_then_72_then_51():
    # Psi still definite at p_0, but a larger weight bound pushes b_y past y_max
    weak = dict(DAMPED, B_xM=600.0, kappa=1.0, Z_M=1000.0)
    b = lyap.theorem1_bounds(weak)
    assert not b["annulus"] and b["breaking_inequality"]["inequality"] == "(74)"
    assert b["y_max"] > 0 and b["psi_m_p0"] > 0 and b["breaking_inequality"]["shortfall"] > 0
    # (74) with Psi at p_0 gives a radius below y_max, yet Psi at p(||y||) is too weak there:
    # checking Psi only at p_0 would wrongly certify this plant
    b = lyap.theorem1_bounds(dict(DAMPED, B_xM=1000.0))
    assert b["b_y_p0"] < b["y_max"] and not b["annulus"] and b["breaking_inequality"]["inequality"] == "(74)"
    b = lyap.theorem1_bounds(dict(DAMPED, B_xM=1500.0))
    assert b["breaking_inequality"]["inequality"] == "(72)" and b["y_max"] == 0.0
    assert b["breaking_inequality"]["lhs"] == pytest.approx(2 * 1500.0 * DAMPED["xd_M"])
    b = lyap.theorem1_bounds(dict(DAMPED, l_Dm=40.0))
    assert b["breaking_inequality"]["inequality"] == "(51)" and b["breaking_inequality"]["shortfall"] > 0


# ---------------------------------------------------------------- lyapunov_theorem1 on the PUMA

def test_shipped_gains_have_no_certificate_psi_indefinite_at_p0(shipped):
    r = shipped
    assert r["name"] == "lyapunov_theorem1" and not r["certified"] and not r["passed"]
    assert r["expected_to_fail"]  # reported, not counted, without --require-certificate
    br, b = r["breaking_inequality"], r["bounds"]
    assert br["inequality"] == "(72)" and br["lhs"] == pytest.approx(b["p_0"]) and b["p_0"] >= b["p_lim"]
    c = r["constants"]
    assert b["p_lim"] == pytest.approx(2 * math.sqrt(c["K_vm"] * (c["M_m"] * c["l_Dm"] - c["K_vM"])))
    assert r["y_max"] == 0.0 and r["sources"]["B_xM"] == "samples"
    for key in ("K_vm", "K_vM", "l_Dm", "M_m", "B_xM", "xd_M", "zeta_friction", "w_M", "xi_M", "Z_M"):
        assert math.isfinite(c[key]) and c[key] > 0, key


def test_required_certificate_counts_as_failure(puma, cfg, ideal):
    r = lyap.lyapunov_theorem1(puma, cfg, samples=10, ideal=ideal, require_certificate=True)
    assert not r["passed"] and not r["expected_to_fail"]


def test_stiff_gains_are_not_certified_either(puma):
    """K_v = 80, I_D = 8000 1/s: Psi is definite near y = 0, but b_y exceeds y_max."""
    r = lyap.lyapunov_theorem1(puma, config.load(overrides=STIFF), samples=SAMPLES)
    b = r["bounds"]
    assert b["psi_m_p0"] > 0 and r["constants"]["margin_51"] > 0
    assert not r["certified"] and r["breaking_inequality"]["inequality"] == "(74)"
    assert 0 < r["y_max"] < b["b_y_p0"]


def test_near_path_constants_do_not_bound_states_far_out(puma, cfg, ideal, gains, shipped):
    far = lyap.sample_states(puma, cfg, ideal, 5, rng(7), y_norm=np.full(5, 10.0))
    ex = lyap._constant_excess(puma, far, shipped["constants"], gains.nn, gains.tune, ideal.w)
    assert ex["xd_M"] > 1.0  # ||xdot|| <= xd_M, assumed by (64), fails at ||y|| = 10


# ---------------------------------------------------------------- the measured decrease

def test_decrease_annulus_is_the_longest_run_of_decreasing_shells():
    assert lyap.decrease_annulus([0.0, 1.0, 0.5, 1.0, 1.0, 1.0, 0.9]) == (3, 3, 5)
    assert lyap.decrease_annulus([1.0, 1.0, 0.0]) == (2, 0, 1)
    assert lyap.decrease_annulus([0.2, 0.99]) == (0, -1, -1)


def test_empirical_shells_on_shipped_gains(puma, cfg, ideal, gains):
    radii = np.array([1e-3, 1e-2, 30.0, 100.0])
    y_run = np.array([0.1, 2.0])
    r = lyap.lyapunov_empirical(puma, cfg, radii=radii, samples_per_shell=8, seed=0, ideal=ideal, y_run=y_run)
    assert r["samples_per_shell"] == 8 and r["seed"] == 0 and r["y_run"]["max"] == 2.0
    # near y = 0 the sigma-modification term kappa <Z_tilde, Z_hat> of (67) makes V grow
    # for weights between the zero start and learned: the kappa Z_M^2 / 4 of (73)
    assert r["decreasing"][0] < 1.0 and r["vdot_max"][0] > 0
    n, i0, i1 = lyap.decrease_annulus(r["decreasing"])
    assert r["passed"] == (n >= 2 and 2.0 < radii[i1])
    broken = lyap.lyapunov_empirical(puma, cfg, radii=radii, samples_per_shell=8, seed=0, ideal=ideal,
                                     y_run=y_run, tune=-100.0 * gains.tune)
    assert sum(broken["decreasing"][2:]) < sum(r["decreasing"][2:])  # a wrong tuning law shows


def test_run_y_norms_of_a_short_run(puma, cfg):
    y = lyap.run_y_norms(puma, cfg, seconds=1.0)
    assert y.size == 1000 and np.all(np.isfinite(y)) and 0 < np.median(y) < y.max()


def test_rejects_bad_arguments(puma, cfg, ideal):
    with pytest.raises(VerifyError):
        lyap.lyapunov_theorem1(puma, cfg, samples=0, ideal=ideal)
    with pytest.raises(VerifyError):
        lyap.lyapunov_empirical(puma, cfg, radii=[1.0, 0.5], ideal=ideal)


def test_empirical_names_the_largest_term_at_growing_states(puma, cfg, ideal):
    r = lyap.lyapunov_empirical(puma, cfg, radii=[1e-3, 1e3], samples_per_shell=6, ideal=ideal, y_run=np.ones(2))
    for frac, count in zip(r["decreasing"], r["dominant_term"]):
        assert sum(count.values()) == round((1 - frac) * 6)
    assert max(r["dominant_term"][0], key=r["dominant_term"][0].get) == "kappa"  # y -> 0: the leak of (67)

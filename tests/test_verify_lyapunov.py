"""Theorem 1 on the PUMA: V (61), its exact rate, b_y (74) and the decrease check."""

from __future__ import annotations

import math

import numpy as np
import pytest

from conftest import rng
from nnosc.runtime import config
from nnosc.verify import VerifyError
from nnosc.verify import lyapunov as lyap

SAMPLES = 100
STIFF = {"gains": {"k_v": [80.0] * 6}, "nn": {"i_d": [8000.0] * 6}}  # (72) positive definite at p_0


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
def nominal(puma, cfg, ideal):
    return lyap.lyapunov_decrease(puma, cfg, samples=SAMPLES, ideal=ideal)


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


def test_check_on_shipped_config_is_well_formed(nominal):
    r = nominal
    assert r["name"] == "lyapunov_decrease"
    assert 0.0 <= r["value"] <= 1.0
    assert r["bound"] == r["bounds"]["b_y"] and 0 < r["bound"] < math.inf
    c = r["constants"]
    for key in ("K_vm", "K_vM", "l_Dm", "M_m", "B_xM", "xd_M", "zeta_friction", "w_M", "xi_M", "zeta_M", "Z_M"):
        assert math.isfinite(c[key]) and c[key] > 0, key
    assert c["zeta_M"] == pytest.approx(c["zeta_friction"] + c["w_M"] + 2 * c["xi_M"])
    assert r["failing"] == round((1 - r["value"]) * SAMPLES)
    assert sum(r["dominant_term"].values()) == r["failing"]
    if not r["bounds"]["psi_pd"]:
        assert not r["passed"]  # the theorem's hypothesis (72) fails: no pass


def test_b_y_follows_74(nominal):
    c, b = nominal["constants"], nominal["bounds"]
    z, k, Z, psi = c["zeta_M"], c["kappa"], c["Z_M"], b["psi_m"]
    assert b["b_y"] == pytest.approx(math.sqrt(z**2 / (4 * psi**2) + k * Z**2 / (4 * psi)) + z / (2 * psi))
    assert b["psi_pd"] == (b["p_0"] < b["p_lim"])


def test_broken_tuning_law_lowers_the_fraction(puma, cfg, ideal, gains, nominal):
    # wrong sign (and 100 x the rates): the estimates are pushed away along sigma s
    broken = lyap.lyapunov_decrease(puma, cfg, samples=SAMPLES, ideal=ideal, tune=-100.0 * gains.tune)
    assert broken["bound"] == nominal["bound"]  # same states, same b_y
    assert broken["value"] < 0.5 * nominal["value"]
    assert not broken["passed"]


def test_stiff_gains_make_psi_positive_definite_and_the_check_pass(puma):
    cfg = config.load(overrides=STIFF)
    r = lyap.lyapunov_decrease(puma, cfg, samples=60)
    assert r["bounds"]["psi_pd"] and r["constants"]["margin_51"] > 0
    assert r["passed"] and r["value"] == 1.0


def test_bounds_reject_psi_indefinite_at_zero_coupling():
    with pytest.raises(VerifyError):
        lyap.bounds(K_vm=2.0, c2=-1.0, B_xM=1.0, xd_M=1.0, zeta_M=1.0, kappa=0.01, Z_M=1.0)


def test_rejects_no_samples(puma, cfg, ideal):
    with pytest.raises(VerifyError):
        lyap.lyapunov_decrease(puma, cfg, samples=0, ideal=ideal)

"""The gains Theorem 1 would need (IPOPT through CasADi) and their realizability."""

from __future__ import annotations

import numpy as np
import pytest

from nnosc.runtime import config
from nnosc.verify import certify
from nnosc.verify import lyapunov as lyap

DAMPED = {"K_vm": 50.0, "K_vM": 50.0, "l_Dm": 1e4, "M_m": 1.0, "B_xM": 1.0, "xd_M": 0.5,
          "zeta_friction": 1.0, "w_M": 1.0, "xi_M": 0.5, "kappa": 0.01, "Z_M": 10.0}


@pytest.mark.parametrize("r_max", [0.05, 0.5])
def test_found_gains_certify_and_are_minimal(r_max):
    sol = certify.certifying_gains(DAMPED, r_max, kappa_bounds=(1e-3, 1e-2))
    b = sol["bounds"]
    assert sol["found"] and b["annulus"] and b["b_y"] <= r_max * (1 + 1e-6)
    assert np.allclose(sol["K_v"], sol["K_v"][0], rtol=1e-6)  # only K_v,m and K_v,M enter Theorem 1
    assert sol["kappa"] == pytest.approx(1e-3, rel=1e-6)  # b_y grows with kappa
    # 2 % smaller K_v and I_D lose the certificate within r_max
    small = dict(DAMPED, K_vm=0.98 * sol["K_v"].min(), K_vM=0.98 * sol["K_v"].max(), l_Dm=0.98 * sol["I_D"],
                 kappa=sol["kappa"])
    bs = lyap.theorem1_bounds(small)
    assert not (bs["annulus"] and bs["b_y"] <= r_max)


def test_smaller_region_needs_larger_gains():
    wide = certify.certifying_gains(DAMPED, 0.5)
    tight = certify.certifying_gains(DAMPED, 0.05)
    assert tight["K_v"].min() > wide["K_v"].min() and tight["I_D"] >= wide["I_D"]


def test_shipped_constants_need_gains_beyond_the_control_rate(puma):
    cfg = config.load()
    ideal = lyap.fit_ideal(puma, cfg)
    c = lyap.lyapunov_theorem1(puma, cfg, samples=40, ideal=ideal)["constants"]
    r = certify.lyapunov_certifying_gains(puma, cfg, c, 2.0, ideal=ideal, samples=20)
    h = 1.0 / cfg["simulation"]["control_rate_hz"]
    assert r["found"] and r["b_y"] <= 2.0 * (1 + 1e-6)
    assert r["I_D_h"] == pytest.approx(r["I_D"] * h)
    assert r["realizable_at_control_rate"] == (r["I_D_h"] <= 1 and max(r["s_bandwidth_h"]) <= 1)
    assert not r["passed"] and r["expected_to_fail"] and "realizable" in r["reason"]
    assert r["recheck"] is not None and "certified" in r["recheck"]


def test_gain_factor_is_the_threshold_of_the_annulus():
    assert certify.gain_factor(DAMPED) == 1.0
    weak = dict(DAMPED, B_xM=600.0, kappa=1.0, Z_M=1000.0)
    lam = certify.gain_factor(weak)
    assert 1.0 < lam < np.inf

    def scaled(f):
        return lyap.theorem1_bounds(dict(weak, K_vm=f * weak["K_vm"], K_vM=f * weak["K_vM"], l_Dm=f * weak["l_Dm"]))

    assert scaled(lam * 1.001)["annulus"] and not scaled(lam / 1.001)["annulus"]
    assert certify.gain_factor(dict(DAMPED, l_Dm=40.0)) == np.inf  # (51) fails whatever the factor


def test_unit_length_scale_reproduces_the_constants(puma):
    cfg = config.load()
    ideal = lyap.fit_ideal(puma, cfg)
    region = lyap.sample_states(puma, cfg, ideal, 8, np.random.default_rng(1))
    c = lyap.constants(puma, cfg, ideal, region, np.random.default_rng(2))
    c1 = certify.scaled_constants(puma, cfg, ideal, region, 1.0, np.random.default_rng(2))
    for k in ("K_vm", "K_vM", "l_Dm", "M_m", "B_xM", "xd_M", "zeta_friction", "w_M", "xi_M", "Z_M"):
        assert c1[k] == pytest.approx(c[k], rel=1e-12), k
    # a shorter length makes the rotational inertia, hence M_m, larger in the scaled coordinates
    c_short = certify.scaled_constants(puma, cfg, ideal, region, 0.3, np.random.default_rng(2))
    assert c_short["M_m"] > c["M_m"] and c_short["K_vm"] == pytest.approx(c["K_vm"] / 0.3**2)


def test_rejects_a_nonpositive_region():
    from nnosc.verify import VerifyError

    with pytest.raises(VerifyError):
        certify.certifying_gains(DAMPED, 0.0)

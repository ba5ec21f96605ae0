"""Theorem 1's gain condition (51) on the shipped config and on broken gains."""

from __future__ import annotations

from nnosc.runtime import config
from nnosc.verify.gains import gain_condition_51


def test_shipped_gains_satisfy_51(puma):
    r = gain_condition_51(puma, config.load())
    assert r["passed"] and r["value"] > 0
    assert r["value"] == r["l_D_m"] - r["K_v_M"] / r["M_m_path"]


def test_low_observer_gain_violates_51(puma):
    r = gain_condition_51(puma, config.load(overrides={"nn": {"i_d": [100.0] * 6}}))
    assert not r["passed"] and r["value"] < 0


def test_workspace_margin_reported(puma):
    r = gain_condition_51(puma, config.load(), M_m_workspace=1e-3)
    assert r["margin_workspace"] == r["l_D_m"] - r["K_v_M"] / 1e-3

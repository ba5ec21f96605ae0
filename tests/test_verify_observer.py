"""Observer error dynamics (30)-(32) and its velocity-estimator response."""

from __future__ import annotations

import numpy as np
import pytest

from nnosc.verify import VerifyError
from nnosc.verify import observer as obs

I_D = np.array([20.0, 20.0, 25.0, 30.0, 30.0, 35.0])
L2 = np.array([50.0, 60.0, 40.0, 45.0, 80.0, 10.0])


def test_poles_at_minus_I_D_and_minus_Lambda_2():
    r = obs.observer_poles(I_D, L2)
    assert r["passed"] and r["value"] < 1e-12
    assert np.allclose(np.sort(r["poles_real"]), np.sort(np.concatenate([-I_D, -L2])))
    assert np.allclose(r["poles_imag"], 0.0)
    assert len(r["bandwidth"]) == 6 and all(b > min(a, c) for b, a, c in zip(r["bandwidth"], I_D, L2))


def test_wrong_gains_fail():
    assert not obs.observer_poles(I_D, L2, L_D=I_D + 2 * L2)["passed"]
    assert not obs.observer_poles(I_D, L2, L_P=I_D + L2)["passed"]


def test_bad_gains_are_errors():
    with pytest.raises(VerifyError):
        obs.observer_poles([1.0, -1.0], [1.0, 1.0])
    with pytest.raises(VerifyError):
        obs.observer_poles([1.0], [1.0, 2.0])


def test_velocity_estimator_response():
    T, res = 1e-3, 1e-4
    w = np.array([0.1, 1.0, 1000.0])
    r = obs.velocity_estimator_response(20.0, 50.0, T, res, freqs=w, duration=1.0)
    assert r["observer_mag"][0] == pytest.approx(1.0, abs=1e-3)
    assert r["observer_mag"][-1] < 0.2
    assert np.allclose(r["diff_mag"], np.abs(np.sinc(w * T / (2 * np.pi))))
    assert r["diff_rms"] == pytest.approx(res / (np.sqrt(6) * T), rel=0.5)

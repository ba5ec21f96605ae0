"""The sympy Euler-Lagrange oracle against the generated PUMA, and against broken models."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import rng
from nnosc.verify import oracle


@pytest.fixture(scope="module")
def orc():
    return oracle.puma560()


@pytest.fixture(scope="module")
def samples():
    gen = rng(7)
    return gen.uniform(-2.5, 2.5, (8, 6)), gen.normal(0.0, 1.0, (8, 6))


def test_oracle_agrees_with_generated_model(puma, orc, samples):
    r = oracle.compare(puma, orc, *samples)
    assert r["passed"] and r["value"] < 1e-9
    assert set(r["errors"]) == {"M", "C", "g"}


def test_oracle_C_is_christoffel(orc, samples):
    q, y = samples[0][0], samples[1][0]
    z = samples[1][1]
    assert np.allclose(orc.C(q, y) @ z, orc.C(q, z) @ y, rtol=1e-12, atol=1e-12)
    D = orc.dM(q)
    Md = D @ y
    S = Md - 2.0 * orc.C(q, y)
    assert np.abs(S + S.T).max() < 1e-12 * np.abs(Md).max()


class _Broken:
    """The PUMA with one joint-space term altered."""

    def __init__(self, robot, term):
        self.robot, self.term = robot, term

    def M(self, q):
        M = self.robot.M(q)
        return M - np.diag(self.robot.manifest["joint_params"]["armature"]) if self.term == "M" else M

    def C(self, q, qd):
        C = self.robot.C(q, qd)
        return C.T if self.term == "C" else C  # not the Christoffel form

    def g(self, q):
        g = self.robot.g(q)
        return g * (9.80665 / 9.81) if self.term == "g" else g


@pytest.mark.parametrize("term", ["M", "C", "g"])
def test_oracle_detects_a_broken_term(puma, orc, samples, term):
    r = oracle.compare(_Broken(puma, term), orc, *samples)
    assert not r["passed"]
    assert r["errors"][term] > 1e-6
    assert all(v < 1e-9 for k, v in r["errors"].items() if k != term)

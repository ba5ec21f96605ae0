"""The shipped PUMA against an independent implementation of its table.

The Robotics Toolbox's DH Puma560 computes M (with motor inertia Jm G^2),
gravity and the Coriolis matrix by its own recursive Newton-Euler code from
the DH parameters; agreement catches DH-to-URDF mistakes.
"""

from __future__ import annotations

import importlib.util
import sys

import numpy as np
import pytest

from conftest import rng
from nnosc import codegen
from reference import rel_err

rtb = pytest.importorskip("roboticstoolbox")


def _make_urdf_module():
    path = codegen.PUMA560_URDF.with_name("make_urdf.py")
    spec = importlib.util.spec_from_file_location("make_urdf", path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules["make_urdf"] = mod
    spec.loader.exec_module(mod)
    return mod


def test_committed_urdf_is_what_the_table_writes():
    assert codegen.PUMA560_URDF.read_text() == _make_urdf_module().urdf()


def test_dynamics_match_robotics_toolbox(puma):
    model = rtb.models.DH.Puma560()
    gen = rng(7)
    lo, hi = np.array([lnk.qlim for lnk in model.links]).T
    for _ in range(100):
        q = gen.uniform(lo, hi)
        qd = gen.normal(size=6)
        assert rel_err(puma.M(q), model.inertia(q)) <= 1e-9
        assert rel_err(puma.g(q), model.gravload(q)) <= 1e-9
        assert rel_err(puma.C(q, qd) @ qd, model.coriolis(q, qd) @ qd) <= 1e-9
        p, R = puma.pose(q)
        T = model.fkine(q).A
        assert rel_err(p, T[:3, 3]) <= 1e-9 and rel_err(R, T[:3, :3]) <= 1e-9


def test_joint_side_drive_parameters(puma):
    """Reflection to the joint side: Jm G^2, B G^2, mean |Tc| |G|."""
    model = rtb.models.DH.Puma560()
    p = puma.manifest["joint_params"]
    for i, link in enumerate(model.links):
        G = link.G
        assert p["armature"][i] == pytest.approx(link.Jm * G**2, rel=1e-12)
        assert p["viscous"][i] == pytest.approx(link.B * G**2, rel=1e-12)
        assert p["coulomb"][i] == pytest.approx(0.5 * (abs(link.Tc[0]) + abs(link.Tc[1])) * abs(G), rel=1e-12)

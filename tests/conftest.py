"""Shared fixtures: the shipped PUMA (generated C), Pinocchio references."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import nnosc
from nnosc import codegen


def site_prefix() -> Path:
    """cmeel prefix of the installed wheels (example-robot-data lives there)."""
    return Path(importlib.util.find_spec("casadi").submodule_search_locations[0]).parent / "cmeel.prefix"


UR5_URDF = site_prefix() / "share/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"


@pytest.fixture(scope="session")
def puma():
    """The shipped PUMA 560, its generated C compiled and loaded."""
    return nnosc.load("puma560")


def pin_model(urdf: Path, armature) -> pin.Model:
    model = pin.buildModelFromUrdf(str(urdf))
    model.armature[:] = armature
    return model


@pytest.fixture(scope="session")
def pin_puma(puma):
    """Pinocchio's numeric model of the same URDF, with the same armature."""
    return pin_model(codegen.PUMA560_URDF, puma.manifest["joint_params"]["armature"])


@pytest.fixture(scope="session")
def ur5(tmp_path_factory):
    """A second arm, generated from example-robot-data's UR5 URDF."""
    out = tmp_path_factory.mktemp("gen")
    folder = codegen.generate(UR5_URDF, "tool0", out, name="ur5")
    return nnosc.load(folder, flags=("-std=c99", "-O1", "-fPIC"))


def rng(seed: int = 0) -> np.random.Generator:
    return np.random.default_rng(seed)

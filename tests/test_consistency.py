"""Physical consistency checks of URDF inertias and limits (nnosc generate)."""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

from conftest import UR5_URDF
from nnosc import codegen
from nnosc.codegen import consistency


def _link(mass, ixx, iyy, izz, ixy=0.0):
    return ET.fromstring(f'<link name="l"><inertial><mass value="{mass}"/><inertia ixx="{ixx}" ixy="{ixy}" '
                         f'ixz="0" iyy="{iyy}" iyz="0" izz="{izz}"/></inertial></link>')


def _joint(lower, upper, effort="10", velocity="2", kind="revolute"):
    return ET.fromstring(f'<joint name="j" type="{kind}"><parent link="a"/><child link="b"/>'
                         f'<limit lower="{lower}" upper="{upper}" effort="{effort}" velocity="{velocity}"/></joint>')


def test_shipped_puma_breaks_what_its_table_breaks():
    got = consistency.problems(ET.parse(codegen.PUMA560_URDF).getroot())
    assert len(got) == 3, got
    assert got[0].startswith("link 'link1': mass 0 but a non-zero inertia")
    assert got[1].startswith("link 'link1': principal moments") and "triangle inequality" in got[1]
    assert got[2].startswith("link 'link3': principal moments (0.0125, 0.066, 0.086)")


def test_ur5_is_consistent():
    assert consistency.problems(ET.parse(UR5_URDF).getroot()) == []


@pytest.mark.parametrize("link, words", [
    (_link(1.0, 0.1, 0.1, 0.1), None),                       # a sphere: fine
    (_link(1.0, 0.1, 0.1, 0.2), None),                       # a thin disc: on the triangle's edge
    (_link(1.0, 0.1, 0.1, 0.21), "triangle inequality"),
    (_link(1.0, 0.1, -0.1, 0.1), "not positive semidefinite"),
    (_link(1.0, 0.1, 0.1, 0.1, ixy=0.2), "not positive semidefinite"),  # products of inertia too large
    (_link(-1.0, 0.1, 0.1, 0.1), "negative mass"),
    (_link(0.0, 0.0, 0.0, 0.0), None),                       # a massless frame
    (_link(0.0, 0.1, 0.1, 0.1), "mass 0 but a non-zero inertia"),
])
def test_link_checks(link, words):
    got = consistency.link_problems(link)
    assert (got == []) if words is None else any(words in g for g in got), got


@pytest.mark.parametrize("joint, words", [
    (_joint(-1, 1), None),
    (_joint(1, -1), "is not below the upper limit"),
    (_joint(-1, 1, effort="0"), "effort limit 0 is not positive"),
    (_joint(-1, 1, velocity="-2"), "velocity limit -2 is not positive"),
    (_joint(1, -1, kind="fixed"), None),                     # limits of a fixed joint mean nothing
])
def test_joint_checks(joint, words):
    got = consistency.joint_problems(joint)
    assert (got == []) if words is None else any(words in g for g in got), got


def test_generate_warns_by_default_and_strict_refuses(tmp_path):
    out = tmp_path / "out"
    strict = subprocess.run([sys.executable, "-m", "nnosc.cli", "generate", "--strict", "--out", str(out)],
                            capture_output=True, text=True)
    assert strict.returncode == 1 and not out.exists()
    assert strict.stderr.startswith("nnosc: error: link 'link1': mass 0") and len(strict.stderr.splitlines()) == 1
    assert "(and 2 more)" in strict.stderr
    with pytest.warns(codegen.ModelWarning, match="link3"):
        codegen.generate(out_dir=out)
    assert (out / "puma560" / "manifest.json").is_file()

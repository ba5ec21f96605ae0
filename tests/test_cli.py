"""`nnosc generate` from the command line, good and bad input."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from nnosc import codegen


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "nnosc.cli", *args], capture_output=True, text=True)


def snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() if p.is_file() else b"<dir>" for p in sorted(folder.rglob("*"))}


@pytest.fixture
def out(tmp_path):
    """An output folder that already holds a robot, to prove nothing is touched."""
    folder = tmp_path / "out"
    (folder / "puma560").mkdir(parents=True)
    (folder / "puma560" / "keep.txt").write_text("existing generation\n")
    return folder


def puma_text() -> str:
    return codegen.PUMA560_URDF.read_text()


def write(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "robot.urdf"
    p.write_text(text)
    return p


CASES = {
    "missing": (lambda tmp: tmp / "nope.urdf", "flange", "URDF not found"),
    "malformed": (lambda tmp: write(tmp, "<robot name='x'><link"), "flange", "malformed URDF"),
    "not_robot": (lambda tmp: write(tmp, "<model/>"), "flange", "not <robot>"),
    "unknown_tip": (lambda tmp: write(tmp, puma_text()), "wrist", "unknown tip frame 'wrist'"),
    "five_dof": (lambda tmp: write(tmp, puma_text().replace('name="joint6" type="revolute"', 'name="joint6" type="fixed"')),
                 "flange", "has 5 dof"),
    "continuous": (lambda tmp: write(tmp, puma_text().replace('name="joint6" type="revolute"',
                                                              'name="joint6" type="continuous"')),
                   "flange", "unsupported type 'continuous'"),
    "bad_number": (lambda tmp: write(tmp, puma_text().replace('stiction="', 'stiction="x', 1)), "flange",
                   "is not a number"),
    "pinocchio_rejects": (lambda tmp: write(tmp, puma_text().replace('<origin xyz="0.0 0.0 0.0"', '<origin xyz="0.0 0.0"', 1)),
                          "flange", "cannot build a model"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_is_one_line_error_and_touches_nothing(case, tmp_path, out):
    make, tip, message = CASES[case]
    urdf = make(tmp_path)
    before = snapshot(out)
    proc = run("generate", "--urdf", str(urdf), "--tip", tip, "--out", str(out), "--name", "puma560")
    assert proc.returncode != 0
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("nnosc: error: "), proc.stderr
    assert message in lines[0]
    assert snapshot(out) == before


def test_urdf_without_tip_needs_tip(tmp_path):
    proc = run("generate", "--urdf", str(codegen.PUMA560_URDF), "--out", str(tmp_path))
    assert proc.returncode != 0 and "--tip" in proc.stderr


def test_generate_prints_what_it_emitted(tmp_path):
    proc = run("generate", "--out", str(tmp_path))
    assert proc.returncode == 0, proc.stderr
    assert "generated puma560" in proc.stdout and "puma560_Mx " in proc.stdout
    assert (tmp_path / "puma560" / "puma560.h").is_file()
    assert [p.name for p in tmp_path.iterdir()] == ["puma560"]  # no staging leftovers


def test_bad_layout_is_one_line_error(tmp_path):
    proc = run("generate", "--out", str(tmp_path), "--activation", "relu")
    assert proc.returncode != 0 and "unknown activation 'relu'" in proc.stderr
    assert list(tmp_path.iterdir()) == []
    proc = run("generate", "--out", str(tmp_path), "--hidden", "10,0,10,10")
    assert proc.returncode != 0 and "hidden sizes must be positive" in proc.stderr


def test_hidden_sizes_reach_the_layout(tmp_path):
    proc = run("generate", "--out", str(tmp_path), "--hidden", "4,3,2,5", "--activation", "tanh")
    assert proc.returncode == 0, proc.stderr
    import json

    layout = json.loads((tmp_path / "puma560" / "manifest.json").read_text())["nn_layout"]
    assert layout["hidden"] == [4, 3, 2, 5] and layout["activation"] == "tanh"


@pytest.mark.parametrize("bridge, message", [("/nonexistent/nnosc-bridge", "nnosc-bridge not found"),
                                             ("/bin/false", "nnosc-bridge failed: exit status 1")])
def test_broken_bridge_is_one_line_error(bridge, message, tmp_path, monkeypatch):
    monkeypatch.setenv("NNOSC_BRIDGE", bridge)
    proc = run("generate", "--out", str(tmp_path))
    assert proc.returncode != 0
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0], proc.stderr
    assert list(tmp_path.iterdir()) == []

"""The controllers and the plant under AddressSanitizer + UndefinedBehaviorSanitizer
and valgrind memcheck: closed loops of the three controllers and hostile inputs
(tests/c/sanitize_driver.c), with zero reports."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
GEN = ROOT / "generated" / "puma560"
EXAMPLE = ROOT / "examples" / "embedded_loop"


def _sources() -> list[str]:
    libs = json.loads((GEN / "manifest.json").read_text())["control"]["libraries"]
    ctrl = [str(GEN / s) for k in ("common", "nn", "id", "pd") for s in libs[k]]
    return ctrl + [str(EXAMPLE / "plant.c"), str(EXAMPLE / "plant_fk.c"), str(ROOT / "tests/c/sanitize_driver.c")]


def _build(tmp_path: Path, flags: list[str], name: str) -> Path:
    exe = tmp_path / name
    cmd = ["gcc", "-std=c99", "-g", *flags, f"-I{GEN}", f"-I{EXAMPLE}", *_sources(), "-lm", "-o", str(exe)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0 and "asan" in proc.stderr.lower():
        pytest.skip(f"sanitizer runtime missing: {proc.stderr.strip().splitlines()[-1]}")
    assert proc.returncode == 0, proc.stderr[:3000]
    return exe


def test_asan_ubsan(tmp_path):
    exe = _build(tmp_path, ["-O1", "-fno-omit-frame-pointer", "-fsanitize=address,undefined",
                            "-fno-sanitize-recover=all"], "asan")
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=0:abort_on_error=0", UBSAN_OPTIONS="print_stacktrace=1")
    proc = subprocess.run([str(exe)], capture_output=True, text=True, env=env, timeout=300)
    assert proc.returncode == 0 and "PASSED" in proc.stdout, proc.stdout[-2000:] + proc.stderr[-3000:]
    assert "runtime error" not in proc.stderr and "ERROR: AddressSanitizer" not in proc.stderr


def test_valgrind_memcheck(tmp_path):
    if shutil.which("valgrind") is None:
        pytest.skip("valgrind not installed")
    exe = _build(tmp_path, ["-O1"], "plain")
    proc = subprocess.run(["valgrind", "--tool=memcheck", "--error-exitcode=3", "--track-origins=yes", str(exe)],
                          capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0 and "PASSED" in proc.stdout, proc.stdout[-2000:] + proc.stderr[-3000:]
    assert "ERROR SUMMARY: 0 errors" in proc.stderr

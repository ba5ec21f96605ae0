"""examples/embedded_loop: the generated controller library as firmware uses it.

Builds the example with CMake (double and float controller), runs it and
compares its peak errors with ``nnosc simulate --controller nn``; checks the
committed params header is what ``nnosc export-params`` writes now; installs
the generated CMake package and builds a consumer with find_package.

Timings of every CMake and run step are printed (pytest -s).
"""

from __future__ import annotations

import json
import re
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "embedded_loop"
PACKAGE = ROOT / "generated" / "puma560"
NNOSC = [sys.executable, "-m", "nnosc.cli"]
AXES = ("x", "y", "z")
LOG_WIDTH = 30  # doubles per record: q_m[6], ref[18], tau[6]

# cmake comes with the test extras (PyPI's cmake), beside this interpreter.
CMAKE = shutil.which("cmake", path=os.pathsep.join([str(Path(sys.executable).parent), os.environ.get("PATH", "")]))
pytestmark = pytest.mark.skipif(CMAKE is None, reason="cmake not found (pip install '.[test]' brings it)")


def run(cmd, what: str, timeout: float = 600, cwd: Path | None = None) -> subprocess.CompletedProcess:
    """Run a command, fail with its output if it fails, print its duration."""
    t0 = time.perf_counter()
    proc = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=timeout, cwd=cwd)
    dt = time.perf_counter() - t0
    print(f"[timing] {what}: {dt:.2f} s")
    if proc.returncode != 0:
        pytest.fail(f"{what} failed ({proc.returncode}): {' '.join(map(str, cmd))}\n"
                    f"stdout:\n{proc.stdout[-4000:]}\nstderr:\n{proc.stderr[-4000:]}")
    return proc


def parse_peak(stdout: str) -> dict[str, float]:
    m = re.search(r"^peak_error_mm x=(\S+) y=(\S+) z=(\S+)$", stdout, re.M)
    assert m, f"no peak_error_mm line in:\n{stdout}"
    return {a: float(v) for a, v in zip(AXES, m.groups())}


def build_example(tmp: Path, name: str, *defs: str) -> Path:
    build = tmp / name
    run([CMAKE, "-S", EXAMPLE, "-B", build, "-DCMAKE_BUILD_TYPE=Release", *defs], f"configure example ({name})")
    run([CMAKE, "--build", build, "-j2"], f"build example ({name})")
    exe = build / "embedded_loop"
    assert exe.is_file()
    return exe


@pytest.fixture(scope="module")
def example_double(tmp_path_factory):
    return build_example(tmp_path_factory.mktemp("embedded"), "double")


@pytest.fixture(scope="module")
def example_float(tmp_path_factory):
    return build_example(tmp_path_factory.mktemp("embedded"), "float", "-DPUMA560_FLOAT=ON")


@pytest.fixture(scope="module")
def run_double(example_double, tmp_path_factory):
    log = tmp_path_factory.mktemp("embedded_log") / "loop.bin"
    proc = run([example_double, log], "run example (double, with log)")
    return parse_peak(proc.stdout), proc.stdout, log


@pytest.fixture(scope="module")
def python_metrics():
    proc = run([*NNOSC, "simulate", "--controller", "nn", "--json"], "nnosc simulate --controller nn")
    return json.loads(proc.stdout)


def test_params_header_is_current():
    """The committed header is what export-params writes from the shipped config now."""
    proc = run([*NNOSC, "export-params"], "nnosc export-params")
    committed = (EXAMPLE / "puma560_params.h").read_text()
    assert committed == proc.stdout, (
        "examples/embedded_loop/puma560_params.h is stale: rerun "
        "`nnosc export-params --out examples/embedded_loop/puma560_params.h`")


def test_example_matches_python_simulator(run_double, python_metrics):
    """Same loop as runtime/sim.py; peaks within 1 % per axis.

    Not bit-identical: the reference samples differ from numpy's in the last
    bit in ~0.5 % of the samples (numpy's vectorized u**n against libm pow),
    which flips an encoder count after a few seconds; the closed loop then
    differs in detail (measured: 0.1-0.3 % in the peaks). Fed numpy's
    reference samples, the example reproduces the simulator's torques exactly.
    """
    peak, stdout, _ = run_double
    py = python_metrics["peak_error_mm"]
    print(f"peak_error_mm double C : " + "  ".join(f"{a}={peak[a]:.6f}" for a in AXES))
    print(f"peak_error_mm python   : " + "  ".join(f"{a}={py[a]:.6f}" for a in AXES))
    print("relative difference    : " + "  ".join(f"{a}={(peak[a] - py[a]) / py[a]:+.4%}" for a in AXES))
    assert "casadi_real=double" in stdout
    for a in AXES:
        assert peak[a] == pytest.approx(py[a], rel=0.01), a


def test_float_controller_close_to_double(example_float, run_double):
    proc = run([example_float], "run example (float)")
    assert "casadi_real=float" in proc.stdout
    flt, dbl = parse_peak(proc.stdout), run_double[0]
    print(f"peak_error_mm float C  : " + "  ".join(f"{a}={flt[a]:.6f}" for a in AXES))
    print(f"peak_error_mm double C : " + "  ".join(f"{a}={dbl[a]:.6f}" for a in AXES))
    print("relative difference    : " + "  ".join(f"{a}={(flt[a] - dbl[a]) / dbl[a]:+.4%}" for a in AXES))
    for a in AXES:
        assert flt[a] == pytest.approx(dbl[a], rel=0.10), a


def test_log_file(run_double, python_metrics):
    """The binary log: one record of 30 doubles per step, the inputs the controller saw."""
    _, stdout, log = run_double
    steps = int(re.search(r"steps=(\d+)", stdout).group(1))
    assert steps == round(python_metrics["duration_s"] / 1e-3)
    rec = np.fromfile(log, dtype=np.float64)
    assert rec.size == steps * LOG_WIDTH
    rec = rec.reshape(steps, LOG_WIDTH)
    assert np.isfinite(rec).all()
    q_m, ref, tau = rec[:, :6], rec[:, 6:24], rec[:, 24:]
    # At rest at the start of the circle: the reference starts with zero velocity.
    assert np.all(ref[0, 6:] == 0.0)
    assert np.abs(ref[:, :6] - ref[0, :6]).max() < 0.2
    assert np.abs(np.diff(q_m, axis=0)).max() < 0.01
    assert np.any(tau != 0.0)


# -- the installed package --------------------------------------------------

CONSUMER_CMAKE = """\
cmake_minimum_required(VERSION 3.13)
project(puma560_consumer LANGUAGES C)
find_package(puma560 0.1 CONFIG REQUIRED)
add_executable(consumer main.c)
target_include_directories(consumer PRIVATE "{example}")
target_link_libraries(consumer PRIVATE nnosc::puma560_nn nnosc::puma560_id nnosc::puma560_pd)
"""

CONSUMER_MAIN = """\
#include <stdio.h>
#include "puma560_ctrl.h"
#include "puma560_params.h"
static puma560_nn_ctx nn;
static puma560_id_ctx id;
static puma560_pd_ctx pd;
int main(void) {
  const double q0[6] = PUMA560_TASK_Q0;
  casadi_real q[6], ref[PUMA560_NREF] = {0}, tau[6];
  const double c[6] = PUMA560_TASK_CENTER;
  int i, s;
  for (i = 0; i < 6; ++i) { q[i] = (casadi_real)q0[i]; ref[i] = (casadi_real)c[i]; }
  ref[PUMA560_TASK_AXIS_A] += (casadi_real)PUMA560_TASK_RADIUS;
  s = puma560_nn_init(&nn, &PUMA560_NN_PARAMS, q);
  if (!s) s = puma560_nn_step(&nn, q, ref, tau);
  if (!s) s = 10 * puma560_id_init(&id, &PUMA560_ID_PARAMS, q);
  if (!s) s = 10 * puma560_id_step(&id, q, ref, tau);
  if (!s) s = 100 * puma560_pd_init(&pd, &PUMA560_PD_PARAMS, q);
  if (!s) s = 100 * puma560_pd_step(&pd, q, ref, tau);
  printf("status=%d sizeof_real=%d tau0=%g\\n", s, (int)sizeof(casadi_real), (double)tau[0]);
  return s != 0;
}
"""


@pytest.fixture(scope="session")
def installed_package(tmp_path_factory):
    """cmake --install of generated/puma560 into a temporary prefix.

    The controllers alone (PUMA560_MODEL=OFF: no 15 MB model target), at -O0.
    """
    tmp = tmp_path_factory.mktemp("pkg")
    build, prefix = tmp / "build", tmp / "inst"
    run([CMAKE, "-S", PACKAGE, "-B", build, "-DCMAKE_BUILD_TYPE=Debug", "-DCMAKE_C_FLAGS_DEBUG=-O0", "-DPUMA560_MODEL=OFF",
         f"-DCMAKE_INSTALL_PREFIX={prefix}"], "configure generated/puma560")
    run([CMAKE, "--build", build, "-j2"], "build generated/puma560 controllers, -O0 -j2", timeout=900)
    run([CMAKE, "--install", build], "install generated/puma560")
    return prefix


def test_package_installs_and_find_package_works(installed_package, tmp_path):
    prefix = installed_package
    for f in ("include/puma560/puma560.h", "include/puma560/puma560_ctrl.h", "lib/cmake/puma560/puma560Config.cmake"):
        assert (prefix / f).is_file(), f
    src = tmp_path / "consumer"
    src.mkdir()
    (src / "CMakeLists.txt").write_text(CONSUMER_CMAKE.format(example=EXAMPLE.as_posix()))
    (src / "main.c").write_text(CONSUMER_MAIN)
    build = tmp_path / "consumer-build"
    run([CMAKE, "-S", src, "-B", build, f"-DCMAKE_PREFIX_PATH={prefix}"], "configure find_package consumer")
    run([CMAKE, "--build", build], "build find_package consumer")
    proc = run([build / "consumer"], "run find_package consumer")
    assert "status=0 sizeof_real=8" in proc.stdout, proc.stdout

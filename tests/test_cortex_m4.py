"""The float NN controller on a Cortex-M4F (QEMU mps2-an386) against the host float build.

firmware/cortex_m4/build.py records STEPS samples of a closed-loop host run
(double controller, generated plant), replays them from init through the
host float build (reference torques) and through the cross-compiled
controller under QEMU, and builds a controller-only image for the sizes.

Needs arm-none-eabi-gcc (+ newlib) and qemu-system-arm; without them the
ARM tests skip, unless NNOSC_REQUIRE_CORTEX_M=1 (CI), where they fail.
"""

from __future__ import annotations

import importlib.util
import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("nnosc_fw_cortex_m4", ROOT / "firmware/cortex_m4/build.py")
fw = importlib.util.module_from_spec(spec)
spec.loader.exec_module(fw)

STEPS = 2000  # 2 s from reset: the whole ramp of the circle, the weights have adapted

# Largest relative torque difference ARM vs host float, |d| / max(|tau_host|,
# 1 % tau_max) (firmware/cortex_m4/compare.h). Measured 2.03e-2 over 2000
# steps (5.0e-3 over the first 1000). This is the float noise of the
# controller itself, not an ARM effect: two host float builds (with and
# without FMA) differ by 1.0e-2, the host float and double builds by 2.6e-2.
# Bound: 2.5x the measured value. A real defect (a double/float mix-up, a
# wrong libm routine, a miscompiled function) shows differences of order 1.
MAX_REL_DIFF = 5e-2
# max_j |d_j| / tau_max_j: measured 1.1e-4 (2.3e-2 N m); bound 3x.
MAX_ABS_FRAC = 3.5e-4


def _require_tools():
    missing = fw.missing_tools()
    if not missing:
        return
    msg = f"Cortex-M4 toolchain missing: {', '.join(missing)} (apt-get install gcc-arm-none-eabi " \
          "libnewlib-arm-none-eabi qemu-system-arm)"
    if os.environ.get("NNOSC_REQUIRE_CORTEX_M") == "1":
        pytest.fail(msg + "; NNOSC_REQUIRE_CORTEX_M=1 requires it")
    pytest.skip(msg)


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    _require_tools()
    return fw.build_all(tmp_path_factory.mktemp("cortex_m4"), STEPS)


@pytest.fixture(scope="module")
def replay(built):
    rc, out, secs = fw.run_qemu(built["elfs"]["replay"], timeout=60)
    return rc, fw.parse_output(out), out, secs


def test_host_float_build_is_strict(tmp_path):
    """The controller sources compile on the host as float C99 with no warning, no double promotion."""
    if shutil.which(fw.host_cc()) is None:
        pytest.skip(f"no host compiler {fw.host_cc()}")
    fw.check_host_float(tmp_path)


def test_arm_replay_matches_host_float(built, replay):
    rc, res, out, secs = replay
    assert built["host"]["host_status"] == 0, built["host"]
    assert rc == 0, out
    assert res["status"] == 0 and res["status.host_status"] == 0, out
    assert res["status.steps"] == STEPS, out
    # the weights have moved: the replay covers adaptation, not just w0
    assert res["weights_l1"] > 10, out
    assert res["max_rel_diff"] < MAX_REL_DIFF, out
    assert res["max_abs_diff.max_abs_frac"] < MAX_ABS_FRAC, out
    assert secs < 30, f"QEMU run took {secs:.1f} s"


def test_controller_fits_stm32f4(built, replay):
    """Controller-only image (init + step, libm, no printf): flash <= 256 KB, RAM <= 64 KB incl. stack."""
    only = built["elfs"]["ctrl_only"]
    rc, out, _ = fw.run_qemu(only, timeout=30)
    assert rc == 0, out  # every step returned PUMA560_OK
    size = fw.sizes(only)
    stack = fw.stack_worst(only.parent, elf=only)
    measured_stack = replay[1]["stack_step_bytes"]
    assert stack["bytes"] >= measured_stack, (stack, measured_stack)
    assert size["flash"] <= fw.FLASH_BUDGET, size
    assert size["ram"] + stack["bytes"] <= fw.RAM_BUDGET, (size, stack)
    # the context, as the target sees it, is the bulk of the RAM
    assert replay[1]["sizeof_ctx"] < size["bss"], (replay[1], size)


def test_no_double_in_arm_controller(built):
    """No soft-float double routine is linked into the controller-only image."""
    nm = shutil.which("arm-none-eabi-nm")
    if nm is None:
        pytest.skip("arm-none-eabi-nm missing")
    syms = subprocess.run([nm, str(built["elfs"]["ctrl_only"])], capture_output=True, text=True,
                          check=True).stdout
    dbl = [s for s in ("__aeabi_dadd", "__aeabi_dmul", "__aeabi_ddiv", "__aeabi_f2d", "__aeabi_d2f")
           if f" {s}\n" in syms]
    assert not dbl, dbl

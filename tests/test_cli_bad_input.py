"""Bad input to `nnosc simulate / paper / export-params / verify`: one line, non-zero exit, nothing written.

Every row fails before a simulation starts, so the table runs in seconds.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from nnosc.runtime import config

SHIPPED = config.DEFAULT.read_text()


def run(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "nnosc.cli", *args], capture_output=True, text=True, cwd=cwd)


def edited(old: str, new: str) -> str:
    assert old in SHIPPED, old
    return SHIPPED.replace(old, new, 1)


# Config files: name -> text.
FILES = {
    "malformed.toml": "[nn\nF_M = [1, 2]\n",
    "not_utf8.toml": b"[nn]\nF_M = \xff\n",
    "unknown_section.toml": SHIPPED + "\n[nnn]\nF_M = 1.0\n",
    "unknown_key.toml": edited("F_M = [", "F_MM = ["),
    "top_level_key.toml": "name = 'puma560'\n" + SHIPPED,
    "wrong_type.toml": edited('radius = 0.075', 'radius = "7.5 cm"'),
    "int_periods_as_float.toml": edited("periods = 10 ", "periods = 10.0 "),
    "wrong_length.toml": edited("lambda_1 = [30.0, 30.0, 30.0, 30.0, 30.0, 30.0]", "lambda_1 = [30.0, 30.0]"),
    "negative_gain.toml": edited("k_v = [80.0, 80.0, 80.0,", "k_v = [80.0, -80.0, 80.0,"),
    "zero_rate.toml": edited("G_B = 1.0", "G_B = 0.0"),
    "missing_key.toml": edited("cond_max = 100.0", ""),
    "bad_plane.toml": edited('plane = "xy"', 'plane = "xyz"'),
    "bad_bandwidth.toml": edited('bandwidth = "matched"', 'bandwidth = "auto"'),
    "substeps.toml": edited("plant_substeps = 5 ", "plant_substeps = 5000 "),
    "huge_periods.toml": edited("periods = 10 ", "periods = 100000000 "),
    "slow_rate.toml": edited("control_rate_hz = 1000.0", "control_rate_hz = 0.5"),
}

PROC_LOG = "/proc/x/y.npz"
E = r"^nnosc: error: "

# id -> (command line, with {tmp} for the case's folder; stderr regex; paths, relative to {tmp}, that must not exist)
CASES = {
    # --set: typos are errors, not defaults
    "set_unknown_section": (
        "simulate --set nosuch.key=1",
        E + r"unknown section \[nosuch\] \(sections: robot, simulation"),
    "set_unknown_key": (
        "simulate --set nn.nosuch=1",
        E + r"unknown key \[nn\] nosuch \(valid keys: lambda_2"),
    "set_typo_suggests": (
        "simulate --set nn.F_MM=[1,1,1,1,1,1]",
        E + r"unknown key \[nn\] F_MM \(did you mean F_M\?\)$"),
    "set_wrong_section": (
        "simulate --set nn.k_v=1",
        E + r"unknown key \[nn\] k_v \(did you mean \[gains\] k_v\?\)$"),
    "set_no_equals": (
        "simulate --set nn.F_M",
        E + r"--set expects section\.key=value, got 'nn\.F_M'$"),
    "set_bad_toml": (
        "simulate --set nn.F_M=[1,2",
        E + r"--set nn\.F_M: '\[1,2' is not a TOML value"),
    "set_unquoted_string": (
        "simulate --set id.bandwidth=matched",
        E + r"--set id\.bandwidth: 'matched' is not a TOML value"),
    "set_wrong_length": (
        "simulate --set nn.F_M=[1,1,1]",
        E + r"\[nn\] F_M must have 6 entries, has 3$"),
    "set_negative_gain": (
        "simulate --set gains.lambda_1=[30,30,-30,30,30,30]",
        E + r"\[gains\] lambda_1 must be positive"),
    "set_wrong_type": (
        "simulate --set trajectory.radius='big'",
        E + r"\[trajectory\] radius is not a number: 'big'$"),
    "set_substeps": (
        "simulate --set simulation.plant_substeps=0",
        E + r"\[simulation\] plant_substeps must be an integer in 1\.\.1000: 0$"),
    "export_set_typo": (
        "export-params --set nn.F_MM=1",
        E + r"unknown key \[nn\] F_MM \(did you mean F_M\?\)$"),
    "paper_set_typo": (
        "paper --set simulation.log_evry=2 --out {tmp}/res",
        E + r"unknown key \[simulation\] log_evry \(did you mean log_every\?\)$",
        ["res"]),
    # durations and periods bounded before allocation
    "duration_negative": (
        "simulate --duration -1",
        E + r"--duration -1 must be a positive, finite number of seconds$"),
    "duration_zero": (
        "simulate --duration 0",
        E + r"--duration 0 must be a positive, finite number of seconds$"),
    "duration_nan": (
        "simulate --duration nan",
        E + r"--duration nan must be a positive, finite number of seconds$"),
    "duration_inf": (
        "simulate --duration inf",
        E + r"--duration inf must be a positive, finite number of seconds$"),
    "duration_below_one_step": (
        "simulate --duration 1e-5",
        E + r"--duration 1e-05 is shorter than one control period \(0\.001 s at 1000 Hz\)$"),
    "duration_huge": (
        "simulate --duration 1e9 --log {tmp}/out.npz",
        E + r"--duration 1e\+09 is too long: 1e\+12 control steps at 1000 Hz need [\d.]+ TiB for the "
            r"reference and log, over the 2 GiB limit \(at most 3780\.78 s",
        ["out.npz"]),
    "periods_zero": (
        "simulate --periods 0",
        E + r"--periods must be a positive integer: 0$"),
    "periods_negative": (
        "paper --periods -2 --out {tmp}/res",
        E + r"--periods must be a positive integer: -2$",
        ["res"]),
    "periods_huge": (
        "simulate --periods 1000000000",
        E + r"\[trajectory\] periods = 1000000000 \(a run of 2 \+ 1000000000 x 2 = 2e\+09 s\) is too long"),
    "paper_three_logs": (
        "paper --periods 1000 --out {tmp}/res",
        E + r"\[trajectory\] periods = 1000 .* reference and 3 runs' logs, over the 2 GiB limit \(at most 1533\.92 s",
        ["res"]),
    "export_periods_huge": (
        "export-params --set trajectory.periods=100000000 --out {tmp}/p.h",
        E + r"\[trajectory\] periods = 100000000 .* is too long",
        ["p.h"]),
    # output paths checked before simulating
    "paper_out_proc": (
        "paper --out /proc/x",
        E + r"cannot write into /proc/x: folder /proc does not take files"),
    "paper_out_is_file": (
        "paper --out {tmp}/afile",
        E + r"cannot write into .*/afile: .*/afile is a file, not a folder$"),
    "paper_out_under_file": (
        "paper --out {tmp}/afile/res",
        E + r"cannot write into \S+/afile/res: \S+/afile is a file, not a folder$"),
    "simulate_log_proc": (
        f"simulate --log {PROC_LOG}",
        E + r"cannot write the log /proc/x/y\.npz: folder /proc does not take"),
    "simulate_log_is_folder": (
        "simulate --log {tmp}",
        E + r"--log .* is a folder; give a file name$"),
    "simulate_log_under_file": (
        "simulate --log {tmp}/afile/y.npz",
        E + r"cannot write the log \S+/afile/y\.npz: \S+/afile is a file, not a folder$"),
    "export_out_proc": (
        "export-params --out /proc/nosuch/params.h",
        E + r"cannot write /proc/nosuch/params\.h"),
    "export_out_is_folder": (
        "export-params --out {tmp}",
        E + r"/\S+ is a folder; give a file name$"),
    # config files
    "config_missing": (
        "simulate --config {tmp}/nope.toml",
        E + r"config not found: .*nope\.toml$"),
    "config_malformed": (
        "simulate --config {tmp}/malformed.toml",
        E + r"malformed config .*malformed\.toml: "),
    "config_not_utf8": (
        "simulate --config {tmp}/not_utf8.toml",
        E + r"cannot read config .*not_utf8\.toml"),
    "config_unknown_section": (
        "simulate --config {tmp}/unknown_section.toml",
        E + r"unknown section \[nnn\] \(did you mean \[nn\]\?\)$"),
    "config_unknown_key": (
        "simulate --config {tmp}/unknown_key.toml",
        E + r"unknown key \[nn\] F_MM \(did you mean F_M\?\)$"),
    "config_top_level_key": (
        "simulate --config {tmp}/top_level_key.toml",
        E + r"unknown top-level key 'name'"),
    "config_wrong_type": (
        "simulate --config {tmp}/wrong_type.toml",
        E + r"\[trajectory\] radius is not a number: '7\.5 cm'$"),
    "config_float_for_int": (
        "simulate --config {tmp}/int_periods_as_float.toml",
        E + r"\[trajectory\] periods must be a positive integer: 10\.0$"),
    "config_wrong_length": (
        "simulate --config {tmp}/wrong_length.toml",
        E + r"\[gains\] lambda_1 must have 6 entries, has 2$"),
    "config_negative_gain": (
        "simulate --config {tmp}/negative_gain.toml",
        E + r"\[gains\] k_v must be positive and finite \(a positive definite diagonal\)"),
    "config_zero_rate": (
        "simulate --config {tmp}/zero_rate.toml",
        E + r"\[nn\] G_B must be positive: 0\.0$"),
    "config_missing_key": (
        "simulate --config {tmp}/missing_key.toml",
        E + r"config lacks \[trajectory\] cond_max$"),
    "config_bad_plane": (
        "simulate --config {tmp}/bad_plane.toml",
        E + r"\[trajectory\] plane must be one of xy, yz, xz: 'xyz'"),
    "config_bad_bandwidth": (
        "simulate --config {tmp}/bad_bandwidth.toml",
        E + r'\[id\] bandwidth must be a positive number \[1/s\] or "matched": \'auto\'$'),
    "config_substeps": (
        "simulate --config {tmp}/substeps.toml",
        E + r"\[simulation\] plant_substeps must be an integer in 1\.\.1000: 5000$"),
    "config_huge_periods": (
        "simulate --config {tmp}/huge_periods.toml",
        E + r"\[trajectory\] periods = 100000000 .* is too long"),
    "config_slow_rate": (
        "simulate --config {tmp}/slow_rate.toml",
        E + r"\[simulation\] control_rate_hz must be in 10\.\.100000 \[Hz\]: 0\.5$"),
    "paper_config_malformed": (
        "paper --config {tmp}/malformed.toml --out {tmp}/res",
        E + r"malformed config",
        ["res"]),
    "export_config_unknown_key": (
        "export-params --config {tmp}/unknown_key.toml --out {tmp}/p.h",
        E + r"unknown key \[nn\] F_MM",
        ["p.h"]),
    "verify_config_unknown_key": (
        "verify --config {tmp}/unknown_key.toml --samples 4 --no-optimize --shell-samples 4",
        E + r"unknown key \[nn\] F_MM \(did you mean F_M\?\)$"),
    "verify_plots_proc": (
        "verify --plots /proc/x --samples 4 --no-optimize --shell-samples 4",
        E + r"cannot write the plots into /proc/x: folder /proc does not take files"),
}


def listing(folder: Path) -> set[str]:
    return {str(p.relative_to(folder)) for p in folder.rglob("*")}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_one_line_nothing_written(case, tmp_path):
    line, message, *rest = CASES[case]
    absent = rest[0] if rest else []
    for name, text in FILES.items():
        (tmp_path / name).write_bytes(text if isinstance(text, bytes) else text.encode())
    (tmp_path / "afile").write_text("a file, not a folder\n")
    cwd = tmp_path / "cwd"  # where default outputs (./results, ./nnosc-failed-*.npz) would land
    cwd.mkdir()
    before = listing(tmp_path)
    proc = run(*line.format(tmp=tmp_path).split(), cwd=cwd)
    assert proc.returncode != 0, proc.stdout
    assert "Traceback" not in proc.stderr, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert re.search(message, lines[0]), lines[0]
    assert proc.stdout == ""
    assert listing(tmp_path) == before  # no output, no temporary or probe file left
    for rel in absent:
        assert not (tmp_path / rel).exists()
    assert not Path(PROC_LOG).exists()


def test_log_written_whole_into_a_new_folder(tmp_path):
    """The path check does not get in the way of a good run: the log lands, with no temporary beside it."""
    proc = run("simulate", "--controller", "pd", "--duration", "0.05", "--log", str(tmp_path / "a" / "b" / "run.npz"),
               cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert listing(tmp_path) == {"a", "a/b", "a/b/run.npz"}
    with np.load(tmp_path / "a" / "b" / "run.npz") as log:
        assert log["t"].size == 50

"""Closed-loop simulations in the C core: the paper's comparison, shortened."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from nnosc.runtime import config, experiment
from nnosc.runtime.config import ConfigError
from nnosc.runtime.experiment import GainError, PathError
from nnosc.runtime.sim import SimulationError, Simulator


@pytest.fixture(scope="module")
def sim(puma):
    return Simulator(puma)


def _peak(m):
    return max(m["peak_error_mm"].values())


@pytest.fixture(scope="module")
def short_runs(puma, sim):
    cfg = config.load(overrides={"trajectory": {"periods": 3}})
    out = {}
    for c in ("id", "pd", "nn"):
        log, facts = experiment.run(puma, cfg, c, simulator=sim)
        out[c] = (log, experiment.metrics(log, cfg, c), facts)
    return out


def test_pd_error_several_times_the_others(short_runs):
    """Table 1's ordering: PD + gravity several times ID and the NN."""
    pd = _peak(short_runs["pd"][1])
    assert pd > 3.0 * _peak(short_runs["id"][1])
    assert pd > 3.0 * _peak(short_runs["nn"][1])


def test_nn_at_most_inverse_dynamics(short_runs):
    """Without a model, after 3 periods, no worse than ID on any axis (ID with
    the shipped, matched gains; it has no friction compensation)."""
    nn, idc = short_runs["nn"][1]["peak_error_mm"], short_runs["id"][1]["peak_error_mm"]
    assert all(nn[a] <= idc[a] for a in "xyz"), (nn, idc)


def test_stiffer_id_pole_reduces_id_error(puma, sim, short_runs):
    """The comparison turns on ID's third pole: bw = 40 1/s beats the matched one."""
    cfg = config.load(overrides={"trajectory": {"periods": 3}, "id": {"bandwidth": 40.0}})
    log, _ = experiment.run(puma, cfg, "id", simulator=sim)
    assert _peak(experiment.metrics(log, cfg, "id")) < 0.6 * _peak(short_runs["id"][1])


def test_runs_are_finite_and_unsaturated_for_model_based(short_runs):
    for c, (log, m, _) in short_runs.items():
        assert np.all(np.isfinite(log["q"])), c
    assert short_runs["id"][1]["saturated_fraction"] == 0.0
    assert short_runs["pd"][1]["saturated_fraction"] == 0.0


def test_path_is_well_conditioned(short_runs):
    facts = short_runs["nn"][2]
    assert facts["cond_max"] < 20.0 and facts["gain_margin_51"] > 0.0


def test_nn_starts_from_zero_output_weights(short_runs):
    log = short_runs["nn"][0]
    assert np.all(log["w_norm"][0, 0::2] == 0.0)  # W_M, W_B, W_g, W_f
    assert np.all(log["w_norm"][-1, 0::2] > 0.0)


def test_nn_weights_stay_bounded(puma, sim):
    cfg = config.load(overrides={"trajectory": {"periods": 100}})
    log, _ = experiment.run(puma, cfg, "nn", simulator=sim)
    wn = log["w_norm"].max(axis=1)
    half = len(wn) // 2
    # No blow-up, and no drift: the second half grows by less than 50 %.
    assert np.all(np.isfinite(wn)) and wn.max() < 100.0
    assert wn[half:].max() < 1.5 * wn[:half].max()
    assert log["saturated"][half:].mean() < 0.01


def test_same_config_same_log(puma, sim):
    cfg = config.load(overrides={"trajectory": {"periods": 1}})
    a, _ = experiment.run(puma, cfg, "nn", simulator=sim)
    b, _ = experiment.run(puma, cfg, "nn", simulator=sim)
    for key in ("q", "tau", "w_norm", "x_est"):
        assert np.array_equal(a[key], b[key]), key


def test_observer_error_converges(short_runs):
    log = short_runs["nn"][0]
    xt = np.abs(log["x"][:, :3] - log["x_est"][:, :3]).max(axis=1)
    assert xt[-1000:].max() < 1e-3  # m, last second


def test_nonfinite_reports_time_and_keeps_log(puma, sim):
    huge = [1e300] * 6
    cfg = config.load(overrides={"trajectory": {"periods": 1}, "nn": {"F_g": huge}})
    with pytest.raises(SimulationError, match=r"NaN or inf .* at t = ") as info:
        experiment.run(puma, cfg, "nn", simulator=sim)
    assert info.value.log["t"].size > 0 and np.all(np.isfinite(info.value.log["tau"]))


def test_gain_condition_51_enforced(puma, sim):
    cfg = config.load(overrides={"nn": {"i_d": [50.0] * 6}})
    with pytest.raises(GainError, match=r"\(51\)"):
        experiment.run(puma, cfg, "nn", simulator=sim)


def test_path_outside_workspace(puma, sim):
    cfg = config.load(overrides={"trajectory": {"radius": 2.0}})
    with pytest.raises(PathError, match="workspace|singularity"):
        experiment.run(puma, cfg, "pd", simulator=sim)


def test_path_near_singularity(puma, sim):
    cfg = config.load(overrides={"trajectory": {"cond_max": 5.0}})
    with pytest.raises(PathError, match=r"singularity: cond\(J_a\) = "):
        experiment.run(puma, cfg, "nn", simulator=sim)


@pytest.mark.parametrize("over, message", [
    ({"gains": {"k_v": [80.0, 80.0, -1.0, 2.0, 2.0, 2.0]}}, "k_v must be positive"),
    ({"gains": {"lambda_1": [1.0, 2.0]}}, "lambda_1 must have 6 entries"),
    ({"nn": {"kappa": -0.1}}, "kappa must be non-negative"),
    ({"trajectory": {"periods": 0}}, "periods must be a positive integer"),
])
def test_bad_config_named(over, message):
    with pytest.raises(ConfigError, match=message):
        config.load(overrides=over)


def test_matched_id_bandwidth_puts_ids_pole_at_kv_over_m(puma):
    cfg = config.load(overrides={"id": {"bandwidth": "matched"}})
    setup, facts = experiment.prepare(puma, cfg, "id", seconds=0.01)
    kv = np.asarray(cfg["gains"]["k_v"])
    lam1 = np.asarray(cfg["gains"]["lambda_1"])
    bw = kv / np.asarray(facts["Mx_diag_mean"])
    assert np.allclose(setup.gain_id[6:12], lam1 + bw)  # K_D = Lambda_1 + bw


def test_set_overrides_parse_toml_values():
    over = config.parse_set(["id.bandwidth=20", 'id.bandwidth="matched"', "nn.F_M=[1, 1, 1, 0.1, 0.1, 0.1]"])
    assert over == {"id": {"bandwidth": "matched"}, "nn": {"F_M": [1, 1, 1, 0.1, 0.1, 0.1]}}
    with pytest.raises(ConfigError, match="section.key=value"):
        config.parse_set(["bandwidth=3"])


def test_simulate_cli_json():
    proc = subprocess.run([sys.executable, "-m", "nnosc.cli", "simulate", "--controller", "pd", "--duration", "1.0",
                           "--json"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    for key in ("controller", "peak_error_mm", "rms_error_mm", "weight_norm_max", "weight_norm_final",
                "saturated_fraction"):
        assert key in out
    assert set(out["peak_error_mm"]) == {"x", "y", "z"}


def test_simulate_cli_failure_keeps_log(tmp_path):
    bad = tmp_path / "diverge.toml"
    text = config.DEFAULT.read_text().replace("F_g = [5000.0", "F_g = [1e300")
    assert text != config.DEFAULT.read_text()
    bad.write_text(text)
    import os
    from pathlib import Path

    import nnosc

    # Run in tmp_path (where the log lands) with the same nnosc as this test.
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [str(Path(nnosc.__file__).resolve().parent.parent), os.environ.get("PYTHONPATH", "")]))
    proc = subprocess.run([sys.executable, "-m", "nnosc.cli", "simulate", "--config", str(bad), "--duration", "1"],
                          capture_output=True, text=True, cwd=tmp_path, env=env)
    assert proc.returncode != 0
    line = proc.stderr.strip()
    assert line.startswith("nnosc: error: NaN or inf") and "t = " in line and "q = " in line
    saved = tmp_path / "nnosc-failed-nn.npz"
    assert saved.is_file() and str(saved.name) in line
    assert np.load(saved)["t"].size > 0


def test_simulate_cli_bad_config(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[gains\n")
    proc = subprocess.run([sys.executable, "-m", "nnosc.cli", "simulate", "--config", str(bad)],
                          capture_output=True, text=True)
    assert proc.returncode != 0
    assert proc.stderr.strip().startswith("nnosc: error: malformed config")


@pytest.mark.parametrize("cc", ["gcc", "clang"])
def test_core_compiles_strictly(cc, tmp_path):
    import shutil

    from nnosc.runtime.sim import CORE_DIR

    if shutil.which(cc) is None:
        pytest.skip(f"{cc} not installed")
    from nnosc.runtime.robot import generated_folder

    cmd = [cc, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", f"-I{generated_folder('puma560')}",
           "-DNNOSC_ROBOT=puma560", "-DNNOSC_ROBOT_UP=PUMA560", '-DNNOSC_CTRL_HEADER="puma560_ctrl.h"',
           "-c", str(CORE_DIR / "nnosc_sim.c"), "-o", str(tmp_path / "core.o")]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr

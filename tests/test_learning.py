"""What the networks learn: their outputs against the true model terms."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from nnosc.errors import NnoscError
from nnosc.runtime import config, experiment, learning
from nnosc.runtime.sim import Simulator


@pytest.fixture(scope="module")
def run(puma):
    cfg = config.load(overrides={"trajectory": {"periods": 2}})
    setup, _ = experiment.prepare(puma, cfg, "nn")
    return cfg, setup, Simulator(puma).run(setup)


def test_model_errors_are_measured(puma, run):
    cfg, setup, log = run
    m = learning.model_errors(puma, cfg, log, setup)
    for k in (*learning.NETWORKS, "total"):
        assert np.isfinite(m[k]["relative_rms"]) and m[k]["relative_rms"] >= 0
        assert m[k]["true_rms"] > 0
    assert m["t"].size == m["series"].size > 0
    # the gravity network does not reproduce g_x, it tracks the residual in time
    assert m["g"]["relative_rms"] > 0.1


def test_true_terms_are_the_model(puma, run):
    """A zero-weight network's error equals the true term: relative RMS 1."""
    cfg, setup, _ = run
    frozen = config.load(overrides={"trajectory": {"periods": 2},
                                    "nn": {k: [1e-300] * 6 for k in ("F_M", "F_B", "F_g", "F_f")}})
    s2, _ = experiment.prepare(puma, frozen, "nn")
    log = Simulator(puma).run(s2)
    m = learning.model_errors(puma, frozen, log, s2)
    for k in learning.NETWORKS:
        assert m[k]["relative_rms"] == pytest.approx(1.0, abs=1e-6), k


def test_a_replay_of_another_setup_is_refused(puma, run):
    cfg, setup, log = run
    other = experiment.prepare(puma, config.load(overrides={"trajectory": {"periods": 2},
                                                            "nn": {"seed": 7}}), "nn")[0]
    with pytest.raises(NnoscError, match="replay differs"):
        learning.model_errors(puma, cfg, log, other)


def test_simulate_json_has_model_error():
    proc = subprocess.run([sys.executable, "-m", "nnosc.cli", "simulate", "--controller", "nn", "--periods", "1",
                           "--json"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    m = json.loads(proc.stdout)
    assert set(m["model_error"]) == {"M", "B", "g", "f", "total"}


def _cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "nnosc.cli", *args], capture_output=True, text=True, cwd=cwd)


def test_learn_save_load_frozen(tmp_path):
    """Learn, save the weights, load them frozen: they do not move, and the run
    reports its tracking and model error."""
    learned, after = tmp_path / "learned.npy", tmp_path / "after.npy"
    p = _cli("simulate", "--controller", "nn", "--periods", "1", "--weights-out", str(learned), "--json")
    assert p.returncode == 0, p.stderr
    w = np.load(learned)
    assert w.shape == (1240,) and np.abs(w).max() > 0
    p = _cli("simulate", "--controller", "nn", "--duration", "0.5", "--weights-in", str(learned),
             "--freeze-after", "0", "--weights-out", str(after), "--json")
    assert p.returncode == 0, p.stderr
    assert np.array_equal(np.load(after), w)
    assert "model_error" in json.loads(p.stdout)


def test_freeze_after_stops_the_weights_there(puma):
    cfg = config.load(overrides={"trajectory": {"periods": 1}})
    sim = Simulator(puma)
    until, _ = experiment.run(puma, cfg, "nn", seconds=0.7, simulator=sim)
    frozen, _ = experiment.run(puma, cfg, "nn", seconds=1.2, simulator=sim, freeze_after=0.7)
    assert np.array_equal(frozen["w_final"], until["w_final"])
    assert np.array_equal(frozen["tau"][:700], until["tau"])  # the same run up to the freeze


@pytest.mark.parametrize("content, message", [
    (np.zeros(7), "the weights have 7 values; puma560's networks have 1240"),
    (np.full(1240, np.nan), "the weights contain NaN or inf"),
    (np.zeros((2, 620)), "does not hold a vector of weights"),
])
def test_bad_weights_file(tmp_path, content, message):
    f = tmp_path / "w.npy"
    np.save(f, content)
    p = _cli("simulate", "--controller", "nn", "--duration", "0.1", "--weights-in", str(f), cwd=tmp_path)
    assert p.returncode == 1 and message in p.stderr and len(p.stderr.splitlines()) == 1, p.stderr


def test_export_params_embeds_learned_weights(tmp_path):
    w = np.random.default_rng(1).normal(0, 0.1, 1240)
    f, out = tmp_path / "w.npy", tmp_path / "p.h"
    np.save(f, w)
    p = _cli("export-params", "--weights", str(f), "--out", str(out))
    assert p.returncode == 0, p.stderr
    text = out.read_text()
    assert all(repr(float(v)) in text for v in w[[0, 500, 1239]])

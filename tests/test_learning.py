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

"""`nnosc bench`: structure of its result, and that both sides compute the same thing."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from nnosc import cli
from nnosc.runtime import bench

MISSING = bench.pin_bench_missing()
pytestmark = pytest.mark.skipif(MISSING is not None, reason=f"pin_bench cannot be built: {MISSING}")

TOL = 1e-9


@pytest.fixture(scope="module")
def result():
    """One small run (the first use compiles pin_bench, about 1.5 min, then cached)."""
    return bench.bench("puma560", repeat=200, realtime=False)


def test_structure_and_times(result):
    names = [r["name"] for r in result["rows"]]
    assert names == list(bench.ROWS)
    for r in result["rows"]:
        assert {"name", "generated_us", "pinocchio_cpp_us", "pinocchio_python_us", "ratio_cpp"} <= set(r)
        times = [r["generated_us"], r["pinocchio_cpp_us"], r["pinocchio_python_us"], r.get("numpy_us")]
        for t in times:
            assert t is None or (math.isfinite(t) and t > 0), (r["name"], t)
        assert r["generated_us"] is not None
        if r["pinocchio_cpp_us"] is not None:
            assert r["ratio_cpp"] == pytest.approx(r["pinocchio_cpp_us"] / r["generated_us"])
        for lo_hi in r["spread_us"].values():
            assert lo_hi is None or 0 < lo_hi[0] <= lo_hi[1]
    rows = {r["name"]: r for r in result["rows"]}
    for name in ("fd", "M", "C_qd", "g", "J", "opspace"):
        assert rows[name]["pinocchio_cpp_us"] is not None and rows[name]["pinocchio_python_us"] is not None
    assert rows["nn_step"]["numpy_us"] > 0
    assert result["realtime_factor"] is None
    json.dumps(result)


def test_same_quantities(result):
    """Pinocchio's C++ (ABA + friction, CRBA, ...), its Python and the numpy NN step
    reproduce the generated C on the timed input."""
    bad = {k: v for k, v in result["checks"].items() if not v <= TOL}
    assert not bad, f"relative difference above {TOL}: {bad}"
    assert {"fd", "M", "C_qd", "g", "J_basic", "Mx_basic", "nn_step_tau", "nn_step_weights"} <= set(result["checks"])


def test_fd_matches_aba_with_friction_elsewhere(puma, pin_puma):
    """pin_bench's ABA + friction against the generated fd at other states."""
    exe, _ = bench.pin_bench_binary()
    params = {k: np.asarray(v, float) for k, v in puma.manifest["joint_params"].items()}
    gen = np.random.default_rng(5)
    for _ in range(3):
        q, qd, tau = gen.uniform(-1.5, 1.5, 6), gen.normal(0, 1, 6), gen.normal(0, 20, 6)
        out = bench.run_pin_bench(exe, pin_puma, puma.manifest["tip"], params, q, qd, tau, repeat=1)
        fd = np.asarray(out["values"]["fd"])
        assert np.abs(fd - puma.fd(q, qd, tau)).max() <= TOL * np.abs(fd).max()


def test_cli_json(capsys):
    assert cli.main(["bench", "--json", "--repeat", "50"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [r["name"] for r in out["rows"]] == list(bench.ROWS)
    assert out["realtime_factor"] > 0

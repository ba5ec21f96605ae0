"""The verification runner: results, statuses, table, JSON, the verify subcommand."""

from __future__ import annotations

import argparse
import json

import numpy as np
import pytest

from nnosc.verify import VerifyError, report
from nnosc.verify.results import failing, result

RADII = ["--shell-samples", "10"]


@pytest.fixture(scope="module")
def results(puma):
    return report.run(puma, samples=15, optimize=True, seed=1, starts=1, oracle_samples=5, shell_samples=10,
                      radii=np.geomspace(1e-2, 1e2, 9), run_seconds=4.0)


def test_run_outcomes(results):
    by = {r["name"]: r for r in results}
    for name in ("property1_Mx_pd", "property2_skew", "property2_skew_basic",
                 "property7_analytic", "sympy_oracle", "observer_poles", "worst_M_m",
                 "gain_condition_51"):
        assert by[name]["passed"] and by[name]["status"] == "passed", name
    assert not by["property7_basic"]["passed"] and by["property7_basic"]["status"] == "expected-to-fail"
    assert "gradients" in by["property7_basic"]["reason"]
    assert not by["property7_basic_searched"]["passed"]
    # The shipped gains satisfy (51) but not (72): no certificate, reported with its reason, not counted.
    th = by["lyapunov_theorem1"]
    assert th["status"] == "expected-to-fail" and th["breaking_inequality"]["inequality"] == "(72)"
    assert th["worst_case"] is not None and th["worst_case"]["constants"]["B_xM"] >= th["constants"]["B_xM"]
    emp = by["lyapunov_empirical"]
    assert emp["status"] == ("passed" if emp["passed"] else "failed")
    assert [r["name"] for r in failing(results)] == ([] if emp["passed"] else ["lyapunov_empirical"])
    assert all("seconds" in r and "status" in r for r in results)


def test_table_and_json(results):
    table = report.format_table(results)
    assert "XFAIL" in table and "property7_basic" in table and "expected to fail: " in table
    doc = json.loads(report.to_json(results))
    assert [r["name"] for r in doc["checks"]] == [r["name"] for r in results]
    th, emp = doc["lyapunov_theorem1"], doc["lyapunov_empirical"]
    assert set(th) >= {"b_y", "y_max", "certified", "breaking_inequality"} and th["certified"] is False
    assert th["b_y"] is None  # no ball at all: strict JSON has no inf
    assert set(emp) >= {"r_in", "r_out", "samples_per_shell", "seed"} and emp["samples_per_shell"] == 10
    assert doc["failed"] == [r["name"] for r in failing(results)]


def _parser():
    ap = argparse.ArgumentParser()
    report.add_parser(ap.add_subparsers(dest="command", required=True))
    return ap


def test_cli_exit_status_follows_the_must_hold_checks(capsys):
    """Without --require-certificate the missing certificate does not decide the exit status."""
    args = _parser().parse_args(["verify", "--samples", "10", "--no-optimize", "--json", "--seed", "2", *RADII])
    rc = args.run(args)
    doc = json.loads(capsys.readouterr().out)
    assert "lyapunov_theorem1" not in doc["failed"] and doc["lyapunov_theorem1"]["status"] == "expected-to-fail"
    assert rc == (1 if doc["failed"] else 0)
    assert doc["failed"] == ([] if doc["lyapunov_empirical"]["passed"] else ["lyapunov_empirical"])


def test_cli_require_certificate_fails_the_stiff_gains_too(tmp_path, capsys):
    """K_v = 80 on every axis, I_D = 8000 1/s: (72) definite at y -> 0, but b_y > y_max."""
    from nnosc.runtime import config

    text = config.DEFAULT.read_text()
    stiff = (text.replace("k_v = [80.0, 80.0, 80.0, 2.0, 2.0, 2.0]", "k_v = [80.0, 80.0, 80.0, 80.0, 80.0, 80.0]")
                 .replace("i_d = [800.0, 800.0, 800.0, 800.0, 800.0, 800.0]",
                          "i_d = [8000.0, 8000.0, 8000.0, 8000.0, 8000.0, 8000.0]"))
    assert stiff.count("8000.0") == 6 and "80.0, 80.0, 80.0]" in stiff
    cfg = tmp_path / "stiff.toml"
    cfg.write_text(stiff)
    args = _parser().parse_args(["verify", "--samples", "10", "--no-optimize", "--config", str(cfg), "--json",
                                 "--require-certificate", *RADII])
    assert args.run(args) == 1
    doc = json.loads(capsys.readouterr().out)
    th = doc["lyapunov_theorem1"]
    assert "lyapunov_theorem1" in doc["failed"] and th["status"] == "failed"
    assert th["breaking_inequality"]["inequality"] == "(74)" and 0 < th["y_max"]


def test_cli_fails_when_a_check_fails(monkeypatch, capsys):
    fake = [result("a", True, 1.0, None, "ok"), result("b", False, 2.0, 1.0, "broken"),
            result("c", False, 3.0, 1.0, "known", expected_to_fail=True)]
    monkeypatch.setattr(report, "run", lambda *a, **k: [report.annotate(r) for r in fake])
    args = _parser().parse_args(["verify"])
    assert args.run(args) == 1
    assert "1 failed: b" in capsys.readouterr().out
    assert [r["status"] for r in fake] == ["passed", "failed", "expected-to-fail"]


def test_cli_passes_when_only_expected_failures(monkeypatch, capsys):
    fake = [result("a", True, 1.0, None, "ok"), result("c", False, 3.0, 1.0, "known", expected_to_fail=True)]
    monkeypatch.setattr(report, "run", lambda *a, **k: [report.annotate(r) for r in fake])
    args = _parser().parse_args(["verify", "--json"])
    assert args.run(args) == 0
    assert json.loads(capsys.readouterr().out)["failed"] == []


def test_bad_samples_is_an_error(puma):
    with pytest.raises(VerifyError):
        report.run(puma, samples=0)

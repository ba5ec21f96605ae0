"""The verification runner: results, table, JSON, the verify subcommand."""

from __future__ import annotations

import argparse
import json

import pytest

from nnosc.verify import VerifyError, report
from nnosc.verify.results import failing, result


@pytest.fixture(scope="module")
def results(puma):
    return report.run(puma, samples=15, optimize=True, seed=1, starts=1, oracle_samples=5)


def test_run_outcomes(results):
    by = {r["name"]: r for r in results}
    for name in ("property1_Mx_pd", "property2_skew", "property2_skew_basic",
                 "property7_analytic", "sympy_oracle", "observer_poles", "worst_M_m",
                 "gain_condition_51"):
        assert by[name]["passed"], name
    assert not by["property7_basic"]["passed"] and by["property7_basic"]["expected_to_fail"]
    assert not by["property7_basic_searched"]["passed"]
    # The shipped gains satisfy (51) but not (72): Psi is indefinite for every
    # y, so the Lyapunov decrease is not established and the check says so.
    assert [r["name"] for r in failing(results)] == ["lyapunov_decrease"]
    assert all("seconds" in r for r in results)


def test_table_and_json(results):
    table = report.format_table(results)
    assert "XFAIL" in table and "property7_basic" in table and "1 failed: lyapunov_decrease" in table
    doc = json.loads(report.to_json(results))
    assert [r["name"] for r in doc["checks"]] == [r["name"] for r in results]


def _parser():
    ap = argparse.ArgumentParser()
    report.add_parser(ap.add_subparsers(dest="command", required=True))
    return ap


def test_cli_json_and_exit_status(capsys):
    """Shipped gains: (72) fails, so the run exits 1 and says why in JSON."""
    args = _parser().parse_args(["verify", "--samples", "10", "--no-optimize", "--json", "--seed", "2"])
    assert args.run(args) == 1
    doc = json.loads(capsys.readouterr().out)
    by = {r["name"]: r for r in doc["checks"]}
    assert "property7_basic" in by and not by["lyapunov_decrease"]["passed"]


def test_cli_passes_with_gains_meeting_the_theorem(tmp_path, capsys):
    """Gains for which Psi (72) is positive definite: every check holds."""
    from nnosc.runtime import config

    text = config.DEFAULT.read_text()
    stiff = (text.replace("k_v = [80.0, 80.0, 80.0, 2.0, 2.0, 2.0]", "k_v = [80.0, 80.0, 80.0, 80.0, 80.0, 80.0]")
                 .replace("i_d = [800.0, 800.0, 800.0, 800.0, 800.0, 800.0]",
                          "i_d = [8000.0, 8000.0, 8000.0, 8000.0, 8000.0, 8000.0]"))
    assert stiff.count("8000.0") == 6 and "80.0, 80.0, 80.0]" in stiff
    cfg = tmp_path / "stiff.toml"
    cfg.write_text(stiff)
    args = _parser().parse_args(["verify", "--samples", "10", "--no-optimize", "--config", str(cfg), "--json"])
    assert args.run(args) == 0, capsys.readouterr().out


def test_cli_fails_when_a_check_fails(monkeypatch, capsys):
    fake = [result("a", True, 1.0, None, "ok"), result("b", False, 2.0, 1.0, "broken"),
            result("c", False, 3.0, 1.0, "known", expected_to_fail=True)]
    monkeypatch.setattr(report, "run", lambda *a, **k: fake)
    args = _parser().parse_args(["verify"])
    assert args.run(args) == 1
    assert "1 failed: b" in capsys.readouterr().out


def test_bad_samples_is_an_error(puma):
    with pytest.raises(VerifyError):
        report.run(puma, samples=0)

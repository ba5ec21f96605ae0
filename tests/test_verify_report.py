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
    assert failing(results) == []
    assert all("seconds" in r for r in results)


def test_table_and_json(results):
    table = report.format_table(results)
    assert "XFAIL" in table and "property7_basic" in table and "0 failed" in table
    doc = json.loads(report.to_json(results))
    assert [r["name"] for r in doc["checks"]] == [r["name"] for r in results]


def _parser():
    ap = argparse.ArgumentParser()
    report.add_parser(ap.add_subparsers(dest="command", required=True))
    return ap


def test_cli_json_and_exit_status(capsys):
    args = _parser().parse_args(["verify", "--samples", "10", "--no-optimize", "--json", "--seed", "2"])
    assert args.run(args) == 0
    doc = json.loads(capsys.readouterr().out)
    assert any(r["name"] == "property7_basic" for r in doc["checks"])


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

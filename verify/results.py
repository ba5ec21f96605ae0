"""The result record every check returns.

A result is a plain dict, JSON-serializable:

``name`` (str), ``passed`` (bool), ``value`` (float: the measured figure),
``bound`` (float or None: the threshold ``value`` is compared with),
``detail`` (str: one line on what was measured), ``expected_to_fail``
(bool: the check documents a known violation and does not fail a run), and
any extra keys of the check (configurations as lists, secondary figures).
"""

from __future__ import annotations

import math

import numpy as np


def _plain(v):
    """numpy scalars and arrays -> Python floats and lists (JSON-ready)."""
    if isinstance(v, np.ndarray):
        return [_plain(x) for x in v.tolist()] if v.ndim else _plain(v.item())
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    if isinstance(v, (np.bool_, bool)):
        return bool(v)
    if isinstance(v, (np.integer, int)):
        return int(v)
    if isinstance(v, (np.floating, float)):
        return float(v)
    return v


def result(name: str, passed: bool, value: float, bound: float | None, detail: str,
           expected_to_fail: bool = False, **extra) -> dict:
    """Build one check result (see the module docstring)."""
    value = float(value)
    return _plain({
        "name": name,
        "passed": bool(passed) and math.isfinite(value),
        "value": value,
        "bound": None if bound is None else float(bound),
        "detail": detail,
        "expected_to_fail": bool(expected_to_fail),
        **extra,
    })


def failing(results: list[dict]) -> list[dict]:
    """Checks that did not pass and were expected to hold."""
    return [r for r in results if not r["passed"] and not r["expected_to_fail"]]

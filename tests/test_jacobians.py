"""Every emitted Jacobian against central finite differences of its function."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import rng

H = 1e-6


def _inputs(puma, info, gen):
    q0 = np.array([0.3, 0.9, -2.6, 0.4, 0.7, -0.2]) + gen.uniform(-0.2, 0.2, 6)
    x0 = puma.fk(q0)
    args = []
    for a in info["inputs"]:
        name, size = a["name"], a["shape"][0]
        if name in ("q", "q_m"):
            args.append(q0.copy())
        elif name in ("qd", "xd", "xd_est"):
            # |qd_i| >= 0.3 keeps the differences off the sgn() kink of (6).
            args.append(gen.choice([-1.0, 1.0], 6) * gen.uniform(0.3, 1.0, 6))
        elif name in ("obs", "ref"):
            args.append(np.concatenate([x0 + gen.normal(0, 0.02, 6), gen.normal(0, 0.3, 12)]))
        elif name in ("gain", "tune"):
            args.append(gen.uniform(0.5, 5.0, size))
        elif name == "w":
            args.append(gen.normal(0.0, 0.3, size))
        else:
            args.append(gen.normal(0.0, 10.0, size))
    return args


def _base_names(puma):
    return [n for n in puma.functions if "_jac_" not in n]


# The fused NN step's front is evaluated only; its parts have Jacobians
# (fk, J, nn_observer, nn_control).
NO_JACOBIANS = {"nn_signals"}


def test_every_function_has_jacobians(puma):
    for name in _base_names(puma):
        if name in NO_JACOBIANS:
            assert puma.info(name)["jacobians"] == []
            continue
        info = puma.info(name)
        assert info["jacobians"], name
        for a in info["jacobians"]:
            assert f"{name}_jac_{a}" in puma.functions


@pytest.mark.parametrize("seed", [0, 1])
def test_jacobians_match_finite_differences(puma, seed):
    gen = rng(10 + seed)
    failures = []
    for name in _base_names(puma):
        info = puma.info(name)
        args = _inputs(puma, info, gen)
        for i, a in enumerate(info["inputs"]):
            if a["name"] not in info["jacobians"]:
                continue
            jac = puma.call(f"{name}_jac_{a['name']}", *args)
            jac = jac if isinstance(jac, tuple) else (jac,)
            fd_cols = []
            for k in range(args[i].size):
                hi = [x.copy() for x in args]
                lo = [x.copy() for x in args]
                hi[i][k] += H
                lo[i][k] -= H
                f_hi, f_lo = puma.call(name, *hi), puma.call(name, *lo)
                f_hi = f_hi if isinstance(f_hi, tuple) else (f_hi,)
                f_lo = f_lo if isinstance(f_lo, tuple) else (f_lo,)
                fd_cols.append([(np.ravel(u, order="F") - np.ravel(v, order="F")) / (2 * H) for u, v in zip(f_hi, f_lo)])
            for o, analytic in enumerate(jac):
                numeric = np.column_stack([col[o] for col in fd_cols])
                scale = max(np.abs(numeric).max(), 1.0)
                err = np.abs(analytic - numeric).max() / scale
                if not err < 1e-6:
                    failures.append((f"{name}_jac_{a['name']}", o, err))
    assert not failures, failures

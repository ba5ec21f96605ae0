r"""Run every verification on one generated robot; table, JSON and CLI.

:func:`run` returns a list of result dicts (:mod:`nnosc.verify.results`):

1. ``sampling``: admissible configurations drawn (joint limits, cond(J_a),
   pitch margin).
2. Properties on samples: 1 (M_x SPD, M_m and M_M (7)), 2 (skew (9),
   analytic and basic Jacobian), 4 (g_M (13)), 6 (B_x,M (15)), 7 ((16),
   analytic: must hold; basic: documented violation, ``expected_to_fail``).
3. With ``optimize``: IPOPT worst cases of M_m, M_M, g_M, B_x,M and a local
   search for the largest identity residuals (:mod:`nnosc.verify.worst_case`).
4. For the PUMA 560: the sympy Euler-Lagrange oracle for M, C, g.
5. ``observer_poles`` of (30)-(32) for the given (or default) gains.

Every result carries ``seconds``, its wall time.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from nnosc.verify import VerifyError, gains, lyapunov, oracle, sampling, worst_case
from nnosc.verify import observer as obs
from nnosc.verify import properties as props
from nnosc.verify.results import failing, result

DEFAULT_SAMPLES = 200


def _limits(robot, urdf):
    """Joint limits [rad] and where they came from."""
    from nnosc import codegen

    if urdf is None and robot.name == "puma560":
        urdf = codegen.PUMA560_URDF
    if urdf is not None:
        lo, hi = sampling.joint_limits(urdf)
        if len(lo) != robot.nq:
            raise VerifyError(f"{urdf} has {len(lo)} joints, the generated robot {robot.nq}")
        return lo, hi, f"limits from {Path(urdf).name}"
    return -np.pi * np.ones(robot.nq), np.pi * np.ones(robot.nq), "limits unknown: [-pi, pi] assumed"


def _timed(results, fn, *args, **kwargs):
    t0 = time.perf_counter()
    r = fn(*args, **kwargs)
    r["seconds"] = time.perf_counter() - t0
    results.append(r)
    return r


def _is_puma(robot) -> bool:
    return robot.name == "puma560" and robot.manifest.get("tip") == "flange"


def run(robot="puma560", samples: int = DEFAULT_SAMPLES, optimize: bool = True, seed: int = 0,
        urdf=None, cond_max: float = sampling.COND_MAX, pitch_margin: float = sampling.PITCH_MARGIN,
        observer_gains=None, oracle_samples: int = 50, starts: int = 3, config=None) -> list[dict]:
    """Run all checks on a generated robot.

    Parameters
    ----------
    robot : shipped name, generated folder, or an already loaded robot.
    samples : number of admissible configurations (and velocity pairs).
    optimize : also run the worst-case searches.
    seed : seed of the random generator.
    urdf : URDF for the joint limits (default: the shipped PUMA's).
    cond_max, pitch_margin : admissible region, see :mod:`nnosc.verify.sampling`.
    observer_gains : (I_D, Lambda_2) [1/s] per axis; default: the shipped
        experiment config's.
    oracle_samples : configurations compared with the sympy oracle.
    starts : IPOPT starts per worst-case search.
    config : experiment config (dict or TOML path) for the observer gains,
        the gain condition (51) and the Lyapunov check; default: the shipped
        paper config (those two run for the PUMA, or for any robot given a
        config).
    """
    import nnosc

    if samples < 1:
        raise VerifyError("samples must be at least 1")
    rob = nnosc.load(robot) if isinstance(robot, (str, Path)) else robot
    rng = np.random.default_rng(seed)
    results: list[dict] = []
    lo, hi, src = _limits(rob, urdf)
    t0 = time.perf_counter()
    qs = sampling.configurations(rob.J, rob.fk, lo, hi, samples, rng, cond_max, pitch_margin)
    n = rob.nq
    qds, ys, zs = (sampling.velocities(samples, n, rng) for _ in range(3))
    results.append(result("sampling", True, samples, None,
                          f"{samples} configurations, cond(J_a) <= {cond_max:g}, |pitch| <= pi/2 - {pitch_margin:g}; {src}",
                          seconds=time.perf_counter() - t0, lower=lo, upper=hi))
    ma, mb = props.model(rob, "analytic"), props.model(rob, "basic")
    _timed(results, props.property1_Mx_pd, ma, qs)
    p2a = _timed(results, props.property2_skew, ma, qs, qds)
    p2b = _timed(results, props.property2_skew, mb, qs, qds)
    _timed(results, props.property4_gx_bound, ma, qs)
    _timed(results, props.property6_Bx_bound, ma, qs, qds)
    p7a = _timed(results, props.property7, ma, qs, ys, zs)
    p7b = _timed(results, props.property7, mb, qs, ys, zs, expected_to_fail=True)
    if optimize:
        d = worst_case.derivs(rob, "analytic")
        kw = dict(starts=starts, cond_max=cond_max, pitch_margin=pitch_margin)
        _timed(results, worst_case.eig_extreme, ma, d, qs, lo, hi, "min", **kw)
        _timed(results, worst_case.eig_extreme, ma, d, qs, lo, hi, "max", **kw)
        _timed(results, worst_case.gx_norm_max, ma, d, qs, lo, hi, **kw)
        _timed(results, worst_case.bx_norm_max, ma, d, qs, qds, lo, hi, **kw)
        kw = dict(cond_max=cond_max, pitch_margin=pitch_margin)
        for check, resid, m in ((p2a, props.skew_residual, ma), (p2b, props.skew_residual, mb),
                                (p7a, props.symmetry_residual, ma), (p7b, props.symmetry_residual, mb)):
            _timed(results, worst_case.residual_max, check, resid, m, lo, hi, rng, **kw)
    if _is_puma(rob):
        t0 = time.perf_counter()
        orc = oracle.puma560()
        k = min(oracle_samples, samples)
        r = oracle.compare(rob, orc, qs[:k], qds[:k])
        r["seconds"] = time.perf_counter() - t0
        results.append(r)
    from nnosc.runtime import config as config_mod

    cfg = config if isinstance(config, dict) else config_mod.load(config)
    if observer_gains is None:
        observer_gains = (cfg["nn"]["i_d"][:n], cfg["nn"]["lambda_2"][:n])
    I_D, L2 = observer_gains
    _timed(results, obs.observer_poles, I_D, L2)
    if _is_puma(rob) or config is not None:
        p1 = next(r for r in results if r["name"].startswith("property1_Mx_pd"))
        _timed(results, gains.gain_condition_51, rob, cfg, p1.get("M_m"))
        _timed(results, lyapunov.lyapunov_decrease, rob, cfg, samples=min(samples, 200), seed=seed)
    return results


def _status(r: dict) -> str:
    if r["expected_to_fail"]:
        return "XPASS" if r["passed"] else "XFAIL"
    return "PASS" if r["passed"] else "FAIL"


def _num(v) -> str:
    return "-" if v is None else f"{v:.4g}"


def format_table(results: list[dict]) -> str:
    """A fixed-width text table: check, status, value, bound, seconds, detail.

    Status: PASS / FAIL, and for ``expected_to_fail`` checks XFAIL (failed as
    documented) / XPASS (unexpectedly held).
    """
    w = max(len(r["name"]) for r in results)
    lines = [f"{'check':<{w}}  {'status':<6} {'value':>11} {'bound':>9} {'s':>6}  detail"]
    for r in results:
        lines.append(f"{r['name']:<{w}}  {_status(r):<6} {_num(r['value']):>11} {_num(r['bound']):>9} "
                     f"{r.get('seconds', 0.0):>6.2f}  {r['detail']}")
    bad = failing(results)
    lines.append(f"{len(results)} checks, {len(bad)} failed" + (": " + ", ".join(r["name"] for r in bad) if bad else ""))
    return "\n".join(lines)


def to_json(results: list[dict]) -> str:
    """One JSON object ``{"checks": [...]}``."""
    return json.dumps({"checks": results}, indent=1)


def _cmd_verify(args: argparse.Namespace) -> int:
    t0 = time.perf_counter()
    results = run(args.robot, samples=args.samples, optimize=not args.no_optimize, seed=args.seed, urdf=args.urdf,
                  config=args.config)
    if args.plots is not None:
        results.append(_observer_plot(args))
    if args.json:
        print(to_json(results))
    else:
        print(format_table(results))
        print(f"verification took {time.perf_counter() - t0:.1f} s")
    return 1 if failing(results) else 0


def _observer_plot(args) -> dict:
    """Frequency response of the observer as a velocity estimator vs backward
    differencing, for joint 1's encoder quantum and the config's gains."""
    from nnosc.runtime import config as config_mod

    cfg = config_mod.load(args.config)
    args.plots.mkdir(parents=True, exist_ok=True)
    path = args.plots / "observer_frequency_response.png"
    T = 1.0 / float(cfg["simulation"]["control_rate_hz"])
    res = float(config_mod.encoder_resolution(cfg)[0]) or 1e-6
    resp = obs.velocity_estimator_response(float(cfg["nn"]["i_d"][0]), float(cfg["nn"]["lambda_2"][0]), T, res,
                                           plot=str(path))
    return result("observer_frequency_response", True, resp["observer_rms"], None,
                  f"velocity rms error at {resp['test_frequency']:.3g} rad/s: observer {resp['observer_rms']:.3g}, "
                  f"backward difference {resp['diff_rms']:.3g} (quantum {res:.3g} rad, T = {T:g} s); plot {path}",
                  diff_rms=resp["diff_rms"], plot=str(path))


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Add the ``verify`` subcommand to an ``argparse`` subparsers object.

    Runs :func:`run` through ``args.run(args)``; exit status 1 when a check
    that should hold fails (expected-to-fail checks only report).
    """
    p = subparsers.add_parser("verify", help="check the paper's properties on a generated robot")
    p.add_argument("--robot", default="puma560", help="shipped robot name or generated folder (default: puma560)")
    p.add_argument("--urdf", type=Path, help="URDF for the joint limits (default: the shipped PUMA's)")
    p.add_argument("--samples", type=int, default=DEFAULT_SAMPLES, help=f"random configurations (default {DEFAULT_SAMPLES})")
    p.add_argument("--no-optimize", action="store_true", help="skip the IPOPT worst-case searches")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--config", type=Path, help="experiment config for the observer gains (default: shipped)")
    p.add_argument("--plots", type=Path, help="also write the observer's frequency-response plot into this folder")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    p.set_defaults(run=_cmd_verify)
    return p

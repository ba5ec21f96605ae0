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
6. For the PUMA (or any robot given a config): ``gain_condition_51``,
   ``lyapunov_theorem1`` (the certificate of Theorem 1: b_y (74) against
   y_max of (72); its absence is expected-to-fail unless a certificate is
   required) and ``lyapunov_empirical`` (the decrease annulus of V (61)
   measured on shells of ||y|| with the exact dV/dt), then
   ``lyapunov_certifying_gains`` (:mod:`nnosc.verify.certify`: the smallest
   gains with a certificate whose b_y covers the run's ||y||, and whether
   they are realizable at the control rate) and ``lyapunov_length_scale``
   (the conditions against a length scale for the rotational coordinates);
   design figures, never counted as failures.

Every result carries ``seconds``, its wall time, and ``status``: "passed",
"failed", "expected-to-fail" (a documented violation, with its ``reason``)
or "unexpectedly-passed". A run fails (exit status 1) when a check that
must hold fails: Properties 1, 2, 4, 6, 7 with J_a, the worst-case searches,
the sympy oracle, the observer poles, (51) and the measured decrease.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

import numpy as np

from nnosc.verify import VerifyError, certify, gains, lyapunov, oracle, sampling, worst_case
from nnosc.verify import observer as obs
from nnosc.verify import properties as props
from nnosc.verify.results import failing, result

DEFAULT_SAMPLES = 200
DEFAULT_SHELL_SAMPLES = 100  # states per shell of lyapunov_empirical
REASONS = {  # why an expected-to-fail check fails
    "property7_basic": "the angular rows of the basic Jacobian are not gradients of coordinates, "
                       "so Jdot(q, y) z != Jdot(q, z) y (NOTES section 3)",
    "property7_basic_searched": "as property7_basic",
}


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
        observer_gains=None, oracle_samples: int = 50, starts: int = 3, config=None,
        require_certificate: bool = False, shell_samples: int = DEFAULT_SHELL_SAMPLES,
        radii=None, run_seconds: float | None = None) -> list[dict]:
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
        paper config (those run for the PUMA, or for any robot given a
        config).
    require_certificate : count a missing Theorem 1 certificate as a failure.
    shell_samples, radii : states per shell and the shell radii of
        ``lyapunov_empirical`` (default :data:`nnosc.verify.lyapunov.DEFAULT_RADII`).
    run_seconds : simulated seconds for the run's ||y|| (default: the config's run).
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
        ideal = lyapunov.fit_ideal(rob, cfg, seed=seed)
        _timed(results, lyapunov.lyapunov_theorem1, rob, cfg, samples=min(samples, 200), seed=seed, ideal=ideal,
               optimize=optimize, starts=starts, require_certificate=require_certificate)
        th = results[-1]
        emp = _timed(results, lyapunov.lyapunov_empirical, rob, cfg,
                     radii=lyapunov.DEFAULT_RADII if radii is None else radii, samples_per_shell=shell_samples,
                     seed=seed, ideal=ideal, run_seconds=run_seconds)
        # the certificate should cover the states the paper run visits: b_y <= their largest ||y||
        _timed(results, certify.lyapunov_certifying_gains, rob, cfg, th["constants"], emp["y_run"]["max"],
               ideal=ideal, samples=min(samples, 200), seed=seed)
        _timed(results, certify.lyapunov_length_scale, rob, cfg, ideal=ideal, samples=min(samples, 100), seed=seed)
    for r in results:
        annotate(r)
    return results


def annotate(r: dict) -> dict:
    """Add ``status`` (and ``reason`` for expected-to-fail checks) to a result, in place."""
    r["status"] = {(True, False): "passed", (False, False): "failed", (False, True): "expected-to-fail",
                   (True, True): "unexpectedly-passed"}[(bool(r["passed"]), bool(r["expected_to_fail"]))]
    if r["expected_to_fail"] and not r.get("reason"):
        r["reason"] = REASONS.get(r["name"], r["detail"])
    return r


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
        why = f" [expected to fail: {r['reason']}]" if r.get("reason") and r["reason"] != r["detail"] else ""
        lines.append(f"{r['name']:<{w}}  {_status(r):<6} {_num(r['value']):>11} {_num(r['bound']):>9} "
                     f"{r.get('seconds', 0.0):>6.2f}  {r['detail']}{why}")
    bad = failing(results)
    lines.append(f"{len(results)} checks, {len(bad)} failed" + (": " + ", ".join(r["name"] for r in bad) if bad else ""))
    return "\n".join(lines)


SUMMARY = {  # top-level keys of the JSON document: the Lyapunov figures
    "lyapunov_theorem1": ("b_y", "b_y_p0", "y_max", "y_upper", "certified", "breaking_inequality", "status"),
    "lyapunov_empirical": ("r_in", "r_in_lower", "r_out", "grows_far", "samples_per_shell", "seed", "y_run",
                           "passed", "status"),
    "lyapunov_certifying_gains": ("K_v", "I_D", "kappa", "I_D_h", "s_bandwidth_h", "realizable_at_control_rate",
                                  "b_y", "y_upper", "r_max", "found", "recheck", "status"),
    "lyapunov_length_scale": ("lengths", "gain_factor", "breaking", "best_L", "gain_factor_L1", "certified_L",
                              "status"),
}


def to_json(results: list[dict]) -> str:
    """One JSON object: ``checks`` (every result), ``failed`` (names of the
    checks that fail the run) and, when run, ``lyapunov_theorem1`` and
    ``lyapunov_empirical`` with their figures (:data:`SUMMARY`)."""
    doc = {"checks": results, "failed": [r["name"] for r in failing(results)]}
    for r in results:
        if r["name"] in SUMMARY:
            doc[r["name"]] = {k: r.get(k) for k in SUMMARY[r["name"]]}
    return json.dumps(_finite(doc), indent=1, allow_nan=False)


def _finite(v):
    """inf and nan -> None, so that the document is strict JSON (an infinite b_y: no ball exists)."""
    if isinstance(v, float):
        return v if math.isfinite(v) else None
    if isinstance(v, dict):
        return {k: _finite(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_finite(x) for x in v]
    return v


def _cmd_verify(args: argparse.Namespace) -> int:
    from nnosc.runtime import config as config_mod
    from nnosc.runtime.paper import check_out

    # Bad input fails before any check runs.
    config_mod.load(args.config)
    if args.plots is not None:
        check_out(args.plots, f"the plots into {args.plots}")
    t0 = time.perf_counter()
    results = run(args.robot, samples=args.samples, optimize=not args.no_optimize, seed=args.seed, urdf=args.urdf,
                  config=args.config, require_certificate=args.require_certificate,
                  shell_samples=args.shell_samples)
    if args.plots is not None:
        results.append(annotate(_observer_plot(args)))
        shells = _shell_plot(args, results)
        if shells is not None:
            results.append(annotate(shells))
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


def _shell_plot(args, results) -> dict | None:
    """Largest sampled dV/dt per shell against ||y||, with b_y, y_max, r_in, r_out marked."""
    by = {r["name"]: r for r in results}
    if "lyapunov_empirical" not in by:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    emp, th = by["lyapunov_empirical"], by.get("lyapunov_theorem1", {})
    path = args.plots / "lyapunov_shells.png"
    r, v = np.asarray(emp["radii"]), np.asarray(emp["vdot_max"])
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.loglog(r[v > 0], v[v > 0], "o", color="C3", label="max dV/dt > 0 (V grows)")
    ax.loglog(r[v <= 0], -v[v <= 0], "s", color="C0", label="-max dV/dt (every state decreases)")
    for key, src, color, ls in (("r_in", emp, "C0", "--"), ("r_out", emp, "C0", ":"), ("b_y", th, "k", "--"),
                                ("b_y_p0", th, "0.5", "--"), ("y_max", th, "k", ":")):
        x = src.get(key)
        if x is not None and np.isfinite(x) and x > 0:
            ax.axvline(x, color=color, linestyle=ls, label=f"{key} = {x:.3g}")
    ax.set_xlabel("||y|| = ||(r_1, r_2)|| [m/s, rad/s mixed]")
    ax.set_ylabel("|dV/dt| on the shell")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return result("lyapunov_shells_plot", True, len(r), None, f"dV/dt against ||y||, {len(r)} shells; plot {path}",
                  plot=str(path))


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Add the ``verify`` subcommand to an ``argparse`` subparsers object.

    Runs :func:`run` through ``args.run(args)``; exit status 1 when a check
    that must hold fails (expected-to-fail checks only report; a missing
    Theorem 1 certificate counts only with ``--require-certificate``), else 0.
    """
    p = subparsers.add_parser("verify", help="check the paper's properties on a generated robot")
    p.add_argument("--robot", default="puma560", help="shipped robot name or generated folder (default: puma560)")
    p.add_argument("--urdf", type=Path, help="URDF for the joint limits (default: the shipped PUMA's)")
    p.add_argument("--samples", type=int, default=DEFAULT_SAMPLES, help=f"random configurations (default {DEFAULT_SAMPLES})")
    p.add_argument("--no-optimize", action="store_true", help="skip the IPOPT worst-case searches")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--config", type=Path, help="experiment config for the observer gains (default: shipped)")
    p.add_argument("--require-certificate", action="store_true",
                   help="fail when Theorem 1 gives no certificate (b_y >= y_max) for the config's gains")
    p.add_argument("--shell-samples", type=int, default=DEFAULT_SHELL_SAMPLES,
                   help=f"states per shell of ||y|| for the measured decrease (default {DEFAULT_SHELL_SAMPLES})")
    p.add_argument("--plots", type=Path,
                   help="also write the observer's frequency response and dV/dt against ||y|| into this folder")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    p.set_defaults(run=_cmd_verify)
    return p

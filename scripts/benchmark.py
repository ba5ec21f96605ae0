"""Benchmark: the generated controllers' steps in C, and the simulation's
real-time factor.

    python scripts/benchmark.py [--robot puma560] [--repeat 20000]

Per-call times come from a small C harness timed with clock_gettime over
``--repeat`` calls (median of 5 batches); they are reported beside the
generated forward dynamics ``fd`` (ABA with friction), run in the same
harness, as the baseline unit. The real-time factor is simulated seconds per
wall-clock second of ``nnosc paper``'s runs in the C core.
"""

from __future__ import annotations

import argparse
import ctypes
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

import nnosc
from nnosc.runtime import build, config, experiment
from nnosc.runtime.controller import Controller
from nnosc.runtime.sim import Simulator

HARNESS = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <time.h>
typedef int (*fn_t)(const double **, double **, long long *, double *, int);
static double now(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec + 1e-9 * t.tv_nsec; }
/* Median over 5 batches of `reps` calls, in microseconds per call. */
double time_fn(fn_t f, const double **arg, double **res, long long *iw, double *w, long reps) {
  double best[5]; int b, i, j;
  for (b = 0; b < 5; ++b) {
    double t0 = now(); long r;
    for (r = 0; r < reps; ++r) f(arg, res, iw, w, 0);
    best[b] = (now() - t0) / reps * 1e6;
  }
  for (i = 0; i < 5; ++i) for (j = i + 1; j < 5; ++j) if (best[j] < best[i]) { double t = best[i]; best[i] = best[j]; best[j] = t; }
  return best[2];
}
typedef int (*step_t)(void *, const double *, const double *, double *);
double time_step(step_t f, void *ctx, const double *q, const double *ref, double *tau, long reps) {
  double best[5]; int b, i, j;
  for (b = 0; b < 5; ++b) {
    double t0 = now(); long r;
    for (r = 0; r < reps; ++r) f(ctx, q, ref, tau);
    best[b] = (now() - t0) / reps * 1e6;
  }
  for (i = 0; i < 5; ++i) for (j = i + 1; j < 5; ++j) if (best[j] < best[i]) { double t = best[i]; best[i] = best[j]; best[j] = t; }
  return best[2];
}
"""


def harness() -> ctypes.CDLL:
    d = Path(tempfile.mkdtemp(prefix="nnosc-bench-"))
    (d / "harness.c").write_text(HARNESS)
    lib = ctypes.CDLL(str(build.shared_library(d)))
    lib.time_fn.restype = ctypes.c_double
    return lib


def time_call(h: ctypes.CDLL, robot, name: str, args: list[np.ndarray], reps: int) -> float:
    info = robot.info(name)
    ins = [np.asfortranarray(a, dtype=float) for a in args]
    outs = [np.zeros(tuple(o["shape"])) for o in info["outputs"]]
    w = info["work"]
    P = ctypes.POINTER(ctypes.c_double)
    arg = (P * w["sz_arg"])(*[a.ctypes.data_as(P) for a in ins])
    res = (P * w["sz_res"])(*[o.ctypes.data_as(P) for o in outs])
    iw = (ctypes.c_longlong * max(w["sz_iw"], 1))()
    wk = (ctypes.c_double * max(w["sz_w"], 1))()
    return h.time_fn(ctypes.c_void_p(robot.address(name)), arg, res, iw, wk, ctypes.c_long(reps))


def time_controller(h: ctypes.CDLL, robot, kind: str, cfg: dict, q, ref, reps: int) -> float:
    """Median us per <robot>_<kind>_step call, after 200 steps on the same input."""
    ctrl = Controller(robot, kind, cfg)
    ctrl.reset(q)
    for _ in range(200):
        ctrl.step(q, ref)
    P = ctypes.POINTER(ctypes.c_double)
    q, ref, tau = (np.ascontiguousarray(a, dtype=float) for a in (q, ref, np.zeros(6)))
    fn = ctypes.cast(getattr(robot._lib, f"{robot.manifest['prefix']}{kind}_step"), ctypes.c_void_p)
    return h.time_step(fn, ctypes.byref(ctrl._ctx), q.ctypes.data_as(P), ref.ctypes.data_as(P),
                       tau.ctypes.data_as(P), ctypes.c_long(reps))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robot", default="puma560")
    ap.add_argument("--repeat", type=int, default=20000)
    args = ap.parse_args()
    robot = nnosc.load(args.robot)
    h = harness()
    h.time_step.restype = ctypes.c_double
    cfg = config.load()
    setup, _ = experiment.prepare(robot, cfg, "nn", seconds=0.01)
    q = setup.q0
    obs = np.concatenate([robot.fk(q), np.zeros(12)])
    ref = setup.ref[0]
    g = config.gains(cfg, experiment.check_path(robot, cfg, setup.ref, setup.h)["Mx_diag_mean"])
    w = setup.w0 + 0.01
    cases = {
        "fd": [q, np.full(6, 0.3), np.ones(6)],
        "nn_observer": [q, obs, ref, g.nn],
        "nn_observer_jac_obs": [q, obs, ref, g.nn],
        "nn_control": [q, obs, w, ref, g.nn],
        "nn_tuning": [q, obs, w, ref, g.nn, g.tune],
        "id_control": [q, np.zeros(6), np.zeros(6), ref, g.id],
        "pd_control": [q, np.zeros(6), ref, g.pd],
    }
    us = {name: time_call(h, robot, name, a, args.repeat) for name, a in cases.items()}
    us["nn_signals"] = time_call(h, robot, "nn_signals", [q, obs, ref, g.nn, np.array([setup.h])], args.repeat)
    separate = us["nn_observer"] + us["nn_observer_jac_obs"] + us["nn_control"] + us["nn_tuning"]
    steps = {kind: time_controller(h, robot, kind, cfg, q, ref, args.repeat) for kind in ("nn", "id", "pd")}
    print(f"per call, median of 5 x {args.repeat} calls [us]   (ratio to fd)")
    for name, t in us.items():
        print(f"  {name:<28} {t:9.3f}   {t / us['fd']:6.2f}")
    print(f"  {'NN step as 4 separate calls':<28} {separate:9.3f}   {separate / us['fd']:6.2f}   "
          "(observer + its Jacobian + networks and law + tuning laws)")
    for kind, t in steps.items():
        print(f"  {kind + '_step (ctrl.h)':<28} {t:9.3f}   {t / us['fd']:6.2f}")
    print(f"  fused NN step is {separate / steps['nn']:.2f}x faster than the separate calls")

    sim = Simulator(robot)
    print("real-time factor of the paper run (simulated s / wall s):")
    for c in ("id", "pd", "nn"):
        t0 = time.perf_counter()
        log, _ = experiment.run(robot, cfg, c, simulator=sim)
        wall = time.perf_counter() - t0
        simulated = log["t"][-1] + setup.h
        print(f"  {c}: {simulated:.1f} s in {wall:.2f} s wall, factor {simulated / wall:.1f}")


if __name__ == "__main__":
    main()

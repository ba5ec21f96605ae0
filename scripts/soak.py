"""Soak: one hour of the paper's circle with the NN controller, adapting.

    python scripts/soak.py [--periods 1800] [--out soak.npz]

Runs ``--periods`` full-speed periods (1800 x 2 s = one hour simulated) in
the C core and reduces the log per period: peak position error [mm], the
largest weight-block norm, the fraction of saturated control periods. Writes
them to ``--out`` and prints the drift: the least-squares slope over the
run's second half of each figure, per simulated hour. A benchmark, not a test.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

import nnosc
from nnosc.runtime import config, experiment
from nnosc.runtime.sim import Simulator


def per_period(log: dict, ramp: float, period: float) -> dict[str, np.ndarray]:
    """Per full-speed period: start time [s], peak |e| [mm], max weight norm, saturated fraction."""
    t = log["t"]
    k = np.floor((t - ramp) / period + 1e-9).astype(int)
    sel = k >= 0
    e = np.abs(log["x_d"][:, :3] - log["x"][:, :3]).max(axis=1) * 1e3
    n = k[sel].max() + 1
    out = {"t": ramp + period * np.arange(n), "peak_mm": np.zeros(n), "w_norm": np.zeros(n), "saturated": np.zeros(n)}
    for i in range(n):
        m = sel & (k == i)
        out["peak_mm"][i] = e[m].max()
        out["w_norm"][i] = log["w_norm"][m].max()
        out["saturated"][i] = log["saturated"][m].mean()
    return out


def drift_per_hour(t: np.ndarray, y: np.ndarray) -> float:
    """Least-squares slope of y over the second half of the run, per hour."""
    h = t.size // 2
    return float(np.polyfit(t[h:], y[h:], 1)[0] * 3600.0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--periods", type=int, default=1800)
    ap.add_argument("--out", type=Path, default=Path("soak.npz"))
    args = ap.parse_args()
    robot = nnosc.load("puma560")
    # Every 10th control period logged: an hour at 1 kHz in 0.7 GB.
    cfg = config.load(overrides={"trajectory": {"periods": args.periods}, "simulation": {"log_every": 10}})
    t0 = time.perf_counter()
    log, _ = experiment.run(robot, cfg, "nn", simulator=Simulator(robot))
    wall = time.perf_counter() - t0
    tr = cfg["trajectory"]
    p = per_period(log, tr["ramp_time"], tr["period"])
    np.savez_compressed(args.out, **p)
    hours = (p["t"][-1] + tr["period"] - p["t"][0]) / 3600.0
    print(f"{args.periods} periods ({hours:.2f} h simulated) in {wall:.0f} s wall; per period -> {args.out}")
    for key, unit in (("peak_mm", "mm"), ("w_norm", ""), ("saturated", "")):
        y = p[key]
        print(f"  {key:<10} first {y[0]:.4g}  last {y[-1]:.4g}  max {y.max():.4g}  "
              f"drift {drift_per_hour(p['t'], y):+.3g} {unit}/h (second half)")


if __name__ == "__main__":
    main()

"""``nnosc paper``: the three controllers on the circle, Table 1 and Figures 1-2."""

from __future__ import annotations

import json
import os
import tempfile
import time
from pathlib import Path

import numpy as np

from nnosc.errors import NnoscError
from nnosc.runtime import experiment
from nnosc.runtime.robot import Robot
from nnosc.runtime.sim import W_BLOCKS, SimulationError, Simulator

LABELS = {"id": "Inverse dynamics", "pd": "PD + gravity", "nn": "NN with observer"}
ORDER = ("id", "pd", "nn")


def check_out(folder: Path, what: str | None = None) -> None:
    """Fail at once, before any simulation, if ``folder`` cannot be created or
    written: the nearest existing ancestor must be a folder that takes a
    file (probed with a temporary file, removed again; nothing is created)."""
    folder = Path(folder)
    what = what or str(folder)
    base = folder
    while not base.exists() and base.parent != base:
        base = base.parent
    if not base.is_dir():
        raise NnoscError(f"cannot write {what}: {base} is a file, not a folder")
    try:
        fd, probe = tempfile.mkstemp(prefix=".nnosc-probe-", dir=base)
    except OSError as exc:
        raise NnoscError(f"cannot write {what}: folder {base} does not take files ({exc.strerror})") from None
    os.close(fd)
    os.unlink(probe)


def run_all(robot: Robot, cfg: dict, progress: bool = True) -> dict:
    """Run every controller; return {controller: (log, metrics, facts, seconds)}."""
    sim = Simulator(robot)
    out = {}
    for c in ORDER:
        bar = _bar(c, progress)
        t0 = time.perf_counter()
        try:
            log, facts = experiment.run(robot, cfg, c, simulator=sim, progress=bar)
        except SimulationError as exc:
            raise SimulationError(f"{LABELS[c]}: {exc}", exc.log) from None
        finally:
            if hasattr(bar, "close"):
                bar.close()
        wall = time.perf_counter() - t0
        out[c] = (log, experiment.metrics(log, cfg, c), facts, wall)
    return out


def _bar(label: str, enabled: bool):
    if not enabled:
        return None
    try:
        from tqdm import tqdm
    except ImportError:
        return None
    bar = tqdm(total=100, desc=f"{label:>3}", unit="%", leave=False, bar_format="{desc} {bar} {percentage:3.0f}%")

    def update(done, total):
        bar.n = int(100 * done / total)
        bar.refresh()

    update.close = bar.close
    return update


def table(results: dict) -> str:
    """Table 1: per-axis peak (and RMS) position error [mm] over the last two periods."""
    lines = [f"{'':10}" + "".join(f"{LABELS[c]:>20}" for c in ORDER)]
    for a in experiment.AXES:
        row = [f"{results[c][1]['peak_error_mm'][a]:.2f} ({results[c][1]['rms_error_mm'][a]:.2f})" for c in ORDER]
        lines.append(f"{a.upper() + ' error':10}" + "".join(f"{v:>20}" for v in row))
    sat = [f"{100 * results[c][1]['saturated_fraction']:.1f} %" for c in ORDER]
    lines.append(f"{'saturated':10}" + "".join(f"{v:>20}" for v in sat))
    lines.append("peak (RMS) error in mm over the last two periods")
    return "\n".join(lines)


def write(results: dict, cfg: dict, out: Path) -> list[Path]:
    """Write table.txt, results.json, logs.npz and the figures into out/."""
    out.mkdir(parents=True, exist_ok=True)
    written = []
    p = out / "table.txt"
    p.write_text(table(results) + "\n")
    written.append(p)
    summary = {c: {**results[c][1], "path": results[c][2], "wall_s": results[c][3]} for c in ORDER}
    p = out / "results.json"
    p.write_text(json.dumps(summary, indent=1, sort_keys=True) + "\n")
    written.append(p)
    arrays = {f"{c}_{k}": v for c in ORDER for k, v in results[c][0].items() if isinstance(v, np.ndarray)}
    p = out / "logs.npz"
    np.savez_compressed(p, **arrays)
    written.append(p)
    written += _figures(results, out)
    return written


def _figures(results: dict, out: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    paths = []
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for ax, c in zip(axes, ORDER):
        log = results[c][0]
        e = (log["x_d"][:, :3] - log["x"][:, :3]) * 1e3
        for i, a in enumerate(experiment.AXES):
            ax.plot(log["t"], e[:, i], lw=0.7, label=a)
        ax.set_ylabel("error [mm]")
        ax.set_title(LABELS[c])
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper right", ncol=3)
    axes[-1].set_xlabel("t [s]")
    fig.tight_layout()
    paths.append(out / "fig1_tracking_error.png")
    fig.savefig(paths[-1], dpi=120)
    plt.close(fig)

    log = results["nn"][0]
    fig, ax = plt.subplots(figsize=(8, 4))
    for i, b in enumerate(W_BLOCKS):
        ax.plot(log["t"], log["w_norm"][:, i], lw=0.8, label=b)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("Frobenius norm")
    ax.set_title("NN weight norms")
    ax.legend(ncol=4, fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    paths.append(out / "fig2_weight_norms.png")
    fig.savefig(paths[-1], dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 4))
    xt = (log["x"][:, :3] - log["x_est"][:, :3]) * 1e3
    for i, a in enumerate(experiment.AXES):
        ax.plot(log["t"], xt[:, i], lw=0.7, label=a)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("x - xhat [mm]")
    ax.set_title("Observer estimation error")
    ax.legend(ncol=3)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    paths.append(out / "fig_observer_error.png")
    fig.savefig(paths[-1], dpi=120)
    plt.close(fig)
    return paths

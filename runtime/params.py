"""Controller parameters from a config, as plain arrays or as a C header.

The controllers' params structs (``<robot>_ctrl.h``) are filled from the
same numbers :func:`nnosc.runtime.experiment.prepare` gives the simulator, so
firmware built with ``nnosc export-params`` runs the gains, limits and
initial weights of the simulation.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np

from nnosc.errors import NnoscError
from nnosc.runtime import experiment, paper
from nnosc.runtime.robot import Robot

KINDS = ("nn", "id", "pd")


def values(robot: Robot, cfg: dict, kind: str, setup=None) -> dict[str, np.ndarray | float]:
    """Field name -> value of ``<robot>_<kind>_params`` for a config.

    Parameters
    ----------
    robot : a loaded generated robot.
    cfg : a validated config (:func:`nnosc.runtime.config.load`).
    kind : "nn", "id" or "pd".
    setup : a prepared :class:`~nnosc.runtime.sim.Setup` to take them from
        (default: prepared here, checking the path and (51)).
    """
    if kind not in KINDS:
        raise NnoscError(f"unknown controller '{kind}' (choose from {', '.join(KINDS)})")
    if setup is None:
        setup, _ = experiment.prepare(robot, cfg, kind)
    out: dict = {"h": float(setup.h)}
    if kind == "nn":
        out.update(gain=setup.gain_nn, tune=setup.tune)
    else:
        out["gain"] = setup.gain_id if kind == "id" else setup.gain_pd
    out.update(tau_max=setup.tau_max, enc_res=setup.enc_res)
    if kind == "nn":
        out["w0"] = setup.w0
    else:
        out["vel_filter_tc"] = float(setup.vel_filter_tc)
    return out


def _c_number(v: float) -> str:
    if not np.isfinite(v):
        raise NnoscError(f"parameter value {v} is not finite")
    return repr(float(v))


def _initializer(fields: list, vals: dict) -> str:
    parts = []
    for name, _, count, _ in fields:
        v = vals[name]
        if count:
            arr = np.asarray(v, dtype=float).ravel()
            if arr.size != count:
                raise NnoscError(f"parameter '{name}' has {arr.size} values, the struct {count}")
            rows = [", ".join(_c_number(x) for x in arr[i:i + 6]) for i in range(0, arr.size, 6)]
            parts.append("  {" + (",\n   ".join(rows)) + "}")
        else:
            parts.append("  " + _c_number(v))
    return "{\n" + ",\n".join(parts) + "\n}"


def header(robot: Robot, cfg: dict, source: str = "the shipped config", w0: np.ndarray | None = None) -> str:
    """A C header with the three params initializers and the task's constants;
    ``w0``: NN initial weights instead of the config's (learned ones, say)."""
    p = robot.manifest["prefix"][:-1]
    up = p.upper()
    structs = robot.manifest["control"]["structs"]
    setup, _ = experiment.prepare(robot, cfg, "nn", w0=w0)
    tr = cfg["trajectory"]
    center = robot.fk(np.asarray(tr["center_q"], float))
    axes = experiment.trajectory.PLANES[tr.get("plane", "xy")]
    guard = f"NNOSC_{up}_PARAMS_H"
    lines = [
        f"/* Controller parameters for '{p}' from {source}, written by nnosc export-params. */",
        f"#ifndef {guard}",
        f"#define {guard}",
        "",
        f'#include "{p}_ctrl.h"',
        "",
    ]
    for kind in KINDS:
        fields = structs[f"{kind}_params"]
        vals = values(robot, cfg, kind, setup if kind == "nn" else None)
        lines.append(f"static const {p}_{kind}_params {up}_{kind.upper()}_PARAMS = {_initializer(fields, vals)};")
        lines.append("")
    n_sub = int(cfg["simulation"]["plant_substeps"])
    task = [
        ("Q0", "initial joint angles [rad], at rest on the circle's start", setup.q0),
        ("CENTER", "circle centre x_c [m, rad]", center),
        ("RADIUS", "circle radius [m]", tr["radius"]),
        ("PERIOD", "period at full speed [s]", tr["period"]),
        ("RAMP_TIME", "quintic ramp of the angular rate from rest [s]", tr["ramp_time"]),
        ("PERIODS", "full-speed periods after the ramp", int(tr["periods"])),
        ("AXIS_A", "x index of the circle's first axis", axes[0]),
        ("AXIS_B", "x index of its second axis", axes[1]),
        ("PLANT_SUBSTEPS", "plant steps per control period in the simulation", n_sub),
    ]
    lines.append("/* The experiment's task, for examples and tests. */")
    for name, doc, v in task:
        if isinstance(v, int):
            text = str(v)
        elif np.ndim(v):
            text = "{" + ", ".join(_c_number(x) for x in np.asarray(v, float)) + "}"
        else:
            text = _c_number(v)
        lines.append(f"#define {up}_TASK_{name} {text}  /* {doc} */")
    lines += ["", f"#endif /* {guard} */", ""]
    return "\n".join(lines)


def check_writable(path: Path) -> None:
    """Fail before any work if ``path`` cannot be written."""
    parent = path.parent if str(path.parent) else Path(".")
    if path.is_dir():
        raise NnoscError(f"{path} is a folder; give a file name")
    if not parent.is_dir():
        raise NnoscError(f"cannot write {path}: folder {parent} does not exist")
    # A real probe, as for the other outputs: os.access says yes to root.
    paper.check_out(parent, what=str(path))


def write(path: str | Path, text: str) -> Path:
    """Write ``text`` to ``path`` atomically (a whole file or none)."""
    path = Path(path)
    check_writable(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path

"""Experiment configuration: TOML in, validated plain data out.

The shipped default is ``runtime/config/paper.toml``. Every gain is the
diagonal of the paper's gain matrix; see the file for units.

The file is checked against :data:`SCHEMA` (sections, keys, types, units,
ranges, list lengths). Unknown sections or keys are errors that name the
closest valid one, so a typo cannot fall back to a default silently;
``--set`` overrides are merged first and checked the same way. Optional keys
get their defaults filled in. Table of the schema (``v6``: a list of six
numbers; ranges as checked)::

    [robot]
      name                          str   --        default "puma560"   generated robot name or folder
    [simulation]
      control_rate_hz               float Hz        10 .. 1e5           controller sample rate
      plant_substeps                int   --        1 .. 1000           plant RK4 steps per control period
      encoder_counts_per_motor_rev  float counts    >= 0, default 0     0: ideal (unquantized) encoders
      gear_ratio                    v6    --        non-zero            motor / joint angle
      torque_limit                  v6    N m       > 0                 joint torque saturation
      velocity_filter_tc            float s         >= 0                low-pass on backward differences (ID, PD)
      log_every                     int   steps     >= 1, default 1     log one record every this many steps
    [trajectory]
      center_q                      v6    rad       finite              joint angles at the circle's centre
      radius                        float m         > 0
      period                        float s         > 0                 period at full speed
      plane                         str   --        xy, yz, xz; default "xy"
      ramp_time                     float s         > 0                 angular-rate ramp from rest
      periods                       int   --        >= 1                full-speed periods after the ramp
      cond_max                      float --        >= 1                largest cond(J_a) accepted on the path
    [gains]
      lambda_1                      v6    1/s       > 0
      lambda_i                      v6    1/s^2     > 0
      k_v                           v6    N s/m, N m s/rad  > 0
    [nn]
      lambda_2                      v6    1/s       > 0                 observer
      i_d                           v6    1/s       > 0                 observer, (51)
      F_M, F_B, F_g, F_f            v6    --        > 0                 output-layer rates, (52)-(58)
      G_M, G_B, G_g, G_f            float --        > 0                 first-layer rates
      kappa                         float --        >= 0                sigma-modification
      init_v_std                    float rad^-1    >= 0                first-layer weights' spread
      init_v_std_velocity           float s/m, s/rad  >= 0, default init_v_std   velocity inputs' rows
      seed                          int   --        >= 0, default 0     random seed of the first layer
    [id]
      bandwidth                     float 1/s > 0, or "matched"
    [pd]                            (no keys)

Every number must be finite. A run's size is bounded too (:func:`check_run`):
the reference and the log are allocated up front, so the control steps of one
run times their bytes must stay under :data:`MAX_RUN_BYTES` (2 GiB): at
1 kHz with ``log_every = 1`` that is about 3780 s.
"""

from __future__ import annotations

import copy
import dataclasses
import difflib
import math
import tomllib
from pathlib import Path

import numpy as np

from nnosc.errors import NnoscError

DEFAULT = Path(__file__).parent / "config" / "paper.toml"
N = 6

# Memory bound of one run: the reference (NREF doubles per control step, plus
# its time sample) and the log (LOG_WIDTH doubles per record, one record every
# log_every steps) are allocated before the loop starts. Same widths as
# runtime/sim.py (a test checks that).
MAX_RUN_BYTES = 2 * 2**30
NREF = 18
LOG_WIDTH = 52

_REQUIRED = object()


class ConfigError(NnoscError):
    """The configuration is invalid."""


@dataclasses.dataclass(frozen=True)
class Key:
    """One config key: its type, unit, range and default.

    kind : "float", "int", "str", "vec" (a list of ``n`` numbers) or
        "bandwidth" (a positive float or the string "matched").
    lo, hi : bounds; ``lo_open`` makes the lower one strict (> lo).
    default : the value filled in when the key is absent; a key without one
        is required. ``default_from`` names a key of the same section whose
        value is the default.
    """

    kind: str
    unit: str = ""
    doc: str = ""
    lo: float | None = None
    hi: float | None = None
    lo_open: bool = False
    nonzero: bool = False
    choices: tuple = ()
    n: int = N
    default: object = _REQUIRED
    default_from: str | None = None

    @property
    def required(self) -> bool:
        return self.default is _REQUIRED and self.default_from is None

    def range_text(self) -> str:
        if self.lo is not None and self.hi is not None:
            return f"in {self.lo:g}..{self.hi:g}"
        if self.lo == 0 and self.lo_open:
            return "positive"
        if self.lo == 0:
            return "non-negative"
        if self.lo is not None:
            return f"{'>' if self.lo_open else '>='} {self.lo:g}"
        if self.nonzero:
            return "non-zero"
        return "finite"


def _pos(kind="vec", unit="", doc="", **kw) -> Key:
    return Key(kind, unit, doc, lo=0.0, lo_open=True, **kw)


def _nonneg(kind="float", unit="", doc="", **kw) -> Key:
    return Key(kind, unit, doc, lo=0.0, **kw)


SCHEMA: dict[str, dict[str, Key]] = {
    "robot": {
        "name": Key("str", "", "generated robot name or folder", default="puma560"),
    },
    "simulation": {
        "control_rate_hz": Key("float", "Hz", "controller sample rate (zero-order hold)", lo=10.0, hi=1e5),
        "plant_substeps": Key("int", "", "plant RK4 steps per control period", lo=1, hi=1000),
        "encoder_counts_per_motor_rev": _nonneg("float", "counts", "0: ideal encoders", default=0),
        "gear_ratio": Key("vec", "", "motor angle / joint angle", nonzero=True),
        "torque_limit": _pos("vec", "N m", "joint torque saturation"),
        "velocity_filter_tc": _nonneg("float", "s", "low-pass on backward differences (ID, PD)"),
        "log_every": Key("int", "control steps", "one log record every this many steps", lo=1, default=1),
    },
    "trajectory": {
        "center_q": Key("vec", "rad", "joint angles at the circle's centre"),
        "radius": _pos("float", "m"),
        "period": _pos("float", "s", "period at full speed"),
        "plane": Key("str", "", "plane of the circle", choices=("xy", "yz", "xz"), default="xy"),
        "ramp_time": _pos("float", "s", "angular-rate ramp from rest"),
        "periods": Key("int", "", "full-speed periods after the ramp", lo=1),
        "cond_max": Key("float", "", "largest cond(J_a) accepted along the path", lo=1.0),
    },
    "gains": {
        "lambda_1": _pos("vec", "1/s"),
        "lambda_i": _pos("vec", "1/s^2"),
        "k_v": _pos("vec", "N s/m, N m s/rad"),
    },
    "nn": {
        "lambda_2": _pos("vec", "1/s", "observer"),
        "i_d": _pos("vec", "1/s", "observer; (51)"),
        **{k: _pos("vec", "", "output-layer rate, (52)-(58)") for k in ("F_M", "F_B", "F_g", "F_f")},
        **{k: _pos("float", "", "first-layer rate") for k in ("G_M", "G_B", "G_g", "G_f")},
        "kappa": _nonneg("float", "", "sigma-modification"),
        "init_v_std": _nonneg("float", "1/rad", "spread of the first-layer weights"),
        "init_v_std_velocity": _nonneg("float", "s/m, s/rad", "spread of the velocity inputs' rows",
                                       default_from="init_v_std"),
        "seed": Key("int", "", "random seed of the first-layer weights", lo=0, default=0),
    },
    "id": {
        "bandwidth": Key("bandwidth", "1/s", 'third error pole, or "matched" (k_v,i / M_x,ii)'),
    },
    "pd": {},
}


def load(path: str | Path | None = None, overrides: dict | None = None) -> dict:
    """Read a config (default: the paper's), apply overrides, validate.

    Parameters
    ----------
    path : TOML file; None for the shipped default.
    overrides : nested dict merged over the file, e.g.
        ``{"trajectory": {"periods": 2}}``.
    """
    path = Path(path) if path is not None else DEFAULT
    if not path.is_file():
        raise ConfigError(f"config not found: {path}")
    try:
        cfg = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"malformed config {path}: {exc}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"cannot read config {path}: {exc}") from None
    cfg = _merge(cfg, overrides or {})
    validate(cfg)
    return cfg


def parse_set(items: list[str]) -> dict:
    """Overrides from ``section.key=value`` strings, values in TOML syntax.

    >>> parse_set(["id.bandwidth=20", 'nn.F_M=[1, 1, 1, 0.01, 0.01, 0.01]'])
    {'id': {'bandwidth': 20}, 'nn': {'F_M': [1, 1, 1, 0.01, 0.01, 0.01]}}
    """
    out: dict = {}
    for item in items:
        key, sep, raw = item.partition("=")
        path = key.strip().split(".")
        if not sep or len(path) != 2 or not all(path):
            raise ConfigError(f"--set expects section.key=value, got '{item}'")
        try:
            value = tomllib.loads(f"v = {raw.strip()}")["v"]
        except tomllib.TOMLDecodeError:
            raise ConfigError(f"--set {key}: '{raw}' is not a TOML value (quote strings: '\"matched\"')") from None
        out.setdefault(path[0], {})[path[1]] = value
    return out


def _merge(base: dict, over: dict) -> dict:
    out = copy.deepcopy(base)
    for k, v in over.items():
        out[k] = _merge(out.get(k, {}) if isinstance(out.get(k), dict) else {}, v) if isinstance(v, dict) else v
    return out


def _suggest(name: str, valid, fmt=str) -> str:
    close = difflib.get_close_matches(name, list(valid), n=1, cutoff=0.6)
    if not close:  # case slips (f_m for F_M) score low on the ratio
        close = [v for v in valid if v.lower() == name.lower()][:1]
    return f" (did you mean {fmt(close[0])}?)" if close else ""


def _unknown(cfg: dict) -> list[str]:
    """Messages for every unknown section or key, each with the closest valid name."""
    bad = []
    for section, body in cfg.items():
        if section not in SCHEMA:
            hint = _suggest(section, SCHEMA, lambda s: f"[{s}]")
            if not hint and isinstance(body, dict):
                homes = {s for k in body for s, keys in SCHEMA.items() if k in keys}
                hint = f" (did you mean [{homes.pop()}]?)" if len(homes) == 1 else ""
            what = "section" if isinstance(body, dict) else "top-level key"
            bad.append(f"unknown {what} [{section}]" if what == "section" else f"unknown {what} '{section}'")
            bad[-1] += hint or f" (sections: {', '.join(SCHEMA)})"
            continue
        if not isinstance(body, dict):
            continue  # reported as "must be a table" below
        for key in body:
            if key in SCHEMA[section]:
                continue
            hint = _suggest(key, SCHEMA[section])
            if not hint:
                homes = [s for s, keys in SCHEMA.items() if key in keys]
                hint = f" (did you mean [{homes[0]}] {key}?)" if homes else ""
            if not hint:
                valid = ", ".join(SCHEMA[section]) or "none"
                hint = f" (valid keys: {valid})"
            bad.append(f"unknown key [{section}] {key}{hint}")
    return bad


def _is_number(v) -> bool:
    return isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, (bool, np.bool_))


def _check(section: str, key: str, spec: Key, v) -> None:
    name = f"[{section}] {key}"
    unit = f" [{spec.unit}]" if spec.unit else ""
    if spec.kind == "str":
        if not isinstance(v, str):
            raise ConfigError(f"{name} must be a string: {v!r}")
        if spec.choices and v not in spec.choices:
            raise ConfigError(f"{name} must be one of {', '.join(spec.choices)}: {v!r}"
                              + _suggest(v, spec.choices, lambda s: repr(s)))
        return
    if spec.kind == "bandwidth":
        if isinstance(v, str):
            if v != "matched":
                raise ConfigError(f'{name} must be a positive number{unit} or "matched": {v!r}'
                                  + _suggest(v, ["matched"], lambda s: f'"{s}"'))
            return
        if not _is_number(v) or not math.isfinite(v) or v <= 0:
            raise ConfigError(f'{name} must be a positive number{unit} or "matched": {v!r}')
        return
    if spec.kind == "vec":
        if isinstance(v, np.ndarray):
            v = v.tolist()
        if not isinstance(v, (list, tuple)):
            raise ConfigError(f"{name} must be a list of {spec.n} numbers{unit}, got {v!r}")
        if len(v) != spec.n:
            raise ConfigError(f"{name} must have {spec.n} entries, has {len(v)}")
        for i, x in enumerate(v):
            if not _is_number(x):
                raise ConfigError(f"{name} must be a list of {spec.n} numbers{unit}: entry {i + 1} is {x!r}")
        arr = np.asarray(v, dtype=float)
        ok = np.isfinite(arr)
        if spec.lo is not None:
            ok &= arr > spec.lo if spec.lo_open else arr >= spec.lo
        if spec.nonzero:
            ok &= arr != 0
        if not np.all(ok):
            what = (f"{spec.range_text()} and finite" if spec.range_text() != "positive"
                    else "positive and finite (a positive definite diagonal)")
            raise ConfigError(f"{name} must be {what}: {arr.tolist()}")
        return
    if spec.kind == "int":
        if spec.lo is not None and spec.hi is not None:
            what = f"an integer in {spec.lo:g}..{spec.hi:g}"
        else:
            what = {0: "a non-negative integer", 1: "a positive integer"}.get(spec.lo, "an integer")
        if (not isinstance(v, (int, np.integer)) or isinstance(v, (bool, np.bool_))
                or (spec.lo is not None and v < spec.lo) or (spec.hi is not None and v > spec.hi)):
            raise ConfigError(f"{name} must be {what}: {v!r}")
        return
    # float
    if not _is_number(v):
        raise ConfigError(f"{name} is not a number: {v!r}")
    bad = not math.isfinite(v)
    if spec.lo is not None:
        bad |= v <= spec.lo if spec.lo_open else v < spec.lo
    if spec.hi is not None:
        bad |= v > spec.hi
    if bad:
        raise ConfigError(f"{name} must be {spec.range_text()}{unit}: {v!r}")


def validate(cfg: dict) -> None:
    """Check ``cfg`` against :data:`SCHEMA`; fill in the optional keys' defaults.

    Raises ConfigError naming the section and key: unknown sections or keys
    (with the closest valid name), missing required keys, wrong types, list
    lengths, values out of range, and runs too large to allocate
    (:func:`check_run`).
    """
    if not isinstance(cfg, dict):
        raise ConfigError("a config is a table of sections")
    bad = _unknown(cfg)
    if bad:
        raise ConfigError("; ".join(bad))
    for section, keys in SCHEMA.items():
        body = cfg.get(section)
        if body is None:
            missing = [k for k, s in keys.items() if s.required]
            if missing:
                raise ConfigError(f"config lacks section [{section}] (keys {', '.join(missing)})")
            body = cfg[section] = {}
        if not isinstance(body, dict):
            raise ConfigError(f"[{section}] must be a table (a [{section}] section), got {body!r}")
        for key, spec in keys.items():
            if key not in body:
                if spec.required:
                    raise ConfigError(f"config lacks [{section}] {key}")
                continue
            _check(section, key, spec, body[key])
        for key, spec in keys.items():
            if key not in body:
                body[key] = copy.deepcopy(body[spec.default_from] if spec.default_from else spec.default)
    check_run(cfg)


def _bytes(n: float) -> str:
    for unit, size in (("EiB", 2**60), ("PiB", 2**50), ("TiB", 2**40), ("GiB", 2**30), ("MiB", 2**20)):
        if n >= size:
            return f"{n / size:.3g} {unit}"
    return f"{n / 2**10:.3g} KiB"


def run_bytes(steps: float, log_every: int = 1, runs: int = 1) -> float:
    """Bytes allocated up front for ``runs`` runs of ``steps`` control steps:
    one reference (with its time samples) at a time, every run's log kept."""
    return steps * (NREF + 1) * 8 + runs * math.ceil(steps / log_every) * LOG_WIDTH * 8


def max_seconds(cfg: dict, runs: int = 1) -> float:
    """The longest run [s] that :data:`MAX_RUN_BYTES` allows for this config."""
    le = int(cfg["simulation"].get("log_every", 1))
    per_step = (NREF + 1) * 8 + runs * LOG_WIDTH * 8 / le
    return math.floor(MAX_RUN_BYTES / per_step) / float(cfg["simulation"]["control_rate_hz"])


def check_run(cfg: dict, seconds: float | None = None, runs: int = 1, what: str | None = None) -> int:
    """Bound a run before anything is allocated; return its control steps.

    seconds : simulated time [s]; None for the config's ramp + periods.
    runs : runs whose logs are kept together (``nnosc paper``: 3).
    what : how to name the duration in the message (default: from the config).
    """
    sim, tr = cfg["simulation"], cfg["trajectory"]
    rate = float(sim["control_rate_hz"])
    if seconds is None:
        seconds = float(tr["ramp_time"]) + tr["periods"] * float(tr["period"])
        what = what or (f"[trajectory] periods = {tr['periods']} (a run of {tr['ramp_time']:g} + "
                        f"{tr['periods']} x {tr['period']:g} = {seconds:.4g} s)")
    else:
        what = what or f"{seconds:g} s"
        if not math.isfinite(seconds) or seconds <= 0:
            raise ConfigError(f"{what} must be a positive, finite number of seconds")
        if seconds * rate < 1:
            raise ConfigError(f"{what} is shorter than one control period ({1 / rate:g} s at {rate:g} Hz)")
    steps = seconds * rate
    le = int(sim.get("log_every", 1))
    need = run_bytes(steps, le, runs)
    if need > MAX_RUN_BYTES:
        logs = f"{runs} runs' logs" if runs > 1 else "log"
        raise ConfigError(f"{what} is too long: {steps:.4g} control steps at {rate:g} Hz need {_bytes(need)} for the "
                          f"reference and {logs}, over the {_bytes(MAX_RUN_BYTES)} limit (at most "
                          f"{max_seconds(cfg, runs):.6g} s with log_every = {le}"
                          + ("; raise [simulation] log_every to log less)" if le < 100 else ")"))
    return int(round(steps))


@dataclasses.dataclass(frozen=True)
class Gains:
    """Controller gains derived from a config (diagonals)."""

    nn: np.ndarray  # Lambda_1, Lambda_i, Lambda_2, I_D, K_v (30)
    tune: np.ndarray  # F_M F_B F_g F_f (6 each), G_M G_B G_g G_f kappa (29)
    id: np.ndarray | None  # K_P, K_D, K_I (18) per unit error; None if "matched" without M_x
    pd: np.ndarray  # K_P, K_D (12), forces per unit error


def gains(cfg: dict, Mx_diag: np.ndarray | None = None) -> Gains:
    """The three controllers' gains from the shared set.

    Parameters
    ----------
    cfg : a validated config.
    Mx_diag : (6,) mean diagonal of M_x along the path [kg, kg m^2]; needed
        when ``[id] bandwidth = "matched"``: then ID's third pole sits at
        K_v,i / M_x,ii, where the NN law (17) with an exact model puts the
        decay of s (M_x sdot = -K_v s), so both share their error dynamics.
    """
    g, nn = cfg["gains"], cfg["nn"]
    lam1, lami, kv = (np.asarray(g[k], float) for k in ("lambda_1", "lambda_i", "k_v"))
    lam2, i_d = np.asarray(nn["lambda_2"], float), np.asarray(nn["i_d"], float)
    tune = np.concatenate([np.asarray(nn[k], float) for k in ("F_M", "F_B", "F_g", "F_f")]
                          + [np.array([nn[k] for k in ("G_M", "G_B", "G_g", "G_f", "kappa")], float)])
    if cfg["id"]["bandwidth"] != "matched":
        bw = float(cfg["id"]["bandwidth"])
    elif Mx_diag is not None:
        bw = kv / np.asarray(Mx_diag, float)
    else:
        bw = None  # ID gains need M_x along the path
    id_gain = None if bw is None else np.concatenate([lam1 * bw + lami, lam1 + bw, lami * bw])
    pd_gain = np.concatenate([kv * lam1, kv])
    return Gains(np.concatenate([lam1, lami, lam2, i_d, kv]), tune, id_gain, pd_gain)


def encoder_resolution(cfg: dict) -> np.ndarray:
    """Joint-side encoder resolution [rad]: 2 pi / (counts per motor rev |G|)."""
    sim = cfg["simulation"]
    counts = float(sim.get("encoder_counts_per_motor_rev", 0))
    if counts <= 0:
        return np.zeros(N)
    return 2 * np.pi / (counts * np.abs(np.asarray(sim["gear_ratio"], float)))

"""Experiment configuration: TOML in, validated plain data out.

The shipped default is ``runtime/config/paper.toml``. Every gain is the
diagonal of the paper's gain matrix; see the file for units.
"""

from __future__ import annotations

import copy
import dataclasses
import tomllib
from pathlib import Path

import numpy as np

from nnosc.errors import NnoscError

DEFAULT = Path(__file__).parent / "config" / "paper.toml"
N = 6


class ConfigError(NnoscError):
    """The configuration is invalid."""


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
        out[k] = _merge(out.get(k, {}), v) if isinstance(v, dict) else v
    return out


def _vec(cfg: dict, section: str, key: str, n: int = N, positive: bool = True) -> np.ndarray:
    try:
        v = np.asarray(cfg[section][key], dtype=float)
    except KeyError:
        raise ConfigError(f"config lacks [{section}] {key}") from None
    except (TypeError, ValueError):
        raise ConfigError(f"[{section}] {key} is not numeric") from None
    if v.shape != (n,):
        raise ConfigError(f"[{section}] {key} must have {n} entries, has {v.size}")
    if not np.all(np.isfinite(v)) or (positive and not np.all(v > 0)):
        raise ConfigError(f"[{section}] {key} must be positive and finite (a positive definite diagonal): {v.tolist()}")
    return v


def _scalar(cfg: dict, section: str, key: str, positive: bool = True) -> float:
    try:
        v = float(cfg[section][key])
    except KeyError:
        raise ConfigError(f"config lacks [{section}] {key}") from None
    except (TypeError, ValueError):
        raise ConfigError(f"[{section}] {key} is not a number") from None
    if not np.isfinite(v) or (positive and v <= 0) or (not positive and v < 0):
        raise ConfigError(f"[{section}] {key} must be {'positive' if positive else 'non-negative'}: {v}")
    return v


def validate(cfg: dict) -> None:
    """Check shapes, signs and finiteness; raise ConfigError naming the key."""
    for key in ("lambda_1", "lambda_i", "k_v"):
        _vec(cfg, "gains", key)
    for key in ("lambda_2", "i_d"):
        _vec(cfg, "nn", key)
    for key in ("F_M", "F_B", "F_g", "F_f"):
        _vec(cfg, "nn", key)
    for key in ("G_M", "G_B", "G_g", "G_f"):
        _scalar(cfg, "nn", key)
    _scalar(cfg, "nn", "kappa", positive=False)
    _scalar(cfg, "nn", "init_v_std", positive=False)
    if cfg.get("id", {}).get("bandwidth") != "matched":
        _scalar(cfg, "id", "bandwidth")
    _scalar(cfg, "simulation", "control_rate_hz")
    _vec(cfg, "simulation", "torque_limit")
    _vec(cfg, "simulation", "gear_ratio", positive=False)
    _scalar(cfg, "simulation", "velocity_filter_tc", positive=False)
    for key in ("radius", "period", "ramp_time", "cond_max"):
        _scalar(cfg, "trajectory", key)
    _vec(cfg, "trajectory", "center_q", positive=False)
    if cfg["trajectory"].get("plane", "xy") not in ("xy", "yz", "xz"):
        raise ConfigError("[trajectory] plane must be one of xy, yz, xz")
    for section, key in (("simulation", "plant_substeps"), ("simulation", "log_every"), ("trajectory", "periods")):
        v = cfg[section].get(key)
        if not isinstance(v, int) or v < 1:
            raise ConfigError(f"[{section}] {key} must be a positive integer: {v!r}")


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

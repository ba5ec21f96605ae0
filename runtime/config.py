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
    id: np.ndarray  # K_P, K_D, K_I (18), accelerations per unit error
    pd: np.ndarray  # K_P, K_D (12), forces per unit error


def gains(cfg: dict) -> Gains:
    """The three controllers' gains from the shared set."""
    g, nn = cfg["gains"], cfg["nn"]
    lam1, lami, kv = (np.asarray(g[k], float) for k in ("lambda_1", "lambda_i", "k_v"))
    lam2, i_d = np.asarray(nn["lambda_2"], float), np.asarray(nn["i_d"], float)
    tune = np.concatenate([np.asarray(nn[k], float) for k in ("F_M", "F_B", "F_g", "F_f")]
                          + [np.array([nn[k] for k in ("G_M", "G_B", "G_g", "G_f", "kappa")], float)])
    bw = float(cfg["id"]["bandwidth"])
    id_gain = np.concatenate([lam1 * bw + lami, lam1 + bw, lami * bw])
    pd_gain = np.concatenate([kv * lam1, kv])
    return Gains(np.concatenate([lam1, lami, lam2, i_d, kv]), tune, id_gain, pd_gain)


def encoder_resolution(cfg: dict) -> np.ndarray:
    """Joint-side encoder resolution [rad]: 2 pi / (counts per motor rev |G|)."""
    sim = cfg["simulation"]
    counts = float(sim.get("encoder_counts_per_motor_rev", 0))
    if counts <= 0:
        return np.zeros(N)
    return 2 * np.pi / (counts * np.abs(np.asarray(sim["gear_ratio"], float)))

"""The paper's experiment (Section 4): a circle tracked by three controllers.

``prepare`` turns a config into a :class:`~nnosc.runtime.sim.Setup` (and
checks the path and gains), ``run`` runs it in the C core, ``metrics``
reduces a log to the figures of Table 1.
"""

from __future__ import annotations

import numpy as np

from nnosc.errors import NnoscError
from nnosc.runtime import config as config_mod
from nnosc.runtime import trajectory
from nnosc.runtime.robot import Robot
from nnosc.runtime.sim import CONTROLLERS, W_BLOCKS, Setup, Simulator

AXES = ("x", "y", "z")


class PathError(NnoscError):
    """The desired path leaves the workspace or passes near a singularity."""


class GainError(NnoscError):
    """The gains violate a condition of the paper's theorem."""


def ik(robot: Robot, x_target: np.ndarray, q_init: np.ndarray, tol: float = 1e-11, iters: int = 50) -> np.ndarray:
    """Joint angles with fk(q) = x_target by Newton's method on the analytic Jacobian."""
    q = np.array(q_init, dtype=float)
    for _ in range(iters):
        err = x_target - robot.fk(q)
        if np.abs(err).max() < tol:
            return q
        q = q + np.linalg.solve(robot.J(q), err)
    raise PathError(f"no joint solution for x = {np.round(x_target, 4).tolist()}: outside the workspace")


def duration(cfg: dict) -> float:
    tr = cfg["trajectory"]
    return tr["ramp_time"] + tr["periods"] * tr["period"]


def reference(robot: Robot, cfg: dict, t: np.ndarray) -> np.ndarray:
    """Reference samples at times t for the configured circle."""
    tr = cfg["trajectory"]
    center = robot.fk(np.asarray(tr["center_q"], float))
    return trajectory.circle(t, center, tr["radius"], tr["period"], tr["ramp_time"], tr.get("plane", "xy"))


def check_path(robot: Robot, cfg: dict, ref: np.ndarray, h: float) -> dict:
    """Follow the path by IK every 10 ms; return cond(J_a), M_m and the mean
    diagonal of M_x along it.

    Raises PathError if a point has no solution or cond(J_a) > cond_max.
    """
    tr = cfg["trajectory"]
    every = max(1, int(round(0.01 / h)))
    q = np.asarray(tr["center_q"], float)
    conds, m_min, diags = [], np.inf, []
    one_period = int(round((tr["ramp_time"] + tr["period"]) / h))
    for k in range(0, min(len(ref), one_period + 1), every):
        q = ik(robot, ref[k, :6], q)
        c = np.linalg.cond(robot.J(q))
        if not c <= tr["cond_max"]:
            raise PathError(f"path passes near a singularity: cond(J_a) = {c:.1f} > {tr['cond_max']} "
                            f"at t = {k * h:.3f} s, q = {np.round(q, 3).tolist()}")
        conds.append(c)
        Mx = robot.Mx(q)
        m_min = min(m_min, np.linalg.eigvalsh(Mx).min())
        diags.append(np.diag(Mx))
    return {"cond_max": float(max(conds)), "cond_min": float(min(conds)), "M_m": float(m_min),
            "Mx_diag_mean": np.mean(diags, axis=0).tolist()}


def check_gain_condition(cfg: dict, M_m: float) -> float:
    """(51): l_D,m > K_v,M / M_m; returns the margin l_D,m - K_v,M / M_m [1/s]."""
    l_Dm = float(np.min(cfg["nn"]["i_d"]))
    K_vM = float(np.max(cfg["gains"]["k_v"]))
    margin = l_Dm - K_vM / M_m
    if not margin > 0:
        raise GainError(f"gain condition (51) fails: min I_D = {l_Dm:g} 1/s <= max K_v / M_m = "
                        f"{K_vM:g} / {M_m:.4g} = {K_vM / M_m:.4g} 1/s")
    return margin


def initial_weights(robot: Robot, cfg: dict) -> np.ndarray:
    """W = 0 (no prior knowledge), V random (seeded) with centred hidden units.

    Every network's first input is the bias and the next n are q. The q rows
    of V are drawn N(0, init_v_std^2) and the bias row set to -V_q^T q_c,
    q_c the path's centre configuration, so each hidden unit starts at the
    middle of its activation there instead of saturated by the offset of q.
    Rows of velocity inputs (xd_0 for B_x, qhat_dot for f_x) are drawn with
    ``init_v_std_velocity`` [s/m, s/rad]: a steep unit in velocity is what
    lets f_x represent the Coulomb and Stribeck terms of (6).
    The output of (35)-(37) starts at zero.
    """
    layout = robot.manifest["nn_layout"]
    n = layout["n"]
    rng = np.random.default_rng(int(cfg["nn"].get("seed", 0)))
    std = float(cfg["nn"]["init_v_std"])
    std_v = float(cfg["nn"].get("init_v_std_velocity", std))
    q_c = np.asarray(cfg["trajectory"]["center_q"], float)
    parts = []
    for name, (r, c) in layout["blocks"]:
        if name.startswith("W_"):
            parts.append(np.zeros(r * c))
            continue
        V = rng.normal(0.0, std, (r, c))
        if r > 1 + n:  # B_x and f_x networks: velocity inputs after q
            V[1 + n:] = rng.normal(0.0, std_v, (r - 1 - n, c))
        V[0] = -(q_c @ V[1:1 + n])
        parts.append(V.ravel(order="F"))
    return np.concatenate(parts)


def check_weights(robot: Robot, w) -> np.ndarray:
    """Weights of the robot's NN layout, finite, as a float array."""
    w = np.asarray(w, dtype=float).ravel()
    nw = robot.manifest["nn_layout"]["size"]
    if w.size != nw:
        raise NnoscError(f"the weights have {w.size} values; {robot.name}'s networks have {nw}")
    if not np.all(np.isfinite(w)):
        raise NnoscError("the weights contain NaN or inf")
    return w


def prepare(robot: Robot, cfg: dict, controller: str, seconds: float | None = None,
            w0: np.ndarray | None = None, freeze_after: float | None = None) -> tuple[Setup, dict]:
    """A Setup for one controller and the path facts (cond(J_a), M_m, (51) margin);
    w0 and freeze_after as for :func:`run`."""
    sim = cfg["simulation"]
    h = 1.0 / float(sim["control_rate_hz"])
    T = duration(cfg) if seconds is None else float(seconds)
    t = np.arange(int(round(T / h))) * h
    ref = reference(robot, cfg, t)
    # The path facts (and the matched ID gains) come from the whole first
    # period whatever the duration run, so a short run has the same gains.
    tr = cfg["trajectory"]
    one_period = np.arange(int(round((tr["ramp_time"] + tr["period"]) / h)) + 1) * h
    facts = check_path(robot, cfg, reference(robot, cfg, one_period), h)
    if controller == "nn":
        facts["gain_margin_51"] = check_gain_condition(cfg, facts["M_m"])
    q0 = ik(robot, ref[0, :6], np.asarray(cfg["trajectory"]["center_q"], float))
    g = config_mod.gains(cfg, facts["Mx_diag_mean"])
    setup = Setup(
        controller=controller, q0=q0, ref=ref, h=h, n_sub=int(sim["plant_substeps"]),
        tau_max=np.asarray(sim["torque_limit"], float), enc_res=config_mod.encoder_resolution(cfg),
        gain_nn=g.nn, tune=g.tune, gain_id=g.id, gain_pd=g.pd,
        vel_filter_tc=float(sim["velocity_filter_tc"]),
        w0=initial_weights(robot, cfg) if w0 is None else check_weights(robot, w0),
        log_every=int(sim.get("log_every", 1)), freeze_after=freeze_after,
    )
    return setup, facts


def run(robot: Robot, cfg: dict, controller: str, seconds: float | None = None,
        simulator: Simulator | None = None, progress=None, w0: np.ndarray | None = None,
        freeze_after: float | None = None) -> tuple[dict, dict]:
    """Run one controller; return (log, facts).

    progress : optional callable(done_steps, total_steps) called between chunks.
    w0 : NN initial weights instead of :func:`initial_weights` (a warm start).
    freeze_after : [s] NN tuning rates are zero from then on (0: frozen weights).
    """
    if controller not in CONTROLLERS:
        raise NnoscError(f"unknown controller '{controller}' (choose from {', '.join(CONTROLLERS)})")
    setup, facts = prepare(robot, cfg, controller, seconds, w0=w0, freeze_after=freeze_after)
    log = (simulator or Simulator(robot)).run(setup, progress=progress)
    return log, facts


def metrics(log: dict, cfg: dict, controller: str, last_periods: int = 2) -> dict:
    """Table 1 figures over the last periods: peak and RMS position error [mm]."""
    period = cfg["trajectory"]["period"]
    t = log["t"]
    sel = t >= t[-1] - last_periods * period + 1e-9 if t.size else slice(0)
    e = (log["x_d"][sel, :3] - log["x"][sel, :3]) * 1e3
    wn = log["w_norm"]
    return {
        "controller": controller,
        "peak_error_mm": {a: float(np.abs(e[:, i]).max()) for i, a in enumerate(AXES)},
        "rms_error_mm": {a: float(np.sqrt(np.mean(e[:, i] ** 2))) for i, a in enumerate(AXES)},
        "orientation_peak_error_mrad": float(np.abs(log["x_d"][sel, 3:] - log["x"][sel, 3:]).max() * 1e3),
        "weight_norm_max": float(wn.max()) if wn.size and controller == "nn" else 0.0,
        "weight_norm_final": ({b: float(wn[-1, i]) for i, b in enumerate(W_BLOCKS)}
                              if wn.size and controller == "nn" else {}),
        "saturated_fraction": float(log["saturated"].mean()) if log["saturated"].size else 0.0,
        "duration_s": float(t[-1] + (t[1] - t[0])) if t.size > 1 else 0.0,
    }

"""What the networks learn: their outputs against the true terms of the model.

The NN law (17) uses M_x^ xdd_r + B_x^ xd_r + g_x^ + f_x^ where an exact
model would use M_x xdd_r + B_x xd_r + g_x + f_x (2)-(5). The controller
never sees the true terms; here they come from the robot's generated model
functions at the simulated state, beside the networks' outputs at the same
samples, read from the controller's context after each step of a replay of
the run's encoder readings (the replay reproduces the run's torques bit for
bit; checked).
"""

from __future__ import annotations

import numpy as np

from nnosc.errors import NnoscError
from nnosc.runtime import params as params_mod
from nnosc.runtime.controller import Controller
from nnosc.runtime.robot import Robot
from nnosc.runtime.sim import freeze_step

NETWORKS = ("M", "B", "g", "f")


def _relative_rms(est: np.ndarray, true: np.ndarray) -> float:
    """sqrt(mean ||est - true||^2) / sqrt(mean ||true||^2) over samples (rows)."""
    den = np.sqrt(np.mean(np.sum(true ** 2, axis=1)))
    return float(np.sqrt(np.mean(np.sum((est - true) ** 2, axis=1))) / den) if den > 0 else float("nan")


def model_errors(robot: Robot, cfg: dict, log: dict, setup, last_periods: int = 2) -> dict:
    """Each network's output against its true term over the last periods.

    Parameters
    ----------
    robot : the generated robot of the run.
    cfg : its config; setup : the run's :class:`~nnosc.runtime.sim.Setup` (NN).
    log : the run's log (:meth:`~nnosc.runtime.sim.Simulator.run`).
    last_periods : how many final periods of the circle to compare over.

    Returns
    -------
    dict with, per network M, B, g, f and for their sum ("total"), the
    relative RMS error ||est - true|| / ||true|| [1] (RMS over samples) and
    the RMS of the true term [N, N m]; and ``t`` [s] with the per-sample
    error norms ``series`` [N, N m] of the sum, for plots.
    """
    if setup.controller != "nn":
        raise NnoscError("model errors are defined for the NN controller only")
    ctrl = Controller(robot, "nn", cfg, values=params_mod.values(robot, cfg, "nn", setup=setup))
    res = np.asarray(ctrl.params.enc_res[:])
    q_log, qd_log = log["q"], log["qd"]
    n = robot.nq
    steps = q_log.shape[0]
    if steps == 0:
        raise NnoscError("empty log")
    qm = np.where(res > 0, res * np.floor(q_log / np.where(res > 0, res, 1.0) + 0.5), q_log)
    t = log["t"]
    start = np.searchsorted(t, t[-1] - last_periods * cfg["trajectory"]["period"] + 1e-9)
    est = {k: [] for k in NETWORKS}
    true = {k: [] for k in NETWORKS}
    k_freeze = freeze_step(setup)
    ctrl.reset(qm[0])
    for k in range(steps):
        if k == k_freeze:
            ctrl.params.tune[:] = [0.0] * len(ctrl.params.tune)
        tau = ctrl.step(qm[k], setup.ref[k])
        if not np.array_equal(tau, log["tau"][k]):
            raise NnoscError(f"the replay differs from the run at step {k}: not the run's setup")
        if k < start:
            continue
        y = np.array(ctrl._ctx.y[:])  # network outputs of this step (work array, valid after it)
        front = np.array(ctrl._ctx.front[:])  # x, J_a, xhat', xd_r, xdd_r, ... (see ctrl.h)
        xd_r, xdd_r = front[n + n * n + n:n + n * n + 2 * n], front[n + n * n + 2 * n:n + n * n + 3 * n]
        M_hat = y[:n * n].reshape(n, n, order="F")
        B_hat = y[n * n:2 * n * n].reshape(n, n, order="F")
        q, qd = q_log[k], qd_log[k]
        xd = robot.J(q) @ qd
        est["M"].append(M_hat @ xdd_r)
        est["B"].append(B_hat @ xd_r)
        est["g"].append(y[2 * n * n:2 * n * n + n])
        est["f"].append(y[2 * n * n + n:])
        true["M"].append(robot.Mx(q) @ xdd_r)  # (2)
        true["B"].append(robot.Bx(q, xd) @ xd_r)  # (3)
        true["g"].append(robot.gx(q))  # (4)
        true["f"].append(robot.fx(q, qd))  # (5)
    out = {}
    for k in NETWORKS:
        e, tr = np.array(est[k]), np.array(true[k])
        out[k] = {"relative_rms": _relative_rms(e, tr), "true_rms": float(np.sqrt(np.mean(np.sum(tr ** 2, axis=1))))}
    e_sum, t_sum = sum(np.array(est[k]) for k in NETWORKS), sum(np.array(true[k]) for k in NETWORKS)
    out["total"] = {"relative_rms": _relative_rms(e_sum, t_sum),
                    "true_rms": float(np.sqrt(np.mean(np.sum(t_sum ** 2, axis=1))))}
    out["t"] = t[start:]
    out["series"] = np.linalg.norm(e_sum - t_sum, axis=1)
    return out

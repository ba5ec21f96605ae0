"""Theorem 1's gain condition (51) for a given experiment config."""

from __future__ import annotations

import numpy as np

from nnosc.verify.results import result


def gain_condition_51(robot, cfg: dict, M_m_workspace: float | None = None) -> dict:
    r"""(51): l_D,m > K_v,M / M_m, with l_D = I_D (33), (62).

    M_m is the smallest eigenvalue of M_x(q) [kg m^2 for the rotational
    directions, kg for the translational ones: (51) mixes them, as the paper
    does] over the configurations the task visits: the circle of the config,
    followed by inverse kinematics every 10 ms (see
    :func:`nnosc.runtime.experiment.check_path`). The margin
    l_D,m - K_v,M / M_m [1/s] is the value; the check passes when positive.

    Parameters
    ----------
    robot : a loaded generated robot.
    cfg : an experiment config (:func:`nnosc.runtime.config.load`).
    M_m_workspace : optional M_m over the whole sampled workspace (from
        Property 1), reported beside the path's: the margin there says
        whether the gains would also hold everywhere.
    """
    from nnosc.runtime import experiment

    h = 1.0 / float(cfg["simulation"]["control_rate_hz"])
    t = np.arange(int(round((cfg["trajectory"]["ramp_time"] + cfg["trajectory"]["period"]) / h))) * h
    facts = experiment.check_path(robot, cfg, experiment.reference(robot, cfg, t), h)
    l_Dm = float(np.min(cfg["nn"]["i_d"]))
    K_vM = float(np.max(cfg["gains"]["k_v"]))
    margin = l_Dm - K_vM / facts["M_m"]
    detail = (f"min I_D = {l_Dm:g} 1/s vs max K_v / M_m = {K_vM:g} / {facts['M_m']:.4g} "
              f"= {K_vM / facts['M_m']:.4g} 1/s along the task path")
    extra = {"l_D_m": l_Dm, "K_v_M": K_vM, "M_m_path": facts["M_m"]}
    if M_m_workspace is not None:
        ws = l_Dm - K_vM / M_m_workspace
        detail += f"; over the sampled workspace (M_m = {M_m_workspace:.3g}) the margin would be {ws:.4g} 1/s"
        extra.update(M_m_workspace=M_m_workspace, margin_workspace=ws)
    return result("gain_condition_51", margin > 0, margin, 0.0, detail, **extra)

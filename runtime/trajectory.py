"""Desired trajectories: the paper's circle at constant orientation.

x_d(t) = c + r (cos th, sin th) in the chosen plane, orientation fixed at the
centre configuration's. The angular rate ramps from rest to 2 pi / T with a
quintic smoothstep over ``ramp_time``, so x_d, xd_d and xdd_d start at rest
and stay continuous:

    th_dot(t) = w S(t / T_r),   S(u) = 10 u^3 - 15 u^4 + 6 u^5 (u <= 1),
    th(t) = w T_r (5/2 u^4 - 3 u^5 + u^6) for u <= 1, linear after.
"""

from __future__ import annotations

import numpy as np

PLANES = {"xy": (0, 1), "yz": (1, 2), "xz": (0, 2)}


def _phase(t: np.ndarray, w: float, T_r: float):
    u = np.clip(t / T_r, 0.0, 1.0)
    S = 10 * u**3 - 15 * u**4 + 6 * u**5
    dS = (30 * u**2 - 60 * u**3 + 30 * u**4) / T_r
    th_ramp = w * T_r * (2.5 * u**4 - 3 * u**5 + u**6)
    th = np.where(t <= T_r, th_ramp, w * T_r * 0.5 + w * (t - T_r))
    return th, w * S, w * dS * (t <= T_r)


def circle(t: np.ndarray, center: np.ndarray, radius: float, period: float, ramp_time: float,
           plane: str = "xy") -> np.ndarray:
    """Reference samples (x_d, xd_d, xdd_d) at times t [s]: shape (len(t), 18).

    Parameters
    ----------
    center : (6,) operational coordinates of the centre [m, rad]; the circle
        starts at centre + radius along the plane's first axis.
    radius : [m]; period : [s] at full speed; ramp_time : [s].
    """
    t = np.asarray(t, dtype=float)
    th, thd, thdd = _phase(t, 2 * np.pi / period, ramp_time)
    a, b = PLANES[plane]
    out = np.zeros((t.size, 18))
    out[:, :6] = center
    c, s = np.cos(th), np.sin(th)
    out[:, a] += radius * c
    out[:, b] += radius * s
    out[:, 6 + a] = -radius * s * thd
    out[:, 6 + b] = radius * c * thd
    out[:, 12 + a] = -radius * s * thdd - radius * c * thd**2
    out[:, 12 + b] = radius * c * thdd - radius * s * thd**2
    return out

r"""Random reachable, non-singular configurations within the joint limits.

A configuration q [rad] is *admissible* when

* lower <= q <= upper (the URDF joint limits),
* cond_2(J_a(q)) <= cond_max, with J_a = dx/dq the analytic Jacobian, so that
  (2)-(5) exist (J^-1 bounded), and
* |pitch(q)| <= pi/2 - pitch_margin, away from the singularity of the ZYX
  Euler angles in x = (p, roll, pitch, yaw).

cond_2 mixes units (m/rad in the position rows, 1 in the orientation rows);
it is a relative distance to singularity, not a physical quantity.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from nnosc.verify import VerifyError

COND_MAX = 100.0
PITCH_MARGIN = 0.1  # [rad]


def joint_limits(urdf: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper joint limits [rad] of a URDF, in joint order.

    Read with Pinocchio's URDF parser (``lowerPositionLimit``,
    ``upperPositionLimit``).
    """
    import pinocchio as pin

    try:
        model = pin.buildModelFromUrdf(str(urdf))
    except (RuntimeError, ValueError) as exc:
        raise VerifyError(f"cannot read joint limits from {urdf}: {str(exc).splitlines()[0]}") from None
    return np.array(model.lowerPositionLimit, dtype=float), np.array(model.upperPositionLimit, dtype=float)


def admissible(J_fn, fk_fn, q, cond_max: float = COND_MAX, pitch_margin: float = PITCH_MARGIN) -> bool:
    """True if q is away from kinematic and Euler-angle singularities.

    Parameters
    ----------
    J_fn : q -> (n, n) analytic Jacobian J_a(q).
    fk_fn : q -> x = (p [m], roll, pitch, yaw [rad]).
    q : (n,) configuration [rad].
    cond_max : largest accepted 2-norm condition number of J_a.
    pitch_margin : smallest accepted distance [rad] of the pitch from +-pi/2.
    """
    x = fk_fn(q)
    if abs(x[4]) > np.pi / 2 - pitch_margin:
        return False
    return bool(np.linalg.cond(J_fn(q)) <= cond_max)


def configurations(
    J_fn,
    fk_fn,
    lower,
    upper,
    n: int,
    rng: np.random.Generator,
    cond_max: float = COND_MAX,
    pitch_margin: float = PITCH_MARGIN,
    max_tries: int | None = None,
) -> np.ndarray:
    """n admissible configurations drawn uniformly in the joint box.

    Rejection sampling: q ~ U[lower, upper], kept if :func:`admissible`.

    Returns
    -------
    (n, nq) array of configurations [rad].

    Raises
    ------
    VerifyError
        If fewer than n admissible samples are found in ``max_tries`` draws
        (default 50 n).
    """
    lower, upper = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
    if n < 1 or lower.shape != upper.shape or np.any(lower >= upper):
        raise VerifyError("need n >= 1 and lower < upper for every joint")
    max_tries = 50 * n if max_tries is None else max_tries
    out = []
    for _ in range(max_tries):
        q = rng.uniform(lower, upper)
        if admissible(J_fn, fk_fn, q, cond_max, pitch_margin):
            out.append(q)
            if len(out) == n:
                return np.array(out)
    raise VerifyError(f"only {len(out)} of {n} admissible configurations in {max_tries} draws; raise cond_max")


def velocities(n: int, nq: int, rng: np.random.Generator, scale: float = 1.0) -> np.ndarray:
    """n random velocity vectors, components ~ N(0, scale^2) [rad/s or m/s]."""
    return rng.normal(0.0, scale, (n, nq))

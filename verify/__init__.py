"""Numerical checks of the paper's properties on the generated functions.

Modules, one concept each:

``sampling``
    random reachable, non-singular configurations within the joint limits.
``properties``
    Properties 1, 2, 4, 6, 7 of the effector dynamics (1) checked on samples.
``worst_case``
    IPOPT searches for the extreme constants M_m, M_M (7), g_M (13),
    B_x,M (15) and the largest identity residuals.
``oracle``
    an independent sympy Euler-Lagrange model of the PUMA 560.
``observer``
    the observer error dynamics (30)-(32) and its use as a velocity estimator.
``gains``
    Theorem 1's gain condition (51) for a config.
``lyapunov``
    V of (61), its exact rate, Theorem 1's certificate b_y (74) < y_max
    (72), and the decrease of V measured on shells of ||y||.
``certify``
    the gains a certificate would need (IPOPT) and the effect of a length
    scale for the rotational coordinates.
``report``
    runs everything, formats a table or JSON, and the ``verify`` subcommand.
"""

from nnosc.errors import NnoscError


class VerifyError(NnoscError):
    """A verification cannot be run as asked (bad arguments, no admissible samples)."""

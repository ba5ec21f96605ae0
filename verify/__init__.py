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
``report``
    runs everything, formats a table or JSON, and the ``verify`` subcommand.
"""

from nnosc.errors import NnoscError


class VerifyError(NnoscError):
    """A verification cannot be run as asked (bad arguments, no admissible samples)."""

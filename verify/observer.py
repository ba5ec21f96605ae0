r"""The velocity observer (28)-(32): error poles and use as a velocity estimator.

Error dynamics (30), per operational axis i (gains in 1/s):

    xtilde'' + L_D,i xtilde' + L_P,i xtilde = u,   u = -r1'

with L_D = I_D + Lambda_2 (31) and L_P = I_D Lambda_2 (32), so
s^2 + L_D s + L_P = (s + I_D)(s + Lambda_2): poles at -I_D and -Lambda_2.

As a pure position-based velocity estimator (the acceleration input
xddot_r of (29) set to zero, the worst case), with xtilde = x - xhat:

    xhat' = z + L_D xtilde,   z' = L_P xtilde,   xhatdot = z + L_D xtilde,

so xhatdot / xdot = (L_D s + L_P) / (s^2 + L_D s + L_P): unit gain at low
frequency, first-order roll-off above about max(I_D, Lambda_2).
"""

from __future__ import annotations

import numpy as np

from nnosc.verify import VerifyError
from nnosc.verify.results import result


def _gains(I_D, Lambda_2):
    I_D, L2 = np.atleast_1d(np.asarray(I_D, dtype=float)), np.atleast_1d(np.asarray(Lambda_2, dtype=float))
    if I_D.shape != L2.shape or I_D.ndim != 1 or np.any(I_D <= 0) or np.any(L2 <= 0):
        raise VerifyError("I_D and Lambda_2 must be positive arrays of the same length")
    return I_D, L2


def error_system(L_D, L_P):
    """State space of (30) for all axes: state (xtilde, xtilde'), input u, output xtilde."""
    import control

    L_D, L_P = np.atleast_1d(L_D).astype(float), np.atleast_1d(L_P).astype(float)
    n = len(L_D)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-np.diag(L_P), -np.diag(L_D)]])  # (30)
    B = np.vstack([np.zeros((n, n)), np.eye(n)])
    C = np.hstack([np.eye(n), np.zeros((n, n))])
    return control.ss(A, B, C, np.zeros((n, n)))


def estimator_tf(L_D: float, L_P: float):
    """xhatdot/xdot = (L_D s + L_P)/(s^2 + L_D s + L_P) of one axis (python-control tf)."""
    import control

    return control.tf([L_D, L_P], [1.0, L_D, L_P])


def observer_poles(I_D, Lambda_2, L_D=None, L_P=None, tol: float = 1e-6) -> dict:
    r"""Check that the error system (30) has its poles at -I_D and -Lambda_2.

    Parameters
    ----------
    I_D, Lambda_2 : (n,) diagonal gains [1/s].
    L_D, L_P : (n,) observer gains [1/s, 1/s^2]; default (31), (32). Pass
        others to check a given gain set against the intended poles.
    tol : relative pole error allowed (eigenvalues of a double pole, I_D =
        Lambda_2, are only accurate to about sqrt(eps)).

    Returns
    -------
    Result with ``value`` the worst relative pole error, the poles found and
    the -3 dB bandwidth [rad/s] of :func:`estimator_tf` per axis.
    """
    import control

    I_D, L2 = _gains(I_D, Lambda_2)
    L_D = I_D + L2 if L_D is None else np.asarray(L_D, dtype=float)  # (31)
    L_P = I_D * L2 if L_P is None else np.asarray(L_P, dtype=float)  # (32)
    poles = np.asarray(control.poles(error_system(L_D, L_P)))
    want = np.concatenate([-I_D, -L2])
    got = np.sort_complex(poles)
    want_s = np.sort_complex(want.astype(complex))
    err = float(np.max(np.abs(got - want_s) / np.abs(want_s)))
    bw = [float(control.bandwidth(estimator_tf(d, p))) for d, p in zip(L_D, L_P)]
    return result("observer_poles", err < tol, err, tol,
                  f"poles of (30) vs -I_D, -Lambda_2; estimator bandwidth {min(bw):.4g}..{max(bw):.4g} rad/s",
                  poles_real=got.real, poles_imag=got.imag, bandwidth=bw)


def velocity_estimator_response(I_D: float, Lambda_2: float, T: float, resolution: float,
                                freqs=None, amplitude: float = 0.1, duration: float = 4.0,
                                plot: str | None = None) -> dict:
    r"""Observer vs backward differencing of quantized encoder readings, one axis.

    Frequency responses (ratio of estimated to true velocity) at ``freqs``
    [rad/s]:

    * observer, Tustin (bilinear) discretization at T of x -> xhatdot,
      s (L_D s + L_P) / (s^2 + L_D s + L_P) (its input is the sampled
      position), divided by jw (a zero-order hold would bias the gain by
      about L_D T / 2, treating the position as held between samples);
    * backward difference v_k = (x_k - x_{k-1}) / T:
      H(e^{jwT}) = (1 - e^{-jwT}) / (jwT).

    Quantization: positions rounded to ``resolution`` [m or rad] per count.
    Both estimators run on x(t) = amplitude sin(w t) with w one tenth of the
    observer bandwidth [rad/s], for ``duration`` [s]; the rms error against the true velocity over the second half is reported
    [m/s or rad/s]. For backward differences the quantization noise alone is
    about resolution / (sqrt(6) T).

    Parameters
    ----------
    I_D, Lambda_2 : scalar gains [1/s]; T : sample period [s];
    resolution : encoder quantum; freqs : (m,) [rad/s], default logspace to
    the Nyquist frequency pi/T; plot : optional path of a PNG (matplotlib).

    Returns
    -------
    dict with ``freqs``, ``observer_mag``, ``observer_phase``, ``diff_mag``,
    ``diff_phase`` (phase in rad), ``test_frequency``, ``observer_rms``,
    ``diff_rms``.
    """
    import control

    if T <= 0 or resolution <= 0:
        raise VerifyError("T and resolution must be positive")
    L_D, L_P = I_D + Lambda_2, I_D * Lambda_2  # (31), (32)
    pos_to_vel = control.tf([L_D, L_P, 0.0], [1.0, L_D, L_P])  # s * estimator_tf
    sysd = control.c2d(control.ss(pos_to_vel), T, "tustin")
    w = np.logspace(np.log10(0.01 * min(I_D, Lambda_2)), np.log10(np.pi / T), 200) if freqs is None else np.asarray(freqs)
    h_obs = np.array([complex(sysd(np.exp(1j * wi * T))) for wi in w]) / (1j * w)
    h_bd = (1.0 - np.exp(-1j * w * T)) / (1j * w * T)
    w0 = 0.1 * float(control.bandwidth(estimator_tf(L_D, L_P)))
    t = np.arange(0.0, duration, T)
    x = np.round(amplitude * np.sin(w0 * t) / resolution) * resolution  # encoder counts
    v = amplitude * w0 * np.cos(w0 * t)
    v_obs = np.asarray(control.forced_response(sysd, T=t, U=x).outputs).ravel()
    v_bd = np.concatenate([[0.0], np.diff(x) / T])
    half = t >= duration / 2
    out = {
        "freqs": w, "observer_mag": np.abs(h_obs), "observer_phase": np.angle(h_obs),
        "diff_mag": np.abs(h_bd), "diff_phase": np.angle(h_bd), "test_frequency": w0,
        "observer_rms": float(np.sqrt(np.mean((v_obs - v)[half] ** 2))),
        "diff_rms": float(np.sqrt(np.mean((v_bd - v)[half] ** 2))),
    }
    if plot:
        _plot(out, plot)
    return out


def _plot(resp: dict, path: str) -> None:
    """Bode magnitude/phase of both estimators to a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a1, a2) = plt.subplots(2, 1, sharex=True, figsize=(6, 5))
    for key, label in (("observer", "observer (30)-(32)"), ("diff", "backward difference")):
        a1.semilogx(resp["freqs"], 20 * np.log10(resp[f"{key}_mag"]), label=label)
        a2.semilogx(resp["freqs"], np.degrees(resp[f"{key}_phase"]), label=label)
    a1.set_ylabel("|v_hat / v| [dB]")
    a2.set_ylabel("phase [deg]")
    a2.set_xlabel("frequency [rad/s]")
    a1.legend()
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)

"""The generated controller against an independent numpy evaluation, and the
observer alone on a known signal."""

from __future__ import annotations

import numpy as np

from conftest import rng
from nn_reference import controller
from reference import rel_err

Q0 = np.array([0.0, np.pi / 4, -np.pi, 0.0, np.pi / 4, 0.0])


def _random_case(puma, gen):
    layout = puma.manifest["nn_layout"]
    q = Q0 + gen.uniform(-0.3, 0.3, 6)
    x = puma.fk(q)
    obs = np.concatenate([x + gen.normal(0, 0.01, 6), gen.normal(0, 0.2, 6), gen.normal(0, 0.01, 6)])
    w = gen.normal(0.0, 0.5, layout["size"])
    ref = np.concatenate([x + gen.normal(0, 0.02, 6), gen.normal(0, 0.3, 6), gen.normal(0, 1.0, 6)])
    gain = gen.uniform(1.0, 30.0, 30)
    tune = gen.uniform(0.1, 10.0, 29)
    return q, obs, w, ref, gain, tune


def test_control_and_tuning_laws_match_numpy(puma):
    gen = rng(20)
    layout = puma.manifest["nn_layout"]
    for _ in range(20):
        q, obs, w, ref, gain, tune = _random_case(puma, gen)
        tau, F, s, obs_dot, w_dot = controller(puma.fk(q), puma.J(q), q, obs, w, ref, gain, tune, layout)
        g_tau, g_F, g_s, g_x, _ = puma.call("nn_control", q, obs, w, ref, gain)
        assert rel_err(g_tau, tau) <= 1e-10
        assert rel_err(g_F, F) <= 1e-10
        assert rel_err(g_s, s) <= 1e-12
        assert rel_err(puma.call("nn_observer", q, obs, ref, gain), obs_dot) <= 1e-12
        assert rel_err(puma.call("nn_tuning", q, obs, w, ref, gain, tune), w_dot) <= 1e-10


def test_zero_output_weights_give_pure_feedback(puma):
    """With W = 0 (no prior knowledge) F reduces to K_v s."""
    gen = rng(21)
    layout = puma.manifest["nn_layout"]
    q, obs, w, ref, gain, _ = _random_case(puma, gen)
    i = 0
    for name, (r, c) in layout["blocks"]:
        if name.startswith("W_"):
            w[i:i + r * c] = 0.0
        i += r * c
    _, F, s, _, _ = puma.call("nn_control", q, obs, w, ref, gain)
    assert rel_err(F, gain[24:] * s) <= 1e-14


def test_observer_error_decays_at_its_poles(puma):
    """x known (x_d = x), Lambda_1 = Lambda_i = 0: (30) reduces to
    xt'' + L_D xt' + L_P xt = 0, poles -I_D and -Lambda_2 (31)-(32)."""
    i_d, lam2 = np.full(6, 40.0), np.full(6, 15.0)
    gain = np.concatenate([np.zeros(6), np.zeros(6), lam2, i_d, np.ones(6)])
    amp, om = np.array([0.1, 0.2, 0.15, 0.1, 0.05, 0.1]), 2 * np.pi * 0.5

    def q_of(t):
        return Q0 + amp * np.sin(om * t), amp * om * np.cos(om * t), -amp * om**2 * np.sin(om * t)

    def rhs(t, o):
        q, qd, qdd = q_of(t)
        J = puma.J(q)
        x = puma.fk(q)
        xd = J @ qd
        xdd = J @ qdd + puma.Jdot_qd(q, qd)
        return puma.call("nn_observer", q, o, np.concatenate([x, xd, xdd]), gain)

    q, qd, _ = q_of(0.0)
    x0, xd0 = puma.fk(q), puma.J(q) @ qd
    xt0 = np.array([0.01, -0.02, 0.005, 0.02, -0.01, 0.03])
    obs = np.concatenate([x0 - xt0, np.zeros(6), np.zeros(6)])
    L_D = i_d + lam2
    xtd0 = xd0 - (obs[6:12] + L_D * xt0)  # xt' = xdot - xhat'
    h, T = 1e-3, 0.5
    t = 0.0
    while t < T - 1e-12:  # classical RK4
        k1 = rhs(t, obs)
        k2 = rhs(t + h / 2, obs + h / 2 * k1)
        k3 = rhs(t + h / 2, obs + h / 2 * k2)
        k4 = rhs(t + h, obs + h * k3)
        obs = obs + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        t += h
    q, _, _ = q_of(T)
    xt = puma.fk(q) - obs[:6]
    # Analytic solution A e^{-a t} + B e^{-b t} of the 2nd-order error system.
    a, b = i_d, lam2
    B = (xtd0 + a * xt0) / (a - b)
    A = xt0 - B
    expected = A * np.exp(-a * T) + B * np.exp(-b * T)
    assert np.abs(xt - expected).max() <= 1e-8
    assert np.abs(xt).max() <= np.abs(xt0).max() * np.exp(-15.0 * T) * 5

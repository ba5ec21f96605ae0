"""The embeddable controller library (<robot>_ctrl.h) through nnosc.Controller."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

import nnosc
from nnosc.runtime import config, experiment
from nnosc.runtime.controller import ControllerError
from nnosc.runtime.sim import Simulator

from conftest import rng

BIG = np.full(6, 1e9)  # torque limits that never clip
# Float vs double torques along the paper run, as a fraction of the limit:
# measured 2.65e-3 (0.35 N m; relative to |tau| with a 1 % floor: 0.26, at
# near-zero torques); bound about 4x. Closed loop: tests/test_embedded_example.py.
FLOAT_MAX_FRAC = 1e-2


def rel_err(a, b) -> float:
    a, b = np.asarray(a), np.asarray(b)
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1e-300))


@pytest.fixture(scope="module")
def cfg():
    return config.load()


def _random_state(puma, g):
    q = np.array([0.0, 0.7, -2.9, 0.0, 0.7, 0.0]) + g.normal(0, 0.05, 6)
    x = puma.fk(q)
    obs = np.concatenate([x + g.normal(0, 1e-3, 6), g.normal(0, 0.05, 6), g.normal(0, 1e-3, 6)])
    ref = np.concatenate([x + g.normal(0, 1e-3, 6), g.normal(0, 0.1, 6), g.normal(0, 0.5, 6)])
    return q, obs, ref


def _set_nn_state(ctrl, obs, w):
    ctrl._ctx.obs[:] = obs.tolist()  # no API for the observer state: tests only
    ctrl.set_weights(w)


def test_fused_nn_step_equals_the_reference_terms(puma, cfg):
    """tau of (17), the implicit observer step and the Euler weight step of
    (52)-(59) from the fused step equal the separate generated terms."""
    ctrl = nnosc.Controller(puma, "nn", cfg, values={"tau_max": BIG})
    p = ctrl.params
    gain, tune, h = np.array(p.gain[:]), np.array(p.tune[:]), p.h
    g = rng(3)
    for _ in range(10):
        q, obs, ref = _random_state(puma, g)
        w = g.normal(0, 0.3, puma.manifest["nn_layout"]["size"])
        ctrl.reset(q)
        _set_nn_state(ctrl, obs, w)
        tau = ctrl.step(q, ref)
        ref_tau = puma.call("nn_control", q, obs, w, ref, gain)[0]
        f = puma.call("nn_observer", q, obs, ref, gain)
        A = puma.call("nn_observer_jac_obs", q, obs, ref, gain)
        obs_next = obs + h * np.linalg.solve(np.eye(18) - h * A, f)
        w_next = w + h * puma.call("nn_tuning", q, obs, w, ref, gain, tune)
        assert rel_err(tau, ref_tau) <= 1e-12
        assert rel_err(ctrl.observer, obs_next) <= 1e-13
        assert rel_err(ctrl.weights, w_next) <= 1e-12


@pytest.mark.parametrize("kind", ["id", "pd"])
def test_baseline_step_equals_the_reference_term(puma, cfg, kind):
    ctrl = nnosc.Controller(puma, kind, cfg, values={"tau_max": BIG})
    p = ctrl.params
    gain, h, tc = np.array(p.gain[:]), p.h, p.vel_filter_tc
    g = rng(4)
    q0, _, ref = _random_state(puma, g)
    q1 = q0 + g.normal(0, 1e-3, 6)
    ctrl.reset(q0)
    tau = ctrl.step(q1, ref)
    xd = (h / (tc + h)) * (puma.fk(q1) - puma.fk(q0)) / h
    if kind == "id":
        want = puma.call("id_control", q1, xd, np.zeros(6), ref, gain)[0]
    else:
        want = puma.call("pd_control", q1, xd, ref, gain)[0]
    assert rel_err(tau, want) <= 1e-12
    st = ctrl.state()
    assert rel_err(st["xd_est"], xd) <= 1e-12
    if kind == "id":
        assert rel_err(st["int_e"], h * (ref[:6] - puma.fk(q1))) <= 1e-12


def _inputs(puma, steps, seed):
    g = rng(seed)
    q, _, ref = _random_state(puma, g)
    qs = q + np.cumsum(g.normal(0, 1e-4, (steps, 6)), axis=0)
    refs = ref + np.cumsum(g.normal(0, 1e-4, (steps, 18)), axis=0)
    return qs, refs


@pytest.mark.parametrize("kind", ["nn", "id", "pd"])
def test_contexts_are_independent(puma, cfg, kind):
    """Two contexts stepped interleaved give exactly what each gives alone."""
    qa, ra = _inputs(puma, 60, 1)
    qb, rb = _inputs(puma, 60, 2)

    def alone(qs, rs):
        c = nnosc.Controller(puma, kind, cfg)
        c.reset(qs[0])
        return np.array([c.step(q, r) for q, r in zip(qs, rs)])

    ta, tb = alone(qa, ra), alone(qb, rb)
    ca, cb = nnosc.Controller(puma, kind, cfg), nnosc.Controller(puma, kind, cfg)
    ca.reset(qa[0])
    cb.reset(qb[0])
    ia, ib = [], []
    for k in range(60):
        ia.append(ca.step(qa[k], ra[k]))
        ib.append(cb.step(qb[k], rb[k]))
    assert np.array_equal(np.array(ia), ta) and np.array_equal(np.array(ib), tb)
    assert not np.array_equal(ta, tb)


def _same_state(a: dict, b: dict) -> bool:
    return a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)


@pytest.mark.parametrize("kind", ["nn", "id", "pd"])
def test_bad_input_returns_an_error_zero_torque_and_keeps_the_state(puma, cfg, kind):
    ctrl = nnosc.Controller(puma, kind, cfg)
    qs, rs = _inputs(puma, 5, 7)
    ctrl.reset(qs[0])
    for k in range(4):
        ctrl.step(qs[k], rs[k])
    before = ctrl.state()
    status = puma.manifest["control"]["status"]
    bad_q, bad_ref, huge_ref = qs[4].copy(), rs[4].copy(), rs[4].copy()
    bad_q[2] = np.nan
    bad_ref[7] = np.inf
    huge_ref[0] = 1e308  # finite input, non-finite result (e = x_d - x overflows the law)
    for q, r, code in ((bad_q, rs[4], "EINPUT"), (qs[4], bad_ref, "EINPUT"), (qs[4], huge_ref, "ENONFINITE")):
        ctrl._tau[:] = 1.0
        with pytest.raises(ControllerError) as err:
            ctrl.step(q, r)
        assert err.value.status == status[code], (code, str(err.value))
        assert np.array_equal(ctrl._tau, np.zeros(6))  # the documented safe torque
        assert _same_state(ctrl.state(), before)
    # and the controller goes on from where it was
    assert np.all(np.isfinite(ctrl.step(qs[4], rs[4])))


def test_set_weights_refuses_nonfinite(puma, cfg):
    ctrl = nnosc.Controller(puma, "nn", cfg)
    ctrl.reset(np.array([0.0, 0.7, -2.9, 0.0, 0.7, 0.0]))
    w = ctrl.weights
    bad = w.copy()
    bad[7] = np.nan
    with pytest.raises(ControllerError, match="EINPUT"):
        ctrl.set_weights(bad)
    assert np.array_equal(ctrl.weights, w)


def test_weight_overflow_is_caught(puma, cfg):
    """Only the new weights overflow (torque finite): the step reports
    ENONFINITE and keeps the state. V_g = 1e10 saturates the g_x network
    (sigma' = 0, W_g = 0 so its output is 0), and G_g = 1e305 makes the leak
    factor 1 - h G kappa = -1e300, so V_g -> -1e300 V_g overflows."""
    g_ = nnosc.Controller(puma, "nn", cfg)
    tune = np.array(g_.params.tune[:])
    tune[4 * 6 + 2] = 1e305
    ctrl = nnosc.Controller(puma, "nn", cfg, values={"tune": tune})
    qs, rs = _inputs(puma, 2, 9)
    ctrl.reset(qs[0])
    w = ctrl.weights
    w[980:1050] = 1e10  # V_g (7 x 10)
    ctrl.set_weights(w)
    before = ctrl.state()
    with pytest.raises(ControllerError, match="ENONFINITE"):
        ctrl.step(qs[1], rs[1])
    assert _same_state(ctrl.state(), before)
    # the same weights with the shipped rates step fine: only the overflow was refused
    ok = nnosc.Controller(puma, "nn", cfg)
    ok.reset(qs[0])
    ok.set_weights(w)
    assert np.all(np.isfinite(ok.step(qs[1], rs[1]))) and np.all(np.isfinite(ok.weights))


def test_bad_params_are_refused(puma, cfg):
    ctrl = nnosc.Controller(puma, "nn", cfg, values={"h": -1e-3})
    with pytest.raises(ControllerError, match="EBADARG"):
        ctrl.reset(np.zeros(6))


@pytest.mark.parametrize("kind", ["nn", "id", "pd"])
def test_simulator_runs_the_same_step(puma, cfg, kind):
    """Replaying the simulator's encoder readings through nnosc.Controller
    gives its torques bit for bit: one implementation."""
    short = config.load(overrides={"trajectory": {"periods": 1}})
    log, _ = experiment.run(puma, short, kind, seconds=0.5, simulator=Simulator(puma))
    ctrl = nnosc.Controller(puma, kind, short)
    res = ctrl.params.enc_res[:]
    qm = np.array([np.where(np.array(res) > 0, res * np.floor(q / res + 0.5), q) for q in log["q"]])
    setup, _ = experiment.prepare(puma, short, kind, seconds=0.5)
    ctrl.reset(qm[0])
    taus = np.array([ctrl.step(qm[k], setup.ref[k]) for k in range(len(qm))])
    assert np.array_equal(taus, log["tau"])


def test_export_params_header_compiles_and_matches(puma, cfg, tmp_path):
    out = tmp_path / "params.h"
    proc = subprocess.run([sys.executable, "-m", "nnosc.cli", "export-params", "--out", str(out)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    folder = puma.folder
    prog = tmp_path / "main.c"
    prog.write_text('#include <stdio.h>\n#include "params.h"\n'
                    "int main(void) {\n  int i;\n"
                    '  printf("%.17g\\n", PUMA560_NN_PARAMS.h);\n'
                    '  for (i = 0; i < PUMA560_NN_NW; ++i) printf("%.17g\\n", PUMA560_NN_PARAMS.w0[i]);\n'
                    '  for (i = 0; i < PUMA560_ID_NGAIN; ++i) printf("%.17g\\n", PUMA560_ID_PARAMS.gain[i]);\n'
                    "  return 0;\n}\n")
    exe = tmp_path / "main"
    cc = ["gcc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", f"-I{folder}", f"-I{tmp_path}",
          str(prog), "-o", str(exe)]
    subprocess.run(cc, check=True, capture_output=True)
    vals = np.array([float(v) for v in subprocess.run([str(exe)], check=True, capture_output=True,
                                                      text=True).stdout.split()])
    ctrl_nn, ctrl_id = nnosc.Controller(puma, "nn", cfg), nnosc.Controller(puma, "id", cfg)
    assert vals[0] == ctrl_nn.params.h
    assert np.array_equal(vals[1:1 + 1240], np.array(ctrl_nn.params.w0[:]))
    assert np.array_equal(vals[1241:], np.array(ctrl_id.params.gain[:]))


def test_export_params_refuses_an_unwritable_path(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "nnosc.cli", "export-params", "--out", "/proc/nosuch/params.h"],
                          capture_output=True, text=True)
    assert proc.returncode == 1
    assert proc.stderr.startswith("nnosc: error: cannot write") and len(proc.stderr.splitlines()) == 1


def test_nn_library_is_lean(puma):
    """The NN controller needs fk, nn_signals and its own code: a program
    linking only those links (no M_x, B_x or Jacobians)."""
    libs = puma.manifest["control"]["libraries"]
    assert set(libs["nn"]) == {"puma560_nn_ctrl.c", "puma560_nn_signals.c"}
    assert set(libs["common"]) == {"puma560_fk.c", "puma560_ctrl_util.c"}
    every = {s for v in libs.values() for s in v}
    assert every == {p.name for p in puma.folder.glob("*.c")}


def test_float_controller_along_the_paper_run(puma, cfg, capsys):
    """The float build of the NN controller, fed the encoder readings and
    references of the double closed loop (the whole paper run), stays close
    to the double controller's torques."""
    log, _ = experiment.run(puma, cfg, "nn", simulator=Simulator(puma))
    setup, _ = experiment.prepare(puma, cfg, "nn")
    ctrl = nnosc.Controller(puma, "nn", cfg, precision="float")
    res = np.array(nnosc.Controller(puma, "nn", cfg).params.enc_res[:])
    qm = res * np.floor(log["q"] / res + 0.5)
    ctrl.reset(qm[0])
    tau = np.array([ctrl.step(qm[k], setup.ref[k]) for k in range(len(qm))])
    tau_max = np.asarray(cfg["simulation"]["torque_limit"])
    dev = np.abs(tau - log["tau"])
    frac = (dev / tau_max).max()
    rel = (dev / np.maximum(np.abs(log["tau"]), 0.01 * tau_max)).max()
    with capsys.disabled():
        print(f"\nfloat vs double NN controller over {len(qm)} steps: max |d tau| = {dev.max():.3g} N m "
              f"({frac:.2e} of the limit), max relative {rel:.2e} (floor 1 % of the limit)")
    assert frac < FLOAT_MAX_FRAC

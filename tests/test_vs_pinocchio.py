"""The generated C against Pinocchio's numeric algorithms (double precision)."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import UR5_URDF, pin_model, rng
from reference import PinReference, rel_err, sample_configurations

N_CONFIGS = 120
TOL = 1e-9


def _reference(robot, model):
    R_ref = np.array(robot.manifest["R_ref"]).reshape(3, 3)
    return PinReference(model, robot.manifest["tip"], R_ref, robot.manifest["joint_params"])


def _compare(robot, ref, n=N_CONFIGS, seed=1):
    gen = rng(seed)
    worst = {}
    for q in sample_configurations(ref, n, gen):
        qd = gen.normal(0.0, 1.0, 6)
        tau = gen.normal(0.0, 20.0, 6)
        p, R = robot.pose(q)
        p_ref, R_ref = ref.placement(q)
        pairs = {
            "M": (robot.M(q), ref.M(q)),
            "C": (robot.C(q, qd), ref.C(q, qd)),
            "C_qd": (robot.C(q, qd) @ qd, ref.Cqd(q, qd)),
            "g": (robot.g(q), ref.g(q)),
            "fk_p": (p, p_ref),
            "fk_R": (R, R_ref),
            "fk_x": (robot.fk(q), ref.x(q)),
            "J_basic": (robot.J_basic(q), ref.J_basic(q)),
            "J": (robot.J(q), ref.J_analytic(q)),
            "Jdot_qd_basic": (robot.call("Jdot_qd_basic", q, qd), ref.Jdot_basic(q, qd) @ qd),
            "Jdot_qd": (robot.Jdot_qd(q, qd), ref.Jdot_qd_analytic(q, qd)),
            "friction": (robot.friction(qd), ref.friction(qd)),
            "fd": (robot.fd(q, qd, tau), ref.fd(q, qd, tau)),
        }
        for key, (a, b) in pairs.items():
            worst[key] = max(worst.get(key, 0.0), rel_err(a, b))
    return worst


def test_puma_matches_pinocchio(puma, pin_puma):
    worst = _compare(puma, _reference(puma, pin_puma))
    bad = {k: v for k, v in worst.items() if not v <= TOL}
    assert not bad, f"relative error above {TOL}: {bad}"


def test_ur5_matches_pinocchio(ur5):
    model = pin_model(UR5_URDF, ur5.manifest["joint_params"]["armature"])
    worst = _compare(ur5, _reference(ur5, model), n=60, seed=2)
    bad = {k: v for k, v in worst.items() if not v <= TOL}
    assert not bad, f"relative error above {TOL}: {bad}"


def test_opspace_terms_match_definitions(puma, pin_puma):
    """(2)-(5) on the generated C against their definitions with numpy."""
    ref = _reference(puma, pin_puma)
    gen = rng(3)
    for q in sample_configurations(ref, 30, gen):
        qd, xd = gen.normal(size=6), gen.normal(size=6)
        J = ref.J_analytic(q)
        Jinv = np.linalg.inv(J)
        M = ref.M(q)
        Mx = Jinv.T @ M @ Jinv
        assert rel_err(puma.Mx(q), Mx) <= 1e-9
        assert rel_err(puma.gx(q), Jinv.T @ ref.g(q)) <= 1e-9
        assert rel_err(puma.fx(q, qd), Jinv.T @ ref.friction(qd)) <= 1e-9
        qx = Jinv @ xd
        Jdot = puma.call("Jdot", q, qx)
        Bx = (Jinv.T @ ref.C(q, qx) - Mx @ Jdot) @ Jinv
        assert rel_err(puma.Bx(q, xd), Bx) <= 1e-8
        # B_x xd + Mx xdd reproduces J^-T (M qdd + C qd): (1) at qdd with xdd = J qdd + Jdot qd
        qdd = gen.normal(size=6)
        xdd = J @ qdd + Jdot @ qx
        lhs = puma.Mx(q) @ xdd + puma.Bx(q, xd) @ xd
        assert rel_err(lhs, Jinv.T @ (M @ qdd + ref.Cqd(q, qx))) <= 1e-8


@pytest.mark.parametrize("name", ["M", "Mx", "Mx_basic"])
def test_inertias_symmetric(puma, pin_puma, name):
    ref = _reference(puma, pin_puma)
    for q in sample_configurations(ref, 10, rng(4)):
        A = puma.call(name, q)
        assert np.array_equal(A, A.T)

"""Numpy/Pinocchio reference evaluations, independent of the generated C."""

from __future__ import annotations

import numpy as np
import pinocchio as pin


def rel_err(a, b) -> float:
    """max |a - b| / max(max |b|, 1e-12): relative to the reference's scale."""
    a, b = np.asarray(a), np.asarray(b)
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1e-12))


def euler_zyx(R: np.ndarray) -> np.ndarray:
    """(roll, pitch, yaw) with R = Rz(yaw) Ry(pitch) Rx(roll)."""
    return np.array([
        np.arctan2(R[2, 1], R[2, 2]),
        np.arctan2(-R[2, 0], np.hypot(R[2, 1], R[2, 2])),
        np.arctan2(R[1, 0], R[0, 0]),
    ])


def euler_rate_map(phi: np.ndarray) -> np.ndarray:
    """E with omega = E (roll, pitch, yaw)^dot, omega in the reference frame."""
    _, th, ps = phi
    return np.array([
        [np.cos(ps) * np.cos(th), -np.sin(ps), 0.0],
        [np.sin(ps) * np.cos(th), np.cos(ps), 0.0],
        [-np.sin(th), 0.0, 1.0],
    ])


def euler_rate_map_dot(phi: np.ndarray, phid: np.ndarray) -> np.ndarray:
    _, th, ps = phi
    _, thd, psd = phid
    c1 = [-np.sin(ps) * np.cos(th) * psd - np.cos(ps) * np.sin(th) * thd,
          np.cos(ps) * np.cos(th) * psd - np.sin(ps) * np.sin(th) * thd,
          -np.cos(th) * thd]
    c2 = [-np.cos(ps) * psd, -np.sin(ps) * psd, 0.0]
    return np.array([c1, c2, [0.0, 0.0, 0.0]]).T


class PinReference:
    """Pinocchio numeric terms of one model and tip frame."""

    def __init__(self, model: pin.Model, tip: str, R_ref: np.ndarray, params: dict):
        self.model, self.data = model, model.createData()
        self.fid = model.getFrameId(tip)
        self.R_ref = R_ref
        self.params = {k: np.asarray(v) for k, v in params.items()}

    def friction(self, qd):
        p = self.params
        return p["viscous"] * qd + (p["coulomb"] + p["stiction"] * np.exp(-p["stribeck"] * qd**2)) * np.sign(qd)

    def M(self, q):
        pin.crba(self.model, self.data, q)
        return np.triu(self.data.M) + np.triu(self.data.M, 1).T

    def C(self, q, qd):
        return pin.computeCoriolisMatrix(self.model, self.data, q, qd).copy()

    def Cqd(self, q, qd):
        return pin.nonLinearEffects(self.model, self.data, q, qd) - self.g(q)

    def g(self, q):
        return pin.computeGeneralizedGravity(self.model, self.data, q).copy()

    def fd(self, q, qd, tau):
        return pin.aba(self.model, self.data, q, qd, tau - self.friction(qd)).copy()

    def placement(self, q):
        pin.framesForwardKinematics(self.model, self.data, q)
        oMf = self.data.oMf[self.fid]
        return oMf.translation.copy(), oMf.rotation.copy()

    def J_basic(self, q):
        pin.computeJointJacobians(self.model, self.data, q)
        pin.updateFramePlacements(self.model, self.data)
        return pin.getFrameJacobian(self.model, self.data, self.fid, pin.LOCAL_WORLD_ALIGNED).copy()

    def Jdot_basic(self, q, qd):
        pin.computeJointJacobiansTimeVariation(self.model, self.data, q, qd)
        pin.updateFramePlacements(self.model, self.data)
        return pin.getFrameJacobianTimeVariation(self.model, self.data, self.fid, pin.LOCAL_WORLD_ALIGNED).copy()

    def x(self, q):
        p, R = self.placement(q)
        return np.concatenate([p, euler_zyx(self.R_ref.T @ R)])

    def J_analytic(self, q):
        """J_a = blockdiag(I, E^-1 R_ref^T) J_basic."""
        phi = self.x(q)[3:]
        T = np.eye(6)
        T[3:, 3:] = np.linalg.solve(euler_rate_map(phi), self.R_ref.T)
        return T @ self.J_basic(q)

    def Jdot_qd_analytic(self, q, qd):
        """d/dt (J_a qd) at qdd = 0, from omega_dot = E phi_dd + E_dot phi_d."""
        phi = self.x(q)[3:]
        Jb = self.J_basic(q)
        acc = self.Jdot_basic(q, qd) @ qd
        E = euler_rate_map(phi)
        phid = np.linalg.solve(E, self.R_ref.T @ (Jb[3:] @ qd))
        phidd = np.linalg.solve(E, self.R_ref.T @ acc[3:] - euler_rate_map_dot(phi, phid) @ phid)
        return np.concatenate([acc[:3], phidd])


def sample_configurations(ref: PinReference, n: int, rng, cond_max: float = 50.0, pitch_max: float = 1.2):
    """n joint configurations within limits, away from singularities.

    Rejects cond(J_basic) > cond_max and |pitch| > pitch_max [rad] (the
    Euler coordinates' singularity).
    """
    lo, hi = ref.model.lowerPositionLimit, ref.model.upperPositionLimit
    lo, hi = np.maximum(lo, -np.pi), np.minimum(hi, np.pi)
    out = []
    while len(out) < n:
        q = rng.uniform(lo, hi)
        if np.linalg.cond(ref.J_basic(q)) > cond_max or abs(ref.x(q)[4]) > pitch_max:
            continue
        out.append(q)
    return out

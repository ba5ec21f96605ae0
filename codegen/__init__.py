"""Symbolic model -> C: URDF checks, the Pinocchio bridge, the operational-space
terms and their emission. Nothing here imports the runtime or verification."""

from __future__ import annotations

import re
import warnings
from pathlib import Path

import numpy as np

from nnosc.codegen import baselines, bridge, cmake, controller, embed, emit, opspace, urdf
from nnosc.errors import ModelError, ModelWarning

PUMA560_URDF = Path(__file__).parent / "robots" / "puma560" / "puma560.urdf"
PUMA560_TIP = "flange"
# The Robotics Toolbox's nominal PUMA pose "qn" [rad]: its tip orientation is
# the PUMA's default task reference, so tasks near it sit at phi = 0.
PUMA560_QREF = (0.0, np.pi / 4, -np.pi, 0.0, np.pi / 4, 0.0)


def generate(
    urdf_path: str | Path = PUMA560_URDF,
    tip: str = PUMA560_TIP,
    out_dir: str | Path = "generated",
    name: str | None = None,
    R_ref: np.ndarray | None = None,
    q_ref: np.ndarray | None = None,
    layout: controller.NNLayout | None = None,
    strict: bool = False,
) -> Path:
    """Generate the C model of a 6-dof arm; return the folder written.

    Parameters
    ----------
    urdf_path : URDF of the arm (default: the shipped PUMA 560).
    tip : tip frame (a URDF link).
    out_dir : parent folder; the robot goes to ``out_dir/<name>``.
    name : robot name and C prefix (default: the URDF's robot name).
    R_ref : (3, 3) task reference orientation in the world frame.
    q_ref : joint configuration [rad] whose tip orientation is R_ref, used when
        R_ref is not given (default: PUMA560_QREF for the shipped PUMA, else
        zeros).
    layout : neural-network sizes of the controller (default: NNLayout()).
    strict : physical inconsistencies of the URDF (impossible inertias,
        unordered limits) are an error instead of a :class:`ModelWarning`.
    """
    desc = urdf.read(urdf_path, tip)
    for problem in desc.problems:
        if strict:
            more = f" (and {len(desc.problems) - 1} more)" if len(desc.problems) > 1 else ""
            raise ModelError(f"{problem}{more}; generate without --strict to accept it")
        warnings.warn(problem, ModelWarning, stacklevel=2)
    name = _c_name(name or desc.name)
    prims = bridge.joint_space(desc.path, desc.tip, desc.params.armature)
    if R_ref is None:
        if q_ref is None:
            q_ref = PUMA560_QREF if desc.path == PUMA560_URDF.resolve() else np.zeros(len(desc.joints))
        R_ref = np.array(prims["pose"](np.asarray(q_ref, dtype=float))[1])
    R_ref = _rotation(R_ref)
    terms = opspace.build(prims, desc.params, R_ref)
    model = {t.name: t.function("") for t in terms}
    layout = layout or controller.NNLayout(n=len(desc.joints))
    terms += controller.build(model["fk"], model["J"], layout)
    terms += baselines.build(model, n=len(desc.joints))
    meta = {
        "urdf_sha256": desc.sha256,
        "tip": desc.tip,
        "joints": list(desc.joints),
        "R_ref": [float(v) for v in R_ref.ravel()],
        "nn_layout": layout.as_dict(),
        "tune_names": list(controller.TUNE_NAMES),
        "joint_params": {k: [float(v) for v in getattr(desc.params, k)] for k in
                         ("armature", "viscous", "coulomb", "stiction", "stribeck")},
    }
    return emit.emit(name, terms, out_dir, meta, extras=_library)


def _library(manifest: dict) -> tuple[dict, dict[str, str]]:
    """The controller library and the CMake package, from the emitted functions."""
    section = embed.manifest_section(manifest)
    files = embed.sources(manifest)
    from nnosc import __version__

    files["CMakeLists.txt"] = cmake.cmakelists(manifest["robot"], section["libraries"], __version__)
    return {"control": section}, files


def _rotation(R) -> np.ndarray:
    R = np.asarray(R, dtype=float)
    if R.shape != (3, 3) or not np.allclose(R.T @ R, np.eye(3), atol=1e-9) or np.linalg.det(R) < 0:
        raise ModelError("R_ref is not a 3x3 rotation matrix")
    # Round to 12 digits: the reference enters the C as literals, and the same
    # inputs must give the same bytes on every libm.
    return np.round(R, 12)


def _c_name(name: str) -> str:
    """A valid lower-case C identifier from a robot name."""
    c = re.sub(r"[^0-9a-zA-Z_]", "_", name).lower()
    if not c or c[0].isdigit():
        raise ModelError(f"robot name '{name}' cannot be made a C identifier; pass --name")
    return c

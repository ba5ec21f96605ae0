"""Reading and checking a URDF before it reaches Pinocchio.

Pinocchio's parser reports most problems as a generic "not a valid URDF";
this module finds them first and names them. It also reads the joint
parameters nnosc needs that URDF does not standardize:

``<dynamics damping="..." friction="..."/>`` (standard URDF)
    viscous friction tau_vis [N m s/rad] and Coulomb friction tau_cou [N m]
    of (6), referred to the joint side.
``<nnosc:joint armature="..." stiction="..." stribeck="..."/>``
    rotor inertia reflected to the joint, J_m G^2 [kg m^2]; stiction
    tau_sti [N m]; Stribeck decay tau_dec [s^2/rad^2] of (6). The element
    lives in the namespace ``urn:nnosc:urdf``; other parsers ignore it.

Missing values are zero.
"""

from __future__ import annotations

import dataclasses
import hashlib
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from nnosc.codegen import consistency
from nnosc.errors import ModelError

NNOSC_NS = "urn:nnosc:urdf"
SUPPORTED_JOINTS = ("revolute", "prismatic")
MOVING_JOINTS = ("revolute", "prismatic", "continuous", "floating", "planar")
REQUIRED_DOF = 6


@dataclasses.dataclass(frozen=True)
class JointParams:
    """Per-joint drive parameters, each an array of length n (joint order)."""

    armature: np.ndarray  # [kg m^2], reflected rotor inertia J_m G^2
    viscous: np.ndarray  # [N m s/rad], tau_vis of (6)
    coulomb: np.ndarray  # [N m], tau_cou of (6)
    stiction: np.ndarray  # [N m], tau_sti of (6)
    stribeck: np.ndarray  # [s^2/rad^2], tau_dec of (6)


@dataclasses.dataclass(frozen=True)
class RobotDescription:
    """What nnosc reads from a URDF: the moving chain and its parameters."""

    name: str
    path: Path
    sha256: str
    tip: str
    joints: tuple[str, ...]  # moving joints, root to tip
    params: JointParams
    problems: tuple[str, ...] = ()  # physical inconsistencies (consistency.problems)


def _float(elem: ET.Element, attr: str, where: str) -> float:
    raw = elem.get(attr)
    if raw is None:
        return 0.0
    try:
        return float(raw)
    except ValueError:
        raise ModelError(f"{where}: attribute {attr}='{raw}' is not a number") from None


def read(path: str | Path, tip: str) -> RobotDescription:
    """Parse and check a URDF for code generation.

    Parameters
    ----------
    path : path to the URDF file.
    tip : name of the tip frame, a link of the URDF.

    Raises
    ------
    ModelError
        If the file is missing or malformed, the tip is unknown, the chain to
        the tip does not have exactly 6 moving joints, or a joint type is
        not supported.
    """
    path = Path(path)
    if not path.is_file():
        raise ModelError(f"URDF not found: {path}")
    data = path.read_bytes()
    try:
        root = ET.fromstring(data)
    except ET.ParseError as exc:
        raise ModelError(f"malformed URDF {path}: {exc}") from None
    if root.tag != "robot":
        raise ModelError(f"malformed URDF {path}: root element is <{root.tag}>, not <robot>")
    name = root.get("name") or path.stem

    links = {link.get("name") for link in root.findall("link")}
    joints = {}
    parent_of = {}  # child link -> joint element
    for j in root.findall("joint"):
        jname, jtype = j.get("name"), j.get("type")
        parent, child = j.find("parent"), j.find("child")
        if not jname or not jtype or parent is None or child is None:
            raise ModelError(f"malformed URDF {path}: a <joint> lacks name, type, parent or child")
        joints[jname] = j
        parent_of[child.get("link")] = j

    if tip not in links:
        raise ModelError(f"unknown tip frame '{tip}' (not a link of {path.name})")

    chain = []
    link = tip
    while link in parent_of:
        j = parent_of[link]
        chain.append(j)
        link = j.find("parent").get("link")
        if len(chain) > len(joints):
            raise ModelError(f"malformed URDF {path}: the kinematic tree has a loop")
    chain.reverse()

    for j in joints.values():
        if j.get("type") in MOVING_JOINTS and j.get("type") not in SUPPORTED_JOINTS:
            raise ModelError(
                f"joint '{j.get('name')}' has unsupported type '{j.get('type')}'"
                f" (supported: {', '.join(SUPPORTED_JOINTS)})"
            )
    moving_all = [j for j in joints.values() if j.get("type") in SUPPORTED_JOINTS]
    moving = [j for j in chain if j.get("type") in SUPPORTED_JOINTS]
    if len(moving_all) != REQUIRED_DOF:
        raise ModelError(f"the model has {len(moving_all)} dof; nnosc needs a {REQUIRED_DOF}-dof arm")
    if len(moving) != REQUIRED_DOF:
        raise ModelError(
            f"the chain to '{tip}' has {len(moving)} moving joints; nnosc needs {REQUIRED_DOF}"
        )

    return RobotDescription(
        name=name,
        path=path.resolve(),
        sha256=hashlib.sha256(data).hexdigest(),
        tip=tip,
        joints=tuple(j.get("name") for j in moving),
        params=_params(moving),
        problems=tuple(consistency.problems(root)),
    )


def _params(moving: list[ET.Element]) -> JointParams:
    cols = {k: [] for k in ("armature", "viscous", "coulomb", "stiction", "stribeck")}
    for j in moving:
        where = f"joint '{j.get('name')}'"
        dyn = j.find("dynamics")
        ext = j.find(f"{{{NNOSC_NS}}}joint")
        cols["viscous"].append(_float(dyn, "damping", where) if dyn is not None else 0.0)
        cols["coulomb"].append(_float(dyn, "friction", where) if dyn is not None else 0.0)
        for key in ("armature", "stiction", "stribeck"):
            cols[key].append(_float(ext, key, where) if ext is not None else 0.0)
    for key, values in cols.items():
        if any(v < 0 for v in values):
            raise ModelError(f"negative {key} in the joint parameters: {values}")
    return JointParams(**{k: np.array(v, dtype=float) for k, v in cols.items()})

"""Physical consistency of a URDF's inertias and joint limits.

A rigid body's inertia about its centre of mass is positive semidefinite and
its principal moments satisfy the triangle inequality I_a + I_b >= I_c (each
is an integral of a sum of two squared coordinates); a body with inertia has
mass. Joint limits are ordered, effort and velocity limits positive. URDF
checks none of this, and published parameter tables do not always satisfy
it, so a violation is a warning (``nnosc generate --strict``: an error).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

TOL = 1e-9  # relative, on the principal moments


def _f(elem: ET.Element | None, attr: str, default: float = 0.0) -> float:
    if elem is None or elem.get(attr) is None:
        return default
    try:
        return float(elem.get(attr))
    except ValueError:
        return float("nan")


def _fmt(values) -> str:
    return "(" + ", ".join(f"{v:.4g}" for v in values) + ")"


def link_problems(link: ET.Element) -> list[str]:
    """What is physically impossible about one <link>'s <inertial>."""
    name = link.get("name")
    inertial = link.find("inertial")
    if inertial is None:
        return []
    mass = _f(inertial.find("mass"), "value")
    t = inertial.find("inertia")
    ixx, ixy, ixz, iyy, iyz, izz = (_f(t, k) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz"))
    I = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
    out = []
    if not np.all(np.isfinite(I)) or not np.isfinite(mass):
        return [f"link '{name}': mass or inertia is not a finite number"]
    if mass < 0:
        out.append(f"link '{name}': negative mass {mass:g} kg")
    if mass == 0 and np.any(I != 0):
        out.append(f"link '{name}': mass 0 but a non-zero inertia {_fmt(np.diag(I))} kg m^2")
    lam = np.linalg.eigvalsh(I)  # ascending
    scale = max(abs(lam).max(), 1e-300)
    if lam[0] < -TOL * scale:
        out.append(f"link '{name}': inertia not positive semidefinite, principal moments {_fmt(lam)} kg m^2")
    elif lam[0] + lam[1] < lam[2] * (1 - TOL):
        out.append(f"link '{name}': principal moments {_fmt(lam)} kg m^2 break the triangle inequality "
                   f"({lam[0]:.4g} + {lam[1]:.4g} < {lam[2]:.4g})")
    return out


def joint_problems(joint: ET.Element) -> list[str]:
    """Unordered or non-positive limits of one revolute or prismatic <joint>."""
    name, kind = joint.get("name"), joint.get("type")
    limit = joint.find("limit")
    if kind not in ("revolute", "prismatic") or limit is None:
        return []
    out = []
    lo, hi = _f(limit, "lower"), _f(limit, "upper")
    if not lo < hi:
        out.append(f"joint '{name}': lower limit {lo:g} is not below the upper limit {hi:g}")
    for attr in ("effort", "velocity"):
        v = _f(limit, attr, default=float("nan"))
        if not v > 0:
            out.append(f"joint '{name}': {attr} limit {limit.get(attr)!s} is not positive")
    return out


def problems(root: ET.Element) -> list[str]:
    """Every violation in a parsed URDF, links first, in file order."""
    out = []
    for link in root.findall("link"):
        out += link_problems(link)
    for joint in root.findall("joint"):
        out += joint_problems(joint)
    return out

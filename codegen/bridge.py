"""Joint-space symbolic model from Pinocchio's C++ CasADi interface.

The pip ``pin`` wheel has no ``pinocchio.casadi`` Python module, so nnosc
ships a small C++ program, ``nnosc-bridge`` (built by ``pip install``), that
runs Pinocchio's templated algorithms on ``casadi::SX`` and saves the results
as serialized CasADi Functions. This module runs it and loads them back.

Functions returned (all SX, joint order of the URDF chain):

=============  =====================  ==========================================
name           inputs                 outputs
=============  =====================  ==========================================
pose           q [rad]                p [m] (3), R (3x3): tip placement in world
J_basic        q                      J (6xn): [v; omega] at the tip, world axes
Jdot_basic     q, qd [rad/s]          dJ/dt (6xn), same convention
M              q                      M (nxn) [kg m^2], CRBA with armature
C              q, qd                  C (nxn), Pinocchio's Coriolis matrix
g              q                      g (n) [N m]
nle            q, qd                  C qd + g (n) [N m]
aba            q, qd, tau [N m]       qdd (n) [rad/s^2], ABA with armature
=============  =====================  ==========================================
"""

from __future__ import annotations

import importlib.metadata
import importlib.util
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import casadi as ca
import numpy as np

from nnosc.errors import BridgeError, ModelError

PRIMITIVES = ("pose", "J_basic", "Jdot_basic", "M", "C", "g", "nle", "aba")


def executable() -> Path:
    """Path of the installed ``nnosc-bridge`` (``$NNOSC_BRIDGE`` overrides)."""
    override = os.environ.get("NNOSC_BRIDGE")
    if override:
        return Path(override)
    import nnosc

    here = Path(nnosc.__file__).parent / "bin" / "nnosc-bridge"
    if here.is_file():
        return here
    # A source checkout uses the bridge of the installed distribution.
    try:
        return Path(importlib.metadata.distribution("nnosc").locate_file("nnosc/bin/nnosc-bridge"))
    except importlib.metadata.PackageNotFoundError:
        return here


def _library_path() -> str:
    """Folders holding libcasadi and libpinocchio, for the bridge's loader."""
    casadi_dir = Path(importlib.util.find_spec("casadi").submodule_search_locations[0])
    cmeel_lib = casadi_dir.parent / "cmeel.prefix" / "lib"
    paths = [str(casadi_dir), str(cmeel_lib)]
    if os.environ.get("LD_LIBRARY_PATH"):
        paths.append(os.environ["LD_LIBRARY_PATH"])
    return os.pathsep.join(paths)


def joint_space(urdf: str | Path, tip: str, armature: np.ndarray) -> dict[str, ca.Function]:
    """Run the bridge on a URDF and load its CasADi Functions.

    Parameters
    ----------
    urdf : path to the URDF.
    tip : tip frame name.
    armature : reflected rotor inertia per joint [kg m^2], added to M's diagonal.

    Returns
    -------
    dict mapping each name of :data:`PRIMITIVES` to its ``casadi.Function``.
    """
    exe = executable()
    if not exe.is_file():
        raise BridgeError(f"nnosc-bridge not found at {exe}; reinstall nnosc with 'pip install .'")
    tmp = Path(tempfile.mkdtemp(prefix="nnosc-bridge-"))
    try:
        args = [str(exe), str(urdf), tip, str(tmp), ",".join(repr(float(a)) for a in armature)]
        env = dict(os.environ, LD_LIBRARY_PATH=_library_path())
        proc = subprocess.run(args, capture_output=True, text=True, env=env, check=False)
        if proc.returncode != 0:
            # The bridge reports its own errors on one "error: " line; anything
            # else (a crash, a missing library) is the bridge's failure.
            lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("error: ")]
            if lines:
                raise ModelError(lines[-1][len("error: "):])
            last = (proc.stderr.strip().splitlines() or [f"exit status {proc.returncode}"])[-1]
            raise BridgeError(f"nnosc-bridge failed: {last}")
        return {name: ca.Function.load(str(tmp / f"{name}.casadi")) for name in PRIMITIVES}
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

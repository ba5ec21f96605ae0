"""A Python view of a generated robot, evaluating its compiled C.

>>> import nnosc
>>> puma = nnosc.load("puma560")
>>> puma.Mx(q)          # (6, 6) operational-space inertia (2)

Each generated function is also reachable by name, e.g.
``puma.call("Bx_jac_q", q, xd)``. Inputs are numpy-compatible arrays of the
documented shape; outputs are new float64 arrays. Nothing here goes through
CasADi: calls run the same C a real-time controller links.
"""

from __future__ import annotations

import ctypes
import json
from pathlib import Path

import numpy as np

from nnosc.errors import ModelError, ShapeError
from nnosc.runtime import build

_REAL_P = ctypes.POINTER(ctypes.c_double)
# Jacobians: long straight-line functions (the largest, 2 MB of C, compiles in
# 57 s at -O2 and 250 s at -O1, 7.5 s at -O0), used by verification and tests,
# not by a control step: compiled on first use, without optimization.
JAC_FLAGS = ("-std=c99", "-O0", "-fPIC")
_SIG = [
    ctypes.POINTER(_REAL_P),
    ctypes.POINTER(_REAL_P),
    ctypes.POINTER(ctypes.c_longlong),
    _REAL_P,
    ctypes.c_int,
]


def generated_folder(robot: str | Path) -> Path:
    """Folder of a generated robot: a path, or a name shipped with nnosc."""
    p = Path(robot)
    if (p / "manifest.json").is_file():
        return p
    shipped = Path(__file__).resolve().parent.parent / "generated" / str(robot)
    if (shipped / "manifest.json").is_file():
        return shipped
    raise ModelError(f"no generated robot '{robot}' (neither a folder with manifest.json nor a shipped name)")


class _CFunction:
    """One generated C function with caller-owned work arrays."""

    def __init__(self, lib: ctypes.CDLL, info: dict):
        self.name = info["name"]
        self.info = info
        self._f = getattr(lib, self.name)
        self._f.argtypes = _SIG
        self._f.restype = ctypes.c_int
        work = info["work"]
        self._arg = (_REAL_P * work["sz_arg"])()
        self._res = (_REAL_P * work["sz_res"])()
        self._iw = (ctypes.c_longlong * max(work["sz_iw"], 1))()
        self._w = (ctypes.c_double * max(work["sz_w"], 1))()
        self.in_shapes = [tuple(a["shape"]) for a in info["inputs"]]
        self.out_shapes = [tuple(a["shape"]) for a in info["outputs"]]

    def __call__(self, *args):
        if len(args) != len(self.in_shapes):
            raise ShapeError(f"{self.name} takes {len(self.in_shapes)} inputs, got {len(args)}")
        keep = []
        for i, (a, shape) in enumerate(zip(args, self.in_shapes)):
            arr = np.asarray(a, dtype=np.float64)
            want = shape if shape[1] != 1 else (shape[0],)
            if arr.shape != want and not (shape[1] == 1 and arr.shape == shape):
                name = self.info["inputs"][i]["name"]
                raise ShapeError(f"{self.name}: input '{name}' must have shape {want}, got {arr.shape}")
            arr = np.asfortranarray(arr)
            keep.append(arr)
            self._arg[i] = arr.ctypes.data_as(_REAL_P)
        outs = [np.zeros(s, dtype=np.float64, order="F") for s in self.out_shapes]
        for i, o in enumerate(outs):
            self._res[i] = o.ctypes.data_as(_REAL_P)
        status = self._f(self._arg, self._res, self._iw, self._w, 0)
        if status != 0:
            raise RuntimeError(f"{self.name} returned {status}")
        outs = [o[:, 0] if s[1] == 1 else o for o, s in zip(outs, self.out_shapes)]
        return outs[0] if len(outs) == 1 else tuple(outs)


class Robot:
    """A generated robot model loaded from its C code.

    Attributes
    ----------
    name : robot name (C prefix without the trailing underscore).
    folder : the generated folder.
    manifest : its ``manifest.json`` as a dict.
    nq : number of joints.
    functions : names of all generated functions, without the prefix.
    """

    def __init__(self, folder: str | Path, flags: tuple[str, ...] = build.DEFAULT_FLAGS):
        self.folder = Path(folder)
        self.manifest = json.loads((self.folder / "manifest.json").read_text())
        self.name = self.manifest["robot"]
        self.nq = len(self.manifest["joints"])
        self._prefix = self.manifest["prefix"]
        self._infos = {info["name"][len(self._prefix):]: info for info in self.manifest["functions"]}
        # The Jacobians are compiled on first use, one file each (see JAC_FLAGS);
        # everything else, the controllers included, now.
        self._lazy = {n: i["source"] for n, i in self._infos.items() if "_jac_" in n and "source" in i}
        base = None
        if self._lazy:
            base = tuple(sorted({p.name for p in self.folder.glob("*.c")} - set(self._lazy.values())))
        self._lib = ctypes.CDLL(str(build.shared_library(self.folder, flags, only=base)))
        self._libs = {}
        self._fns = {n: _CFunction(self._lib, i) for n, i in self._infos.items() if n not in self._lazy}
        self.functions = tuple(self._infos)

    def _fn(self, name: str) -> "_CFunction":
        if name not in self._infos:
            raise ModelError(f"{self.name} has no generated function '{name}'")
        if name not in self._fns:
            src = self._lazy[name]
            lib = ctypes.CDLL(str(build.shared_library(self.folder, JAC_FLAGS, only=(src,),
                                                       name=Path(src).stem)))
            self._libs[name] = lib
            self._fns[name] = _CFunction(lib, self._infos[name])
        return self._fns[name]

    def call(self, name: str, *args):
        """Evaluate the generated function ``<prefix><name>``."""
        return self._fn(name)(*args)

    def info(self, name: str) -> dict:
        """Manifest entry of ``<prefix><name>``: inputs, outputs, work sizes."""
        try:
            return self._infos[name]
        except KeyError:
            raise ModelError(f"{self.name} has no generated function '{name}'") from None

    def address(self, name: str) -> int:
        """Address of the C function ``<prefix><name>``, for C callers (the core)."""
        self._fn(name)
        lib = self._libs.get(name, self._lib)
        return ctypes.cast(getattr(lib, self._prefix + name), ctypes.c_void_p).value

    def fk(self, q):
        """Operational coordinates x = (p [m], roll, pitch, yaw [rad]), shape (6,)."""
        return self.call("fk", q)

    def pose(self, q):
        """Tip position p [m] (3,) and rotation R (3, 3) in the world frame."""
        return self.call("pose", q)

    def J(self, q):
        """Analytic Jacobian dx/dq, (6, 6)."""
        return self.call("J", q)

    def J_basic(self, q):
        """Basic Jacobian qd -> tip twist (v, omega), world axes, (6, 6)."""
        return self.call("J_basic", q)

    def Jdot_qd(self, q, qd):
        """Jdot_a(q, qd) qd [m/s^2, rad/s^2], (6,)."""
        return self.call("Jdot_qd", q, qd)

    def M(self, q):
        """Joint-space inertia with armature [kg m^2], (6, 6)."""
        return self.call("M", q)

    def C(self, q, qd):
        """Christoffel-form Coriolis matrix B(q, qd), (6, 6)."""
        return self.call("C", q, qd)

    def g(self, q):
        """Gravity torque [N m], (6,)."""
        return self.call("g", q)

    def friction(self, qd):
        """Joint friction tau_f(qd) of (6) [N m], (6,)."""
        return self.call("friction", qd)

    def Mx(self, q):
        """Operational-space inertia (2), (6, 6)."""
        return self.call("Mx", q)

    def Bx(self, q, xd):
        """Operational-space Coriolis matrix B_x(q, xd) (14), (6, 6)."""
        return self.call("Bx", q, xd)

    def gx(self, q):
        """Operational-space gravity (4) [N, N m], (6,)."""
        return self.call("gx", q)

    def fx(self, q, qd):
        """Operational-space friction (5) [N, N m], (6,)."""
        return self.call("fx", q, qd)

    def fd(self, q, qd, tau):
        """Forward dynamics with armature and friction: qdd [rad/s^2], (6,)."""
        return self.call("fd", q, qd, tau)

    def __repr__(self) -> str:
        return f"Robot({self.name!r}, {len(self.functions)} functions, folder={str(self.folder)!r})"


def load(robot: str | Path = "puma560", flags: tuple[str, ...] = build.DEFAULT_FLAGS) -> Robot:
    """Load a generated robot by shipped name or folder path, compiling on first use."""
    return Robot(generated_folder(robot), flags)

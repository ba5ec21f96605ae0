"""A generated controller, stepped from Python through its C library.

>>> import nnosc
>>> ctrl = nnosc.Controller("puma560", "nn")      # shipped config's gains
>>> ctrl.reset(q_m0)
>>> tau = ctrl.step(q_m, ref)                      # the C of <robot>_nn_step

The same ``<robot>_<kind>_init/reset/step`` a firmware links, with its
params and context structs built from the robot's manifest, so a plant loop
or a robot driver written in Python runs the deployed code.
"""

from __future__ import annotations

import ctypes
from pathlib import Path

import numpy as np

from nnosc.errors import NnoscError, ShapeError
from nnosc.runtime import build
from nnosc.runtime import config as config_mod
from nnosc.runtime import params as params_mod
from nnosc.runtime.cstruct import fill, structure
from nnosc.runtime.robot import Robot, load

KINDS = ("nn", "id", "pd")
class ControllerError(NnoscError):
    """A controller call returned an error status; the torque it wrote is zero."""

    def __init__(self, message: str, status: int):
        super().__init__(message)
        self.status = status


def _float_library(robot: Robot) -> ctypes.CDLL:
    """The robot's controllers (not its model) compiled with casadi_real = float."""
    libs = robot.manifest["control"]["libraries"]
    only = tuple(s for k in ("common", "nn", "id", "pd") for s in libs[k])
    flags = (*build.DEFAULT_FLAGS, "-Dcasadi_real=float")
    return ctypes.CDLL(str(build.shared_library(robot.folder, flags, only=only, name=f"{robot.name}-ctrl-float")))


class Controller:
    """One generated controller with its own context.

    Parameters
    ----------
    robot : a loaded :class:`~nnosc.runtime.robot.Robot`, or a shipped name or folder.
    kind : "nn" (neuro-adaptive with observer), "id" or "pd".
    config : a config dict, a TOML path, or None for the shipped one; gives
        the gains, limits, sample time and initial weights.
    values : optional overrides of params fields, e.g. ``{"w0": w}``.
    precision : "double", or "float": the controller library compiled with
        casadi_real = float (as on a microcontroller with a single-precision
        FPU); inputs are rounded to float, torques returned as float64.
    """

    def __init__(self, robot: Robot | str | Path = "puma560", kind: str = "nn", config=None,
                 values: dict | None = None, precision: str = "double"):
        if kind not in KINDS:
            raise NnoscError(f"unknown controller '{kind}' (choose from {', '.join(KINDS)})")
        if precision not in ("double", "float"):
            raise NnoscError(f"precision must be 'double' or 'float', not '{precision}'")
        self.robot = robot if isinstance(robot, Robot) else load(robot)
        self.kind = kind
        cfg = config if isinstance(config, dict) else config_mod.load(config)
        section = self.robot.manifest["control"]
        structs = section["structs"]
        self._status_names = {v: k for k, v in section["status"].items()}
        self.precision = precision
        real = ctypes.c_double if precision == "double" else ctypes.c_float
        self._dtype = np.float64 if precision == "double" else np.float32
        self.params = fill(structure(f"{kind}_params", structs[f"{kind}_params"], real)(),
                           {**params_mod.values(self.robot, cfg, kind), **(values or {})})
        self._ctx = structure(f"{kind}_ctx", structs[f"{kind}_ctx"], real)()
        self._work = {f[0] for f in structs[f"{kind}_ctx"] if f[3]}
        self.n = self.robot.nq
        self.nref = section["sizes"]["nref"]
        prefix = self.robot.manifest["prefix"]
        lib = self.robot._lib if precision == "double" else _float_library(self.robot)
        P = ctypes.POINTER(real)
        self._P = P
        self._init = getattr(lib, f"{prefix}{kind}_init")
        self._reset = getattr(lib, f"{prefix}{kind}_reset")
        self._step = getattr(lib, f"{prefix}{kind}_step")
        for f, args in ((self._init, [ctypes.c_void_p, ctypes.c_void_p, P]), (self._reset, [ctypes.c_void_p, P]),
                        (self._step, [ctypes.c_void_p, P, P, P])):
            f.argtypes, f.restype = args, ctypes.c_int
        if kind == "nn":
            self._weights = getattr(lib, f"{prefix}nn_weights")
            self._weights.argtypes, self._weights.restype = [ctypes.c_void_p], P
            self._set_weights = getattr(lib, f"{prefix}nn_set_weights")
            self._set_weights.argtypes, self._set_weights.restype = [ctypes.c_void_p, P], ctypes.c_int
        self._tau = np.zeros(self.n, dtype=self._dtype)
        self._initialized = False

    def _check(self, status: int, what: str) -> None:
        if status:
            name = self._status_names.get(status, str(status))
            raise ControllerError(f"{self.robot.name}_{self.kind}_{what} returned {name}", status)

    def _vec(self, v, n: int, name: str) -> np.ndarray:
        arr = np.ascontiguousarray(v, dtype=self._dtype)
        if arr.shape != (n,):
            raise ShapeError(f"{name} must have shape ({n},), got {arr.shape}")
        return arr

    def reset(self, q_m0) -> None:
        """Start at rest at the encoder reading q_m0 [rad] (initial weights from params)."""
        q = self._vec(q_m0, self.n, "q_m0")
        P = self._P
        if not self._initialized:
            status = self._init(ctypes.byref(self._ctx), ctypes.byref(self.params), q.ctypes.data_as(P))
        else:
            status = self._reset(ctypes.byref(self._ctx), q.ctypes.data_as(P))
        self._check(status, "init" if not self._initialized else "reset")
        self._initialized = True

    def step(self, q_m, ref) -> np.ndarray:
        """Torque [N m] for one sample from the encoder angles q_m [rad] and the
        reference (x_d, xd_d, xdd_d); advances the controller state by params.h.

        Raises ControllerError (the C wrote zero torque and kept its state) on
        a NaN or inf in the inputs or the result.
        """
        if not self._initialized:
            raise NnoscError("call reset(q_m0) before step")
        q = self._vec(q_m, self.n, "q_m")
        r = self._vec(ref, self.nref, "ref")
        P = self._P
        status = self._step(ctypes.byref(self._ctx), q.ctypes.data_as(P), r.ctypes.data_as(P),
                            self._tau.ctypes.data_as(P))
        self._check(status, "step")
        return self._tau.astype(np.float64)

    @property
    def weights(self) -> np.ndarray:
        """Current weight estimates (NN), a copy."""
        if self.kind != "nn":
            raise NnoscError(f"the {self.kind} controller has no weights")
        nw = self.robot.manifest["control"]["sizes"]["nw"]
        return np.ctypeslib.as_array(self._weights(ctypes.byref(self._ctx)), (nw,)).astype(np.float64)

    def set_weights(self, w) -> None:
        """Replace the weight estimates (a warm start), after reset."""
        if self.kind != "nn":
            raise NnoscError(f"the {self.kind} controller has no weights")
        if not self._initialized:
            raise NnoscError("call reset(q_m0) before set_weights")
        arr = self._vec(w, self.robot.manifest["control"]["sizes"]["nw"], "w")
        self._check(self._set_weights(ctypes.byref(self._ctx), arr.ctypes.data_as(self._P)), "set_weights")

    @property
    def observer(self) -> np.ndarray:
        """Observer state (xhat, z, int e) (NN), a copy."""
        if self.kind != "nn":
            raise NnoscError(f"the {self.kind} controller has no observer")
        return np.array(self._ctx.obs[:], dtype=np.float64)

    def state(self) -> dict:
        """Everything the controller keeps between samples, as arrays (copies).

        Work arrays are left out; for the NN the weights are the current half
        of the weight buffers.
        """
        out = {}
        for name, ctype in self._ctx._fields_:
            if name in self._work or name == "params":
                continue
            if name == "w_buf":
                out["w"] = self.weights
            elif name == "cur":
                continue
            else:
                v = getattr(self._ctx, name)
                out[name] = np.array(v[:]) if hasattr(ctype, "_length_") else v
        return out

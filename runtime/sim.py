"""Python front of the C closed-loop core (``runtime/c/nnosc_sim.h``).

Builds the core and a robot's generated library (both cached by content),
fills the core's plain structs, allocates every buffer up front and returns
the log as numpy arrays. The loop itself runs in C.
"""

from __future__ import annotations

import ctypes
import dataclasses
from pathlib import Path

import numpy as np

from nnosc.errors import NnoscError
from nnosc.runtime import build
from nnosc.runtime.cstruct import fill, structure
from nnosc.runtime.robot import Robot

N = 6
NOBS = 18
NREF = 18
LOG_WIDTH = 52
CONTROLLERS = {"nn": 0, "id": 1, "pd": 2}
CORE_DIR = Path(__file__).parent / "c"

# Column slices of a log record (see nnosc_sim.h).
LOG = {
    "t": slice(0, 1), "q": slice(1, 7), "qd": slice(7, 13), "x": slice(13, 19), "x_d": slice(19, 25),
    "x_est": slice(25, 31), "xd_est": slice(31, 37), "tau": slice(37, 43), "w_norm": slice(43, 51),
    "saturated": slice(51, 52),
}
W_BLOCKS = ("W_M", "V_M", "W_B", "V_B", "W_g", "V_g", "W_f", "V_f")


class SimulationError(NnoscError):
    """The closed loop failed (non-finite values, bad arguments)."""

    def __init__(self, message: str, log: dict | None = None):
        super().__init__(message)
        self.log = log


def _core(robot: Robot) -> ctypes.CDLL:
    """The core compiled with the robot's generated C (controllers included)."""
    name = robot.name
    defines = (f"-DNNOSC_ROBOT={name}", f"-DNNOSC_ROBOT_UP={name.upper()}", f'-DNNOSC_CTRL_HEADER="{name}_ctrl.h"')
    libs = robot.manifest["control"]["libraries"]
    # The plant and the three controllers: nothing else of the model.
    only = tuple(sorted({s for k in ("common", "nn", "id", "pd") for s in libs[k]} | {robot.info("fd")["source"]}))
    path = build.shared_library(robot.folder, extra=((CORE_DIR / "nnosc_sim.c", defines),), name=f"{name}-sim",
                                only=only)
    lib = ctypes.CDLL(str(path))
    P, V, LL = ctypes.POINTER(ctypes.c_double), ctypes.c_void_p, ctypes.c_longlong
    for fn, args, res in (
        ("nnosc_sim_size", [], LL),
        ("nnosc_sim_init", [V, ctypes.c_int, V, P, ctypes.c_int, ctypes.c_int], ctypes.c_int),
        ("nnosc_sim_run", [V, P, LL, P, LL, ctypes.POINTER(LL), ctypes.POINTER(LL)], ctypes.c_int),
        ("nnosc_sim_time", [V], ctypes.c_double),
        ("nnosc_sim_plant", [V, P, P], None),
        ("nnosc_sim_controller_status", [V], ctypes.c_int),
        ("nnosc_sim_weights", [V], P),
    ):
        f = getattr(lib, fn)
        f.argtypes, f.restype = args, res
    return lib


@dataclasses.dataclass
class Setup:
    """Everything one run needs, as plain numbers."""

    controller: str
    q0: np.ndarray  # initial joint angles [rad], at rest
    ref: np.ndarray  # (steps, 18) reference per control period
    h: float  # control period [s]
    n_sub: int
    tau_max: np.ndarray
    enc_res: np.ndarray
    gain_nn: np.ndarray
    tune: np.ndarray
    gain_id: np.ndarray
    gain_pd: np.ndarray
    vel_filter_tc: float
    w0: np.ndarray  # initial NN weights
    log_every: int = 1
    freeze_after: float | None = None  # [s] NN: tuning rates zero from then on (None: never)


class Simulator:
    """The C core bound to one generated robot."""

    def __init__(self, robot: Robot):
        self.robot = robot
        self._core = _core(robot)
        self.nw = robot.manifest["nn_layout"]["size"]
        self._structs = robot.manifest["control"]["structs"]
        self._status = {v: k for k, v in robot.manifest["control"]["status"].items()}
        self._block = np.zeros(self._core.nnosc_sim_size(), dtype=np.uint8)

    def params(self, s: Setup) -> ctypes.Structure:
        """The controller's params struct for a setup."""
        vals = {"h": s.h, "tau_max": s.tau_max, "enc_res": s.enc_res}
        if s.controller == "nn":
            w0 = np.asarray(s.w0, dtype=float)
            if w0.shape != (self.nw,):
                raise SimulationError(f"initial weights must have {self.nw} entries, have {w0.size}")
            vals.update(gain=s.gain_nn, tune=s.tune, w0=w0)
        else:
            vals.update(gain=s.gain_id if s.controller == "id" else s.gain_pd, vel_filter_tc=s.vel_filter_tc)
        return fill(structure(f"{s.controller}_params", self._structs[f"{s.controller}_params"])(), vals)

    def run(self, s: Setup, progress=None) -> dict:
        """Run one closed loop; return the log as a dict of arrays.

        Raises
        ------
        SimulationError
            On NaN/inf or a controller error (with the log up to then in ``.log``).
        """
        P = ctypes.POINTER(ctypes.c_double)
        params = self.params(s)
        sim = self._block.ctypes.data_as(ctypes.c_void_p)
        q0 = np.ascontiguousarray(s.q0, dtype=np.float64)
        status = self._core.nnosc_sim_init(sim, CONTROLLERS[s.controller], ctypes.byref(params),
                                           q0.ctypes.data_as(P), int(s.n_sub), int(s.log_every))
        if status != 0:
            raise SimulationError(self._what(status, sim) + " at the start")
        ref = np.ascontiguousarray(s.ref, dtype=np.float64)
        steps = ref.shape[0]
        cap = (steps + s.log_every - 1) // s.log_every
        log = np.zeros((cap, LOG_WIDTH))
        # Chunks of whole log periods (about 1 s) so a caller can show progress.
        chunk = max(s.log_every, int(round(1.0 / s.h)) // s.log_every * s.log_every)
        k_freeze = freeze_step(s)
        k0, count = 0, 0
        while k0 < steps and status == 0:
            if k0 == k_freeze:
                params.tune[:] = [0.0] * len(params.tune)  # the context reads these params at each step
            n = min(chunk, steps - k0, (k_freeze - k0) if k_freeze > k0 else steps)
            done, got = ctypes.c_longlong(0), ctypes.c_longlong(0)
            status = self._core.nnosc_sim_run(sim, ref[k0:].ctypes.data_as(P), n, log[count:].ctypes.data_as(P),
                                              cap - count, ctypes.byref(done), ctypes.byref(got))
            k0 += done.value
            count += got.value
            if progress is not None:
                progress(k0, steps)
        out = split_log(log[:count])
        if s.controller == "nn":
            out["w_final"] = np.ctypeslib.as_array(self._core.nnosc_sim_weights(sim), (self.nw,)).copy()
        else:
            out["w_final"] = np.asarray(s.w0, dtype=float).copy()
        out["steps_done"] = k0
        if status != 0:
            q, qd = np.zeros(N), np.zeros(N)
            self._core.nnosc_sim_plant(sim, q.ctypes.data_as(P), qd.ctypes.data_as(P))
            t = self._core.nnosc_sim_time(sim)
            raise SimulationError(f"{self._what(status, sim)} at t = {t:.4f} s (step {k0}), "
                                  f"q = {np.round(q, 4).tolist()}", out)
        return out

    def _what(self, status: int, sim) -> str:
        if status == 4:
            c = self._core.nnosc_sim_controller_status(sim)
            name = self._status.get(c, str(c))
            what = {"ENONFINITE": "NaN or inf in the controller's result", "EINPUT": "NaN or inf in the controller's input"}
            return f"{what[name]} (its step returned {name})" if name in what else f"the controller returned {name}"
        return {1: "NaN or inf in the plant", 2: "bad arguments to the core",
                3: "a generated function failed"}.get(status, f"status {status}")


def freeze_step(s: Setup) -> int:
    """The first control period with zero tuning rates (-1: none)."""
    if s.controller != "nn" or s.freeze_after is None:
        return -1
    if not s.freeze_after >= 0:
        raise SimulationError(f"freeze_after must be a time >= 0 s, not {s.freeze_after}")
    return int(np.ceil(s.freeze_after / s.h - 1e-9))


def split_log(log: np.ndarray) -> dict:
    """Named columns of a raw log."""
    out = {k: log[:, sl] for k, sl in LOG.items()}
    out["t"] = out["t"][:, 0]
    out["saturated"] = out["saturated"][:, 0]
    return out

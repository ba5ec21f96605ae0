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


_FN = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p,
                       ctypes.c_int)


class _Fn(ctypes.Structure):
    _fields_ = [("f", ctypes.c_void_p), ("sz_arg", ctypes.c_longlong), ("sz_res", ctypes.c_longlong),
                ("sz_iw", ctypes.c_longlong), ("sz_w", ctypes.c_longlong)]


_ROBOT_FNS = ("fd", "fk", "nn_observer", "nn_observer_jac", "nn_control", "nn_tuning", "id_control", "pd_control")


class _Robot(ctypes.Structure):
    _fields_ = [("nw", ctypes.c_int), ("w_block", ctypes.c_longlong * 8)] + [(n, _Fn) for n in _ROBOT_FNS]


class _Config(ctypes.Structure):
    _fields_ = [
        ("controller", ctypes.c_int), ("n_sub", ctypes.c_int), ("dt_plant", ctypes.c_double),
        ("tau_max", ctypes.c_double * N), ("enc_res", ctypes.c_double * N),
        ("gain_nn", ctypes.c_double * (5 * N)), ("tune", ctypes.c_double * (4 * N + 5)),
        ("gain_id", ctypes.c_double * (3 * N)), ("gain_pd", ctypes.c_double * (2 * N)),
        ("vel_filter_tc", ctypes.c_double), ("log_every", ctypes.c_int),
    ]


class _State(ctypes.Structure):
    _fields_ = [
        ("t", ctypes.c_double), ("step", ctypes.c_longlong), ("q", ctypes.c_double * N),
        ("qd", ctypes.c_double * N), ("obs", ctypes.c_double * NOBS), ("w", ctypes.POINTER(ctypes.c_double)),
        ("x_prev", ctypes.c_double * N), ("xd_est", ctypes.c_double * N), ("int_e", ctypes.c_double * N),
        ("started", ctypes.c_int),
    ]


def _core() -> ctypes.CDLL:
    lib = ctypes.CDLL(str(build.shared_library(CORE_DIR)))
    lib.nnosc_run.restype = ctypes.c_int
    lib.nnosc_work_doubles.restype = ctypes.c_longlong
    lib.nnosc_work_ints.restype = ctypes.c_longlong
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


class Simulator:
    """The C core bound to one generated robot."""

    def __init__(self, robot: Robot):
        self.robot = robot
        self._core = _core()
        self._r = _Robot()
        layout = robot.manifest["nn_layout"]
        self.nw = layout["size"]
        self._r.nw = self.nw
        for i, (name, (r, c)) in enumerate(layout["blocks"]):
            self._r.w_block[i] = r * c
        for field in _ROBOT_FNS:
            gen_name = "nn_observer_jac_obs" if field == "nn_observer_jac" else field
            info = robot.info(gen_name)
            fn = getattr(self._r, field)
            fn.f = robot.address(gen_name)
            work = info["work"]
            fn.sz_arg, fn.sz_res, fn.sz_iw, fn.sz_w = work["sz_arg"], work["sz_res"], work["sz_iw"], work["sz_w"]
        self._work = np.zeros(self._core.nnosc_work_doubles(ctypes.byref(self._r)))
        self._iwork = np.zeros(self._core.nnosc_work_ints(ctypes.byref(self._r)), dtype=np.int64)

    def run(self, s: Setup, progress=None) -> dict:
        """Run one closed loop; return the log as a dict of arrays.

        Raises
        ------
        SimulationError
            On NaN/inf (with the log up to that point in ``.log``).
        """
        cfg = _Config()
        cfg.controller = CONTROLLERS[s.controller]
        cfg.n_sub = s.n_sub
        cfg.dt_plant = s.h / s.n_sub
        cfg.vel_filter_tc = s.vel_filter_tc
        cfg.log_every = s.log_every
        for name in ("tau_max", "enc_res", "gain_nn", "tune", "gain_id", "gain_pd"):
            getattr(cfg, name)[:] = [float(v) for v in getattr(s, name)]
        st = _State()
        st.q[:] = [float(v) for v in s.q0]
        w = np.ascontiguousarray(s.w0, dtype=np.float64).copy()
        if w.shape != (self.nw,):
            raise SimulationError(f"initial weights must have {self.nw} entries, have {w.size}")
        st.w = w.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
        x0 = self.robot.fk(s.q0)
        st.obs[:N] = [float(v) for v in x0]  # the observer starts at the first reading
        ref = np.ascontiguousarray(s.ref, dtype=np.float64)
        steps = ref.shape[0]
        cap = (steps + s.log_every - 1) // s.log_every
        log = np.zeros((cap, LOG_WIDTH))
        dp = ctypes.POINTER(ctypes.c_double)
        # Chunks of whole log periods (about 1 s) so a caller can show progress.
        chunk = max(s.log_every, int(round(1.0 / s.h)) // s.log_every * s.log_every)
        k0, count, status = 0, 0, 0
        while k0 < steps and status == 0:
            n = min(chunk, steps - k0)
            done, got = ctypes.c_longlong(0), ctypes.c_longlong(0)
            status = self._core.nnosc_run(
                ctypes.byref(self._r), ctypes.byref(cfg), ctypes.byref(st),
                ref[k0:].ctypes.data_as(dp), ctypes.c_longlong(n),
                log[count:].ctypes.data_as(dp), ctypes.c_longlong(cap - count),
                self._work.ctypes.data_as(dp), self._iwork.ctypes.data_as(ctypes.POINTER(ctypes.c_longlong)),
                ctypes.byref(done), ctypes.byref(got),
            )
            k0 += done.value
            count += got.value
            if progress is not None:
                progress(k0, steps)
        out = split_log(log[:count])
        out["w_final"] = w
        out["steps_done"] = k0
        if status != 0:
            what = {1: "NaN or inf in the closed loop", 2: "bad arguments to the core",
                    3: "a generated function failed"}.get(status, f"status {status}")
            q = np.array(st.q[:])
            raise SimulationError(f"{what} at t = {st.t:.4f} s (step {k0}), q = {np.round(q, 4).tolist()}", out)
        return out


def split_log(log: np.ndarray) -> dict:
    """Named columns of a raw log."""
    out = {k: log[:, sl] for k, sl in LOG.items()}
    out["t"] = out["t"][:, 0]
    out["saturated"] = out["saturated"][:, 0]
    return out

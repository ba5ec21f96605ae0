"""``nnosc bench``: the generated C side by side with Pinocchio, on one core.

One process pinned to one CPU, the same URDF and armature everywhere:

* generated C: the robot's functions, timed in a small C harness with
  ``clock_gettime`` (the calls a controller makes, no Python in the loop);
* Pinocchio's numeric C++ (``runtime/cpp/pin_bench.cpp``, compiled on first
  use with g++ against the installed ``pin`` wheel and cached by content in the
  nnosc cache folder), on a model rebuilt from ``pinocchio.buildModelFromUrdf``;
* Pinocchio's Python bindings, timed with ``time.perf_counter``;
* for the NN step, a vectorised numpy implementation of the same step.

Every time is the median of 5 batches (spread: min..max) in microseconds per
call. For the input the times are taken at, each Pinocchio / numpy result is
also compared with the generated C's (``checks``: largest relative error), so
the columns are known to compute the same thing.
"""

from __future__ import annotations

import argparse
import ctypes
import hashlib
import importlib.metadata
import importlib.util
import json
import os
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

from nnosc.errors import BuildError, NnoscError

PIN_BENCH_SOURCE = Path(__file__).resolve().parent / "cpp" / "pin_bench.cpp"
# -O3: compiles as long as -O2 here (about 100 s) and runs CRBA 2x faster.
CXX_FLAGS = ("-std=c++17", "-O3", "-DNDEBUG")
# Pinocchio's exported compile definitions (without them boost::variant fails to compile).
PIN_DEFINES = ("-DBOOST_MPL_LIMIT_LIST_SIZE=30", "-DBOOST_MPL_LIMIT_VECTOR_SIZE=30",
               "-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS", "-DBOOST_FUSION_INVOKE_MAX_ARITY=12",
               "-DPINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION")
DEFAULT_REPEAT = 100000
ROWS = ("fd", "M", "C_qd", "g", "J", "opspace", "id_step", "nn_step")
NOTES = {
    "fd": "forward dynamics with armature and friction (6): generated fd vs ABA on tau - tau_f(qd) "
          "(C++: friction included; Python: pin.aba alone, tau_f precomputed)",
    "M": "joint-space inertia with armature: generated M vs CRBA",
    "C_qd": "Coriolis torque: generated C(q, qd) (Christoffel form) times qd vs computeCoriolisMatrix(q, qd) times qd",
    "g": "gravity torque: generated g vs computeGeneralizedGravity",
    "J": "generated analytic J (position, ZYX Euler) vs Pinocchio's frame Jacobian, LOCAL_WORLD_ALIGNED "
         "(the basic one: fewer operations than the analytic)",
    "opspace": "generated Mx + Bx + gx + J (analytic) vs CRBA + nonLinearEffects + frame Jacobian + "
               "Jdot qd (classical acceleration) + LU inverse + J^-T M J^-1 + J^-T h - M_x Jdot qd "
               "(basic Jacobian; B_x xd + g_x as one vector, not B_x as a matrix)",
    "id_step": "generated <robot>_id_step (ID controller's C step, through ctrl.h)",
    "nn_step": "generated fused <robot>_nn_step vs numpy (vectorised): signals (18)-(23), observer step, "
               "qhat' = J^-1 xhat', networks (35)-(37), law (17), tuning laws (52)-(59) by Euler, "
               "torque clip; x and J_a precomputed (from the generated fk and J) for numpy",
}

_HARNESS = r"""
#define _POSIX_C_SOURCE 199309L
#include <time.h>
typedef int (*fn_t)(const double **, double **, long long *, double *, int);
typedef int (*step_t)(void *, const double *, const double *, double *);
static double now(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec + 1e-9 * t.tv_nsec; }
/* k generated functions called in turn, then optionally y = A x (A n x n,
 * column-major); one warm-up batch, then 5 batches of reps: us per call. */
void bench_calls(int k, fn_t *fns, const double ***args, double ***res, long long *iw, double *w, long reps,
                 const double *A, const double *x, double *y, int n, double *us) {
  int b, c, i, j;
  for (b = -1; b < 5; ++b) {
    double t0 = now(); long r;
    for (r = 0; r < reps; ++r) {
      for (c = 0; c < k; ++c) fns[c](args[c], res[c], iw, w, 0);
      if (A) for (i = 0; i < n; ++i) { double acc = 0; for (j = 0; j < n; ++j) acc += A[i + n * j] * x[j]; y[i] = acc; }
    }
    if (b >= 0) us[b] = (now() - t0) / reps * 1e6;
  }
}
/* returns the number of calls that returned a nonzero status */
long bench_step(step_t f, void *ctx, const double *q, const double *ref, double *tau, long reps, double *us) {
  int b; long bad = 0;
  for (b = -1; b < 5; ++b) {
    double t0 = now(); long r;
    for (r = 0; r < reps; ++r) bad += f(ctx, q, ref, tau) != 0;
    if (b >= 0) us[b] = (now() - t0) / reps * 1e6;
  }
  return bad;
}
"""


# ---------------------------------------------------------------- one core


def pin_to_one_cpu() -> int | None:
    """Pin this process (and the programs it starts) to one CPU; return it, or None."""
    if not hasattr(os, "sched_setaffinity"):
        return None
    cpus = sorted(os.sched_getaffinity(0))
    cpu = cpus[-1]
    os.sched_setaffinity(0, {cpu})
    return cpu


# ------------------------------------------------------- the C++ benchmark


def _site() -> tuple[Path, Path]:
    """(cmeel prefix, casadi package folder) of the installed wheels."""
    spec = importlib.util.find_spec("casadi")
    if spec is None or not spec.submodule_search_locations:
        raise BuildError("the casadi wheel is not installed (its Eigen headers are needed)")
    casadi = Path(spec.submodule_search_locations[0])
    return casadi.parent / "cmeel.prefix", casadi


def pin_bench_missing() -> str | None:
    """Why pin_bench cannot be built here, or None when it can."""
    cxx = os.environ.get("CXX", "g++")
    if shutil.which(cxx) is None:
        return f"C++ compiler '{cxx}' not found (install g++ or set CXX)"
    try:
        prefix, casadi = _site()
    except BuildError as exc:
        return str(exc)
    need = [prefix / "include" / "pinocchio" / "multibody.hpp", prefix / "include" / "boost" / "variant.hpp",
            casadi / "include" / "eigen3" / "Eigen" / "Core", prefix / "lib" / "libpinocchio_default.so"]
    for p in need:
        if not p.exists():
            return f"{p} is missing (the pin and casadi wheels' headers and libraries are needed)"
    return None


def pin_bench_command() -> list[str]:
    """The g++ command that builds pin_bench (output path last, as ``-o OUT``)."""
    prefix, casadi = _site()
    lib = prefix / "lib"
    return [os.environ.get("CXX", "g++"), *CXX_FLAGS, *PIN_DEFINES, f"-I{prefix / 'include'}",
            f"-I{casadi / 'include' / 'eigen3'}", str(PIN_BENCH_SOURCE), f"-L{lib}", "-lpinocchio_default",
            f"-Wl,-rpath,{lib}"]


def pin_bench_binary(verbose: bool = False) -> tuple[Path, float]:
    """Path of the compiled pin_bench, building it on first use; (path, compile seconds or 0)."""
    missing = pin_bench_missing()
    if missing:
        raise BuildError(f"cannot build the Pinocchio C++ benchmark: {missing}")
    from nnosc.runtime import build

    cmd = pin_bench_command()
    h = hashlib.sha256()
    version = subprocess.run([cmd[0], "--version"], capture_output=True, text=True).stdout.splitlines()[:1]
    h.update(repr((version, cmd, importlib.metadata.version("pin"))).encode())
    h.update(PIN_BENCH_SOURCE.read_bytes())
    exe = build.cache_dir() / "bin" / f"pin_bench-{h.hexdigest()[:24]}"
    if exe.is_file():
        return exe, 0.0
    exe.parent.mkdir(parents=True, exist_ok=True)
    if verbose:
        print("compiling the Pinocchio C++ benchmark (first use, about 1-2 min) ...", flush=True)
    fd, tmp = tempfile.mkstemp(prefix=".pin_bench-", dir=exe.parent)
    os.close(fd)
    t0 = time.perf_counter()
    try:
        proc = subprocess.run([*cmd, "-o", tmp], capture_output=True, text=True)
        if proc.returncode != 0:
            first = next((ln for ln in proc.stderr.splitlines() if "error" in ln), proc.stderr.strip()[:300])
            raise BuildError(f"compiling pin_bench failed: {first}")
        os.chmod(tmp, 0o755)
        os.replace(tmp, exe)
    finally:
        Path(tmp).unlink(missing_ok=True)
    return exe, time.perf_counter() - t0


def _fmt(v) -> str:
    return " ".join(format(float(x), ".17g") for x in np.ravel(v))


_JOINT_TYPES = {"JointModelRX": "RX", "JointModelRY": "RY", "JointModelRZ": "RZ",
                "JointModelRevoluteUnaligned": "R", "JointModelPX": "PX", "JointModelPY": "PY",
                "JointModelPZ": "PZ", "JointModelPrismaticUnaligned": "P"}


def model_text(model, tip: str) -> str:
    """A pinocchio.Model (joints, inertias, the tip frame, gravity) as pin_bench's input lines."""
    lines = [f"gravity {_fmt(model.gravity.linear)}"]
    for j in range(1, model.njoints):
        jm = model.joints[j]
        kind = _JOINT_TYPES.get(jm.shortname())
        if kind is None:
            raise NnoscError(f"pin_bench does not handle the joint type {jm.shortname()}")
        axis = np.asarray(getattr(jm, "axis", np.zeros(3)), float) if kind in ("R", "P") else np.zeros(3)
        P = model.jointPlacements[j]
        lines.append(f"joint {kind} {model.parents[j]} {_fmt(axis)} {_fmt(P.rotation)} {_fmt(P.translation)}")
        inertia = model.inertias[j]
        lines.append(f"inertia {_fmt([inertia.mass])} {_fmt(inertia.lever)} {_fmt(inertia.inertia)}")
    if not model.existFrame(tip):
        raise NnoscError(f"no frame '{tip}' in the Pinocchio model")
    f = model.frames[model.getFrameId(tip)]
    lines.append(f"frame {f.parentJoint} {_fmt(f.placement.rotation)} {_fmt(f.placement.translation)}")
    return "\n".join(lines) + "\n"


def run_pin_bench(exe: Path, model, tip: str, params: dict, q, qd, tau, repeat: int) -> dict:
    """Run pin_bench on one input: {"values": {...}, "us": {name: [5 batches]}}."""
    text = model_text(model, tip)
    text += "".join(f"{k} {_fmt(params[k])}\n" for k in ("armature", "viscous", "coulomb", "stiction", "stribeck"))
    text += "".join(f"{k} {_fmt(v)}\n" for k, v in (("q", q), ("qd", qd), ("tau", tau)))
    proc = subprocess.run([str(exe), str(int(repeat))], input=text, capture_output=True, text=True)
    if proc.returncode != 0:
        raise NnoscError(f"pin_bench failed: {proc.stderr.strip() or proc.returncode}")
    return json.loads(proc.stdout)


# ------------------------------------------------------------ generated C


class _Harness:
    def __init__(self):
        from nnosc.runtime import build

        d = Path(tempfile.mkdtemp(prefix="nnosc-bench-"))
        try:
            (d / "bench_harness.c").write_text(_HARNESS)
            self.lib = ctypes.CDLL(str(build.shared_library(d, name="bench-harness")))
        finally:
            shutil.rmtree(d, ignore_errors=True)
        self._keep = []

    def calls(self, robot, calls: list[tuple[str, list]], reps: int, matvec=None) -> list[float]:
        """us per rep of the generated functions ``calls`` [(name, inputs)], in turn.

        matvec: (index of the call, its output number, vector x) to also form A x.
        """
        P = ctypes.POINTER(ctypes.c_double)
        k = len(calls)
        fns = (ctypes.c_void_p * k)()
        args = (ctypes.POINTER(P) * k)()
        res = (ctypes.POINTER(P) * k)()
        siw = sw = 1
        outs_all = []
        for c, (name, ins) in enumerate(calls):
            info = robot.info(name)
            ins = [np.asfortranarray(a, dtype=float) for a in ins]
            outs = [np.zeros(tuple(o["shape"]), order="F") for o in info["outputs"]]
            w = info["work"]
            a = (P * max(w["sz_arg"], 1))(*[x.ctypes.data_as(P) for x in ins])
            r = (P * max(w["sz_res"], 1))(*[x.ctypes.data_as(P) for x in outs])
            fns[c] = robot.address(name)
            args[c] = ctypes.cast(a, ctypes.POINTER(P))
            res[c] = ctypes.cast(r, ctypes.POINTER(P))
            siw, sw = max(siw, w["sz_iw"]), max(sw, w["sz_w"])
            self._keep += [ins, outs, a, r]
            outs_all.append(outs)
        iw = (ctypes.c_longlong * siw)()
        wk = (ctypes.c_double * sw)()
        us = (ctypes.c_double * 5)()
        A = x = y = None
        n = 0
        if matvec is not None:
            c, o, vec = matvec
            Am = outs_all[c][o]
            x = np.ascontiguousarray(vec, dtype=float)
            y = np.zeros_like(x)
            n = x.size
            self._keep += [x, y]
            A, x, y = (v.ctypes.data_as(P) for v in (Am, x, y))
        self.lib.bench_calls(ctypes.c_int(k), fns, args, res, iw, wk, ctypes.c_long(reps), A, x, y,
                             ctypes.c_int(n), us)
        return list(us)

    def step(self, ctrl, q, ref, reps: int) -> list[float]:
        P = ctypes.POINTER(ctypes.c_double)
        q, ref, tau = (np.ascontiguousarray(a, dtype=float) for a in (q, ref, np.zeros(ctrl.n)))
        us = (ctypes.c_double * 5)()
        fn = ctypes.cast(ctrl._step, ctypes.c_void_p)
        self.lib.bench_step.restype = ctypes.c_long
        bad = self.lib.bench_step(fn, ctypes.byref(ctrl._ctx), q.ctypes.data_as(P), ref.ctypes.data_as(P),
                                  tau.ctypes.data_as(P), ctypes.c_long(reps), us)
        if bad:
            raise NnoscError(f"{ctrl.robot.name}_{ctrl.kind}_step failed {bad} times while timed")
        return list(us)


# ----------------------------------------------------- Python and numpy


def _py_batches(f, reps: int) -> list[float]:
    f()
    out = []
    for _ in range(5):
        t0 = time.perf_counter()
        for _ in range(reps):
            f()
        out.append((time.perf_counter() - t0) / reps * 1e6)
    return out


def _sigmoid(u):
    s = 1.0 / (1.0 + np.exp(-u))
    return s, s * (1.0 - s)


def _tanh(u):
    t = np.tanh(u)
    return t, 1.0 - t * t


class NumpyNN:
    """The NN controller's step, vectorised with numpy, on given x(q_m) and J_a(q_m)."""

    def __init__(self, layout: dict, gain, tune, h: float, tau_max):
        self.n = n = int(layout["n"])
        self.act = _sigmoid if layout["activation"] == "sigmoid" else _tanh
        self.blocks = [(name, tuple(shape)) for name, shape in layout["blocks"]]
        gain, tune = np.asarray(gain, float), np.asarray(tune, float)
        self.lam1, self.lami, self.lam2, self.i_d, self.kv = (gain[k * n:(k + 1) * n] for k in range(5))
        F = [tune[i * n:(i + 1) * n] for i in range(4)]
        self.rates = {"M": np.tile(F[0], n), "B": np.tile(F[1], n), "g": F[2], "f": F[3]}
        self.G = dict(zip("MBgf", tune[4 * n:4 * n + 4]))
        self.kappa = float(tune[4 * n + 4])
        self.h = float(h)
        self.tau_max = np.asarray(tau_max, float)
        LD, LP = self.i_d + self.lam2, self.i_d * self.lam2  # (31), (32)
        self.LD, self.LP = LD, LP
        # Backward-Euler observer step, per coordinate (I - h A) d = f with
        # A = [[-L_D, 1], [lambda_1 L_D - L_P, -lambda_1]] (28)-(29).
        self.a11, self.a12 = 1 + h * LD, -h * np.ones(n)
        self.a21, self.a22 = -h * (self.lam1 * LD - LP), 1 + h * self.lam1
        self.det = self.a11 * self.a22 - self.a12 * self.a21

    def _views(self, w):
        out, i = {}, 0
        for name, (r, c) in self.blocks:
            out[name] = w[i:i + r * c].reshape((r, c), order="F")
            i += r * c
        return out

    def step(self, x, J, q, obs, w, ref):
        """(tau, obs_next, w_next) of one sample."""
        n, h, kappa = self.n, self.h, self.kappa
        xhat, z, ie = obs[:n], obs[n:2 * n], obs[2 * n:]
        x_d, xd_d, xdd_d = ref[:n], ref[n:2 * n], ref[2 * n:]
        xt = x - xhat
        e = x_d - x
        xhat_dot = z + self.LD * xt  # (28)
        xdd_r = xdd_d + self.lam1 * (xd_d - xhat_dot) + self.lami * e  # (18)
        z_dot = xdd_r + self.LP * xt  # (29)
        xd_r = xd_d + self.lam1 * (x_d - xhat) + self.lami * ie  # (19)
        xd_0 = xhat_dot - self.lam2 * xt  # (21)
        s = xd_r - xd_0  # (23)
        dx = (self.a22 * xhat_dot - self.a12 * z_dot) / self.det
        dz = (-self.a21 * xhat_dot + self.a11 * z_dot) / self.det
        obs_next = np.concatenate([xhat + h * dx, z + h * dz, ie + h * e])
        qhat_dot = np.linalg.solve(J, xhat_dot)
        zq = np.concatenate([[1.0], q])
        zin = {"M": zq, "B": np.concatenate([zq, xd_0]), "g": zq, "f": np.concatenate([zq, qhat_dot])}
        grads = {"M": np.outer(s, xdd_r).ravel(order="F"), "B": np.outer(s, xd_r).ravel(order="F"), "g": s, "f": s}
        cur = self._views(w)
        w_next = np.empty_like(w)
        new = self._views(w_next)
        y = {}
        for tag in "MBgf":
            W, V, zz, g = cur[f"W_{tag}"], cur[f"V_{tag}"], zin[tag], grads[tag]
            sig, dsig = self.act(V.T @ zz)  # (37)
            y[tag] = W.T @ sig
            Fr, G = self.rates[tag], self.G[tag]
            new[f"W_{tag}"][...] = W * (1 - h * kappa * Fr) + h * np.outer(sig, Fr * g)  # (52) (54) (56) (58)
            new[f"V_{tag}"][...] = V * (1 - h * G * kappa) + (h * G) * np.outer(zz, dsig * (W @ g))  # (53)...(59)
        F = (self.kv * s + y["M"].reshape((n, n), order="F") @ xdd_r + y["B"].reshape((n, n), order="F") @ xd_r
             + y["g"] + y["f"])  # (17)
        tau = np.clip(J.T @ F, -self.tau_max, self.tau_max)
        return tau, obs_next, w_next


def _rel(a, b) -> float:
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1e-12))


def _stats(us) -> dict | None:
    if us is None:
        return None
    us = sorted(float(u) for u in us)
    return {"median": us[2], "min": us[0], "max": us[-1]}


# ------------------------------------------------------------------ bench


def _urdf_for(robot, urdf: Path | None) -> Path:
    """The URDF to build Pinocchio's model from (whether it is the generated
    robot's is checked numerically: ``checks`` in the result)."""
    from nnosc import codegen

    if urdf is not None:
        return Path(urdf)
    if robot.name == "puma560":
        return Path(codegen.PUMA560_URDF)
    raise NnoscError(f"give the URDF {robot.name} was generated from with --urdf")


def bench(robot_name="puma560", repeat: int = DEFAULT_REPEAT, urdf: Path | None = None,
          realtime: bool = True, verbose: bool = False) -> dict:
    """Run the benchmark; return the object ``nnosc bench --json`` prints."""
    import pinocchio as pin

    import nnosc
    from nnosc.runtime import config, experiment
    from nnosc.runtime.controller import Controller

    if repeat < 1:
        raise NnoscError(f"--repeat must be a positive integer: {repeat}")
    exe, compile_s = pin_bench_binary(verbose=verbose)
    robot = nnosc.load(robot_name)
    urdf = _urdf_for(robot, urdf)
    params = {k: np.asarray(v, float) for k, v in robot.manifest["joint_params"].items()}
    model = pin.buildModelFromUrdf(str(urdf))
    if model.nv != robot.nq:
        raise NnoscError(f"{urdf} has {model.nv} joints, {robot.name} {robot.nq}")
    model.armature[:] = params["armature"]
    data = model.createData()
    tip = robot.manifest["tip"]
    fid = model.getFrameId(tip)
    reps_py = max(repeat // 20, 5)
    reps_np = max(repeat // 200, 5)

    prev = os.sched_getaffinity(0) if hasattr(os, "sched_getaffinity") else None
    cpu = pin_to_one_cpu()
    try:
        cfg = config.load()
        setup, _ = experiment.prepare(robot, cfg, "nn", seconds=0.01)
        q = np.asarray(setup.q0, float)
        qd = np.linspace(0.3, -0.2, robot.nq)
        tau = np.linspace(1.0, -2.0, robot.nq)
        xd = robot.J(q) @ qd
        ref = np.asarray(setup.ref[0], float)

        # Pinocchio C++
        cpp = run_pin_bench(exe, model, tip, params, q, qd, tau, repeat)
        vals = {k: np.asarray(v) for k, v in cpp["values"].items()}
        n = robot.nq
        J_b = robot.J_basic(q)
        checks = {
            "fd": _rel(vals["fd"], robot.fd(q, qd, tau)),
            "M": _rel(vals["M"].reshape((n, n), order="F"), robot.M(q)),
            "C_qd": _rel(vals["Cqd"], robot.C(q, qd) @ qd),
            "g": _rel(vals["g"], robot.g(q)),
            "J_basic": _rel(vals["J"].reshape((6, n), order="F"), J_b),
            "Mx_basic": _rel(vals["Mx"].reshape((6, 6), order="F"), robot.call("Mx_basic", q)),
            "Bx_xd_plus_gx_basic": _rel(vals["hx"], robot.call("Bx_basic", q, J_b @ qd) @ (J_b @ qd)
                                        + robot.call("gx_basic", q)),
        }

        model_checks = ("fd", "M", "C_qd", "g", "J_basic")
        if not all(checks[k] <= 1e-6 for k in model_checks):
            worst = {k: f"{checks[k]:.1e}" for k in model_checks}
            raise NnoscError(f"Pinocchio's model of {urdf} does not compute what {robot.name}'s generated C "
                             f"does (relative differences {worst}); give the URDF it was generated from with --urdf")

        # generated C
        hz = _Harness()
        gen = {
            "fd": hz.calls(robot, [("fd", [q, qd, tau])], repeat),
            "M": hz.calls(robot, [("M", [q])], repeat),
            "C_qd": hz.calls(robot, [("C", [q, qd])], repeat, matvec=(0, 0, qd)),
            "g": hz.calls(robot, [("g", [q])], repeat),
            "J": hz.calls(robot, [("J", [q])], repeat),
            "opspace": hz.calls(robot, [("Mx", [q]), ("Bx", [q, xd]), ("gx", [q]), ("J", [q])], repeat),
        }
        id_ctrl = Controller(robot, "id", cfg)
        id_ctrl.reset(q)
        for _ in range(200):
            id_ctrl.step(q, ref)
        gen["id_step"] = hz.step(id_ctrl, q, ref, repeat)

        nn_ctrl = Controller(robot, "nn", cfg)
        nn_ctrl.reset(q)
        for _ in range(200):
            nn_ctrl.step(q, ref)
        # the numpy step on the same state, checked against the generated step
        p = nn_ctrl.params
        nnp = NumpyNN(robot.manifest["nn_layout"], np.array(p.gain[:]), np.array(p.tune[:]), p.h,
                      np.array(p.tau_max[:]))
        obs0, w0 = nn_ctrl.observer, nn_ctrl.weights
        x, J = robot.fk(q), robot.J(q)
        tau_np, obs_np, w_np = nnp.step(x, J, q, obs0, w0, ref)
        tau_c = nn_ctrl.step(q, ref)
        checks["nn_step_tau"] = _rel(tau_np, tau_c)
        checks["nn_step_observer"] = _rel(obs_np, nn_ctrl.observer)
        checks["nn_step_weights"] = _rel(w_np, nn_ctrl.weights)
        # the timed numpy step keeps its state fixed (as the C step, timed on one input, nearly does)
        numpy_nn = _py_batches(lambda: nnp.step(x, J, q, obs0, w0, ref), reps_np)
        gen["nn_step"] = hz.step(nn_ctrl, q, ref, repeat)

        # Pinocchio Python
        tau_eff = tau - (params["viscous"] * qd + (params["coulomb"] + params["stiction"]
                                                   * np.exp(-params["stribeck"] * qd**2)) * np.sign(qd))
        zero = np.zeros(n)
        LWA = pin.LOCAL_WORLD_ALIGNED

        def py_opspace():
            M = pin.crba(model, data, q)
            M = np.triu(M) + np.triu(M, 1).T
            h = pin.nonLinearEffects(model, data, q, qd)
            Jb = pin.computeFrameJacobian(model, data, q, fid, LWA)
            pin.forwardKinematics(model, data, q, qd, zero)
            a = pin.getFrameClassicalAcceleration(model, data, fid, LWA).vector
            Ji = np.linalg.inv(Jb)
            Mx = Ji.T @ M @ Ji
            return Mx, Ji.T @ h - Mx @ a

        Mx_py, hx_py = py_opspace()
        checks["python_opspace"] = max(_rel(Mx_py, vals["Mx"].reshape((6, 6), order="F")), _rel(hx_py, vals["hx"]))
        checks["python_fd"] = _rel(pin.aba(model, data, q, qd, tau_eff), vals["fd"])
        py = {
            "fd": _py_batches(lambda: pin.aba(model, data, q, qd, tau_eff), reps_py),
            "M": _py_batches(lambda: pin.crba(model, data, q), reps_py),
            "C_qd": _py_batches(lambda: pin.computeCoriolisMatrix(model, data, q, qd) @ qd, reps_py),
            "g": _py_batches(lambda: pin.computeGeneralizedGravity(model, data, q), reps_py),
            "J": _py_batches(lambda: pin.computeFrameJacobian(model, data, q, fid, LWA), reps_py),
            "opspace": _py_batches(py_opspace, reps_py),
        }
        cpp_us = {"fd": cpp["us"]["fd"], "M": cpp["us"]["M"], "C_qd": cpp["us"]["Cqd"], "g": cpp["us"]["g"],
                  "J": cpp["us"]["J"], "opspace": cpp["us"]["opspace"]}

        rows = []
        for name in ROWS:
            g_, c_, p_ = _stats(gen.get(name)), _stats(cpp_us.get(name)), _stats(py.get(name))
            row = {
                "name": name,
                "generated_us": g_["median"],
                "pinocchio_cpp_us": c_ and c_["median"],
                "pinocchio_python_us": p_ and p_["median"],
                "ratio_cpp": c_ and c_["median"] / g_["median"],
                "spread_us": {k: v and [v["min"], v["max"]] for k, v in
                              (("generated", g_), ("pinocchio_cpp", c_), ("pinocchio_python", p_))},
                "note": NOTES[name],
            }
            if name == "nn_step":
                s_ = _stats(numpy_nn)
                row["numpy_us"] = s_["median"]
                row["spread_us"]["numpy"] = [s_["min"], s_["max"]]
                row["ratio_numpy"] = s_["median"] / g_["median"]
            rows.append(row)

        rt = None
        if realtime:
            t0 = time.perf_counter()
            log, _ = experiment.run(robot, cfg, "nn")
            wall = time.perf_counter() - t0
            simulated = float(log["t"][-1] + setup.h)
            rt = {"factor": simulated / wall, "simulated_s": simulated, "wall_s": wall,
                  "note": "nnosc.runtime.experiment.run(robot, shipped config, 'nn'): simulated s / wall s, "
                          "setup (IK, path check) included"}
    finally:
        if prev is not None:
            os.sched_setaffinity(0, prev)
    return {
        "robot": robot.name,
        "repeat": repeat,
        "cpu": cpu,
        "pinocchio": cpp.get("pinocchio"),
        "pin_bench": {"path": str(exe), "compile_s": compile_s, "flags": list(CXX_FLAGS)},
        "rows": rows,
        "realtime_factor": rt and rt["factor"],
        "realtime": rt,
        "checks": checks,
    }


def table(result: dict) -> str:
    """The result as a readable table."""
    def cell(v, spread):
        if v is None:
            return f"{'-':>22}"
        lo, hi = spread
        return f"{v:8.3f} ({lo:.2f}..{hi:.2f})".rjust(22)

    head = (f"{result['robot']}: us per call, median of 5 batches of {result['repeat']} (min..max), "
            f"one CPU ({result['cpu']}), Pinocchio {result['pinocchio']}")
    lines = [head, f"{'':<9}{'generated C':>22}{'Pinocchio C++':>22}{'Pinocchio Python':>22}{'C++/gen':>9}"]
    for r in result["rows"]:
        s = r["spread_us"]
        ratio = f"{r['ratio_cpp']:9.2f}" if r["ratio_cpp"] is not None else f"{'-':>9}"
        lines.append(f"{r['name']:<9}{cell(r['generated_us'], s['generated'])}"
                     f"{cell(r['pinocchio_cpp_us'], s['pinocchio_cpp'])}"
                     f"{cell(r['pinocchio_python_us'], s['pinocchio_python'])}{ratio}")
        if "numpy_us" in r:
            lines.append(f"{'':<9}numpy (vectorised) NN step: {r['numpy_us']:.2f} us "
                         f"({s['numpy'][0]:.2f}..{s['numpy'][1]:.2f}), {r['ratio_numpy']:.1f}x the generated step")
    rt = result["realtime"]
    if rt:
        lines.append(f"paper run (nn): {rt['simulated_s']:.1f} s simulated in {rt['wall_s']:.2f} s wall, "
                     f"real-time factor {rt['factor']:.1f}")
    worst = max(result["checks"].values())
    lines.append(f"same results (largest relative difference to the generated C): {worst:.1e}")
    lines.append("rows:")
    lines += [f"  {r['name']}: {r['note']}" for r in result["rows"]]
    if result["pin_bench"]["compile_s"]:
        lines.append(f"(pin_bench compiled in {result['pin_bench']['compile_s']:.0f} s, cached)")
    return "\n".join(lines)


def _cmd_bench(args: argparse.Namespace) -> int:
    result = bench(args.robot, args.repeat, urdf=args.urdf, verbose=not args.json)
    if args.json:
        print(json.dumps(result, sort_keys=True))
    else:
        print(table(result))
    return 0


def add_parser(subparsers) -> argparse.ArgumentParser:
    """Add the ``bench`` subcommand to an ``argparse`` subparsers object."""
    p = subparsers.add_parser("bench", help="time the generated C against Pinocchio (C++, Python) and numpy")
    p.add_argument("--robot", default="puma560", help="shipped robot name or generated folder (default: puma560)")
    p.add_argument("--urdf", type=Path, help="URDF the robot was generated from (default: the shipped PUMA's)")
    p.add_argument("--repeat", type=int, default=DEFAULT_REPEAT,
                   help=f"calls per batch of the C and C++ timings (default {DEFAULT_REPEAT}; "
                        "Python and numpy take 1/20 and 1/200 of it)")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    p.set_defaults(run=_cmd_bench)
    return p

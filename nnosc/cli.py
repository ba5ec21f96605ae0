"""The ``nnosc`` command line."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from nnosc.errors import NnoscError


def _floats(n: int):
    def parse(text: str):
        try:
            values = [float(v) for v in text.replace(",", " ").split()]
        except ValueError:
            raise argparse.ArgumentTypeError(f"'{text}' is not a list of numbers") from None
        if len(values) != n:
            raise argparse.ArgumentTypeError(f"expected {n} numbers, got {len(values)}")
        return values

    return parse


def _cmd_generate(args: argparse.Namespace) -> int:
    import numpy as np

    from nnosc import codegen

    urdf = args.urdf or codegen.PUMA560_URDF
    tip = args.tip or (codegen.PUMA560_TIP if args.urdf is None else None)
    if tip is None:
        raise NnoscError("--tip FRAME is required with --urdf")
    R_ref = None
    if args.ref_rpy is not None:
        r, p, y = args.ref_rpy
        cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
        R_ref = np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                          [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                          [-sp, cp * sr, cp * cr]])
    from nnosc.codegen.controller import ACTIVATIONS, NNLayout

    if args.activation not in ACTIVATIONS:
        raise NnoscError(f"unknown activation '{args.activation}' (choose from {', '.join(ACTIVATIONS)})")
    if any(k != int(k) or k < 1 for k in args.hidden):
        raise NnoscError(f"hidden sizes must be positive integers: {args.hidden}")
    hidden = tuple(int(k) for k in args.hidden)
    layout = NNLayout(hidden=hidden, activation=args.activation)
    t0 = time.perf_counter()
    import warnings

    from nnosc.errors import ModelWarning

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", ModelWarning)
        folder = codegen.generate(urdf, tip, args.out, name=args.name, R_ref=R_ref, q_ref=args.ref_q, layout=layout,
                                  strict=args.strict)
    for w in caught:
        if issubclass(w.category, ModelWarning):
            print(f"nnosc: warning: {w.message}", file=sys.stderr)
    elapsed = time.perf_counter() - t0
    files = sorted(folder.iterdir())
    total = sum(f.stat().st_size for f in files)
    import json

    manifest = json.loads((folder / "manifest.json").read_text())
    print(f"generated {manifest['robot']} from {Path(urdf)} (tip '{manifest['tip']}') in {elapsed:.1f} s")
    print(f"  {len(manifest['functions'])} functions, {len(files)} files, {total / 1e6:.2f} MB in {folder}")
    for f in manifest["functions"]:
        if "_jac_" in f["name"]:
            continue
        ins = ", ".join(f"{a['name']}{a['shape']}" for a in f["inputs"])
        outs = ", ".join(f"{a['name']}{a['shape']}" for a in f["outputs"])
        print(f"  {f['name']:<28} ({ins}) -> ({outs})  {f['instructions']} ops")
    return 0


def _load_experiment(args):
    import nnosc

    cfg = _config(args)
    return nnosc.load(args.robot or cfg["robot"]["name"]), cfg


def _config(args) -> dict:
    """The validated config of a command: file, --set overrides, --periods."""
    from nnosc.runtime import config

    overrides = config.parse_set(args.set or [])
    periods = getattr(args, "periods", None)
    if periods is not None:
        if periods < 1:
            raise NnoscError(f"--periods must be a positive integer: {periods}")
        overrides.setdefault("trajectory", {})["periods"] = periods
    return config.load(args.config, overrides)


def _check_log_path(path: Path) -> None:
    """Fail before simulating if the log cannot be written at ``path``."""
    from nnosc.runtime import paper

    if path.is_dir():
        raise NnoscError(f"--log {path} is a folder; give a file name")
    paper.check_out(path.parent, what=f"the log {path}")


def _cmd_simulate(args: argparse.Namespace) -> int:
    import json

    import nnosc
    from nnosc.runtime import config, experiment
    from nnosc.runtime.sim import SimulationError

    cfg = _config(args)
    if args.duration is not None:
        config.check_run(cfg, args.duration, what=f"--duration {args.duration:g}")
    if args.log:
        _check_log_path(args.log)
    if args.weights_out:
        _check_log_path(args.weights_out)
    if (args.weights_in or args.freeze_after is not None or args.weights_out) and args.controller != "nn":
        raise NnoscError("--weights-in, --weights-out and --freeze-after are for --controller nn")
    if args.freeze_after is not None and not args.freeze_after >= 0:
        raise NnoscError(f"--freeze-after {args.freeze_after:g} must be a time >= 0 s")
    w0 = _load_weights(args.weights_in) if args.weights_in else None
    robot = nnosc.load(args.robot or cfg["robot"]["name"])
    try:
        log, facts = experiment.run(robot, cfg, args.controller, seconds=args.duration, w0=w0,
                                    freeze_after=args.freeze_after)
    except SimulationError as exc:
        path = args.log or Path(f"nnosc-failed-{args.controller}.npz")
        try:
            path = _save_log(path, exc.log or {})
        except NnoscError as save:
            raise NnoscError(f"{exc} ({save})") from None
        raise NnoscError(f"{exc} (log up to then in {path})") from None
    m = experiment.metrics(log, cfg, args.controller)
    m["path"] = facts
    if args.controller == "nn":
        from nnosc.runtime import learning

        setup, _ = experiment.prepare(robot, cfg, "nn", seconds=args.duration, w0=w0, freeze_after=args.freeze_after)
        err = learning.model_errors(robot, cfg, log, setup)
        m["model_error"] = {k: err[k] for k in (*learning.NETWORKS, "total")}
    if args.log:
        _save_log(args.log, log)
    if args.weights_out:
        _save_weights(args.weights_out, log["w_final"])
    if args.json:
        print(json.dumps(m, sort_keys=True))
    else:
        print(f"{args.controller}: {m['duration_s']:.1f} s simulated")
        for key in ("peak_error_mm", "rms_error_mm"):
            print(f"  {key:<14} " + "  ".join(f"{a}={v:.3f}" for a, v in m[key].items()))
        print(f"  saturated {100 * m['saturated_fraction']:.2f} %, weight norm max {m['weight_norm_max']:.3g}")
        if "model_error" in m:
            print("  network vs true term, relative RMS over the last two periods: " + "  ".join(
                f"{k}={v['relative_rms']:.3f}" for k, v in m["model_error"].items()))
    return 0


def _save_log(path: Path, log: dict) -> Path:
    """Write a log as NPZ (``.npz`` appended if missing, as numpy does), whole or not at all."""
    import os
    import tempfile

    import numpy as np

    path = Path(path)
    if path.suffix != ".npz":
        path = path.with_name(path.name + ".npz")
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
        with os.fdopen(fd, "wb") as f:
            np.savez_compressed(f, **{k: v for k, v in log.items() if isinstance(v, np.ndarray)})
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except OSError as exc:
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)
        raise NnoscError(f"cannot write the log {path}: {exc.strerror or exc}") from None
    return path


def _load_weights(path: Path):
    """NN weights from a .npy file (a vector), checked against the robot later."""
    import numpy as np

    try:
        w = np.load(path, allow_pickle=False)
    except (OSError, ValueError) as exc:
        raise NnoscError(f"cannot read weights from {path}: {exc}") from None
    if w.ndim != 1 or not np.issubdtype(w.dtype, np.floating):
        raise NnoscError(f"{path} does not hold a vector of weights (shape {w.shape}, {w.dtype})")
    return w


def _save_weights(path: Path, w) -> None:
    """The weights as .npy, written whole or not at all."""
    import os
    import tempfile

    import numpy as np

    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".npy", dir=path.parent if str(path.parent) else ".")
    try:
        with os.fdopen(fd, "wb") as f:
            np.save(f, np.asarray(w, dtype=float))
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _cmd_paper(args: argparse.Namespace) -> int:
    import nnosc
    from nnosc.runtime import config, paper
    from nnosc.runtime.sim import SimulationError

    cfg = _config(args)
    config.check_run(cfg, runs=len(paper.ORDER))
    paper.check_out(args.out, what=f"into {args.out}")
    robot = nnosc.load(args.robot or cfg["robot"]["name"])
    try:
        results = paper.run_all(robot, cfg, progress=not args.no_progress)
    except SimulationError as exc:
        try:
            path = _save_log(args.out / "failed.npz", exc.log or {})
        except NnoscError as save:
            raise NnoscError(f"{exc} ({save})") from None
        raise NnoscError(f"{exc} (log up to then in {path})") from None
    print(paper.table(results))
    facts = results["nn"][2]
    print(f"path: cond(J_a) {facts['cond_min']:.1f}..{facts['cond_max']:.1f}, M_m {facts['M_m']:.4f}, "
          f"(51) margin {facts['gain_margin_51']:.1f} 1/s")
    for p in paper.write(results, cfg, args.out):
        print(f"wrote {p}")
    return 0


def _cmd_export_params(args: argparse.Namespace) -> int:
    from nnosc.runtime import params

    if args.out is not None:
        params.check_writable(args.out)
    w0 = _load_weights(args.weights) if args.weights else None
    robot, cfg = _load_experiment(args)
    source = str(args.config) if args.config else "the shipped config"
    if args.weights:
        source += f", NN weights from {args.weights.name}"
    text = params.header(robot, cfg, source=source, w0=w0)
    if args.out is None:
        sys.stdout.write(text)
    else:
        params.write(args.out, text)
        print(f"wrote {args.out}")
    return 0


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="nnosc", description=__doc__)
    sub = ap.add_subparsers(dest="command", required=True)
    gen = sub.add_parser("generate", help="emit the C model of a 6-dof arm")
    gen.add_argument("--urdf", type=Path, help="URDF of the arm (default: the shipped PUMA 560)")
    gen.add_argument("--tip", help="tip frame, a URDF link (default for the PUMA: flange)")
    gen.add_argument("--out", type=Path, default=Path("generated"), help="parent folder (default: ./generated)")
    gen.add_argument("--name", help="robot name and C prefix (default: the URDF's robot name)")
    ref = gen.add_mutually_exclusive_group()
    ref.add_argument("--ref-rpy", type=_floats(3), metavar="R,P,Y",
                     help="task reference orientation as roll, pitch, yaw [rad]")
    ref.add_argument("--ref-q", type=_floats(6), metavar="Q1,...,Q6",
                     help="joint configuration [rad] whose tip orientation is the reference")
    gen.add_argument("--hidden", type=_floats(4), default=[10, 10, 10, 10], metavar="K_M,K_B,K_g,K_f",
                     help="hidden-layer sizes of the M_x, B_x, g_x, f_x networks (default: 10 each)")
    gen.add_argument("--activation", default="sigmoid", help="sigmoid or tanh (default: sigmoid)")
    gen.add_argument("--strict", action="store_true",
                     help="physically impossible inertias or unordered limits are an error, not a warning")
    gen.set_defaults(run=_cmd_generate)

    simc = sub.add_parser("simulate", help="run one controller on the paper's circle")
    simc.add_argument("--controller", choices=("nn", "id", "pd"), default="nn")
    simc.add_argument("--duration", type=float, help="simulated time [s] (default: ramp + periods)")
    simc.add_argument("--periods", type=int, help="full-speed periods after the ramp")
    simc.add_argument("--config", type=Path, help="TOML config (default: the shipped paper.toml)")
    simc.add_argument("--robot", help="generated robot name or folder (default: from the config)")
    simc.add_argument("--set", action="append", metavar="SECTION.KEY=VALUE",
                      help="override a config value (TOML syntax), repeatable")
    simc.add_argument("--log", type=Path,
                      help="write the log (NPZ) here; on failure it is written anyway, by default to "
                           "./nnosc-failed-<controller>.npz")
    simc.add_argument("--json", action="store_true", help="print one JSON object")
    simc.add_argument("--weights-in", type=Path, metavar="FILE.npy", help="NN: start from these weights")
    simc.add_argument("--weights-out", type=Path, metavar="FILE.npy", help="NN: save the final weights here")
    simc.add_argument("--freeze-after", type=float, metavar="S",
                      help="NN: tuning rates zero from this time [s] on (0: frozen weights)")
    simc.set_defaults(run=_cmd_simulate)

    pap = sub.add_parser("paper", help="the paper's experiment: Table 1, Figures 1-2, logs")
    pap.add_argument("--config", type=Path, help="TOML config (default: the shipped paper.toml)")
    pap.add_argument("--robot", help="generated robot name or folder (default: from the config)")
    pap.add_argument("--periods", type=int, help="full-speed periods after the ramp")
    pap.add_argument("--set", action="append", metavar="SECTION.KEY=VALUE",
                     help="override a config value (TOML syntax), repeatable")
    pap.add_argument("--out", type=Path, default=Path("results"), help="output folder (default: ./results)")
    pap.add_argument("--no-progress", action="store_true", help="no progress bar")
    pap.set_defaults(run=_cmd_paper)

    exp = sub.add_parser("export-params", help="write a config's controller parameters as a C header")
    exp.add_argument("--config", type=Path, help="TOML config (default: the shipped paper.toml)")
    exp.add_argument("--robot", help="generated robot name or folder (default: from the config)")
    exp.add_argument("--set", action="append", metavar="SECTION.KEY=VALUE",
                     help="override a config value (TOML syntax), repeatable")
    exp.add_argument("--out", type=Path, help="header to write (default: standard output)")
    exp.add_argument("--weights", type=Path, metavar="FILE.npy",
                     help="NN initial weights (e.g. from simulate --weights-out) instead of the config's")
    exp.set_defaults(run=_cmd_export_params)

    from nnosc.verify import report

    report.add_parser(sub)
    from nnosc.runtime import bench
    bench.add_parser(sub)
    return ap


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        return args.run(args)
    except NnoscError as exc:
        print(f"nnosc: error: {exc}", file=sys.stderr)
        return 1
    except BrokenPipeError:  # output piped into a reader that stopped (head)
        sys.stderr.close()
        return 0


if __name__ == "__main__":
    sys.exit(main())

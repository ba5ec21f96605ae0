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
    t0 = time.perf_counter()
    folder = codegen.generate(urdf, tip, args.out, name=args.name, R_ref=R_ref, q_ref=args.ref_q)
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
    gen.set_defaults(run=_cmd_generate)
    return ap


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        return args.run(args)
    except NnoscError as exc:
        print(f"nnosc: error: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())

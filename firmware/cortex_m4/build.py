#!/usr/bin/env python3
"""Build and run the float NN controller on a Cortex-M4F (QEMU mps2-an386).

Steps (each a function, used by tests/test_cortex_m4.py):

1. ``export_params``: ``nnosc export-params`` -> BUILD/puma560_params.h.
2. ``check_host_float``: the controller sources compile on the host with
   ``gcc -std=c99 -Wall -Wextra -Werror -pedantic -Wdouble-promotion
   -Dcasadi_real=float`` (no double promotion anywhere).
3. ``record``: host_record.c (double build) runs the controller closed loop
   against the generated plant and writes BUILD/recorded_inputs.h (float
   arrays of q_m and ref for STEPS samples from reset).
4. ``host_reference``: host_replay.c (float build) steps the controller over
   those inputs and writes BUILD/host_tau.h (its torques).
5. ``cross_compile``: arm-none-eabi-gcc builds BUILD/arm/replay.elf (the
   harness, newlib + semihosting printf) and BUILD/arm/ctrl_only.elf (just
   init + step, no I/O) from the same controller objects.
6. ``run_qemu``: runs an ELF under qemu-system-arm -M mps2-an386.
7. ``sizes`` / ``map_breakdown`` / ``stack_worst``: flash, RAM and stack
   figures of the controller.

usage: python firmware/cortex_m4/build.py [--steps N] [--out DIR]
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
GEN = REPO / "generated" / "puma560"

CTRL_SOURCES = ("puma560_nn_ctrl.c", "puma560_nn_signals.c", "puma560_fk.c", "puma560_ctrl_util.c")
CROSS_CC = "arm-none-eabi-gcc"
CROSS_SIZE = "arm-none-eabi-size"
QEMU = "qemu-system-arm"
TOOLS = (CROSS_CC, CROSS_SIZE, QEMU)

CPU = ["-mcpu=cortex-m4", "-mthumb", "-mfpu=fpv4-sp-d16", "-mfloat-abi=hard"]
# -std=c99 also keeps GCC from contracting a*b+c into vfma (ISO mode:
# -ffp-contract=off), as on the x86-64 host, which has no FMA at -O2.
CROSS_CFLAGS = CPU + ["-std=c99", "-O2", "-ffunction-sections", "-fdata-sections", "-fstack-usage",
                      "-fcallgraph-info=su", "-Dcasadi_real=float", "-Dcasadi_int=int",
                      "-Wall", "-Wextra", "-Wdouble-promotion", "-Werror"]
LDFLAGS = CPU + ["-Wl,--gc-sections", "-T", str(HERE / "link.ld")]
HOST_STRICT = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-Wdouble-promotion", "-Dcasadi_real=float"]

# STM32F4-class budget for the controller alone.
FLASH_BUDGET = 256 * 1024
RAM_BUDGET = 64 * 1024


def missing_tools() -> list[str]:
    return [t for t in TOOLS if shutil.which(t) is None]


def _run(cmd: list[str], **kw) -> subprocess.CompletedProcess:
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        raise RuntimeError(f"command failed ({r.returncode}): {' '.join(map(str, cmd))}\n{r.stdout}{r.stderr}")
    return r


def host_cc() -> str:
    return os.environ.get("CC", "gcc")


def export_params(build: Path) -> Path:
    out = build / "puma560_params.h"
    _run([sys.executable, "-m", "nnosc.cli", "export-params", "--robot", str(GEN), "--out", str(out)])
    return out


def check_host_float(build: Path) -> None:
    """The controller sources, float, strict C99, on the host: any warning fails."""
    obj = build / "strict"
    obj.mkdir(parents=True, exist_ok=True)
    for src in CTRL_SOURCES:
        _run([host_cc(), *HOST_STRICT, "-c", str(GEN / src), "-o", str(obj / (src[:-2] + ".o"))])


def record(build: Path, steps: int) -> Path:
    exe = build / "host_record"
    _run([host_cc(), "-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", f"-I{build}", f"-I{GEN}",
          str(HERE / "host_record.c"), *(str(GEN / s) for s in CTRL_SOURCES), str(GEN / "puma560_fd.c"),
          "-o", str(exe), "-lm"])
    out = build / "recorded_inputs.h"
    _run([str(exe), str(steps), str(out)])
    return out


def host_reference(build: Path) -> dict:
    exe = build / "host_replay"
    _run([host_cc(), "-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-Wdouble-promotion",
          "-Dcasadi_real=float", "-Dcasadi_int=int", "-DREC_WITH_DOUBLE_TAU", f"-I{build}", f"-I{GEN}",
          f"-I{HERE}", str(HERE / "host_replay.c"), *(str(GEN / s) for s in CTRL_SOURCES),
          "-o", str(exe), "-lm"])
    r = _run([str(exe), str(build / "host_tau.h")])
    return parse_output(r.stdout)


def cross_compile(build: Path) -> dict[str, Path]:
    arm = build / "arm"
    arm.mkdir(parents=True, exist_ok=True)
    inc = [f"-I{build}", f"-I{GEN}", f"-I{HERE}"]

    def cc(src: Path, obj: str, *extra: str) -> Path:
        o = arm / obj
        _run([CROSS_CC, *CROSS_CFLAGS, *extra, *inc, "-c", str(src), "-o", str(o)])
        return o

    ctrl = [cc(GEN / s, s[:-2] + ".o") for s in CTRL_SOURCES]
    # The harness prints floats through printf's varargs (explicit casts).
    replay_o = [cc(HERE / "startup.c", "startup.o"), cc(HERE / "replay_main.c", "replay_main.o")]
    bare_o = [cc(HERE / "startup.c", "startup_bare.o", "-DNNOSC_BARE"), cc(HERE / "ctrl_only.c", "ctrl_only.o")]

    replay = arm / "replay.elf"
    _run([CROSS_CC, *LDFLAGS, f"-Wl,-Map={arm / 'replay.map'}", "-nostartfiles", "--specs=rdimon.specs",
          *map(str, ctrl + replay_o), "-lm", "-o", str(replay)])
    only = arm / "ctrl_only.elf"
    _run([CROSS_CC, *LDFLAGS, f"-Wl,-Map={arm / 'ctrl_only.map'}", "-nostartfiles", "-nostdlib",
          *map(str, ctrl + bare_o), "-Wl,--start-group", "-lm", "-lc", "-lgcc", "-Wl,--end-group",
          "-o", str(only)])
    return {"replay": replay, "ctrl_only": only}


def run_qemu(elf: Path, timeout: float = 120.0) -> tuple[int, str, float]:
    cmd = [QEMU, "-M", "mps2-an386", "-nographic",
           "-semihosting-config", "enable=on,target=native", "-kernel", str(elf)]
    t0 = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, stdin=subprocess.DEVNULL)
    return r.returncode, r.stdout + r.stderr, time.perf_counter() - t0


_NUM = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^[-+]?(nan|inf)$", re.I)


def parse_output(text: str) -> dict:
    """'key value key value ...' lines -> {first_key: value, first_key.key: value}."""
    out: dict = {}
    for line in text.splitlines():
        tok = line.split()
        if len(tok) < 2:
            continue
        head = tok[0]
        for i in range(0, len(tok) - 1, 2):
            k, v = tok[i], tok[i + 1]
            if not _NUM.match(v):
                continue
            key = k if i == 0 else f"{head}.{k}"
            out[key] = float(v) if any(c in v for c in ".eEnN") else int(v)
    return out


def sizes(elf: Path) -> dict:
    """Berkeley sizes; flash = text + data, ram = data + bss (static, no stack)."""
    text, data, bss = map(int, _run([CROSS_SIZE, "-B", str(elf)]).stdout.splitlines()[1].split()[:3])
    return {"text": text, "data": data, "bss": bss, "flash": text + data, "ram": data + bss}


_FLASH_SECS = (".text", ".rodata", ".ARM.exidx", ".ARM.extab", ".isr_vector", ".init", ".fini",
               ".init_array", ".fini_array", ".preinit_array")


def map_breakdown(map_file: Path) -> dict:
    """Flash and RAM bytes per input object (archives by member group) from a GNU ld map."""
    lines = map_file.read_text().splitlines()
    try:
        lines = lines[next(i for i, l in enumerate(lines) if l.startswith("Linker script and memory map")):]
    except StopIteration:
        return {}
    out_sec = None
    acc: dict[str, dict[str, int]] = {}
    pend = None
    rx = re.compile(r"^\s+0x[0-9a-f]+\s+0x([0-9a-f]+)\s+(\S.*)$")
    for line in lines:
        if re.match(r"^\.\S+", line):
            out_sec = line.split()[0]
            continue
        m = re.match(r"^ (\.\S+|COMMON)(\s+0x[0-9a-f]+\s+0x([0-9a-f]+)\s+(\S.*))?$", line)
        if m and m.group(2) is None:
            pend = m.group(1)
            continue
        if m:
            size, obj = int(m.group(3), 16), m.group(4)
        elif pend and (m2 := rx.match(line)):
            size, obj = int(m2.group(1), 16), m2.group(2)
        else:
            pend = None
            continue
        pend = None
        if size == 0 or out_sec is None:
            continue
        name = Path(obj.split("(")[0]).name
        if obj.endswith(")"):
            name += "(" + obj.split("(", 1)[1]
        kind = "data" if out_sec == ".data" else "bss" if out_sec == ".bss" else \
            "flash" if out_sec.startswith(_FLASH_SECS) else None
        if kind is None:
            continue
        d = acc.setdefault(name, {"flash": 0, "data": 0, "bss": 0})
        d[kind] += size
    return acc


def group_breakdown(acc: dict) -> dict:
    """Sum map_breakdown by group: controller objects, libm, libc, libgcc, harness."""
    groups: dict[str, dict[str, int]] = {}
    for name, d in acc.items():
        if name.startswith("libm.a"):
            g = "libm"
        elif name.startswith(("libc.a", "libc_nano.a", "librdimon")):
            g = "libc"
        elif name.startswith("libgcc"):
            g = "libgcc"
        elif name.startswith("puma560_"):
            g = "controller"
        else:
            g = "harness"
        s = groups.setdefault(g, {"flash": 0, "data": 0, "bss": 0})
        for k in s:
            s[k] += d[k]
    for s in groups.values():
        s["flash_total"] = s["flash"] + s["data"]
        s["ram"] = s["data"] + s["bss"]
    return groups


def _parse_ci(path: Path) -> tuple[dict[str, int], list[tuple[str, str]]]:
    """Defined functions (name -> static frame bytes) and call edges of a GCC
    -fcallgraph-info=su file; callees without a frame are defined elsewhere."""
    text = path.read_text()
    nodes: dict[str, int] = {}
    for m in re.finditer(r'node: \{ title: "([^"]+)" label: "([^"]*)"', text):
        b = re.search(r"(\d+) bytes", m.group(2))
        if b:
            nodes[m.group(1)] = int(b.group(1))
    edges = re.findall(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"', text)
    return nodes, edges


_PUSH = re.compile(r"\b(push|stmdb\s+sp!,)\s*\{([^}]*)\}")
_VPUSH = re.compile(r"\bvpush\s*\{([^}]*)\}")
_SUBSP = re.compile(r"\bsub(?:w|\.w)?\s+sp,\s*(?:sp,\s*)?#(\d+)")
_CALL = re.compile(r"\b(?:bl|b\.w|b)\s+[0-9a-f]+ <([^>+]+)>")


def _reg_count(regs: str) -> int:
    n = 0
    for part in regs.split(","):
        part = part.strip()
        if "-" in part:
            a, b = part.split("-")
            n += int(b.strip()[1:]) - int(a.strip()[1:]) + 1
        elif part:
            n += 1
    return n


def elf_frames(elf: Path, names: set[str]) -> tuple[dict[str, int], dict[str, set[str]]]:
    """Approximate frames and callees of library functions from the disassembly:
    push/vpush/sub sp in each function, callees by bl and tail b to a symbol."""
    dis = _run(["arm-none-eabi-objdump", "-d", "--no-show-raw-insn", str(elf)]).stdout
    frames: dict[str, int] = {}
    calls: dict[str, set[str]] = {}
    cur = None
    for line in dis.splitlines():
        m = re.match(r"^[0-9a-f]+ <([^>]+)>:$", line)
        if m:
            cur = m.group(1)
            frames[cur] = 0
            calls[cur] = set()
            continue
        if cur is None:
            continue
        if (m := _PUSH.search(line)):
            frames[cur] += 4 * _reg_count(m.group(2))
        elif (m := _VPUSH.search(line)):
            regs = m.group(1)
            frames[cur] += (8 if "d" in regs else 4) * _reg_count(regs.replace("d", "r").replace("s", "r"))
        elif (m := _SUBSP.search(line)):
            frames[cur] += int(m.group(1))
        elif (m := _CALL.search(line)) and m.group(1) != cur:
            calls[cur].add(m.group(1))
    return frames, calls


def stack_worst(arm: Path, root: str = "puma560_nn_step", elf: Path | None = None) -> dict:
    """Worst static stack of root's call chain.

    Controller functions: the frames GCC reports (-fstack-usage .su,
    -fcallgraph-info=su .ci; all 'static', i.e. exact). Functions outside the
    controller (libm's sinf/cosf/atan2f/sqrtf/expf, memcpy/memset): frames
    estimated from the linked ELF's disassembly if elf is given, else 0."""
    frames: dict[str, int] = {}
    calls: dict[str, set[str]] = {}
    for src in CTRL_SOURCES:
        nodes, edges = _parse_ci(arm / (src[:-2] + ".ci"))
        frames.update(nodes)
        for a, b in edges:
            calls.setdefault(a, set()).add(b)
    kinds = {}
    for src in CTRL_SOURCES:
        for line in (arm / (src[:-2] + ".su")).read_text().splitlines():
            loc, b, kind = line.split("\t")
            kinds[loc.rsplit(":", 1)[-1]] = kind
    lib_frames, lib_calls = elf_frames(elf, set()) if elf else ({}, {})
    external: dict[str, int] = {}

    def worst(f: str, seen: tuple) -> tuple[int, list[str]]:
        if f in frames:
            own, callees = frames[f], calls.get(f, ())
        else:
            own, callees = lib_frames.get(f, 0), lib_calls.get(f, ())
            external[f] = own
        best, path = 0, []
        for g in callees:
            if g in seen:
                continue
            w, p = worst(g, seen + (g,))
            if w > best:
                best, path = w, p
        return own + best, [f] + path

    total, path = worst(root, (root,))
    ctrl_only = sum(frames[f] for f in path if f in frames)
    return {"bytes": total, "controller_bytes": ctrl_only, "path": path,
            "frames": {f: frames.get(f, external.get(f)) for f in path},
            "kinds": {f: kinds.get(f, "lib (disassembly)") for f in path},
            "external": external}


def build_all(build: Path, steps: int) -> dict:
    build.mkdir(parents=True, exist_ok=True)
    t = {}
    t0 = time.perf_counter()
    export_params(build)
    check_host_float(build)
    t["host_strict_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    record(build, steps)
    t["record_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    host = host_reference(build)
    t["host_replay_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    elfs = cross_compile(build)
    t["cross_s"] = time.perf_counter() - t0
    return {"host": host, "elfs": elfs, "times": t}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=2000, help="recorded samples from reset (default 2000)")
    ap.add_argument("--out", type=Path, default=Path("build/cortex_m4"), help="build folder")
    args = ap.parse_args(argv)
    if missing := missing_tools():
        print(f"missing tools: {', '.join(missing)}", file=sys.stderr)
        return 2
    res = build_all(args.out.resolve(), args.steps)
    rc, out, secs = run_qemu(res["elfs"]["replay"])
    print(out, end="")
    rc2, out2, secs2 = run_qemu(res["elfs"]["ctrl_only"])
    arm = args.out.resolve() / "arm"
    summary = {
        "host": res["host"],
        "times_s": {**res["times"], "qemu_replay_s": secs, "qemu_ctrl_only_s": secs2},
        "qemu_rc": rc, "qemu_ctrl_only_rc": rc2,
        "replay": parse_output(out),
        "sizes_replay_elf": sizes(res["elfs"]["replay"]),
        "sizes_ctrl_only_elf": sizes(res["elfs"]["ctrl_only"]),
        "ctrl_only_groups": group_breakdown(map_breakdown(arm / "ctrl_only.map")),
        "replay_groups": group_breakdown(map_breakdown(arm / "replay.map")),
        "stack_static": stack_worst(arm, elf=res["elfs"]["ctrl_only"]),
    }
    print(json.dumps(summary, indent=1, default=str))
    return 0 if rc == 0 and rc2 == 0 else 1


if __name__ == "__main__":
    sys.exit(main())

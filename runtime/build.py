"""Compiling generated C into a shared library, cached by content.

The cache key is the SHA-256 of every source and header, the compiler's
version line and the flags, so a regenerated model or a different compiler
never reuses a stale library. Libraries go to ``$NNOSC_CACHE`` (default
``~/.cache/nnosc``) and appear there atomically.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from nnosc.errors import BuildError

DEFAULT_FLAGS = ("-std=c99", "-O2", "-fPIC")


def cache_dir() -> Path:
    """Folder of compiled libraries."""
    return Path(os.environ.get("NNOSC_CACHE", Path.home() / ".cache" / "nnosc"))


def _compiler() -> str:
    cc = os.environ.get("CC", "cc")
    if shutil.which(cc) is None:
        raise BuildError(f"C compiler '{cc}' not found; install gcc or set CC")
    return cc


def _key(sources: list[Path], headers: list[Path], cc: str, flags: tuple[str, ...]) -> str:
    h = hashlib.sha256()
    version = subprocess.run([cc, "--version"], capture_output=True, text=True).stdout.splitlines()[:1]
    h.update(repr((version, flags)).encode())
    for p in sorted(sources + headers):
        h.update(p.name.encode() + b"\0" + p.read_bytes() + b"\0")
    return h.hexdigest()[:24]


def shared_library(folder: str | Path, flags: tuple[str, ...] = DEFAULT_FLAGS, jobs: int | None = None,
                   extra: tuple[tuple[Path, tuple[str, ...]], ...] = (), name: str | None = None,
                   only: tuple[str, ...] | None = None) -> Path:
    """Compile every ``*.c`` of ``folder`` into one shared library; return its path.

    Parameters
    ----------
    folder : a generated robot folder.
    flags : compiler flags (``-fPIC`` is needed for a shared library).
    jobs : parallel compiler processes (default: the number of CPUs).
    extra : further (source, extra flags) compiled into the same library, with
        ``folder`` on their include path (the simulator core).
    name : library name (default: the folder's).
    only : file names of the folder to compile (default: every ``*.c``).
    """
    folder = Path(folder)
    headers = sorted(folder.glob("*.h"))
    # (source, flags, headers it may include)
    units = [(src, tuple(flags), headers) for src in sorted(folder.glob("*.c"))
             if only is None or src.name in only]
    if not units:
        raise BuildError(f"no C sources in {folder}")
    for src, more in extra:
        src = Path(src)
        units.append((src, (*flags, f"-I{folder}", *more), headers + sorted(src.parent.glob("*.h"))))
    cc = _compiler()
    h = hashlib.sha256()
    for src, fl, hdr in units:
        h.update(_key([src], hdr, cc, fl).encode())
    key = h.hexdigest()[:24]
    lib = cache_dir() / f"{name or folder.name}-{key}.so"
    if lib.is_file():
        return lib
    lib.parent.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix="build-", dir=lib.parent))
    try:
        def compile_one(unit) -> Path:
            # Objects are cached one by one, so a regeneration that changes a
            # few files recompiles only those.
            src, fl, hdr = unit
            obj = cache_dir() / "obj" / f"{src.stem}-{_key([src], hdr, cc, fl)}.o"
            if not obj.is_file():
                obj.parent.mkdir(parents=True, exist_ok=True)
                tmp_obj = work / (src.stem + ".o")
                _run([cc, *fl, "-c", str(src), "-o", str(tmp_obj)])
                os.replace(tmp_obj, obj)
            return obj

        with ThreadPoolExecutor(max_workers=jobs or os.cpu_count() or 1) as pool:
            objects = list(pool.map(compile_one, units))
        tmp_lib = work / "lib.so"
        _run([cc, "-shared", *[str(o) for o in objects], "-o", str(tmp_lib), "-lm"])
        os.replace(tmp_lib, lib)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return lib


def _run(cmd: list[str]) -> None:
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        first = (proc.stderr.strip().splitlines() or ["(no output)"])[0]
        raise BuildError(f"compiling failed: {' '.join(cmd[:2])} ... : {first}")

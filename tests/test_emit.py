"""Properties of the emitted C: strict compilation, determinism, headers."""

from __future__ import annotations

import filecmp
import shutil
import subprocess
from pathlib import Path

import pytest

from nnosc import codegen

REPO = Path(__file__).resolve().parent.parent
STRICT = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O0", "-c"]


def _shipped() -> Path:
    from nnosc.runtime.robot import generated_folder

    return generated_folder("puma560")


@pytest.fixture(scope="module")
def fresh(tmp_path_factory):
    return codegen.generate(out_dir=tmp_path_factory.mktemp("fresh"))


def _same_tree(a: Path, b: Path) -> list[str]:
    cmp = filecmp.dircmp(a, b)
    names = sorted(set(cmp.left_list) | set(cmp.right_list))
    return [n for n in names if not ((a / n).is_file() and (b / n).is_file() and
                                     (a / n).read_bytes() == (b / n).read_bytes())]


def test_generation_is_deterministic(fresh, tmp_path):
    again = codegen.generate(out_dir=tmp_path)
    assert _same_tree(fresh, again) == []


def test_shipped_code_is_current(fresh):
    assert _same_tree(fresh, _shipped()) == [], "generated/ is stale: run 'nnosc generate'"


@pytest.mark.parametrize("cc", ["gcc", "clang"])
def test_compiles_strictly(cc, tmp_path):
    if shutil.which(cc) is None:
        pytest.skip(f"{cc} not installed")
    folder = _shipped()
    header = folder / "puma560.h"
    for src in sorted(folder.glob("*.c")):
        # -include checks every declaration of the header against its definition.
        cmd = [cc, *STRICT, "-include", str(header), str(src), "-o", str(tmp_path / (src.stem + ".o"))]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        assert proc.returncode == 0, f"{src.name}: {proc.stderr[:2000]}"


def test_float_build_compiles(tmp_path):
    folder = _shipped()
    src = folder / "puma560_Mx.c"
    cmd = ["gcc", *STRICT, "-Dcasadi_real=float", "-include", str(folder / "puma560.h"), str(src),
           "-o", str(tmp_path / "mx.o")]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[:2000]


def test_float_controllers_stay_single_precision(tmp_path):
    """Every controller source in single precision: no float is promoted to
    double, neither by a literal nor by a math call (tgmath)."""
    import json

    folder = _shipped()
    libs = json.loads((folder / "manifest.json").read_text())["control"]["libraries"]
    for name in sorted({s for k in ("common", "nn", "id", "pd") for s in libs[k]}):
        cmd = ["gcc", *STRICT, "-Wdouble-promotion", "-Dcasadi_real=float", "-Dcasadi_int=int", f"-I{folder}",
               str(folder / name), "-o", str(tmp_path / "x.o")]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        assert proc.returncode == 0, f"{name}: {proc.stderr[:2000]}"


def test_c_sources_use_only_libc_and_libm():
    for src in _shipped().glob("*.c"):
        includes = {ln.split()[1] for ln in src.read_text().splitlines() if ln.startswith("#include")}
        local = {'"puma560.h"', '"puma560_ctrl.h"'}
        assert includes <= {"<math.h>", "<float.h>", "<string.h>", "<stdlib.h>"} | local, (src.name, includes)
        assert "malloc" not in src.read_text()


def test_header_documents_every_function():
    folder = _shipped()
    import json

    manifest = json.loads((folder / "manifest.json").read_text())
    text = (folder / "puma560.h").read_text()
    for f in manifest["functions"]:
        assert f"/* {f['name']}: " in text
        assert f"#define {f['name'].upper()}_SZ_W {f['work']['sz_w']}" in text
        assert f"int {f['name']}(const casadi_real **arg" in text


def test_c_caller_with_static_buffers(tmp_path):
    """A plain C program calls Mx with stack buffers sized by the header macros."""
    folder = _shipped()
    prog = tmp_path / "main.c"
    prog.write_text(
        '#include <stdio.h>\n#include "puma560.h"\n'
        "int main(void) {\n"
        "  casadi_real q[6] = {0.1, 0.8, -2.5, 0.2, 0.6, 0.0}, mx[36];\n"
        "  const casadi_real *arg[PUMA560_MX_SZ_ARG] = {q};\n"
        "  casadi_real *res[PUMA560_MX_SZ_RES] = {mx};\n"
        "  casadi_int iw[PUMA560_MX_SZ_IW + 1];\n  casadi_real w[PUMA560_MX_SZ_W + 1];\n"
        "  if (puma560_Mx(arg, res, iw, w, 0)) return 1;\n"
        '  printf("%.17g %.17g\\n", mx[0], mx[35]);\n  return 0;\n}\n'
    )
    exe = tmp_path / "main"
    cmd = ["gcc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", f"-I{folder}", str(prog),
           str(folder / "puma560_Mx.c"), "-lm", "-o", str(exe)]
    subprocess.run(cmd, check=True, capture_output=True)
    out = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout.split()
    import numpy as np

    import nnosc

    mx = nnosc.load("puma560").Mx(np.array([0.1, 0.8, -2.5, 0.2, 0.6, 0.0]))
    assert float(out[0]) == mx[0, 0] and float(out[1]) == mx[5, 5]

"""Emission of a robot's terms as dependency-free C99.

Layout of ``<out>/<robot>/``:

``<robot>_<term>.c``, ``<robot>_<term>_jac_<input>.c``
    CasADi-generated C for one term, and for its Jacobian with respect to
    each input, one function per file.
``<robot>.h``
    The only header a caller needs: every function with its inputs, outputs,
    sizes, units and work-array sizes (also as macros, for static buffers).
``manifest.json``
    The same facts for tools (the Python view reads it).

The folder is written elsewhere and moved into place at the end, so a failed
generation leaves an existing folder untouched. Nothing in the output
depends on time, paths or the machine: same inputs, same bytes.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import tempfile
from pathlib import Path

import casadi as ca

from nnosc.codegen.term import Term

CG_OPTIONS = {"with_header": False, "verbose": False}

# A C function definition emitted by CasADi: "<ret> <name>(<params>) {"
_DEF = re.compile(r"^((?:static |CASADI_SYMBOL_EXPORT )?[\w ]+?\**\s*\w+)\(([^()]*)\)\s*\{\s*$")


def _void_unused(src: str) -> str:
    """Mark every parameter of every function definition as used.

    CasADi's generated functions share one signature whether or not they
    touch ``iw``, ``w`` or ``mem``; ``(void)p;`` keeps -Wextra -Werror quiet
    without compiler-specific pragmas.
    """
    out = []
    for line in src.splitlines(keepends=True):
        out.append(line)
        m = _DEF.match(line.rstrip("\n"))
        if not m or m.group(2).strip() in ("", "void"):
            continue
        names = [p.strip().split()[-1].lstrip("*") for p in m.group(2).split(",")]
        out.append("  " + " ".join(f"(void){p};" for p in names) + "\n")
    return "".join(out)


# Math calls of the generated C, in the precision of casadi_real.
MATH = ("sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp", "log", "sqrt",
        "pow", "fabs", "floor", "ceil", "fmin", "fmax", "copysign", "erf", "expm1", "log1p")
_CALL = re.compile(r"(?<![\w.])(" + "|".join(MATH) + r")\(")
# A float literal inside an expression: "(1./a012)".
_STMT = re.compile(r"^(\s+\w+(?:\[\d+\])*=)(.*;)$")
_LITERAL = re.compile(r"(?<![\w.])(\d+\.\d*(?:e[-+]?\d+)?)(?![\w.])")
_PURE_LITERAL = re.compile(r"^-?\d+\.\d*(?:e[-+]?\d+)?;$")
# Chooses sinf or sin, ... by what casadi_real expands to, in the
# preprocessor (C99, no <tgmath.h>: newlib's does not build).
PRECISION = """/* Math calls in the precision of casadi_real: NNOSC_M(sin) is sinf when
 * casadi_real is float, sin when it is double. */
#define NNOSC_CAT_(a, b) a##b
#define NNOSC_CAT(a, b) NNOSC_CAT_(a, b)
#define NNOSC_REAL_IS_double 0
#define NNOSC_REAL_IS_float 1
#if NNOSC_CAT(NNOSC_REAL_IS_, casadi_real)
#define NNOSC_M(fn) fn##f
#else
#define NNOSC_M(fn) fn
#endif
"""


def _single_precision_safe(src: str) -> str:
    """Math and literals in the precision of casadi_real, so it may be float.

    Every math call becomes NNOSC_M(f)(...) (see PRECISION, inserted after the
    casadi_real default). A literal assigned on its own (``a=1.5e-01;``) is
    converted once at compile time; one inside an expression is cast to
    casadi_real. So a float build has no double promotion (-Wdouble-promotion).
    """
    out, done = [], False
    lines = src.splitlines(keepends=True)
    for i, line in enumerate(lines):
        m = _STMT.match(line.rstrip("\n"))
        if m:
            rhs = m.group(2)
            if not _PURE_LITERAL.match(rhs) and _LITERAL.search(rhs):
                rhs = _LITERAL.sub(r"((casadi_real)\1)", rhs)
            line = m.group(1) + _CALL.sub(r"NNOSC_M(\1)(", rhs) + "\n"
        out.append(line)
        if not done and line.startswith("#define casadi_real double") and lines[i + 1].startswith("#endif"):
            out.append(lines[i + 1])
            out.append("\n" + PRECISION)
            lines[i + 1] = ""
            done = True
    if not done:
        raise ValueError("generated C without the casadi_real default")
    return "".join(out)


def jacobians(f: ca.Function, name: str, only: tuple[str, ...] | None = None) -> list[ca.Function]:
    """f's Jacobian w.r.t. each input (or those named in ``only``).

    Outputs d<out>_d<in> = d vec(out) / d in, one per output of f.
    """
    sx_in = f.sx_in()
    sx_out = f.call(sx_in)
    result = []
    for i, arg in enumerate(sx_in):
        in_name = f.name_in(i)
        if only is not None and in_name not in only:
            continue
        outs = [ca.densify(ca.jacobian(ca.vec(o), arg)) for o in sx_out]
        out_names = [f"d{f.name_out(k)}_d{in_name}" for k in range(f.n_out())]
        result.append(ca.Function(f"{name}_jac_{in_name}", sx_in, outs, f.name_in(), out_names))
    return result


def _info(f: ca.Function, doc: str, units: dict[str, str]) -> dict:
    sz_arg, sz_res, sz_iw, sz_w = f.sz_arg(), f.sz_res(), f.sz_iw(), f.sz_w()
    return {
        "name": f.name(),
        "doc": doc,
        "inputs": [
            {"name": f.name_in(i), "shape": [f.size1_in(i), f.size2_in(i)], "unit": units.get(f.name_in(i), "")}
            for i in range(f.n_in())
        ],
        "outputs": [
            {"name": f.name_out(i), "shape": [f.size1_out(i), f.size2_out(i)], "unit": units.get(f.name_out(i), "")}
            for i in range(f.n_out())
        ],
        "work": {"sz_arg": sz_arg, "sz_res": sz_res, "sz_iw": sz_iw, "sz_w": sz_w},
        "instructions": f.n_instructions(),
    }


def _jac_units(term: Term, in_name: str) -> dict[str, str]:
    u_in = term.units.get(in_name, "")
    units = {n: u for n, u in term.units.items() if n in dict(term.inputs)}
    for out_name, _ in term.outputs:
        units[f"d{out_name}_d{in_name}"] = f"({term.units.get(out_name, '')}) / ({u_in})"
    return units


def emit(robot: str, terms: list[Term], out_dir: str | Path, meta: dict, extras=None) -> Path:
    """Write ``<out_dir>/<robot>/`` atomically and return its path.

    Parameters
    ----------
    robot : robot name, used as the C symbol prefix (``<robot>_``).
    terms : symbolic terms from :func:`nnosc.codegen.opspace.build`.
    out_dir : parent folder; created if missing.
    meta : facts recorded in the manifest and header (source hash, tip, ...).
    extras : optional callable(manifest) -> (manifest entries, {file name: text})
        for files rendered from the functions' facts (controller library,
        build files).
    """
    prefix = robot + "_"
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    final = out_dir / robot
    stage = Path(tempfile.mkdtemp(prefix=f".{robot}-", dir=out_dir))
    try:
        functions = []
        for term in terms:
            f = term.function(prefix)
            fam = [(f, term.doc, term.units)]
            jac_inputs = [n for n, _ in term.inputs if term.jac is None or n in term.jac]
            for jf in jacobians(f, f.name(), term.jac):
                in_name = jf.name().rsplit("_jac_", 1)[1]
                fam.append((jf, f"Jacobian of {f.name()} w.r.t. {in_name}", _jac_units(term, in_name)))
            # One file per function: a caller compiles only what it uses, and
            # the large Jacobians never slow the build of the functions.
            infos = []
            for fn, doc, units in fam:
                cg = ca.CodeGenerator(fn.name() + ".c", CG_OPTIONS)
                cg.add(fn)
                (stage / f"{fn.name()}.c").write_text(_single_precision_safe(_void_unused(cg.dump())))
                infos.append({**_info(fn, doc, units), "source": f"{fn.name()}.c"})
            infos[0]["jacobians"] = jac_inputs
            functions += infos
        manifest = {"robot": robot, "prefix": prefix, **meta, "functions": functions}
        if extras is not None:
            entries, files = extras(manifest)
            manifest.update(entries)
            for name, text in files.items():
                (stage / name).write_text(text)
        (stage / "manifest.json").write_text(json.dumps(manifest, indent=1, sort_keys=True) + "\n")
        (stage / f"{robot}.h").write_text(header(manifest))
        os.chmod(stage, 0o755)
        _replace(stage, final)
    except BaseException:
        shutil.rmtree(stage, ignore_errors=True)
        raise
    return final


def _replace(stage: Path, final: Path) -> None:
    """Move ``stage`` to ``final``, replacing an existing folder."""
    if final.exists():
        old = final.with_name(f".{final.name}.old")
        shutil.rmtree(old, ignore_errors=True)
        final.rename(old)
        stage.rename(final)
        shutil.rmtree(old)
    else:
        stage.rename(final)


def _shape(shape) -> str:
    r, c = shape
    return f"[{r}]" if c == 1 else f"[{r}x{c}]"


def header(manifest: dict) -> str:
    """The documented C header of a generated robot."""
    robot, prefix = manifest["robot"], manifest["prefix"]
    guard = f"NNOSC_{robot.upper()}_H"
    up = prefix.upper()
    fns = manifest["functions"]
    lines = [
        f"/* {robot}.h: operational-space model of '{robot}', generated by nnosc. Do not edit. */",
        "/*",
        f" * Source URDF sha256: {manifest['urdf_sha256']}",
        f" * Tip frame: {manifest['tip']}; joints: {', '.join(manifest['joints'])}",
        f" * Task reference orientation R_ref (row-major): {manifest['R_ref']}",
        " *",
        " * Operational coordinates x = (p [m], roll, pitch, yaw [rad]) with",
        " * R_ref^T R = Rz(yaw) Ry(pitch) Rx(roll); singular at pitch = +-pi/2.",
        " *",
        " * Calling convention (every function):",
        " *   int f(const casadi_real **arg, casadi_real **res,",
        " *         casadi_int *iw, casadi_real *w, int mem);",
        " *   arg[i] points to input i, res[i] to output i; all dense, column-major.",
        " *   A NULL arg[i] reads as zeros; a NULL res[i] is not written.",
        " *   iw, w: caller-provided work arrays of at least <F>_SZ_IW and <F>_SZ_W",
        " *   elements; arg and res need at least <F>_SZ_ARG and <F>_SZ_RES slots.",
        " *   mem: pass 0. Returns 0. No heap, no global state: functions are",
        " *   reentrant given separate work arrays.",
        " * Jacobians: <f>_jac_<in> returns d vec(out)/d in for each output, named",
        " *   d<out>_d<in>, of size numel(out) x numel(in).",
        " * Types: casadi_real defaults to double (define it as float for a float",
        " *   build, consistently for the header and the sources); casadi_int to",
        " *   long long int.",
        " */",
        f"#ifndef {guard}",
        f"#define {guard}",
        "",
        "#ifndef casadi_real",
        "#define casadi_real double",
        "#endif",
        "#ifndef casadi_int",
        "#define casadi_int long long int",
        "#endif",
        "",
        *PRECISION.splitlines(),
        "",
        "#ifdef __cplusplus",
        'extern "C" {',
        "#endif",
        "",
        f"#define {up}NQ {len(manifest['joints'])}",
    ]
    for key in ("sz_arg", "sz_res", "sz_iw", "sz_w"):
        lines.append(f"#define {up}{key.upper()}_MAX {max(f['work'][key] for f in fns)}")
    lines.append("")
    for f in fns:
        name = f["name"]
        macro = name.upper()
        lines.append(f"/* {name}: {f['doc']}")
        for io, kind in (("inputs", "in "), ("outputs", "out")):
            for i, a in enumerate(f[io]):
                lines.append(f" *   {kind} {i} {a['name']:<12} {_shape(a['shape']):<8} {a['unit']}")
        lines.append(" */")
        for key in ("sz_arg", "sz_res", "sz_iw", "sz_w"):
            lines.append(f"#define {macro}_{key.upper()} {f['work'][key]}")
        lines.append(
            f"int {name}(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);"
        )
        lines.append(f"int {name}_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);")
        lines.append(f"casadi_int {name}_n_in(void);")
        lines.append(f"casadi_int {name}_n_out(void);")
        lines.append(f"const casadi_int *{name}_sparsity_in(casadi_int i);")
        lines.append(f"const casadi_int *{name}_sparsity_out(casadi_int i);")
        lines.append("")
    lines += ["#ifdef __cplusplus", "}", "#endif", "", f"#endif /* {guard} */", ""]
    return "\n".join(lines)

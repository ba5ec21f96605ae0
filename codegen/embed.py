"""The embeddable controller library of a generated robot.

Per robot ``<p>``, beside the CasADi functions:

``<p>_ctrl.h``
    The controller API: for ``c`` in nn, id, pd, a params struct, a context
    struct (all memory, sized by macros) and ``<p>_<c>_init/reset/step``.
``<p>_nn_ctrl.c``, ``<p>_id_ctrl.c``, ``<p>_pd_ctrl.c``, ``<p>_ctrl_util.c``
    Their C99, rendered from ``templates/``.

The structs are described here once, as data, and rendered both into the
header and into the manifest, from which the Python front builds matching
ctypes structures; the two cannot disagree. Which sources each controller
needs is recorded too (``libraries``), for the CMake package and the size
report: the NN controller needs fk and ``nn_signals`` only, not M_x, B_x or
any Jacobian.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from string import Template

TEMPLATES = Path(__file__).parent / "templates"
CONTROLLERS = ("nn", "id", "pd")
ACTIVATION_C = {
    "sigmoid": "#define NN_ACT(u, s, ds) do { (s) = 1 / (1 + NNOSC_M(exp)(-(u))); (ds) = (s) * (1 - (s)); } while (0)",
    "tanh": "#define NN_ACT(u, s, ds) do { (s) = NNOSC_M(tanh)(u); (ds) = 1 - (s) * (s); } while (0)",
}
STATUS = {"OK": 0, "EBADARG": 1, "EINPUT": 2, "ENONFINITE": 3, "EFUNC": 4}


@dataclasses.dataclass(frozen=True)
class Field:
    """One struct member: C type ("real", "int", "long" or a pointer type), count (0: scalar)."""

    name: str
    ctype: str
    count: int
    doc: str

    def c(self, prefix: str) -> str:
        t = {"real": "casadi_real", "int": "int", "long": "long", "iwork": "casadi_int"}.get(self.ctype, self.ctype)
        t = t.replace("@", prefix)
        sep = "" if t.endswith("*") else " "
        dim = f"[{self.count}]" if self.count else ""
        return f"  {t}{sep}{self.name}{dim};"


def _sizes(manifest: dict) -> dict:
    fns = {f["name"][len(manifest["prefix"]):]: f["work"] for f in manifest["functions"]}
    layout = manifest["nn_layout"]
    n = layout["n"]

    def work(*names):
        return {k: max(1, max(fns[m][k] for m in names)) for k in ("sz_arg", "sz_res", "sz_iw", "sz_w")}

    return {
        "n": n, "nref": 3 * n, "nobs": 3 * n, "nw": layout["size"], "ngain": 5 * n, "ntune": 4 * n + 5,
        "nfront": n + n * n + 6 * n + 3 * n, "hidden_max": max(layout["hidden"]),
        "ny": sum(o for o in (n * n, n * n, n, n)),
        "work": {"nn": work("fk", "nn_signals"), "id": work("fk", "id_control"), "pd": work("fk", "pd_control")},
    }


def structs(manifest: dict) -> dict[str, list[Field]]:
    """Params and context structs of the three controllers, by C type name suffix."""
    z = _sizes(manifest)
    n, up = z["n"], manifest["prefix"].upper()
    Q = f"{up}NQ"

    def work(c):
        w = z["work"][c]
        return [
            Field("work", "real", w["sz_w"], "work: generated functions"),
            Field("iwork", "iwork", w["sz_iw"], "work: generated functions"),
            Field("arg", "const casadi_real *", w["sz_arg"], "work: argument slots"),
            Field("res", "casadi_real *", w["sz_res"], "work: result slots"),
        ]

    common_params = [
        Field("tau_max", "real", n, f"torque limits [N m] ({Q}), > 0; the step clips to +-tau_max"),
        Field("enc_res", "real", n, "encoder resolution [rad per count] at the joint, 0: exact; the step "
              "does not use it (q_m = enc_res counts + offset is the caller's), simulators quantize with it"),
    ]
    fb_state = [
        Field("params", f"const @{{c}}_params *", 0, "parameters (caller-owned, must outlive the context)"),
        Field("k", "long", 0, "samples done since the last reset"),
        Field("saturated", "int", 0, "bit i set: joint i was clipped at the last step"),
        Field("x", "real", n, "x from the last q_m [m, rad]: the next backward difference starts here"),
        Field("xd_est", "real", n, "filtered velocity estimate of x [m/s, rad/s]"),
    ]
    out = {
        "nn_params": [
            Field("h", "real", 0, "sample time [s], > 0"),
            Field("gain", "real", z["ngain"], "Lambda_1 [1/s], Lambda_i [1/s^2], Lambda_2 [1/s], I_D [1/s], "
                  "K_v [N s/m, N m s/rad], NQ each, > 0"),
            Field("tune", "real", z["ntune"], "F_M, F_B, F_g, F_f (NQ each: the rate of output row i), "
                  "G_M, G_B, G_g, G_f, kappa; zero rates freeze the weights"),
            *common_params,
            Field("w0", "real", z["nw"], "initial weight estimates (reset copies them)"),
        ],
        "nn_ctx": [
            Field("params", "const @nn_params *", 0, "parameters (caller-owned, must outlive the context)"),
            Field("k", "long", 0, "samples done since the last reset"),
            Field("cur", "int", 0, "half of w_buf that holds the current weights (0 or 1)"),
            Field("saturated", "int", 0, "bit i set: joint i was clipped at the last step"),
            Field("obs", "real", z["nobs"], "observer: xhat [m, rad], z [m/s, rad/s], int e [m s, rad s]"),
            Field("x", "real", n, "x from the last q_m [m, rad]"),
            Field("xhat_dot", "real", n, "velocity estimate xhat' (28) of the last step [m/s, rad/s]"),
            Field("s", "real", n, "s = r1 + r2 (23) of the last step [m/s, rad/s]"),
            Field("tau", "real", n, "torque of the last step, clipped [N m]"),
            Field("w_bound", "real", 0, "upper bound on |w| (the finiteness check's)"),
            Field("w_buf", "real", 2 * z["nw"], "weight estimates at cur * NN_NW (see _nn_weights); the "
                  "other half is work"),
            Field("front", "real", z["nfront"], "work: outputs of nn_signals"),
            Field("z_q", "real", 1 + n, "work: input (1, q_m) of the M_x and g_x networks"),
            Field("z_b", "real", 1 + 2 * n, "work: input (1, q_m, xd_0) of the B_x network"),
            Field("z_f", "real", 1 + 2 * n, "work: input (1, q_m, qhat') of the f_x network"),
            Field("grad", "real", 2 * n * n, "work: vec(s xdd_r^T), vec(s xd_r^T)"),
            Field("y", "real", z["ny"], "work: network outputs M_x^, B_x^ (column-major), g_x^, f_x^"),
            Field("hid", "real", z["hidden_max"], "work: hidden layer"),
            Field("dhid", "real", z["hidden_max"], "work: its derivative"),
            Field("wg", "real", z["hidden_max"], "work: W g"),
            *work("nn"),
        ],
    }
    for c, ng, doc in (("id", 3 * n, "K_P [1/s^2], K_D [1/s], K_I [1/s^3], NQ each, > 0 (per unit error, "
                                     "accelerations)"),
                       ("pd", 2 * n, "K_P [N/m, N m/rad], K_D [N s/m, N m s/rad], NQ each, > 0")):
        out[f"{c}_params"] = [
            Field("h", "real", 0, "sample time [s], > 0"),
            Field("gain", "real", ng, doc),
            *common_params,
            Field("vel_filter_tc", "real", 0, "time constant of the velocity low-pass [s], >= 0 (0: none)"),
        ]
        state = [dataclasses.replace(f, ctype=f.ctype.replace("{c}", c)) for f in fb_state]
        if c == "id":
            state.append(Field("int_e", "real", n, "integral of e = x_d - x [m s, rad s]"))
        state.append(Field("tau", "real", n, "torque of the last step, clipped [N m]"))
        out[f"{c}_ctx"] = state + work(c)
    return out


def _render_struct(prefix: str, name: str, fields: list[Field]) -> str:
    lines = [f"typedef struct {{"]
    for f in fields:
        lines.append(f"{f.c(prefix):<44} /* {f.doc} */")
    lines.append(f"}} {prefix}{name};")
    return "\n".join(lines)


def _template(name: str, **subs) -> str:
    return Template((TEMPLATES / name).read_text()).substitute(**subs)


def _sizes_block(manifest: dict) -> str:
    z, up = _sizes(manifest), manifest["prefix"].upper()
    lines = [
        f"#define {up}NREF {z['nref']}       /* reference sample: x_d, xd_d, xdd_d */",
        f"#define {up}NN_NOBS {z['nobs']}    /* observer state: xhat, z, int e */",
        f"#define {up}NN_NW {z['nw']}      /* NN weights */",
        f"#define {up}NN_NGAIN {z['ngain']}   /* NN gains */",
        f"#define {up}NN_NTUNE {z['ntune']}   /* NN tuning rates */",
        f"#define {up}ID_NGAIN {3 * z['n']}",
        f"#define {up}PD_NGAIN {2 * z['n']}",
        "/* Offsets of the weight blocks in the weight vector (column-major blocks). */",
    ]
    off = 0
    for name, (r, c) in manifest["nn_layout"]["blocks"]:
        lines.append(f"#define {up}NN_OFF_{name.upper()} {off}  /* {r} x {c} */")
        off += r * c
    return "\n".join(lines)


NET_NAMES = {"M": "M_x network (35)", "B": "B_x network (36)", "g": "g_x network (35)", "f": "f_x network (36)"}


def _nets(manifest: dict) -> tuple[str, str]:
    """The four network functions and their calls in the step."""
    layout = manifest["nn_layout"]
    n = layout["n"]
    blocks = dict((name, (r, c)) for name, (r, c) in layout["blocks"])
    offs, off = {}, 0
    for name, (r, c) in layout["blocks"]:
        offs[name] = off
        off += r * c
    z = {"M": "zq", "B": "zb", "g": "zq", "f": "zf"}
    g = {"M": "gM", "B": "gB", "g": "s", "f": "s"}
    defs, calls = [], []
    for t_i, t in enumerate("MBgf"):
        k, m = blocks[f"W_{t}"]
        l = blocks[f"V_{t}"][0]
        defs.append(_template("nn_net.c.in", NAME=NET_NAMES[t], T=t, L=l, K=k, M=m))
        W, V = offs[f"W_{t}"], offs[f"V_{t}"]
        calls.append(f"  b = nn_net_{t}({z[t]}, w + {W}, w + {V}, {g[t]}, tune + {t_i * n}, tune[{4 * n + t_i}], "
                     f"kappa, h, ctx->w_bound,\n                  y{t}, wn + {W}, wn + {V}, ctx->hid, ctx->dhid, ctx->wg);")
        calls.append("  bound = (b > bound || b != b) ? b : bound;")
    return "\n".join(defs), "\n".join(calls)


def _kernel_call(prefix: str, c: str) -> str:
    if c == "id":
        args = ["q_m", "xd", "ctx->int_e", "ref", "p->gain"]
    else:
        args = ["q_m", "xd", "ref", "p->gain"]
    lines = [f"  ctx->arg[{i}] = {a};" for i, a in enumerate(args)]
    lines += ["  ctx->res[0] = tc; ctx->res[1] = F; ctx->res[2] = xo;",
              f"  if ({prefix}{c}_control(ctx->arg, ctx->res, ctx->iwork, ctx->work, 0)) return "
              f"{prefix.upper()}EFUNC;"]
    return "\n".join(lines)


def _strip(text: str, keep: str, drop: str) -> str:
    out = []
    for line in text.splitlines(keepends=True):
        if f"/* @{drop} */" in line:
            continue
        out.append(line.replace(f" /* @{keep} */", ""))
    return "".join(out)


def sources(manifest: dict) -> dict[str, str]:
    """File name -> text of the controller library of a robot."""
    prefix = manifest["prefix"]
    p, up = prefix[:-1], prefix.upper()[:-1]
    st = structs(manifest)
    rendered = "\n\n".join(_render_struct(prefix, name, fields).replace("@", prefix) for name, fields in st.items())
    nets, calls = _nets(manifest)
    files = {
        f"{p}_ctrl.h": _template("ctrl.h.in", P=p, U=up, SIZES=_sizes_block(manifest), STRUCTS=rendered),
        f"{p}_ctrl_util.c": _template("ctrl_util.c.in", P=p, U=up),
        f"{p}_nn_ctrl.c": _template("nn_ctrl.c.in", P=p, U=up, ACT=ACTIVATION_C[manifest["nn_layout"]["activation"]],
                                    NETS=nets, NET_CALLS=calls),
    }
    for c, title, other in (("id", "inverse-dynamics", "pd"), ("pd", "PD + gravity", "id")):
        text = _template("fb_ctrl.c.in", P=p, U=up, C=c, TITLE=title, NGAIN=f"{up}_{c.upper()}_NGAIN",
                         KERNEL_CALL=_kernel_call(prefix, c))
        files[f"{p}_{c}_ctrl.c"] = _strip(text, keep=c, drop=other)
    return files


def libraries(manifest: dict) -> dict[str, list[str]]:
    """Sources of each library target: common, nn, id, pd, model (the rest)."""
    p = manifest["prefix"][:-1]
    libs = {
        "common": [f"{p}_fk.c", f"{p}_ctrl_util.c"],
        "nn": [f"{p}_nn_ctrl.c", f"{p}_nn_signals.c"],
        "id": [f"{p}_id_ctrl.c", f"{p}_id_control.c"],
        "pd": [f"{p}_pd_ctrl.c", f"{p}_pd_control.c"],
    }
    taken = {s for v in libs.values() for s in v}
    libs["model"] = sorted({f["source"] for f in manifest["functions"]} - taken)
    return libs


def manifest_section(manifest: dict) -> dict:
    """What the Python front needs: struct layouts (name, type, count, is work),
    sizes, status codes, libraries."""
    z = _sizes(manifest)
    return {
        "structs": {name: [[f.name, f.ctype, f.count, f.doc.startswith("work")] for f in fields]
                    for name, fields in structs(manifest).items()},
        "sizes": {k: v for k, v in z.items() if k != "work"},
        "status": STATUS,
        "libraries": libraries(manifest),
    }

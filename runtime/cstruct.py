"""ctypes mirrors of the generated controller structs, from the manifest."""

from __future__ import annotations

import ctypes

import numpy as np

from nnosc.errors import NnoscError, ShapeError

_CTYPES = {"real": ctypes.c_double, "int": ctypes.c_int, "long": ctypes.c_long, "iwork": ctypes.c_longlong}


def structure(name: str, fields: list, real=ctypes.c_double) -> type[ctypes.Structure]:
    """A ctypes Structure laid out like the C struct the manifest describes;
    ``real`` is casadi_real (c_double, or c_float for a float build)."""
    members = []
    for fname, ctype, count, _ in fields:
        base = real if ctype == "real" else _CTYPES.get(ctype, ctypes.c_void_p)  # anything else is a pointer
        members.append((fname, base * count if count else base))
    return type(name, (ctypes.Structure,), {"_fields_": members})


def fill(struct: ctypes.Structure, values: dict) -> ctypes.Structure:
    """Copy values (scalars or arrays of the right length) into a params struct."""
    for name, ctype in struct._fields_:
        if name not in values:
            raise NnoscError(f"no value for parameter '{name}'")
        v = values[name]
        if hasattr(ctype, "_length_"):
            arr = np.asarray(v, dtype=float).ravel()  # ctypes rounds to float for a float build
            if arr.size != ctype._length_:
                raise ShapeError(f"parameter '{name}' needs {ctype._length_} values, got {arr.size}")
            getattr(struct, name)[:] = arr.tolist()
        else:
            setattr(struct, name, float(v))
    return struct

"""nnosc: neuro-adaptive operational-space control, from URDF to C.

Layers, each importing only those before it:
``nnosc.codegen`` (symbolic model -> emitted C) -> ``nnosc.generated``
(the emitted C) -> ``nnosc.runtime`` (compiled and run) -> ``nnosc.verify``.
"""

from pathlib import Path as _Path

__version__ = "0.1.0"

# In a source checkout the subpackages (codegen/, runtime/, verify/,
# generated/) sit beside this folder; an installed wheel nests them inside.
_root = _Path(__file__).resolve().parent.parent
if not (_Path(__file__).parent / "codegen").is_dir() and (_root / "codegen" / "__init__.py").is_file():
    __path__.append(str(_root))  # noqa: F821 (module attribute of a package)


def load(robot="puma560", **kwargs):
    """Load a generated robot; see :func:`nnosc.runtime.load`."""
    from nnosc.runtime import load as _load

    return _load(robot, **kwargs)


def Controller(robot="puma560", kind="nn", config=None, **kwargs):  # noqa: N802 (a class to its users)
    """A generated controller stepped through its C library; see
    :class:`nnosc.runtime.controller.Controller`."""
    from nnosc.runtime.controller import Controller as _Controller

    return _Controller(robot, kind, config, **kwargs)

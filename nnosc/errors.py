"""Exceptions raised by nnosc.

Every user-facing failure is an :class:`NnoscError` whose message is one line
naming the problem; the CLI prints it and exits non-zero.
"""


class NnoscError(Exception):
    """Base class of all nnosc errors."""


class ModelError(NnoscError):
    """The robot description cannot be used (missing, malformed, unsupported)."""


class BridgeError(NnoscError):
    """The Pinocchio/CasADi bridge is missing or failed."""


class BuildError(NnoscError):
    """Compiling generated C failed."""


class ShapeError(NnoscError, ValueError):
    """An array passed to a generated function has the wrong shape."""


class ModelWarning(UserWarning):
    """The robot description is physically inconsistent but usable."""

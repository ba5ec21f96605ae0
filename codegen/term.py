"""A symbolic function to emit, with its documentation."""

from __future__ import annotations

import dataclasses

import casadi as ca


@dataclasses.dataclass(frozen=True)
class Term:
    """One function to emit: its symbolic inputs and outputs, with docs."""

    name: str
    inputs: tuple[tuple[str, ca.SX], ...]
    outputs: tuple[tuple[str, ca.SX], ...]
    doc: str
    units: dict[str, str]
    jac: tuple[str, ...] | None = None  # inputs to differentiate; None: all

    def function(self, prefix: str) -> ca.Function:
        return ca.Function(
            prefix + self.name,
            [s for _, s in self.inputs],
            [ca.densify(e) for _, e in self.outputs],
            [n for n, _ in self.inputs],
            [n for n, _ in self.outputs],
        )

"""Controller inputs: :class:`InputSpec`, one validated input with its range and unit.

The controller's own inputs (hand, robot, object, its pose, ``q``, ``options``) are
listed in :data:`graspviz.controller.INPUTS`; a stage adds the inputs it owns through
:attr:`graspviz.pipeline.Stage.input_specs` (the grasp-space stage adds ``grasp_type``
and ``synergy``), so a new stage brings its inputs without editing the controller.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ._checks import check_real
from .errors import InputError

__all__ = ["InputSpec"]


@dataclass(frozen=True)
class InputSpec:
    """A controller input: default, allowed range (numbers) or choices, unit, meaning.

    ``low``/``high`` make it a real number in ``[low, high]`` (in ``unit``); ``choices``
    make it one of a fixed tuple; with neither, the owner validates it (the controller for
    its own structured inputs, a stage's :meth:`~graspviz.pipeline.Stage.check_input`).
    """

    name: str
    default: Any
    low: float | None = None
    high: float | None = None
    choices: tuple | None = None
    unit: str = ""
    doc: str = ""

    def check(self, value: Any) -> Any:
        """``value`` validated (``InputError`` naming input, value and range) and normalised."""
        if self.choices is not None:
            if not any(value is c or (type(value) is type(c) and value == c)
                       for c in self.choices):
                raise InputError(f"{self.name} must be one of {list(self.choices)}, "
                                 f"got {value!r}", self.name, value)
            return value
        if self.low is not None:
            if isinstance(value, str) or not hasattr(value, "__float__"):
                raise InputError(f"{self.name} must be a number in [{self.low}, {self.high}] "
                                 f"{self.unit}, got {value!r}", self.name, value)
            return check_real(self.name, value, self.low, self.high, self.unit)
        return value

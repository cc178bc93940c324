"""Controller inputs: :class:`InputSpec`, one validated input with its range and unit.

The controller's own inputs (hand, robot, object, its pose, ``q``, ``options``) are
listed in :data:`graspviz.controller.INPUTS`; a stage adds the inputs it owns through
:attr:`graspviz.pipeline.Stage.input_specs` (the grasp-space stage adds ``grasp_type``
and ``synergy``), so a new stage brings its inputs without editing the controller. A
stage's settings are InputSpecs too (:attr:`graspviz.pipeline.Stage.option_specs`), so
that an option is checked when ``options`` is set, by the same code and with the same
messages as an input (``hypotheses.spacing must be in [0.01, 0.1] m, got -1``).

The checks of the controller's structured inputs are here too: :func:`check_q` (a hand
configuration inside the joint limits), :func:`check_size_dict` and :func:`check_sizes`
(``object_size``), :func:`check_options` (``options``: each value by its stage's spec).
Each raises
:class:`~graspviz.errors.InputError` naming the input.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from numbers import Integral
from typing import TYPE_CHECKING, Any

import numpy as np

from . import objects
from ._checks import check_array, check_int, check_real, range_text, short_repr
from .errors import InputError

if TYPE_CHECKING:  # pragma: no cover
    from .pipeline import Stage
    from .robots import Hand, Robot

__all__ = ["InputSpec", "check_arm_q", "check_options", "check_q", "check_size_dict",
           "check_sizes"]

#: How far (radians) ``q`` may pass a joint limit (rounding).
LIMIT_TOLERANCE = 1e-9


@dataclass(frozen=True)
class InputSpec:
    """A controller input or a stage option: default, allowed range or choices, unit, meaning.

    ``low``/``high`` make it a real number in ``[low, high]`` (``(low, high]`` with
    ``low_open``; either end may be ``None``, unbounded) in ``unit``, and ``integer`` an
    integer in that range; ``choices`` make it one of a fixed tuple; with none of these,
    the owner validates it (the controller for its own structured inputs, a stage's
    :meth:`~graspviz.pipeline.Stage.check_input`).

    Numpy scalars count as what they hold: ``np.int64(2)`` is the integer 2 and
    ``np.True_`` is ``True``, each returned as the Python value. Booleans are never
    numbers, and numbers never truth values.
    """

    name: str
    default: Any
    low: float | None = None
    high: float | None = None
    choices: tuple | None = None
    unit: str = ""
    doc: str = ""
    integer: bool = False
    low_open: bool = False

    @property
    def numeric(self) -> bool:
        """Whether the value is a number (real, or an integer with ``integer``)."""
        return self.integer or self.low is not None or self.high is not None

    def check(self, value: Any) -> Any:
        """``value`` validated (``InputError`` naming input, value and range) and normalised."""
        if self.choices is not None:
            for choice in self.choices:
                if _is_choice(value, choice):
                    return choice
            if all(isinstance(c, bool) for c in self.choices):
                raise InputError(f"{self.name} must be True or False, got {short_repr(value)}",
                                 self.name, value)
            raise InputError(f"{self.name} must be one of {list(self.choices)}, "
                             f"got {short_repr(value)}", self.name, value)
        if self.integer:
            return check_int(self.name, value, self.low, self.high)
        if self.numeric:
            if isinstance(value, str) or not hasattr(value, "__float__"):
                allowed = range_text(self.low, self.high, self.low_open)
                raise InputError(f"{self.name} must be a number in {allowed}"
                                 f"{' ' + self.unit if self.unit else ''}, got "
                                 f"{short_repr(value)}", self.name, value)
            return check_real(self.name, value, self.low, self.high, self.unit, self.low_open)
        return value


def _is_choice(value: Any, choice: Any) -> bool:
    """Whether ``value`` is ``choice``: a bool (or ``np.bool_``) for a bool, an integer
    (or numpy integer, never a bool) for an integer, a string for a string."""
    if isinstance(choice, bool):
        return isinstance(value, bool | np.bool_) and bool(value) is choice
    if isinstance(choice, Integral):
        return (isinstance(value, Integral) and not isinstance(value, bool | np.bool_)
                and int(value) == choice)
    if isinstance(choice, str):
        return isinstance(value, str) and str(value) == choice
    return value is choice or (type(value) is type(choice) and value == choice)


def check_arm_q(robot: Robot | None, value: Any) -> np.ndarray:
    """``value`` as the arm joints ``(n_arm,)`` of ``robot`` (``robot.arm_joint_names``
    order): real numbers (radians), each inside its joint's limits (``InputError`` naming
    ``arm_q``, the joint and its range; also without a robot)."""
    if robot is None:
        raise InputError("arm_q needs a robot (robot=None has no arm)", "arm_q", value)
    idx = robot.arm_q_indices
    q = check_array("arm_q", value, (len(idx),), unit="rad")
    lower = np.asarray(robot.model.lowerPositionLimit)[idx]
    upper = np.asarray(robot.model.upperPositionLimit)[idx]
    outside = np.flatnonzero((q < lower - LIMIT_TOLERANCE) | (q > upper + LIMIT_TOLERANCE))
    if outside.size:
        i = int(outside[0])
        raise InputError(f"arm_q[{i}] ({robot.arm_joint_names[i]}) must be in "
                         f"[{lower[i]:.4g}, {upper[i]:.4g}] rad, got {q[i]:.6g}", "arm_q", value)
    return q


def check_q(hand: Hand, value: Any) -> np.ndarray:
    """``value`` as a configuration ``(nq,)`` of ``hand``: real numbers (radians), each
    joint inside its limits (``InputError`` naming ``q``, the joint and its range)."""
    q = check_array("q", value, (hand.nq,), unit="rad")
    lower, upper = np.asarray(hand.lower), np.asarray(hand.upper)
    outside = np.flatnonzero((q < lower - LIMIT_TOLERANCE) | (q > upper + LIMIT_TOLERANCE))
    if outside.size:
        i = int(outside[0])
        joint = hand.joint_names[i] if i < len(hand.joint_names) else f"index {i}"
        raise InputError(f"q[{i}] ({joint}) must be in [{lower[i]:.4g}, {upper[i]:.4g}] rad, "
                         f"got {q[i]:.6g} ({outside.size} joint(s) outside their limits)",
                         "q", value)
    return q


def check_size_dict(value: Any) -> dict[str, Any]:
    """``object_size`` as a dict ``{size name: metres}`` (its values: :func:`check_sizes`)."""
    if not isinstance(value, dict) or not all(isinstance(k, str) for k in value):
        raise InputError(f"object_size must be a dict {{size name: metres}}, got "
                         f"{short_repr(value)}", "object_size", value)
    return dict(value)


def check_sizes(kind: str, sizes: dict[str, Any]) -> dict[str, Any]:
    """``sizes`` of an object type, as floats, and its shape choices as given (``InputError``
    naming ``object_size`` and the size: an unknown name, a value out of
    :data:`graspviz.objects.SIZE_RANGE`, an unknown choice, ...)."""
    try:
        shape = objects.make_object(kind, **sizes)
    except (TypeError, ValueError) as exc:
        raise InputError(f"object_size: {exc}", "object_size", sizes) from None
    options = objects.shape_options(kind)
    # numpy scalars stored as Python values: np.float32 sizes as floats, np.str_ as str
    return {k: _plain(getattr(shape, k)) if k in options else float(getattr(shape, k))
            for k in sizes}


def _plain(value: Any) -> Any:
    """A numpy string or scalar as its Python value; anything else as it is."""
    if isinstance(value, str):
        return str(value)
    return value.item() if isinstance(value, np.generic) else value


def check_options(value: Any, stages: Iterable[Stage]) -> dict[str, dict[str, Any]]:
    """``options`` as ``{stage name: {option: value}}``, each value checked by its stage."""
    name = "options"
    if not isinstance(value, dict):
        raise InputError(f"options must be a dict {{stage: {{option: value}}}}, got "
                         f"{short_repr(value)}", name, value)
    by_name = {s.name: s for s in stages}
    checked = {}
    for stage_name, opts in value.items():
        if stage_name not in by_name:
            raise InputError(f"options for unknown stage {stage_name!r}; stages are "
                             f"{list(by_name)}", name, value)
        if not isinstance(opts, dict):
            raise InputError(f"options[{stage_name!r}] must be a dict {{option: value}}, got "
                             f"{short_repr(opts)}", name, value)
        stage = by_name[stage_name]
        checked[stage_name] = {}
        for key, v in opts.items():
            try:
                checked[stage_name][key] = stage.check_option(key, v)
            except InputError as exc:  # its own message, naming "<stage>.<option>"
                raise InputError(str(exc), name, value) from None
    return checked

"""The building block of the controller's pipeline: a :class:`Stage`.

A stage is one step of a grasp that a student can run on its own (``controller.step()``):
preshape optimisation, fitting a grasp space, warping contacts, ... A stage says

* which controller inputs it reads (``inputs``) and which earlier stages it needs
  (``after``), so that the controller reruns only what a change invalidates;
* which inputs it adds to the controller (``input_specs``, validated by
  ``check_input``; e.g. the grasp-space stage owns ``grasp_type`` and ``synergy``);
* whether it applies to the current inputs (``applies``; e.g. the paper's power-grasp
  preshape needs a cylinder);
* its own settings with defaults (``options``), validated by ``check_option``;
* how to run (``run``, which may report progress) and how to draw its result into a
  :class:`graspviz.scene.Scene` (``draw``);
* what its current result does to the rest of the state: where it puts the hand
  (``hand_state``), which inputs running it sets (``inputs_after_run``), which inputs
  follow when others change (``follow_inputs``: a synergy moves the hand, a moved hand
  has new synergy coordinates);
* what it notes when the user sets inputs, whether or not it has a result
  (``inputs_set``: a synergy set before the grasp space exists is kept for its run);
* what it publishes on the controller: read-only ``attributes`` (``controller.grasp_space``)
  and ``actions`` (``controller.record(...)``), looked up by name, so the controller
  never names a stage.

Stages are small classes in :mod:`graspviz.stages`, one file each; a new capability adds
one file there and one line to :func:`graspviz.stages.default_stages`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any, ClassVar

from ._checks import check_int, check_real, short_repr
from .errors import InputError, StageError
from .inputs import InputSpec

if TYPE_CHECKING:  # pragma: no cover
    from .controller import Controller
    from .scene import Scene

__all__ = ["Progress", "Stage", "StageError"]

#: ``progress(fraction in [0, 1], message)``, called by long stages.
Progress = Callable[[float, str], None]


class Stage:
    """Base class of a pipeline stage (see the module docstring)."""

    name: ClassVar[str] = "stage"
    title: ClassVar[str] = "Stage"
    #: Controller inputs the result depends on (a change drops the result).
    inputs: ClassVar[tuple[str, ...]] = ()
    #: Stages that must run first (their invalidation drops this result too).
    after: ClassVar[tuple[str, ...]] = ()
    #: This stage's settings and their defaults (``controller.set(options={name: ...})``).
    options: ClassVar[dict[str, Any]] = {}
    #: Inputs this stage adds to the controller (``controller.set(<name>=...)``).
    input_specs: ClassVar[tuple[InputSpec, ...]] = ()
    #: Names this stage publishes as read-only controller attributes (see ``attribute``).
    attributes: ClassVar[tuple[str, ...]] = ()
    #: Names of methods ``method(controller, *args)`` published as controller actions.
    actions: ClassVar[tuple[str, ...]] = ()

    def applies(self, controller: Controller) -> bool:
        """Whether this stage is part of the pipeline for the current inputs."""
        return True

    def check_option(self, key: str, value: Any) -> Any:
        """Validate one option value (``InputError`` naming it); return it normalised."""
        if key not in self.options:
            raise InputError(f"stage {self.name!r} has no option {key!r}; "
                             f"options are {sorted(self.options)}", f"{self.name}.{key}", value)
        default = self.options[key]
        where = f"{self.name}.{key}"
        if isinstance(default, bool):
            if not isinstance(value, bool):
                raise InputError(f"option {where} must be True or False, got "
                                 f"{short_repr(value)}", where, value)
        elif isinstance(default, int):
            return check_int(f"option {where}", value)  # an integer, not a bool or 2.5
        elif isinstance(default, float):
            return check_real(f"option {where}", value)  # finite, not a bool or string
        elif isinstance(default, str) and not isinstance(value, str):
            raise InputError(f"option {where} must be a string, got {short_repr(value)}",
                             where, value)
        return value

    def check_input(self, controller: Controller, name: str, value: Any) -> Any:
        """Validate a value for one of this stage's ``input_specs``; return it normalised."""
        spec = next(s for s in self.input_specs if s.name == name)
        return spec.check(value)

    def run(self, controller: Controller, options: dict[str, Any], progress: Progress) -> Any:
        """Compute the stage's result from the controller's inputs and earlier results."""
        raise NotImplementedError  # pragma: no cover - abstract

    def draw(self, controller: Controller, result: Any, scene: Scene) -> None:
        """Add what the result shows to ``scene`` (default: nothing)."""

    def hand_state(self, controller: Controller, result: Any) -> tuple[Any, Any] | None:
        """``(q, T_hand_to_world)`` this result puts the hand in, or ``None`` (default).

        The controller shows the hand there while the result is current (e.g. the
        preshape optimum); the latest such stage in the pipeline wins.
        """
        return None

    def inputs_after_run(self, controller: Controller, result: Any) -> dict[str, Any]:
        """Inputs the fresh result sets, without invalidating anything (default: none).

        E.g. the grasp space sets ``synergy`` to the current posture's latent coordinates,
        so the sliders start where the hand is.
        """
        return {}

    def follow_inputs(self, controller: Controller, result: Any,
                      changed: Mapping[str, Any]) -> dict[str, Any]:
        """Inputs that follow from ``changed`` while this result is current (default: none).

        ``changed`` maps the inputs just set to their new values. E.g. with a grasp space,
        a new ``synergy`` gives a new hand posture ``q``, and a new ``q`` new synergy
        coordinates. The returned values are applied as if set too.
        """
        return {}

    def inputs_set(self, controller: Controller, values: Mapping[str, Any]) -> None:
        """Note inputs the user just set (``values``: validated, changed or not).

        Called after every successful :meth:`~graspviz.controller.Controller.set`, for
        every stage, with or without a current result (default: nothing). E.g. the grasp
        space remembers a synergy set before it has run, to apply it when it runs.
        """

    def attribute(self, controller: Controller, name: str) -> Any:
        """The value of one of this stage's published ``attributes``."""
        raise AttributeError(name)  # pragma: no cover - only called for declared names

    def __repr__(self) -> str:
        return f"<Stage {self.name}>"

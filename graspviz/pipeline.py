"""The building block of the controller's pipeline: a :class:`Stage`.

A stage is one step of a grasp that a student can run on its own (``controller.step()``):
preshape optimisation, fitting a grasp space, warping contacts, ... A stage says

* which controller inputs it reads (``inputs``) and which earlier stages it needs
  (``after``), so that the controller reruns only what a change invalidates;
* which inputs it adds to the controller (``input_specs``, validated by
  ``check_input``; e.g. the grasp-space stage owns ``grasp_type`` and ``synergy``);
* whether it applies to the current inputs (``applies``; e.g. the paper's power-grasp
  preshape needs a cylinder);
* its own settings (``option_specs``: one :class:`~graspviz.inputs.InputSpec` each, with
  its default, range or choices and unit; ``options`` maps each to its default), checked
  by ``check_option`` on the same path and with the same messages as inputs, when the
  controller's ``options`` input is set, not when the stage runs;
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

import dataclasses
import math
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any, ClassVar

from ._checks import short_repr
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
    #: This stage's settings: one InputSpec each (name, default, range or choices, unit).
    option_specs: ClassVar[tuple[InputSpec, ...]] = ()
    #: Their defaults, ``{name: default}`` (``controller.set(options={stage: {...}})``);
    #: derived from ``option_specs``. A stage that declares only ``options`` gets specs
    #: inferred from the defaults' types (see :func:`option_spec_from_default`).
    options: ClassVar[dict[str, Any]] = {}
    #: Inputs this stage adds to the controller (``controller.set(<name>=...)``).
    input_specs: ClassVar[tuple[InputSpec, ...]] = ()
    #: Names this stage publishes as read-only controller attributes (see ``attribute``).
    attributes: ClassVar[tuple[str, ...]] = ()
    #: Names of methods ``method(controller, *args)`` published as controller actions.
    actions: ClassVar[tuple[str, ...]] = ()

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        if "option_specs" in cls.__dict__:
            cls.options = {spec.name: spec.default for spec in cls.option_specs}
        elif "options" in cls.__dict__:
            cls.option_specs = tuple(option_spec_from_default(k, v)
                                     for k, v in cls.options.items())
        names = [spec.name for spec in cls.option_specs]
        if len(set(names)) != len(names):
            raise TypeError(f"stage {cls.name!r} declares an option twice: {names}")
        for spec in cls.option_specs:  # a default outside its own range is a bug
            dataclasses.replace(spec, name=f"{cls.name}.{spec.name}").check(spec.default)

    def applies(self, controller: Controller) -> bool:
        """Whether this stage is part of the pipeline for the current inputs."""
        return True

    def option_spec(self, key: str) -> InputSpec:
        """The spec of option ``key``, named ``"<stage>.<key>"`` so that its messages name
        both (``InputError`` if the stage has no such option)."""
        if "options" in self.__dict__ and "option_specs" not in self.__dict__:
            specs = [option_spec_from_default(k, v) for k, v in self.options.items()]
        else:  # an instance's own defaults, or the class's declaration
            specs = list(self.option_specs)
        spec = next((s for s in specs if isinstance(key, str) and s.name == key), None)
        if spec is None:
            raise InputError(f"stage {self.name!r} has no option {short_repr(key)}; "
                             f"options are {sorted(self.options)}", f"{self.name}.{key}", key)
        return dataclasses.replace(spec, name=f"{self.name}.{key}")

    def check_option(self, key: str, value: Any) -> Any:
        """Validate one option value by its spec (``InputError`` naming ``<stage>.<key>``,
        the value and the allowed range or choices); return it normalised."""
        return self.option_spec(key).check(value)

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


def option_spec_from_default(name: str, default: Any) -> InputSpec:
    """The spec of an option declared only by its ``default``: a bool is ``True`` or
    ``False``, an int any integer, a float any finite real number; anything else is
    checked by the stage's own :meth:`Stage.check_option`. The default pipeline's stages
    declare ``option_specs`` with ranges instead."""
    if isinstance(default, bool):
        return InputSpec(name, default, choices=(False, True))
    if isinstance(default, int):
        return InputSpec(name, default, integer=True)
    if isinstance(default, float):
        return InputSpec(name, default, low=-math.inf, high=math.inf)
    return InputSpec(name, default)

"""The building block of the controller's pipeline: a :class:`Stage`.

A stage is one step of a grasp that a student can run on its own (``controller.step()``):
preshape optimisation, fitting a grasp space, warping contacts, ... Each stage says

* which controller inputs it reads (``inputs``) and which earlier stages it needs
  (``after``), so that the controller reruns only what a change invalidates;
* whether it applies to the current inputs (``applies``; e.g. the paper's power-grasp
  preshape needs a cylinder);
* its options with defaults (``options``), validated by ``check_option``;
* how to run (``run``, which may report progress) and how to draw its result into a
  :class:`graspviz.scene.Scene` (``draw``).

Stages are small classes in :mod:`graspviz.stages`; later lessons add stages without
touching the controller or the other stages.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any, ClassVar

from .errors import StageError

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
    inputs: ClassVar[tuple[str, ...]] = ()
    after: ClassVar[tuple[str, ...]] = ()
    options: ClassVar[dict[str, Any]] = {}

    def applies(self, controller: Controller) -> bool:
        """Whether this stage is part of the pipeline for the current inputs."""
        return True

    def check_option(self, key: str, value: Any) -> Any:
        """Validate one option value (``ValueError`` naming it); return it normalised."""
        if key not in self.options:
            raise ValueError(f"stage {self.name!r} has no option {key!r}; "
                             f"options are {sorted(self.options)}")
        default = self.options[key]
        if isinstance(default, bool):
            if not isinstance(value, bool):
                raise ValueError(f"option {self.name}.{key} must be True or False, got {value!r}")
        elif isinstance(default, int | float) and not isinstance(value, int | float):
            raise ValueError(f"option {self.name}.{key} must be a number, got {value!r}")
        return value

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

    def __repr__(self) -> str:
        return f"<Stage {self.name}>"

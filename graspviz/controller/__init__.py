"""The step-by-step controller: the state a student changes, the stages, the scene.

Every widget action in the notebook app is one call on a :class:`Controller`
(``set(object_x=0.1)``, ``set_joint("index_mcp", 0.4)``, ``step()``, ``run()``,
``reset()``), and the view redraws from :meth:`Controller.scene`. A test makes exactly
the same calls without widgets. The controller imports no widget and no viewer.

Inputs (``Controller.INPUTS`` lists them with ranges and defaults):

* ``hand`` (``"humanlike"``, ``"allegro"``) and ``robot`` (``None`` for the hand alone,
  or ``"panda+allegro"``, ``"ur5+allegro"``, ``"panda+humanlike"``, ``"alex_psyonic"``);
* ``object`` (``"cylinder"``, ``"box"``, ``"sphere"``, ``"mug"``) and ``object_size``
  (a dict of that object's sizes in metres, e.g. ``{"radius": 0.03}``, each in
  :data:`graspviz.objects.SIZE_RANGE`; the names are :func:`graspviz.objects.size_names`).
  Setting ``object`` to the current type keeps its sizes; a new type starts from its
  default sizes unless ``object_size`` comes in the same call;
* the object's pose ``object_x``, ``object_y``, ``object_z`` (metres, the centre of
  mass) and ``object_yaw`` (radians, about the world ``z``);
* ``q``: the hand's joint configuration ``(nq,)`` (radians, each joint inside its limits),
  set directly or through a stage (the grasp space's synergy);
* ``arm_q``: a robot's arm joints ``(n_arm,)`` (radians, ``robot.arm_joint_names`` order,
  each inside its limits), or ``None`` for the arm at its home pose; a new hand or robot
  puts the arm home again (``set_arm_joint`` sets one joint);
* ``options``: per-stage settings, ``{"preshape": {"include_thumb": True}}``, each checked
  here, at ``set()``, by its stage's :attr:`~graspviz.pipeline.Stage.option_specs` (a range
  or choices), not when the stage runs;
* the inputs the stages add (:attr:`graspviz.pipeline.Stage.input_specs`): with the
  default pipeline, ``grasp_type`` and ``synergy`` (five latent coordinates of the grasp
  space), owned by the ``grasp_space`` stage.

Every value is validated before any is applied: numbers must be real numbers (never
booleans or strings), arrays of real numbers of the right shape, names one of their
choices, flags ``True`` or ``False``. Numpy scalars count as the values they hold
(``np.int64(2)`` for ``participant``, ``np.True_`` for a flag) and are stored as Python
values. A bad value raises :class:`~graspviz.errors.InputError` (a ``ValueError``) whose
message names the input, and leaves the state exactly as it was.

Changing an input invalidates the results of the stages that declare it, and of the
stages after those; nothing else is recomputed. A stage reads the state through a
:class:`~graspviz.pipeline.StageContext` that serves only what it declares, so what
invalidates a result is exactly what its computation read. The controller knows no stage
by name: what a stage's result does to the state (where the hand goes, which inputs
follow), what it publishes (``controller.grasp_space``) and its actions
(``controller.record(...)``) are the stage's declarations and hooks
(:class:`graspviz.pipeline.Stage`).

The package has one module per job; :class:`Controller` joins them:

* :mod:`~graspviz.controller.specs`: the controller's own inputs (:data:`INPUTS`);
* :mod:`~graspviz.controller.store`: reading, validating and applying inputs (``set``);
* :mod:`~graspviz.controller.models`: the hand, robot and object the inputs choose, and
  their poses;
* :mod:`~graspviz.controller.placement`: where the hand alone and a robot's base sit;
* :mod:`~graspviz.controller.tracking`: which stages apply, which results are current or
  stale, and what a change invalidates;
* :mod:`~graspviz.controller.runner`: ``step()``, ``run_stage()``, ``run()``;
* :mod:`~graspviz.controller.assembly`: the :class:`~graspviz.scene.Scene` to draw.
"""


from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from .._checks import short_repr
from ..errors import InputError, StageError
from ..inputs import InputSpec
from ..pipeline import PHASES, Progress, Stage, StageContext
from .assembly import SceneAssembly
from .models import ModelState
from .placement import HAND_HEIGHT, ROBOT_BASE_DEFAULT, ROBOT_BASES, hand_pose_facing_down
from .runner import StageRunner
from .specs import INPUTS, ROBOT_CHOICES
from .store import InputStore
from .tracking import ResultTracker


def default_stages() -> list[Stage]:
    """The default pipeline, in order (see :mod:`graspviz.stages`)."""
    from ..stages import default_stages as make

    return make()


class Controller(InputStore, ModelState, ResultTracker, StageRunner, SceneAssembly):
    """Headless state + pipeline of the app (see the module docstring).

    Parameters
    ----------
    stages : sequence of Stage, optional
        The pipeline; default :func:`default_stages`.
    progress : callable, optional
        ``progress(stage_name, fraction, message)`` for long stages (the view shows it).
    **inputs
        Initial inputs, validated like :meth:`set`.
    """

    INPUTS = INPUTS

    def __init__(
        self,
        stages: Sequence[Stage] | None = None,
        progress: Callable[[str, float, str], None] | None = None,
        **inputs: Any,
    ) -> None:
        self._all_stages: list[Stage] = list(default_stages() if stages is None else stages)
        names = [s.name for s in self._all_stages]
        if len(set(names)) != len(names):
            raise InputError(f"stage names must be unique, got {names}", "stages", names)
        self._progress: Callable[[str, float, str], None] | None = None
        self.progress = progress
        self.results: dict[str, Any] = {}
        self.timings: dict[str, float] = {}
        self._cache: dict[str, Any] = {}
        self._stage_caches: dict[str, dict[str, Any]] = {}
        self._hand_q: np.ndarray | None = None
        #: per stage, the followed inputs the user set while it had no result (a request)
        self._requests: dict[str, set[str]] = {}
        self.input_specs: dict[str, InputSpec] = dict(INPUTS)
        self._input_owner: dict[str, Stage] = {}
        for stage in self._all_stages:
            for spec in stage.input_specs:
                if spec.name in self.input_specs:
                    raise InputError(f"stage {stage.name!r} declares input {spec.name!r}, "
                                     f"which exists already", "stages", spec.name)
                self.input_specs[spec.name] = spec
                self._input_owner[spec.name] = stage
        self._check_declarations()
        self._published = {a: s for s in self._all_stages for a in (*s.attributes, *s.actions)}
        self._inputs: dict[str, Any] = {k: spec.default for k, spec in self.input_specs.items()}
        self._inputs["object_size"] = {}
        self._inputs["options"] = {}
        for name, stage in self._input_owner.items():  # stored normalised, as set() would
            self._inputs[name] = stage.check_input(self, name, self.input_specs[name].default)
        self.set(**inputs)

    @property
    def progress(self) -> Callable[[str, float, str], None] | None:
        """``progress(stage_name, fraction, message)``, called by long stages, or ``None``.

        Checked when set: a value that is not callable raises :class:`InputError` at
        once, not when a stage first reports progress.
        """
        return self._progress

    @progress.setter
    def progress(self, value: Callable[[str, float, str], None] | None) -> None:
        if value is not None and not callable(value):
            raise InputError(f"progress must be a callable progress(stage, fraction, message) "
                             f"or None, got {short_repr(value)}", "progress", value)
        self._progress = value

    def _check_declarations(self) -> None:
        """Each stage's ``inputs`` and ``follows`` are inputs; each of its ``after`` stages
        comes earlier in the pipeline (else :class:`StageError` naming the stage)."""
        earlier: list[str] = []
        for stage in self._all_stages:
            for kind, names in (("inputs", stage.inputs), ("follows", stage.follows)):
                unknown = [n for n in names if n not in self.input_specs]
                if unknown:
                    raise StageError(
                        f"stage {stage.name!r} declares {kind} {unknown}, which are not "
                        f"inputs; inputs are {sorted(self.input_specs)} (a change that is "
                        f"not an input goes in the stage's events)", stage=stage.name)
            for up in stage.upstream:
                if up not in earlier:
                    where = ("a later stage" if up in [s.name for s in self._all_stages]
                             else "not in the pipeline")
                    raise StageError(
                        f"stage {stage.name!r} reads the result of {up!r}, which is {where}; "
                        f"stages are {[s.name for s in self._all_stages]}", stage=stage.name)
            earlier.append(stage.name)

    def context(self, stage_name: str, phase: str = "run", *, strict: bool = True
                ) -> StageContext:
        """The :class:`~graspviz.pipeline.StageContext` stage ``stage_name`` gets in
        ``phase`` (one of :data:`graspviz.pipeline.PHASES`): what it may read of this
        controller (see :mod:`graspviz.pipeline`)."""
        if phase not in PHASES:
            raise InputError(f"phase must be one of {list(PHASES)}, got {short_repr(phase)}",
                             "phase", phase)
        return self._context(self.stage(stage_name), phase, strict=strict)

    def _context(self, stage: Stage, phase: str, **kwargs: Any) -> StageContext:
        return StageContext(self, stage, phase, **kwargs)

    def __repr__(self) -> str:
        return (f"Controller(hand={self._inputs['hand']!r}, robot={self._inputs['robot']!r}, "
                f"object={self._inputs['object']!r}, stages={self.stages}, done={self.done})")



__all__ = ["Controller", "HAND_HEIGHT", "INPUTS", "InputSpec", "Progress", "ROBOT_BASES",
           "ROBOT_BASE_DEFAULT", "ROBOT_CHOICES", "StageContext", "StageError",
           "default_stages", "hand_pose_facing_down"]

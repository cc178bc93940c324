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
"""

from __future__ import annotations

import functools
import math
import time
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from . import objects, robots
from ._checks import check_real, short_repr
from .errors import InputError, StageError
from .inputs import (
    InputSpec,
    check_arm_q,
    check_options,
    check_q,
    check_size_dict,
    check_sizes,
)
from .pipeline import PHASES, Progress, Stage, StageContext
from .scene import Scene

#: The ``robot`` input's choices: ``None`` (the hand alone) and the catalogue's robots
#: (:data:`graspviz.robots.catalog.MODELS`).
ROBOT_CHOICES = (None, *robots.ROBOT_NAMES)

INPUTS: dict[str, InputSpec] = {
    spec.name: spec
    for spec in (
        InputSpec("hand", "humanlike", choices=robots.HAND_NAMES, doc="hand model"),
        InputSpec("robot", None, choices=ROBOT_CHOICES, doc="arm carrying the hand, or None"),
        InputSpec("object", "cylinder", choices=objects.OBJECT_TYPES, doc="object type"),
        InputSpec("object_size", {}, doc="object sizes in metres, e.g. {'radius': 0.03}"),
        InputSpec("object_x", 0.0, -0.6, 0.6, unit="m", doc="object centre of mass, world x"),
        InputSpec("object_y", 0.0, -0.6, 0.6, unit="m", doc="object centre of mass, world y"),
        InputSpec("object_z", 0.06, 0.0, 0.8, unit="m", doc="object centre of mass, world z"),
        InputSpec("object_yaw", 0.0, -math.pi, math.pi, unit="rad", doc="rotation about z"),
        InputSpec("q", None, unit="rad", doc="hand joint configuration (nq,)"),
        InputSpec("arm_q", None, unit="rad",
                  doc="arm joints (n_arm,) in robot.arm_joint_names order, or None: home"),
        InputSpec("options", {}, doc="per-stage options {stage: {option: value}}"),
    )
}

#: Where the hand alone sits when no robot carries it: palm facing down (world -z),
#: fingers along world +x, the palm 15 cm above the table and 10 cm behind the origin.
HAND_HEIGHT = 0.2
#: Where a robot's base sits (world x, y, z in metres) so that objects near the origin are
#: in reach: arms stand behind the object; the humanoid's root (its hip) is raised so its
#: right hand hangs beside the object.
ROBOT_BASES: dict[str, tuple[float, float, float]] = {"alex_psyonic": (-0.3, 0.29, 0.4)}
ROBOT_BASE_DEFAULT = (-0.45, 0.0, 0.0)


def default_stages() -> list[Stage]:
    """The default pipeline, in order (see :mod:`graspviz.stages`)."""
    from .stages import default_stages as make

    return make()


def hand_pose_facing_down(hand: robots.Hand, height: float = HAND_HEIGHT) -> np.ndarray:
    """``T_hand_to_world (4, 4)``: palm normal to world ``-z``, distal to world ``+x``."""
    z_palm = -np.asarray(hand.palm_normal, dtype=float)   # world +z in palm coordinates
    x_palm = np.asarray(hand.distal, dtype=float)
    R_world_to_palm = np.column_stack([x_palm, np.cross(z_palm, x_palm), z_palm])
    T = np.eye(4)
    T[:3, :3] = R_world_to_palm.T
    T[:3, 3] = [-0.10, 0.0, height]
    return T


class Controller:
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

    # ------------------------------------------------------------------ inputs
    def __getattr__(self, name: str) -> Any:
        # inputs read like attributes (controller.object_x), and so do what stages publish
        # (controller.grasp_space, controller.record(...))
        inputs = self.__dict__.get("_inputs")
        if inputs is not None and name in inputs:
            return self.hand_q if name == "q" else inputs[name]
        stage = self.__dict__.get("_published", {}).get(name)
        if stage is not None:
            if name in stage.actions:
                return functools.partial(getattr(stage, name), self)
            return stage.attribute(self, name)
        raise AttributeError(name)

    def __dir__(self) -> list[str]:
        return sorted({*super().__dir__(), *self._inputs, *self._published})

    def input(self, name: str) -> Any:
        """The current value of input ``name`` (``q``: :attr:`hand_q`; ``arm_q``:
        :attr:`arm_q`, the home pose until set, ``None`` without a robot), uncopied: treat
        it as read-only (``InputError`` for an unknown input)."""
        if not isinstance(name, str) or name not in self._inputs:
            raise InputError(f"unknown input {short_repr(name)}; inputs are "
                             f"{sorted(self.input_specs)}", str(name), name)
        if name == "q":
            return self.hand_q
        if name == "arm_q":
            return None if self.robot_model is None else self.arm_q
        return self._inputs[name]

    @property
    def inputs(self) -> dict[str, Any]:
        """A copy of the current inputs."""
        out = dict(self._inputs)
        out["q"] = self.hand_q.copy()
        return out

    def stage_cache(self, stage_name: str) -> dict[str, Any]:
        """A dict a stage keeps state in across runs (e.g. the grasp library), per controller.

        It survives :meth:`reset` and input changes; only the stage itself changes it.
        """
        return self._stage_caches.setdefault(stage_name, {})

    def _check(self, name: str, value: Any) -> Any:
        if not isinstance(name, str) or name not in self.input_specs:
            raise InputError(f"unknown input {name!r}; inputs are {sorted(self.input_specs)}",
                             str(name), value)
        try:
            return self._check_value(name, value)
        except (TypeError, ValueError) as exc:  # a stage's or a model's own check
            if isinstance(exc, InputError) and (exc.name == name or name in str(exc)):
                raise
            raise InputError(f"{name}: {exc}", name, value) from exc

    def _check_value(self, name: str, value: Any) -> Any:
        owner = self._input_owner.get(name)
        if owner is not None:
            return owner.check_input(self, name, value)
        if name == "object_size":
            return check_size_dict(value)  # the sizes are checked with the type, in set()
        if name == "options":
            return check_options(value, self._all_stages)
        if name == "q":
            return check_q(self.hand, value)
        if name == "arm_q":
            return None if value is None else check_arm_q(self.robot_model, value)
        return self.input_specs[name].check(value)

    def set(self, **inputs: Any) -> list[str]:
        """Change inputs; return the names of the stages whose results were invalidated.

        All values are validated before any is applied, so a bad value changes nothing.
        Then the stages whose results stay current may derive further inputs from the
        change (:meth:`graspviz.pipeline.Stage.follow`: a synergy moves the hand).
        """
        for joints in ("q", "arm_q"):
            if joints in inputs and {"hand", "robot"} & set(inputs):
                # checked against the current model's joints: not with a new model
                raise InputError(f"set hand/robot and {joints} in separate calls ({joints} "
                                 f"has the new model's joints only once it is chosen)", joints)
        checked = {name: self._check(name, value) for name, value in inputs.items()}
        if "object_size" in checked or "object" in checked:
            kind = checked.get("object", self._inputs["object"])
            if "object_size" in checked:
                sizes = checked["object_size"]
            elif kind == self._inputs["object"]:  # the same type keeps its sizes
                sizes = self._inputs["object_size"]
            else:  # another type starts from its own default sizes
                sizes = {}
            checked["object_size"] = check_sizes(kind, sizes)
        changed = {n: v for n, v in checked.items()
                   if n != "q" and not _same(self._inputs.get(n), v)}
        if "options" in checked:
            changed_options = {s for s in set(checked["options"]) | set(self._inputs["options"])
                               if checked["options"].get(s) != self._inputs["options"].get(s)}
        else:
            changed_options = set()
        self._inputs.update(changed)
        if "hand" in changed or "robot" in changed:
            self._cache.pop("hand", None)
            self._cache.pop("robot", None)
            self._hand_q = None
            if self._inputs["arm_q"] is not None:  # a new model's arm starts at home
                self._inputs["arm_q"] = None
                changed["arm_q"] = None
        if checked.get("q") is not None:
            self._hand_q = checked["q"].copy()
            changed["q"] = self._hand_q
        if {"object", "object_size"} & set(changed):
            self._cache.pop("object_mesh", None)
        invalidated = self._invalidate(set(changed), changed_options)
        followed: dict[str, Any] = {}
        for stage in self._pipeline():
            mine = {n: v for n, v in changed.items() if n in stage.follows}
            if mine and stage.name in self.results:
                followed.update(stage.follow(self._context(stage, "follow"),
                                             self.results[stage.name], mine))
        self._apply_derived(followed)
        for stage in self._all_stages:  # a request for a result to come (Stage.follow)
            named = {n for n in stage.follows if n in checked}
            if named and stage.name not in self.results:
                self._requests[stage.name] = named
        return invalidated + self._invalidate(set(followed) - set(changed), set())

    def _apply_derived(self, values: dict[str, Any]) -> None:
        """Apply inputs a stage derived (trusted values: no validation, no invalidation)."""
        for name, value in values.items():
            if name == "q":
                self._hand_q = np.asarray(value, dtype=float).copy()
            else:
                self._inputs[name] = value

    def set_joint(self, joint_name: str, value: float) -> list[str]:
        """Set one hand joint (radians; ``ValueError`` outside its limits)."""
        hand = self.hand
        if not isinstance(joint_name, str) or joint_name not in hand.joint_names:
            raise InputError(f"hand {hand.name!r} has no joint {short_repr(joint_name)}; "
                             f"joints are {list(hand.joint_names)}", "joint", joint_name)
        i = hand.q_index(joint_name)
        lo, hi = hand.lower[i], hand.upper[i]
        v = check_real(joint_name, value, unit="rad")
        if not lo - 1e-9 <= v <= hi + 1e-9:
            raise InputError(f"joint {joint_name} must be in [{lo:.4g}, {hi:.4g}] rad, "
                             f"got {value!r}", joint_name, value)
        q = self.hand_q.copy()
        q[i] = v
        return self.set(q=q)

    def set_arm_joint(self, joint_name: str, value: float) -> list[str]:
        """Set one arm joint of the robot (radians; ``InputError`` outside its limits or
        without a robot); the other arm joints stay where they are."""
        robot = self.robot_model
        if robot is None:
            raise InputError("no robot is selected (robot=None): there is no arm joint to "
                             "set", "arm_q", joint_name)
        if not isinstance(joint_name, str) or joint_name not in robot.arm_joint_names:
            raise InputError(f"robot {self._inputs['robot']!r} has no arm joint "
                             f"{short_repr(joint_name)}; arm joints are "
                             f"{list(robot.arm_joint_names)}", "arm_q", joint_name)
        q = self.arm_q.copy()
        q[robot.arm_joint_names.index(joint_name)] = check_real(joint_name, value, unit="rad")
        return self.set(arm_q=q)

    @property
    def arm_q(self) -> np.ndarray:
        """The arm's joints ``(n_arm,)`` radians, ``robot.arm_joint_names`` order (its home
        pose until set; ``StageError`` without a robot)."""
        robot = self.robot_model
        if robot is None:
            raise StageError("no robot is selected (robot=None)")
        q = self._inputs["arm_q"]
        return (robot.q_home[robot.arm_q_indices] if q is None else q).copy()

    def stale(self) -> list[str]:
        """Stages whose result is current but put the hand in a posture it has left since
        (:meth:`graspviz.pipeline.Stage.hand_state`): the view hides what they draw
        (``scene(include_stale=False)``)."""
        out = []
        for name in self.done:
            stage = self.stage(name)
            state = stage.hand_state(self._context(stage, "hand_state"), self.results[name])
            if state is not None and not np.allclose(np.asarray(state[0], dtype=float),
                                                     self.hand_q, atol=1e-9):
                out.append(name)
        return out

    def invalidate(self, *names: str) -> list[str]:
        """Drop the results of stages reading any of ``names`` (inputs, or events a stage
        declares, such as the grasp space's ``"library"``); return their names."""
        return self._invalidate(set(names), set())

    # ------------------------------------------------------------------ models
    @property
    def hand(self) -> robots.Hand:
        """The current hand (for a robot: its hand on its own)."""
        if "hand" not in self._cache:
            robot = self.robot_model
            self._cache["hand"] = robot.hand if robot is not None else robots.load_hand(
                self._inputs["hand"])
        return self._cache["hand"]

    @property
    def robot_model(self) -> robots.Robot | None:
        """The current robot, or ``None`` when the hand is on its own."""
        name = self._inputs["robot"]
        if name is None:
            return None
        if "robot" not in self._cache:
            self._cache["robot"] = robots.load(name)
        return self._cache["robot"]

    @property
    def hand_model_name(self) -> str:
        """The model name the scene uses for the hand alone."""
        return self._inputs["hand"] if self._inputs["robot"] is None else self._inputs["robot"]

    @property
    def hand_q(self) -> np.ndarray:
        """The hand configuration ``(nq,)`` radians (the open preshape until set)."""
        if self._hand_q is None:
            self._hand_q = self.hand.q_open.copy()
        return self._hand_q

    @property
    def T_hand_to_world(self) -> np.ndarray:
        """Pose of the hand's palm frame ``(4, 4)``."""
        robot = self.robot_model
        if robot is not None:
            return self.T_robot_base_to_world @ robot.T_palm_to_root(self.robot_q)
        placed = self._placed_by_stage()
        if placed is not None:
            return np.asarray(placed[1], dtype=float)
        return hand_pose_facing_down(self.hand)

    def _placed_by_stage(self) -> tuple[Any, Any] | None:
        """The hand state set by the latest current stage result that places the hand."""
        placed = None
        for s in self._pipeline():
            if s.name in self.results:
                state = s.hand_state(self._context(s, "hand_state"), self.results[s.name])
                if state is not None:
                    placed = state
        return placed

    @property
    def T_robot_base_to_world(self) -> np.ndarray:
        """Pose of a robot's base ``(4, 4)``."""
        T = np.eye(4)
        T[:3, 3] = ROBOT_BASES.get(self._inputs["robot"], ROBOT_BASE_DEFAULT)
        return T

    @property
    def robot_q(self) -> np.ndarray:
        """The whole robot's configuration: the arm at ``arm_q``, the current hand joints."""
        robot = self.robot_model
        if robot is None:
            raise StageError("no robot is selected (robot=None)")
        q = robot.q_home.copy()
        if self._inputs["arm_q"] is not None:
            q[robot.arm_q_indices] = self._inputs["arm_q"]
        return robot.with_hand_q(q, self.hand_q)

    def _make_object(self, kind: str, sizes: dict) -> objects.Shape:
        return objects.make_object(kind, **sizes)

    @property
    def object_shape(self) -> objects.Shape:
        """The current object in its own frame (identity pose): its type and sizes only."""
        key = ("object", self._inputs["object"], tuple(sorted(self._inputs["object_size"].items())))
        cached = self._cache.get("object_shape")
        if cached is None or cached[0] != key:
            cached = (key, self._make_object(self._inputs["object"], self._inputs["object_size"]))
            self._cache["object_shape"] = cached
        return cached[1]

    @property
    def object(self) -> objects.Shape:
        """The current object as a :class:`graspviz.objects.Shape` at its pose."""
        i = self._inputs
        return self.object_shape.with_pose(objects.pose_xyz_yaw(
            i["object_x"], i["object_y"], i["object_z"], i["object_yaw"]))

    # ------------------------------------------------------------------ stages
    @property
    def stages(self) -> list[str]:
        """Ordered names of the stages that apply to the current inputs."""
        return [s.name for s in self._pipeline()]

    def _pipeline(self) -> list[Stage]:
        return [s for s in self._all_stages if self._applies(s)]

    def _applies(self, stage: Stage) -> bool:
        return bool(stage.applies(self._context(stage, "applies")))

    def input_owner(self, name: str) -> str | None:
        """The name of the stage that declares input ``name`` (``None`` for the
        controller's own inputs; ``InputError`` for an unknown input)."""
        if not isinstance(name, str) or name not in self.input_specs:
            raise InputError(f"unknown input {short_repr(name)}; inputs are "
                             f"{sorted(self.input_specs)}", "input", name)
        owner = self._input_owner.get(name)
        return None if owner is None else owner.name

    def stage(self, name: str) -> Stage:
        """The stage object called ``name``."""
        for s in self._all_stages:
            if s.name == name:
                return s
        raise InputError(f"unknown stage {name!r}; stages are "
                         f"{[s.name for s in self._all_stages]}", "stage", name)

    @property
    def next_stage(self) -> str | None:
        """The stage ``step()`` would run, or ``None`` when all have run."""
        for s in self._pipeline():
            if s.name not in self.results:
                return s.name
        return None

    @property
    def done(self) -> list[str]:
        """Stages whose results are current."""
        return [s for s in self.stages if s in self.results]

    def _invalidate(self, changed_inputs: set[str], changed_options: set[str],
                    spare: frozenset[str] = frozenset()) -> list[str]:
        """Drop the results that depend, by their stages' declarations (``inputs``,
        ``events``, ``after``), on ``changed_inputs`` or on their own ``changed_options``;
        the stages in ``spare`` keep theirs."""
        dropped: set[str] = set()
        for s in self._all_stages:  # in pipeline order, so "after" chains propagate
            hit = ({*s.inputs, *s.events} & changed_inputs or s.name in changed_options
                   or set(s.upstream) & dropped)
            if hit and s.name not in spare:
                dropped.add(s.name)
        invalidated = [n for n in self.results if n in dropped]
        for name in invalidated:
            del self.results[name]
            self.timings.pop(name, None)
        return invalidated

    def _needs(self, stage: Stage) -> frozenset[str]:
        """``stage`` and every stage its result depends on through ``after``."""
        out, todo = {stage.name}, list(stage.upstream)
        while todo:
            name = todo.pop()
            if name not in out:
                out.add(name)
                todo.extend(self.stage(name).upstream)
        return frozenset(out)

    def options_for(self, stage_name: str) -> dict[str, Any]:
        """The options a stage runs with (its defaults updated by ``options``)."""
        stage = self.stage(stage_name)
        return {**stage.options, **self._inputs["options"].get(stage_name, {})}

    def step(self) -> Any:
        """Run the next stage and return its result (``StageError`` when all have run)."""
        name = self.next_stage
        if name is None:
            raise StageError(f"all stages have run ({self.stages}); change an input or reset()")
        return self.run_stage(name)

    def run_stage(self, name: str) -> Any:
        """Run stage ``name`` (and, first, any earlier stage it needs that has not run)."""
        stage = self.stage(name)
        if not self._applies(stage):
            raise StageError(f"stage {name!r} does not apply to the current inputs "
                             f"(pipeline: {self.stages})", stage=name)
        for needed in stage.upstream:
            if needed not in self.results and self._applies(self.stage(needed)):
                self.run_stage(needed)

        def report(fraction: float, message: str = "") -> None:
            if self.progress is not None:
                self.progress(name, float(min(max(fraction, 0.0), 1.0)), message)

        report(0.0, f"{stage.title}...")
        ctx = self._context(stage, "run", options=self.options_for(name), progress=report)
        start = time.perf_counter()
        result = (stage.run(ctx, ctx.options, ctx.progress) if stage.legacy_run
                  else stage.run(ctx))
        elapsed = time.perf_counter() - start
        if stage.result_type is not None and not isinstance(result, stage.result_type):
            raise StageError(f"stage {name!r} returned a {type(result).__name__}; it declares "
                             f"results of type {stage.result_type.__name__}", stage=name)
        self.timings[name] = elapsed
        self.results[name] = result
        placed = stage.hand_state(self._context(stage, "hand_state"), result)
        if placed is not None and self.robot_model is None:
            self._hand_q = np.asarray(placed[0], dtype=float).copy()  # show the result
        if stage.follows:  # a request kept while it had no result, or none
            requested = self._requests.pop(name, set())
            derived = stage.follow(self._context(stage, "follow"), result,
                                   {n: getattr(self, n) for n in sorted(requested)})
            self._apply_derived(derived)
            self._invalidate(set(derived), set(), spare=self._needs(stage))
        report(1.0, f"{stage.title}: done in {self.timings[name]:.2f} s")
        return result

    def run(self) -> dict[str, Any]:
        """Run every remaining stage; return all results by stage name."""
        while self.next_stage is not None:
            self.step()
        return dict(self.results)

    def reset(self) -> None:
        """Forget every stage result (inputs stay)."""
        self.results.clear()
        self.timings.clear()

    # ------------------------------------------------------------------ scene
    def object_mesh(self) -> tuple[np.ndarray, np.ndarray]:
        """The current object's display mesh in its own frame (cached)."""
        if "object_mesh" not in self._cache:
            self._cache["object_mesh"] = self.object.mesh()
        return self._cache["object_mesh"]

    def scene(self, include_stale: bool = True, include_hand: bool = True) -> Scene:
        """Everything to draw now: the object, the hand (or robot; not with
        ``include_hand=False``) and each stage's result (without the results of
        :meth:`stale` when ``include_stale`` is false)."""
        scene = Scene()
        vertices, faces = self.object_mesh()
        obj = self.object
        scene.add_mesh("object", vertices, faces, obj.T_object_to_world, color="object")
        robot = self.robot_model
        if include_hand and robot is not None:
            scene.add_robot("robot", self._inputs["robot"], self.robot_q,
                            self.T_robot_base_to_world)
        elif include_hand:
            scene.add_robot("hand", self._inputs["hand"], self.hand_q, self.T_hand_to_world)
        hidden = set() if include_stale else set(self.stale())
        for stage in self._pipeline():
            if stage.name in self.results and stage.name not in hidden:
                stage.draw(self._context(stage, "draw"), self.results[stage.name], scene)
        return scene

    def fingertips(self) -> np.ndarray:
        """Fingertip positions ``(F, 3)`` metres in the world, ``hand.finger_names`` order."""
        robot = self.robot_model
        if robot is not None:
            T = self.T_robot_base_to_world
            return robot.fingertips(self.robot_q) @ T[:3, :3].T + T[:3, 3]
        return self.hand.fingertips(self.hand_q, self.T_hand_to_world)

    def __repr__(self) -> str:
        return (f"Controller(hand={self._inputs['hand']!r}, robot={self._inputs['robot']!r}, "
                f"object={self._inputs['object']!r}, stages={self.stages}, done={self.done})")


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return a is not None and b is not None and np.array_equal(a, b)
    try:
        return bool(a == b)
    except (TypeError, ValueError):  # values that do not compare: treat as changed
        return False


__all__ = ["Controller", "INPUTS", "InputSpec", "Progress", "ROBOT_CHOICES", "StageContext",
           "StageError"]

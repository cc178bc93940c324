"""The building block of the controller's pipeline: a :class:`Stage`, and what it sees of
the controller, a :class:`StageContext`.

A stage is one step of a grasp that a student can run on its own (``controller.step()``):
preshape optimisation, fitting a grasp space, warping contacts, ... A stage declares

* which controller inputs its result depends on (``inputs``), which other changes drop it
  (``events``, e.g. the grasp space's ``"library"``: ``controller.invalidate("library")``)
  and which earlier stages' results it reads (``after``: stage classes or names). The
  controller reruns only what a change invalidates, computed from these declarations, and
  checks them when it is built (an unknown input, or an upstream stage that is not earlier
  in the pipeline, is a :class:`~graspviz.errors.StageError`);
* which inputs it adds to the controller (``input_specs``, validated by ``check_input``;
  e.g. the grasp-space stage owns ``grasp_type`` and ``synergy``);
* its own settings (``option_specs``: one :class:`~graspviz.inputs.InputSpec` each, with
  its default, range or choices and unit; ``options`` maps each to its default), checked
  by ``check_option`` on the same path and with the same messages as inputs, when the
  controller's ``options`` input is set, not when the stage runs;
* its result type, as ``class MyStage(Stage[MyResult])``: the controller refuses a
  ``run`` that returns anything else, and ``ctx.result(MyStage)`` is typed ``MyResult``;
* which inputs follow one another while its result is current (``follows`` and
  :meth:`Stage.follow`: with a grasp space, a synergy moves the hand and a moved hand
  has new synergy coordinates);
* what it publishes on the controller: read-only ``attributes`` (``controller.grasp_space``)
  and ``actions`` (``controller.record(...)``), looked up by name, so the controller
  never names a stage.

The stage's methods get a :class:`StageContext`, not the controller: a strict restriction
of what stages read of the controller (``ctx.object_x``, ``ctx.hand``, ``ctx.object``,
``ctx.inputs["object"]``, ``ctx.results["rate"]``, ``ctx.options_for(name)``,
``ctx.stage_cache(name)``), plus a typed accessor of upstream results,
``ctx.result(HypothesesStage) -> HypothesesStageResult``. What ``run`` and ``follow`` read
is what the result depends on, so there the context serves only the declared inputs (and
what is derived from them: ``ctx.hand`` needs ``hand`` and ``robot``, ``ctx.object`` the
object's type, sizes and pose; :data:`DERIVED`), the declared upstream results and the
stage's own options and cache. ``applies``, ``draw`` and ``hand_state`` are evaluated
afresh on the current state whenever they are called, so they may read any input (never
stale), but results still only of the declared upstream stages. Reading anything else
raises a :class:`~graspviz.errors.StageError` that names the stage, what it read, and
what it declares. ``check_input``, ``attribute`` and the actions get the controller
itself: they are the stage's own interface on the controller, not its computation.

A stage written with the older signature ``run(self, controller, options, progress)`` is
called as ``run(ctx, ctx.options, ctx.progress)``.

Stages are small classes in :mod:`graspviz.stages`, one file each; a new capability adds
one file there and one line to :func:`graspviz.stages.default_stages`.
"""

from __future__ import annotations

import dataclasses
import inspect
import math
from collections.abc import Callable, Iterator, Mapping
from typing import TYPE_CHECKING, Any, ClassVar, Generic, TypeVar, get_args, get_origin

from ._checks import short_repr
from .errors import InputError, StageError
from .inputs import InputSpec

if TYPE_CHECKING:  # pragma: no cover
    from .controller import Controller
    from .objects import Shape
    from .robots import Hand, Robot
    from .scene import Scene

__all__ = ["DERIVED", "HAND_INPUTS", "OBJECT_INPUTS", "OBJECT_POSE", "PHASES", "Progress",
           "Stage", "StageContext", "StageError"]

#: ``progress(fraction in [0, 1], message)``, called by long stages.
Progress = Callable[[float, str], None]

R = TypeVar("R")

#: The inputs of the object's pose, and of the whole object (type, sizes, pose).
OBJECT_POSE: tuple[str, ...] = ("object_x", "object_y", "object_z", "object_yaw")
OBJECT_INPUTS: tuple[str, ...] = ("object", "object_size", *OBJECT_POSE)
#: The inputs that choose the hand (a robot carries its own hand).
HAND_INPUTS: tuple[str, ...] = ("hand", "robot")

#: What a context derives from the inputs, and the inputs each value depends on (of those
#: the controller has: ``arm_q`` counts where it is an input). ``None``: the state as shown,
#: which also depends on other stages' results (the hand's pose is the latest placing
#: result's), so only ``applies``, ``draw`` and ``hand_state`` read it. ``object`` is the
#: object at its pose, except for a stage that declares none of :data:`OBJECT_POSE`: in its
#: ``run`` and ``follow`` it is the object in its own frame (``object_shape``), since the
#: result of such a stage does not depend on where the object stands.
DERIVED: dict[str, tuple[str, ...] | None] = {
    "hand": HAND_INPUTS,
    "robot_model": ("robot",),
    "T_robot_base_to_world": ("robot",),
    "hand_q": (*HAND_INPUTS, "q"),
    "robot_q": (*HAND_INPUTS, "q", "arm_q"),
    "object": OBJECT_INPUTS,
    "object_shape": ("object", "object_size"),
    "object_mesh": ("object", "object_size"),
    "T_hand_to_world": None,
    "fingertips": None,
}

#: The methods a context is made for. In the strict ones (``run``, ``follow``) a stage
#: reads only the inputs it declares.
PHASES: tuple[str, ...] = ("applies", "run", "follow", "draw", "hand_state")
STRICT_PHASES: tuple[str, ...] = ("run", "follow")

_MISSING: Any = object()
#: Hooks of the older stage interface, folded into ``follows`` + :meth:`Stage.follow`.
_REMOVED_HOOKS = ("inputs_after_run", "follow_inputs", "inputs_set")


def _stage_name(stage: str | type[Stage] | Stage) -> str:
    return stage if isinstance(stage, str) else stage.name


class Stage(Generic[R]):
    """Base class of a pipeline stage (see the module docstring); ``R`` is its result type."""

    name: ClassVar[str] = "stage"
    title: ClassVar[str] = "Stage"
    #: When the stage applies (:meth:`applies`), in a student's words: what the view says
    #: about a stage that does not apply to the current inputs.
    needs: ClassVar[str] = ""
    #: Controller inputs the result depends on (a change drops the result).
    inputs: ClassVar[tuple[str, ...]] = ()
    #: Other changes that drop the result (``controller.invalidate(name)``), e.g. "library".
    events: ClassVar[tuple[str, ...]] = ()
    #: Earlier stages (classes or names) whose results this one reads; they run first, and
    #: dropping one of their results drops this one too.
    after: ClassVar[tuple[str | type[Stage], ...]] = ()
    #: Inputs that derive from one another while the result is current (see :meth:`follow`).
    follows: ClassVar[tuple[str, ...]] = ()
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
    #: The type ``run`` returns (from ``class S(Stage[Result])``), or ``None``: any.
    result_type: ClassVar[type | None] = None
    #: Whether ``run`` has the older signature ``run(controller, options, progress)``.
    legacy_run: ClassVar[bool] = False

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        for hook in _REMOVED_HOOKS:
            if hook in cls.__dict__:
                raise TypeError(f"stage {cls.__name__}: the hook {hook}() is gone; declare "
                                f"follows = (input names, ...) and define follow(ctx, result, "
                                f"changed) (graspviz.pipeline.Stage.follow)")
        for base in cls.__dict__.get("__orig_bases__", ()):
            if get_origin(base) is Stage:
                (arg,) = get_args(base)
                if isinstance(arg, type):
                    cls.result_type = arg
        if "run" in cls.__dict__:
            params = list(inspect.signature(cls.__dict__["run"]).parameters.values())[1:]
            positional = [p for p in params if p.kind in (p.POSITIONAL_ONLY,
                                                           p.POSITIONAL_OR_KEYWORD)]
            cls.legacy_run = len(positional) >= 3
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

    @property
    def upstream(self) -> tuple[str, ...]:
        """The names of the stages in ``after``."""
        return tuple(_stage_name(s) for s in self.after)

    def applies(self, ctx: StageContext) -> bool:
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

    def run(self, ctx: StageContext) -> R:
        """Compute the stage's result from its declared inputs and upstream results
        (``ctx.options`` are its options, ``ctx.progress(fraction, message)`` reports)."""
        raise NotImplementedError  # pragma: no cover - abstract

    def draw(self, ctx: StageContext, result: R, scene: Scene) -> None:
        """Add what the result shows to ``scene`` (default: nothing)."""

    def hand_state(self, ctx: StageContext, result: R) -> tuple[Any, Any] | None:
        """``(q, T_hand_to_world)`` this result puts the hand in, or ``None`` (default).

        The controller shows the hand there while the result is current (e.g. the
        preshape optimum); the latest such stage in the pipeline wins.
        """
        return None

    def follow(self, ctx: StageContext, result: R, changed: Mapping[str, Any]) -> dict[str, Any]:
        """Inputs that follow from ``changed`` while this result is current (default: none).

        ``changed`` maps inputs of :attr:`follows` to their values. The controller calls
        this after a ``set()`` that changed some of them while the result is current, and
        once after every run: then ``changed`` holds those of them the user set while the
        stage had no result (a request: only the latest ``set()`` that named any of them
        counts), with their current values, or nothing. The returned values are applied as
        if set too (they drop the results of other stages that read them). E.g. with a
        grasp space, a new ``synergy`` gives a new hand posture ``q``, and a new ``q`` (or,
        after a run with no request, the hand's posture) new synergy coordinates.
        """
        return {}

    def attribute(self, controller: Controller, name: str) -> Any:
        """The value of one of this stage's published ``attributes``."""
        raise AttributeError(name)  # pragma: no cover - only called for declared names

    def __repr__(self) -> str:
        return f"<Stage {self.name}>"


class StageContext:
    """What a stage sees of its controller in one of its methods (see the module docstring).

    Parameters
    ----------
    controller : Controller
    stage : Stage
    phase : str
        One of :data:`PHASES`: which of the stage's methods this context is for.
    options : dict, optional
        The options the stage runs with (default: ``controller.options_for(stage.name)``).
    progress : callable, optional
        ``progress(fraction, message)`` (default: report nothing).
    strict : bool
        ``True`` (the controller's): an undeclared read raises :class:`StageError`.
        ``False``: it is served and noted in :attr:`undeclared` (for tests and tools).

    Attributes
    ----------
    reads : set of str
        The inputs read so far (for a derived value, the inputs it depends on).
    results_read : set of str
        The upstream stages whose results were read so far.
    undeclared : list of str
        With ``strict=False``, the messages an undeclared read would have raised.
    """

    def __init__(self, controller: Controller, stage: Stage, phase: str = "run", *,
                 options: Mapping[str, Any] | None = None, progress: Progress | None = None,
                 strict: bool = True) -> None:
        if phase not in PHASES:
            raise InputError(f"phase must be one of {list(PHASES)}, got {short_repr(phase)}",
                             "phase", phase)
        self._controller = controller
        self._stage = stage
        self.phase = phase
        self.strict = bool(strict)
        self._options = None if options is None else dict(options)
        self._progress = progress
        declared = set(stage.inputs)
        if phase == "follow":
            declared |= set(stage.follows)
        self._allowed: frozenset[str] | None = (frozenset(declared) if phase in STRICT_PHASES
                                                else None)
        self._upstream: tuple[str, ...] = () if phase == "applies" else stage.upstream
        self.reads: set[str] = set()
        self.results_read: set[str] = set()
        self.undeclared: list[str] = []

    # ------------------------------------------------------------------ bookkeeping
    @property
    def stage(self) -> str:
        """The name of the stage this context serves."""
        return self._stage.name

    def _declares(self) -> str:
        inputs = sorted(self._stage.inputs) + (sorted(self._stage.follows)
                                               if self.phase == "follow" else [])
        return (f"it declares inputs {inputs} and upstream results {list(self._upstream)} "
                f"({type(self._stage).__name__}.inputs, .after)")

    def _refuse(self, message: str) -> None:
        message = f"stage {self.stage!r} {message} in {self.phase}(); {self._declares()}"
        if self.strict:
            raise StageError(message, stage=self.stage)
        self.undeclared.append(message)

    def _need(self, what: str, deps: tuple[str, ...] | None) -> None:
        if deps is None:
            if self._allowed is not None:
                self._refuse(f"reads {what}, the state as shown (it depends on other stages' "
                             f"results), which only applies(), draw() and hand_state() read")
            return
        deps = tuple(d for d in deps if d in self._controller.input_specs)
        self.reads.update(deps)
        if self._allowed is not None:
            missing = [d for d in deps if d not in self._allowed]
            if missing and deps == (what,):
                self._refuse(f"reads input {what!r}, which it does not declare")
            elif missing:
                self._refuse(f"reads ctx.{what}, which depends on inputs {missing} it does "
                             f"not declare")

    # ------------------------------------------------------------------ inputs
    def input(self, name: str) -> Any:
        """The value of controller input ``name`` (``q``: the hand's configuration)."""
        c = self._controller
        if not isinstance(name, str) or name not in c.input_specs:
            raise InputError(f"unknown input {short_repr(name)}; inputs are "
                             f"{sorted(c.input_specs)}", str(name), name)
        self._need(name, (name,))
        return c.input(name)

    @property
    def inputs(self) -> Mapping[str, Any]:
        """The inputs as a read-only mapping (only the declared ones in run and follow)."""
        return _Inputs(self)

    def __getattr__(self, name: str) -> Any:
        if name.startswith("_"):
            raise AttributeError(name)
        c = self._controller
        if name in c.input_specs:
            return self.input(name)
        for up in self._upstream:
            if name in c.stage(up).attributes:
                self.results_read.add(up)
                return getattr(c, name)
        if hasattr(c, name):
            self._refuse(f"reads controller.{name}, which is neither an input nor a result "
                         f"of a stage it declares")
            return getattr(c, name)
        raise AttributeError(f"a stage's context has no {name!r}; inputs are "
                             f"{sorted(c.input_specs)}")

    # ------------------------------------------------------------------ derived state
    def _derived(self, name: str) -> Any:
        self._need(name, DERIVED[name])
        return getattr(self._controller, name)

    @property
    def hand(self) -> Hand:
        """The current hand (a robot's own hand when a robot is selected)."""
        return self._derived("hand")

    @property
    def robot_model(self) -> Robot | None:
        """The current robot, or ``None`` for the hand alone."""
        return self._derived("robot_model")

    @property
    def T_robot_base_to_world(self) -> Any:
        """The robot base's pose ``(4, 4)``."""
        return self._derived("T_robot_base_to_world")

    @property
    def hand_q(self) -> Any:
        """The hand's configuration ``(nq,)`` radians."""
        return self._derived("hand_q")

    @property
    def robot_q(self) -> Any:
        """The whole robot's configuration with the current hand joints."""
        return self._derived("robot_q")

    @property
    def object(self) -> Shape:
        """The current object at its pose (in run and follow of a stage that declares none of
        the pose inputs: in its own frame, see :data:`DERIVED`)."""
        if self._allowed is not None and self._allowed.isdisjoint(OBJECT_POSE):
            return self._derived("object_shape")
        return self._derived("object")

    @property
    def object_shape(self) -> Shape:
        """The current object in its own frame (identity pose): its type and sizes only."""
        return self._derived("object_shape")

    def object_mesh(self) -> tuple[Any, Any]:
        """The object's display mesh in its own frame."""
        self._need("object_mesh", DERIVED["object_mesh"])
        return self._controller.object_mesh()

    @property
    def T_hand_to_world(self) -> Any:
        """The hand's palm pose ``(4, 4)`` as shown (not in run or follow)."""
        return self._derived("T_hand_to_world")

    def fingertips(self) -> Any:
        """Fingertip positions ``(F, 3)`` as shown (not in run or follow)."""
        self._need("fingertips", DERIVED["fingertips"])
        return self._controller.fingertips()

    # ------------------------------------------------------------------ results
    def _upstream_name(self, stage: str | type[Stage] | Stage) -> str:
        name = _stage_name(stage)
        if name not in self._upstream:
            self._refuse(f"reads the result of {name!r}, a stage it does not declare")
        self.results_read.add(name)
        return name

    def result(self, stage: type[Stage[R]] | str, default: Any = _MISSING) -> R:
        """The current result of a declared upstream stage (``default`` if it has none;
        without a default, a :class:`StageError` saying it has not run)."""
        name = self._upstream_name(stage)
        results = self._controller.results
        if name in results:
            return results[name]
        if default is not _MISSING:
            return default
        raise StageError(f"stage {self.stage!r} needs the result of {name!r}, which is not "
                         f"current (it has not run, or does not apply: pipeline "
                         f"{self._controller.stages})", stage=self.stage)

    @property
    def results(self) -> Mapping[str, Any]:
        """The current results of the declared upstream stages, by name."""
        return _Results(self)

    # ------------------------------------------------------------------ the stage's own
    @property
    def options(self) -> dict[str, Any]:
        """The options the stage runs with (its defaults updated by ``options``)."""
        if self._options is None:
            self._options = self._controller.options_for(self.stage)
        return dict(self._options)

    def options_for(self, stage_name: str) -> dict[str, Any]:
        """The stage's own options (another stage's are not served)."""
        if stage_name != self.stage:
            self._refuse(f"reads the options of stage {stage_name!r}")
            return self._controller.options_for(stage_name)
        return self.options

    def progress(self, fraction: float, message: str = "") -> None:
        """Report ``fraction`` in [0, 1] of the work done (only while running)."""
        if self._progress is not None:
            self._progress(fraction, message)

    @property
    def cache(self) -> dict[str, Any]:
        """The stage's own cache on this controller (survives resets and input changes)."""
        return self._controller.stage_cache(self.stage)

    def stage_cache(self, stage_name: str) -> dict[str, Any]:
        """The stage's own cache (another stage's is not served)."""
        if stage_name != self.stage:
            self._refuse(f"reads the cache of stage {stage_name!r}")
        return self._controller.stage_cache(stage_name)

    def __repr__(self) -> str:
        return f"<StageContext {self.stage}.{self.phase}>"


class _Inputs(Mapping[str, Any]):
    """``ctx.inputs``: the inputs, reading each through the context's checks."""

    def __init__(self, ctx: StageContext) -> None:
        self._ctx = ctx

    def __getitem__(self, name: str) -> Any:
        if name not in self._ctx._controller.input_specs:
            raise KeyError(name)
        return self._ctx.input(name)

    def __iter__(self) -> Iterator[str]:
        allowed = self._ctx._allowed
        names = self._ctx._controller.input_specs
        return iter([n for n in names if allowed is None or n in allowed])

    def __len__(self) -> int:
        return sum(1 for _ in self)


class _Results(Mapping[str, Any]):
    """``ctx.results``: the current results of the declared upstream stages."""

    def __init__(self, ctx: StageContext) -> None:
        self._ctx = ctx

    def __getitem__(self, name: str) -> Any:
        name = self._ctx._upstream_name(name)
        return self._ctx._controller.results[name]

    def __iter__(self) -> Iterator[str]:
        results = self._ctx._controller.results
        return iter([n for n in self._ctx._upstream if n in results])

    def __len__(self) -> int:
        return sum(1 for _ in self)

    def __contains__(self, name: object) -> bool:
        if not isinstance(name, (str, type)):
            return False
        return self._ctx._upstream_name(name) in self._ctx._controller.results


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

"""The controller's input store: reading inputs, validating and applying changes.

:class:`InputStore` holds the values of every input (the controller's own,
:data:`graspviz.controller.specs.INPUTS`, and those the stages add) and is the one place
they change: :meth:`~InputStore.set` validates every value before it applies any, then
drops the results that depend on what changed (the tracking of
:class:`~graspviz.controller.tracking.ResultTracker`) and lets the current stages derive
further inputs (:meth:`graspviz.pipeline.Stage.follow`).
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING, Any

import numpy as np

from .._checks import check_real, short_repr
from ..errors import InputError, StageError
from ..inputs import InputSpec, check_arm_q, check_options, check_q, check_size_dict, check_sizes

if TYPE_CHECKING:  # pragma: no cover
    from ..pipeline import Stage


class InputStore:
    """The inputs of a :class:`~graspviz.controller.Controller` (a mixin of it).

    Inputs read like attributes (``controller.object_x``), and so does what the stages
    publish (``controller.grasp_space``, ``controller.record(...)``).
    """

    #: Every input's spec by name (the controller's own, then the stages').
    input_specs: dict[str, InputSpec]
    _inputs: dict[str, Any]
    _input_owner: dict[str, Stage]
    _published: dict[str, Stage]
    _stage_caches: dict[str, dict[str, Any]]
    _requests: dict[str, set[str]]
    _hand_q: np.ndarray | None
    _cache: dict[str, Any]
    _all_stages: list[Stage]
    results: dict[str, Any]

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
        """A copy of the current inputs (``q`` a copy of the hand's ``(nq,)`` radians)."""
        out = dict(self._inputs)
        out["q"] = self.hand_q.copy()
        return out

    def input_owner(self, name: str) -> str | None:
        """The name of the stage that declares input ``name`` (``None`` for the
        controller's own inputs; ``InputError`` for an unknown input)."""
        if not isinstance(name, str) or name not in self.input_specs:
            raise InputError(f"unknown input {short_repr(name)}; inputs are "
                             f"{sorted(self.input_specs)}", "input", name)
        owner = self._input_owner.get(name)
        return None if owner is None else owner.name

    def stage_cache(self, stage_name: str) -> dict[str, Any]:
        """A dict a stage keeps state in across runs (e.g. the grasp library), per controller.

        It survives :meth:`reset` and input changes; only the stage itself changes it.
        """
        return self._stage_caches.setdefault(stage_name, {})

    def _check(self, name: str, value: Any) -> Any:
        """``value`` of input ``name`` validated and normalised (``InputError`` naming
        the input otherwise, whichever check refused it)."""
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


def _same(a: Any, b: Any) -> bool:
    """Whether input values ``a`` and ``b`` are equal (arrays element by element)."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return a is not None and b is not None and np.array_equal(a, b)
    try:
        return bool(a == b)
    except (TypeError, ValueError):  # values that do not compare: treat as changed
        return False


__all__ = ["InputStore"]

"""The models the controller's inputs choose, built once and cached: the hand or robot,
the object, and where they are in the world.

:class:`ModelState` turns the inputs ``hand``, ``robot``, ``object``, ``object_size``,
the object's pose, ``q`` and ``arm_q`` into models and poses (metres, radians). A change
of model drops the cached ones (:meth:`graspviz.controller.store.InputStore.set`).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import objects, robots
from ..errors import StageError
from .placement import hand_pose_facing_down, robot_base_pose


class ModelState:
    """The hand, robot and object of a :class:`~graspviz.controller.Controller` (a mixin
    of it), and their poses in the world frame."""

    _inputs: dict[str, Any]
    _cache: dict[str, Any]
    _hand_q: np.ndarray | None
    results: dict[str, Any]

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
        """Pose of the hand's palm frame ``(4, 4)`` (metres): on the robot's arm, where the
        latest current stage result placed it, or facing down
        (:func:`~graspviz.controller.placement.hand_pose_facing_down`)."""
        robot = self.robot_model
        if robot is not None:
            return self.T_robot_base_to_world @ robot.T_palm_to_root(self.robot_q)
        placed = self._placed_by_stage()
        if placed is not None:
            return np.asarray(placed[1], dtype=float)
        return hand_pose_facing_down(self.hand)

    def _placed_by_stage(self) -> tuple[Any, Any] | None:
        """The hand state ``(q (nq,), T_hand_to_world (4, 4))`` set by the latest current
        stage result that places the hand, or ``None``."""
        placed = None
        for stage in self._pipeline():
            if stage.name in self.results:
                state = stage.hand_state(self._context(stage, "hand_state"),
                                         self.results[stage.name])
                if state is not None:
                    placed = state
        return placed

    @property
    def T_robot_base_to_world(self) -> np.ndarray:
        """Pose of a robot's base ``(4, 4)`` (metres; :mod:`graspviz.controller.placement`)."""
        return robot_base_pose(self._inputs["robot"])

    @property
    def robot_q(self) -> np.ndarray:
        """The whole robot's configuration ``(robot.nq,)`` radians: the arm at ``arm_q``,
        the current hand joints (``StageError`` without a robot)."""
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

    def object_mesh(self) -> tuple[np.ndarray, np.ndarray]:
        """The current object's display mesh in its own frame (cached): vertices ``(V, 3)``
        metres and triangles ``(T, 3)`` vertex indices."""
        if "object_mesh" not in self._cache:
            self._cache["object_mesh"] = self.object.mesh()
        return self._cache["object_mesh"]

    def fingertips(self) -> np.ndarray:
        """Fingertip positions ``(F, 3)`` metres in the world, ``hand.finger_names`` order."""
        robot = self.robot_model
        if robot is not None:
            T = self.T_robot_base_to_world
            return robot.fingertips(self.robot_q) @ T[:3, :3].T + T[:3, 3]
        return self.hand.fingertips(self.hand_q, self.T_hand_to_world)


__all__ = ["ModelState"]

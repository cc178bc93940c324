"""The scene the view draws: the object, the hand or robot, and each current result.

:class:`SceneAssembly` builds a plain-data :class:`~graspviz.scene.Scene` (metres, world
frame) from the controller's models and lets every current stage add what it draws
(:meth:`graspviz.pipeline.Stage.draw`); the controller never names a stage's drawing.
"""

from __future__ import annotations

from typing import Any

from ..scene import Scene


class SceneAssembly:
    """The scene of a :class:`~graspviz.controller.Controller` (a mixin of it)."""

    _inputs: dict[str, Any]
    results: dict[str, Any]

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


__all__ = ["SceneAssembly"]

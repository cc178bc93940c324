"""Stage "select": seed 002's choice of the first reachable grasp (Sec. III-D).

Walks the ranking of the ``rate`` stage at the object's current pose and picks the first
hypothesis the robot's arm and torso reach (:func:`graspviz.hypotheses.select`: inverse
kinematics within the joint limits, and a hand clear of the table the object stands on).
It reads the object's pose, so moving the object reruns only this stage and ``execute``.
It applies when ``plan_grasps`` is on, a robot is selected and the object has human data.

It draws the robot at the selected grasp (its arm at the inverse-kinematics solution, the
hand closed), the selected grasp's ray and wrist in red, the wrists of the skipped, more
human-like hypotheses as small red dots, and a label; with nothing reachable, a label says
so.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..hypotheses import FIGURE3_COLORS, Selection, figure3, label_position, select
from ..inputs import InputSpec
from ..pipeline import Stage
from .rate import RATED_OBJECTS

__all__ = ["MAX_TRIES", "SelectStage", "SelectStageResult"]

#: Largest ``max_tries`` (more than any object's hypotheses at the stage's ranges).
MAX_TRIES = 100_000


@dataclass
class SelectStageResult:
    """The selection and the object pose it was made for."""

    selection: Selection
    T_object_to_world: np.ndarray

    @property
    def found(self) -> bool:
        """Whether a reachable hypothesis was found."""
        return self.selection.found


class SelectStage(Stage):
    """The most human-like hypothesis the robot can reach."""

    name = "select"
    title = "Select the first reachable grasp (seed 002)"
    inputs = ("robot", "object", "object_size", "object_x", "object_y", "object_z",
              "object_yaw", "plan_grasps")
    after = ("rate",)
    option_specs = (
        InputSpec("max_tries", 0, 0, MAX_TRIES, integer=True,
                  doc="examine at most this many hypotheses (0: all of them)"),
    )
    attributes = ("selection",)

    def applies(self, controller) -> bool:
        return (bool(controller.plan_grasps) and controller.robot is not None
                and controller.inputs["object"] in RATED_OBJECTS)

    def attribute(self, controller, name: str) -> Any:
        result = controller.results.get(self.name)
        return None if result is None else result.selection

    def run(self, controller, options: dict[str, Any], progress) -> SelectStageResult:
        ranking = controller.results["rate"].ranking
        obj = controller.object
        progress(0.1, f"inverse kinematics for up to {len(ranking)} hypotheses")
        tries = int(options["max_tries"]) or None
        selection = select(ranking, controller.robot_model, obj.T_object_to_world,
                           controller.T_robot_base_to_world, obj=obj, max_tries=tries,
                           plan=False)
        return SelectStageResult(selection, obj.T_object_to_world.copy())

    def draw(self, controller, result: SelectStageResult, scene) -> None:
        s = result.selection
        obj = controller.object
        T = obj.T_object_to_world
        skipped = [controller.results["rate"].ranking.hypotheses[k] for k, _ in s.skipped]
        if skipped:
            fig = figure3(skipped, obj, T)
            scene.add_points("select/skipped", fig.wrists, FIGURE3_COLORS["selected"],
                             size=0.004)
        if not s.found:
            scene.add_label("select/label", s.summary, label_position(obj, 2))
            return
        robot = controller.robot_model
        item = scene.get("robot")
        item.q = robot.with_hand_q(s.q, s.selected.q)   # the arm at the grasp, hand closed
        fig = figure3([s.selected], obj, T)
        scene.add_lines("select/ray", fig.ray_starts, fig.ray_ends, FIGURE3_COLORS["selected"])
        scene.add_points("select/wrist", fig.wrists, FIGURE3_COLORS["selected"], size=0.02)
        scene.add_label("select/label", s.summary, label_position(obj, 2))

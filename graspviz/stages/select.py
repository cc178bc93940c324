"""Stage "select": seed 002's choice of the first reachable grasp (Sec. III-D).

Walks the ranking of the ``rate`` stage at the object's current pose and picks the first
hypothesis the robot's arm and torso reach (:func:`graspviz.hypotheses.select`: inverse
kinematics within the joint limits, and a hand clear of the table the object stands on).
It reads the object's pose, so moving the object reruns only this stage and ``execute``.
It applies when ``plan_grasps`` is on, a robot is selected and the object has human data.

It draws the table the object stands on (its top at the support height the hands were
checked against, :data:`TABLE_SIZE` around the object, legs down to the floor), the robot
at the selected grasp (its arm at the inverse-kinematics solution, the hand closed), the
selected grasp's ray and wrist in red, the wrists of the skipped, more human-like
hypotheses as small red dots, and a label; with nothing reachable, a label says so.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..hypotheses import FIGURE3_COLORS, Selection, figure3, select
from ..inputs import InputSpec
from ..objects import Box
from ..pipeline import OBJECT_INPUTS, Stage, StageContext
from .rate import RATED_OBJECTS, RateStage

__all__ = ["MAX_TRIES", "SelectStage", "SelectStageResult"]

#: Largest ``max_tries`` (more than any object's hypotheses at the stage's ranges).
MAX_TRIES = 100_000
#: The drawn table top: x and y extent round the object, thickness; legs' width (m).
TABLE_SIZE, TABLE_THICKNESS, TABLE_LEG = (0.5, 0.6), 0.02, 0.03
#: The table's colour (light wood).
TABLE_COLOR = (0.72, 0.58, 0.42)


@dataclass
class SelectStageResult:
    """The selection and the object pose it was made for."""

    selection: Selection
    T_object_to_world: np.ndarray

    @property
    def found(self) -> bool:
        """Whether a reachable hypothesis was found."""
        return self.selection.found


class SelectStage(Stage[SelectStageResult]):
    """The most human-like hypothesis the robot can reach."""

    name = "select"
    needs = "plan_grasps on, a robot, and the cylinder or the box"
    title = "Select the first reachable grasp (seed 002)"
    inputs = ("robot", *OBJECT_INPUTS, "plan_grasps")
    after = (RateStage,)
    option_specs = (
        InputSpec("max_tries", 0, 0, MAX_TRIES, integer=True,
                  doc="examine at most this many hypotheses (0: all of them)"),
    )
    attributes = ("selection",)

    def applies(self, ctx: StageContext) -> bool:
        return (bool(ctx.plan_grasps) and ctx.robot is not None
                and ctx.inputs["object"] in RATED_OBJECTS)

    def attribute(self, controller, name: str) -> Any:
        result = controller.results.get(self.name)
        return None if result is None else result.selection

    def run(self, ctx: StageContext) -> SelectStageResult:
        ranking = ctx.result(RateStage).ranking
        obj = ctx.object
        ctx.progress(0.1, f"inverse kinematics for up to {len(ranking)} hypotheses")
        tries = int(ctx.options["max_tries"]) or None
        selection = select(ranking, ctx.robot_model, obj.T_object_to_world,
                           ctx.T_robot_base_to_world, obj=obj, max_tries=tries, plan=False)
        return SelectStageResult(selection, obj.T_object_to_world.copy())

    def draw(self, ctx: StageContext, result: SelectStageResult, scene) -> None:
        s = result.selection
        obj = ctx.object
        T = obj.T_object_to_world
        if s.support_height is not None:
            _add_table(scene, T[:3, 3], s.support_height)
        ranking = ctx.results[RateStage.name].ranking
        skipped = [ranking.hypotheses[k] for k, _ in s.skipped]
        if skipped:
            fig = figure3(skipped, obj, T)
            scene.add_points("select/skipped", fig.wrists, FIGURE3_COLORS["selected"],
                             size=0.004)
        if not s.found:
            scene.add_label("select/label", s.summary, corner=True)
            return
        robot = ctx.robot_model
        item = scene.get("robot")
        item.q = robot.with_hand_q(s.q, s.selected.q)   # the arm at the grasp, hand closed
        fig = figure3([s.selected], obj, T)
        scene.add_lines("select/ray", fig.ray_starts, fig.ray_ends, FIGURE3_COLORS["selected"])
        scene.add_points("select/wrist", fig.wrists, FIGURE3_COLORS["selected"], size=0.02)
        scene.add_label("select/label", s.summary, corner=True)


def _add_table(scene, centre: np.ndarray, top: float) -> None:
    """A table under ``centre (3,)`` (world, m) with its top at ``top`` (world z, m): a slab
    and four legs to the floor (z = 0), drawn only when the top is above the floor."""
    if top <= TABLE_THICKNESS:
        return
    vertices, faces = Box(size_x=1.0, size_y=1.0, size_z=1.0).mesh()
    parts = {"top": ((*TABLE_SIZE, TABLE_THICKNESS),
                     (centre[0], centre[1], top - TABLE_THICKNESS / 2))}
    legs = top - TABLE_THICKNESS
    for k, (sx, sy) in enumerate(((-1, -1), (-1, 1), (1, -1), (1, 1))):
        at = (centre[0] + sx * (TABLE_SIZE[0] / 2 - TABLE_LEG),
              centre[1] + sy * (TABLE_SIZE[1] / 2 - TABLE_LEG), legs / 2)
        parts[f"leg_{k}"] = ((TABLE_LEG, TABLE_LEG, legs), at)
    for name, (size, at) in parts.items():
        T = np.diag([*size, 1.0])
        T[:3, 3] = at
        scene.add_mesh(f"select/table/{name}", vertices, faces, T, color=TABLE_COLOR)

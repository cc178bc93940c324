"""Stage "execute": seed 002's execution of the selected grasp (Sec. III-D), as an animation.

Plans the selected grasp's execution (:func:`graspviz.hypotheses.plan_execution`: from the
robot's home configuration to the pre-pose 8 cm back along the approach, to the grasp pose,
closing the hand, lifting the object 10 cm) and draws it as a timed animation of the robot
and the object, with the palm's path as a line. It applies where ``select`` does; with
nothing selected it says so.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..hypotheses import ExecutionPlan, plan_execution
from ..inputs import InputSpec
from ..pipeline import Stage, StageContext
from ..scene import Animation, AnimationFrame
from .select import SelectStage

__all__ = ["ExecuteStage", "ExecuteStageResult"]


@dataclass
class ExecuteStageResult:
    """The execution plan (``None`` when nothing was selected) and its animation."""

    plan: ExecutionPlan | None
    animation: Animation | None
    palm_path: np.ndarray


class ExecuteStage(Stage[ExecuteStageResult]):
    """Pre-pose, grasp pose, close, lift: the selected grasp, animated."""

    name = "execute"
    needs = "plan_grasps on, a robot, and the cylinder or the box"
    title = "Execute the selected grasp (seed 002)"
    inputs = SelectStage.inputs
    after = (SelectStage,)
    option_specs = (
        InputSpec("pre_distance", 0.08, 0.0, 0.5, unit="m",
                  doc="the pre-pose: this far back along the approach"),
        InputSpec("lift_height", 0.10, 0.0, 0.5, unit="m", doc="how high the object is lifted"),
    )

    def applies(self, ctx: StageContext) -> bool:
        return SelectStage.applies(self, ctx)

    def run(self, ctx: StageContext) -> ExecuteStageResult:
        options = ctx.options
        selection = ctx.result(SelectStage).selection
        if not selection.found:
            return ExecuteStageResult(None, None, np.zeros((0, 3)))
        robot = ctx.robot_model
        T_base = ctx.T_robot_base_to_world
        ctx.progress(0.2, "inverse kinematics of the pre-pose and the lift")
        plan = plan_execution(robot, selection.selected, selection.q,
                              ctx.object.T_object_to_world, T_base,
                              pre_distance=float(options["pre_distance"]),
                              lift_height=float(options["lift_height"]))
        frames = [AnimationFrame(time=float(t), robots={"robot": q},
                                 transforms={"object": T_obj})
                  for t, q, T_obj in zip(plan.times, plan.q, plan.T_object_to_world,
                                         strict=True)]
        palm = np.array([(T_base @ robot.T_palm_to_root(q))[:3, 3] for q in plan.q])
        return ExecuteStageResult(plan, Animation(frames, title="pre-pose, grasp, close, lift"),
                                  palm)

    def draw(self, ctx: StageContext, result: ExecuteStageResult, scene) -> None:
        if result.plan is None:
            scene.add_label("execute/label", "nothing to execute: no hypothesis is reachable",
                            corner=True)
            return
        scene.add_trajectory("execute/palm", result.palm_path, "blue")
        scene.animation = result.animation

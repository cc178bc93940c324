"""Stage "goal": seed 001 D's goal estimation on the warped contacts (Eq. 8).

It applies when the input ``estimate_goal`` is ``True`` (it owns that input; off by
default, so lesson 04's warping pipeline stays as it is) and the object is a mug, after
the ``warp`` stage, whose warped contacts it reaches: the controller's hand's fingers are
matched to them by name (a contact of a finger the hand does not have is dropped:
:mod:`graspviz.goal.fingers`) and :func:`graspviz.goal.estimate_goal` finds the wrist pose
``T_hand_to_world`` and the latent coordinates ``g`` in the grasp space of the warped
grasp's type (``warp_grasp``) for that hand. The rollout stage reads
``T_hand_to_world`` and ``g`` from the result.

The scene shows (beside the warp stage's contacts, large spheres in the fingers' colours)
the hand at the goal (a hand of its own when a robot is selected; otherwise the hand
itself moves there), its fingertips as small spheres, the path of each fingertip over
the iterations as a line in its finger's colour and the distance of each to its contact
as a red line; the animation moves the hand (and with it the fingertips) through the
iterations, from the downward start to the goal. Options: ``precision`` (1/m², all task
variables, or a dict ``{finger: precision}``, checked at ``set()``: fingers left out keep
the default, a finger the current hand lacks has no contact and its precision is not
used), ``damping`` (W, all unknowns), ``max_iter``, ``adaptive``, ``restarts``,
``animate``.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

import numpy as np

from .._checks import short_repr
from ..errors import InputError, StageError
from ..goal import GoalResult, contacts_for_hand, estimate_goal, vector_to_pose
from ..inputs import InputSpec
from ..pipeline import HAND_INPUTS, Stage, StageContext
from ..scene import COLORS, FINGER_COLORS, Animation, AnimationFrame
from .warp import WarpStage

__all__ = ["DAMPING_RANGE", "FRAME_TIME", "GoalStage", "GoalStageResult", "PRECISION_RANGE"]

#: Seconds per iteration in the animation.
FRAME_TIME = 0.25
#: Diameter of the contact and fingertip spheres, metres.
CONTACT_SIZE, TIP_SIZE = 0.012, 0.007
#: The stage's ranges of the precisions C (1/m²: sigma from 1 m to 0.1 mm) and of the
#: damping W. Inside them the estimation takes steps (at the four corners, on the default
#: mug: 25 to 100 iterations); outside, a precision/damping ratio of 1e14 or a damping of
#: 0 gave steps that vanish at once (0 iterations).
PRECISION_RANGE, DAMPING_RANGE = (1.0, 1e8), (1e-3, 1e3)


@dataclass
class GoalStageResult:
    """The estimated goal and its animation.

    Attributes
    ----------
    goal : graspviz.goal.GoalResult
    grasp_type : str
        The grasp space's type (the warped grasp's).
    animation : graspviz.scene.Animation or None
    """

    goal: GoalResult
    grasp_type: str
    animation: Animation | None = None

    @property
    def T_hand_to_world(self) -> np.ndarray:
        """The wrist (palm) goal ``(4, 4)``."""
        return self.goal.T_hand_to_world

    @property
    def g(self) -> np.ndarray:
        """The latent goal ``(k,)``."""
        return self.goal.g

    @property
    def q(self) -> np.ndarray:
        """The hand's goal posture ``(nq,)`` rad."""
        return self.goal.q


def contact_fingers() -> tuple[str, ...]:
    """The fingers a warped contact can belong to: the human-like hand's, whose reference
    grasps are warped (:func:`graspviz.warping.reference_grasps`)."""
    from ..robots import load_hand

    return tuple(load_hand("humanlike").finger_names)


class GoalStage(Stage[GoalStageResult]):
    """Wrist pose and grasp-space posture that put the fingertips on the warped contacts."""

    name = "goal"
    needs = "the mug as the object and estimate_goal on"
    title = "Goal estimation (seed 001 D)"
    inputs = (*HAND_INPUTS, "estimate_goal")
    after = (WarpStage,)
    option_specs = (
        InputSpec("precision", 1e4, *PRECISION_RANGE, unit="1/m²",
                  doc="precision C of every task variable, or a dict {finger: precision}"),
        InputSpec("damping", 1.0, *DAMPING_RANGE, doc="step damping W of every unknown"),
        InputSpec("max_iter", 100, 1, 10_000, integer=True, doc="iterations per start"),
        InputSpec("adaptive", True, choices=(False, True),
                  doc="adapt the damping per step (graspviz's) or keep W fixed (Eq. 8)"),
        InputSpec("restarts", 3, 0, 3, integer=True, doc="further starts if the error stays"),
        InputSpec("animate", True, choices=(False, True), doc="animate the iterations"),
    )
    input_specs = (
        InputSpec("estimate_goal", False, choices=(False, True),
                  doc="run seed 001's goal estimation on the warped contacts (a mug)"),
    )
    attributes = ("goal",)

    def applies(self, ctx: StageContext) -> bool:
        return bool(ctx.estimate_goal) and ctx.inputs["object"] == "mug"

    def check_option(self, key: str, value: Any) -> Any:
        if key == "precision" and isinstance(value, dict):  # per finger: {finger: 1/m²}
            spec = self.option_spec(key)
            fingers = contact_fingers()
            out = {}
            for finger, v in value.items():
                if not isinstance(finger, str):
                    raise InputError(f"goal.precision's keys must be finger names, got "
                                     f"{short_repr(finger)}", spec.name, value)
                if finger not in fingers:
                    raise InputError(f"goal.precision names finger {finger!r}; the warped "
                                     f"contacts' fingers are {list(fingers)}", spec.name, value)
                out[finger] = dataclasses.replace(spec, name=f"{spec.name}[{finger!r}]").check(v)
            return out
        return super().check_option(key, value)

    def attribute(self, controller, name: str) -> Any:
        result = controller.results.get(self.name)
        return None if result is None else result.goal

    def run(self, ctx: StageContext) -> GoalStageResult:
        options, progress = ctx.options, ctx.progress
        warped = ctx.result(WarpStage, None)
        if warped is None:
            raise StageError("goal estimation needs the warped contacts: run the warp stage "
                             "first", stage=self.name)
        from ..synergies import grasp_space

        hand = ctx.hand
        contacts, fingers = contacts_for_hand(hand, warped.contacts.points, warped.fingers)
        space = grasp_space(warped.grasp_type, hand.name)
        progress(0.1, f"Eq. 8 in the {warped.grasp_type} space of the {hand.name} hand")
        precision = options["precision"]
        if isinstance(precision, dict):  # a finger this hand lacks has no contact: dropped
            precision = np.array([precision.get(f, self.options["precision"]) for f in fingers])
        goal = estimate_goal(hand, space, contacts, fingers=fingers,
                             weights=float(options["damping"]), precisions=precision,
                             max_iter=int(options["max_iter"]),
                             adaptive=bool(options["adaptive"]),
                             restarts=int(options["restarts"]))
        animation = None
        if options["animate"]:
            robot = "hand" if ctx.robot is None else "goal/hand"
            frames = []
            for k, y in enumerate(goal.history):
                q, _ = space.to_joints_clipped(y[6:])
                frames.append(AnimationFrame(
                    time=k * FRAME_TIME, robots={robot: q},
                    transforms={robot: vector_to_pose(y)},
                    points={"goal/fingertips": goal.history_fingertips[k]}))
            animation = Animation(frames, title=f"Eq. 8: {goal.iterations} iterations, "
                                                f"mean error {1000 * goal.mean_error:.1f} mm")
        return GoalStageResult(goal, warped.grasp_type, animation)

    def hand_state(self, ctx: StageContext, result: GoalStageResult):
        if ctx.robot is not None:
            return None
        return result.goal.q, result.goal.T_hand_to_world

    def draw(self, ctx: StageContext, result: GoalStageResult, scene) -> None:
        goal = result.goal
        if ctx.robot is not None:
            scene.add_robot("goal/hand", ctx.hand.name, goal.q, goal.T_hand_to_world,
                            opacity=0.8)
        colors = np.array([FINGER_COLORS.get(f, COLORS["orange"]) for f in goal.fingers])
        scene.add_points("goal/fingertips", goal.fingertips, colors, size=TIP_SIZE)
        for k, finger in enumerate(goal.fingers):  # each fingertip's path over the iterations
            scene.add_trajectory(f"goal/paths/{finger}", goal.history_fingertips[:, k],
                                 color=tuple(colors[k]))
        scene.add_lines("goal/errors", goal.fingertips, goal.contacts, color="red")
        reached = ("reached" if goal.reached else
                   f"not reached (max error over {1000 * goal.reach_tol:g} mm)")
        text = (f"goal ({result.grasp_type} space): mean error {1000 * goal.mean_error:.1f} mm, "
                f"{goal.iterations} iterations, "
                f"{'converged' if goal.converged else 'not converged'}, {reached}")
        scene.add_label("goal/label", text, corner=True)
        if result.animation is not None:
            scene.animation = result.animation

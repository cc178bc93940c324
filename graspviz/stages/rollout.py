"""Stage "rollout": seed 001's reach and grasp with latent-space DMPs, for an arm with a hand.

Fits a :class:`graspviz.dmp.LatentDMP` in the current grasp space (the ``grasp_space``
stage's) on the **synthetic** reach-and-grasp trajectories of that grasp type
(:func:`graspviz.dmp.reach_demonstrations`, seed 0; cached per type, hand and options) and
runs :func:`graspviz.dmp.reach_and_grasp` on the controller's robot: the arm follows the
DMP's wrist by differential inverse kinematics while the hand closes, then lifts.

The wrist goal: the result of a ``"goal"`` stage if one has run (seed 001 D's goal
estimation; its ``T_hand_to_world`` (4x4) and latent ``g`` (k,)), otherwise a default
grasp of the object chosen by graspviz (:func:`default_goal`): the palm facing down,
``DEFAULT_CLEARANCE`` above the object's top, the fingers pointing along world ``+x`` and
the palm ``DEFAULT_BACK`` behind the object's centre (as the hand alone is placed by
default), with the latent goal at the grasp space's mean (``g = 0``).

It applies when the controller's model is an arm with a hand the grasp spaces are mapped
to (Panda or UR5 with the Allegro hand) and seed 002's planning (``plan_grasps``) is off,
whose ``execute`` stage animates its own grasp. It draws the wrist path as a line coloured
by phase (blue at ``x = 1``, the start, to red as ``x`` decays), the goal as a coordinate
frame, a label with the wrist error at the grasp, and the reach-and-grasp as an
animation of the robot (the viewer can save it as standalone HTML).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..dmp import LatentDMP, ReachAndGrasp, reach_and_grasp, reach_demonstrations
from ..inputs import InputSpec
from ..pipeline import HAND_INPUTS, OBJECT_INPUTS, Stage, StageContext
from ..scene import COLORS, Animation, AnimationFrame
from ..synergies import GRASP_TYPES, mapped_hands
from .goal import GoalStage
from .grasp_space import GraspSpaceStage

__all__ = ["DEFAULT_BACK", "DEFAULT_CLEARANCE", "MAX_BASIS", "PHASE_BINS", "RolloutStage",
           "RolloutStageResult", "STEPS_RANGE", "default_goal", "phase_color"]

#: The default wrist goal: palm this far above the object's top (m) ...
DEFAULT_CLEARANCE = 0.05
#: ... and this far behind its centre along world -x (m).
DEFAULT_BACK = 0.10
#: The wrist path is drawn in this many pieces, each coloured by its mean phase.
PHASE_BINS = 8
#: Beads along the wrist's path, coloured by phase, and their diameter (m).
PHASE_BEADS, BEAD_SIZE = 30, 0.012
#: The stage's ranges (graspviz's choice): basis functions per latent DMP, and steps of
#: the reach (each one a differential inverse-kinematics step; at 2 or 3 steps the
#: explicit integration diverged).
MAX_BASIS = 100
STEPS_RANGE = (20, 1000)

def phase_color(x: float) -> tuple[float, float, float]:
    """Colour of phase ``x`` in [0, 1]: blue at 1 (the start) to red at 0."""
    b, r = np.array(COLORS["blue"]), np.array(COLORS["red"])
    x = float(np.clip(x, 0.0, 1.0))
    return tuple(float(c) for c in x * b + (1.0 - x) * r)


def default_goal(controller: StageContext, hand) -> np.ndarray:
    """graspviz's default wrist goal ``(4, 4)`` for the object of ``controller`` (a stage
    context or a controller; see the module docstring): palm down, fingers along world
    ``+x``, above and behind the object."""
    z_palm = -np.asarray(hand.palm_normal, dtype=float)
    x_palm = np.asarray(hand.distal, dtype=float)
    R_world_to_palm = np.column_stack([x_palm, np.cross(z_palm, x_palm), z_palm])
    vertices, _ = controller.object_mesh()
    world = controller.object.to_world(vertices)
    centre = controller.object.centre_of_mass
    T = np.eye(4)
    T[:3, :3] = R_world_to_palm.T
    T[:3, 3] = [centre[0] - DEFAULT_BACK, centre[1], world[:, 2].max() + DEFAULT_CLEARANCE]
    return T


@dataclass
class RolloutStageResult:
    """The reach and grasp, the latent DMP behind it, where its goal came from and the
    animation."""

    reach: ReachAndGrasp
    latent_dmp: LatentDMP
    goal_source: str
    animation: Animation | None


class RolloutStage(Stage[RolloutStageResult]):
    """Reach and grasp with latent-space DMPs on an arm (seed 001 Sec. II-C)."""

    name = "rollout"
    needs = "an arm with the Allegro hand (Panda or UR5 + Allegro), plan_grasps off"
    title = "Reach and grasp with latent DMPs (seed 001)"
    # q: the reach starts from the hand's current posture (its latent coordinates); arm_q:
    # the arm's joints where the reach starts
    inputs = (*HAND_INPUTS, "q", "arm_q", "grasp_type", *OBJECT_INPUTS)
    option_specs = (
        InputSpec("n_basis", 30, 1, MAX_BASIS, integer=True,
                  doc="basis functions of each latent DMP"),
        InputSpec("n_steps", 60, *STEPS_RANGE, integer=True, doc="steps of the reach"),
        InputSpec("lift_height", 0.10, 0.0, 0.5, unit="m", doc="how high the hand lifts"),
        InputSpec("animate", True, choices=(False, True), doc="animate the reach"),
    )
    attributes = ("latent_dmp",)

    after = (GraspSpaceStage, GoalStage)

    def applies(self, ctx: StageContext) -> bool:
        if ctx.inputs.get("robot") is None or ctx.inputs.get("plan_grasps"):
            return False
        robot = ctx.robot_model
        return (robot is not None and len(robot.arm_joint_names) > 0
                and robot.hand.name in mapped_hands() and robot.hand.name != "humanlike")

    def attribute(self, controller, name: str) -> Any:
        result = controller.results.get(self.name)
        return None if result is None else result.latent_dmp

    def fitted_latent_dmp(self, ctx: StageContext, space, n_basis: int) -> LatentDMP:
        """The cached latent DMP of ``space`` (fitted on its type's synthetic trajectories)."""
        key = (space.grasp_type, space.hand, n_basis, space.mean.tobytes(),
               space.basis.tobytes())
        cache = ctx.stage_cache(self.name)
        if key not in cache:
            demos = reach_demonstrations(space.grasp_type if space.grasp_type in GRASP_TYPES
                                         else "multi", space.hand)
            cache[key] = LatentDMP(space, n_basis=n_basis).fit(demos)
        return cache[key]

    def run(self, ctx: StageContext) -> RolloutStageResult:
        options, progress = ctx.options, ctx.progress
        robot = ctx.robot_model
        space = ctx.result(GraspSpaceStage).space
        progress(0.1, "fitting the latent DMPs")
        ldmp = self.fitted_latent_dmp(ctx, space, int(options["n_basis"]))
        goal = ctx.result(GoalStage, None)  # goal estimation, if it applies and has run
        if goal is not None and getattr(goal, "T_hand_to_world", None) is not None:
            T_goal, g_goal = np.asarray(goal.T_hand_to_world), np.asarray(goal.g)
            source = "goal estimation (stage goal)"
        else:
            T_goal, g_goal = default_goal(ctx, robot.hand), np.zeros(space.n_components)
            source = "default: palm down above the object, latent goal at the space's mean"
        progress(0.3, "rollout and differential inverse kinematics")
        reach = reach_and_grasp(robot, ldmp, T_goal, g_goal, q_start=ctx.robot_q,
                                T_base_to_world=ctx.T_robot_base_to_world,
                                n_steps=int(options["n_steps"]),
                                lift_height=float(options["lift_height"]))
        animation = None
        if options["animate"]:
            frames = [AnimationFrame(time=float(t), robots={"robot": q})
                      for t, q in zip(reach.t, reach.q, strict=True)]
            animation = Animation(frames, title="latent-DMP reach, grasp and lift")
        return RolloutStageResult(reach, ldmp, source, animation)

    def draw(self, ctx: StageContext, result: RolloutStageResult, scene) -> None:
        reach = result.reach
        path = reach.wrist_path
        edges = np.linspace(0, len(path) - 1, PHASE_BINS + 1).round().astype(int)
        for b in range(PHASE_BINS):
            lo, hi = edges[b], edges[b + 1]
            if hi <= lo:
                continue
            scene.add_trajectory(f"rollout/wrist/{b}", path[lo:hi + 1],
                                 phase_color(float(reach.phase[lo:hi + 1].mean())))
        # a line is one pixel wide in the browser: beads along the path show the phase
        beads = np.unique(np.linspace(0, len(path) - 1, PHASE_BEADS).round().astype(int))
        scene.add_points("rollout/wrist/phase", path[beads],
                         np.array([phase_color(float(reach.phase[k])) for k in beads]),
                         size=BEAD_SIZE)
        T = reach.T_wrist_target[reach.reach_end]
        for axis, color in enumerate(("red", "green", "blue")):
            scene.add_lines(f"rollout/goal_{'xyz'[axis]}", T[:3, 3][None],
                            (T[:3, 3] + 0.05 * T[:3, axis])[None], color)
        # short: the goal's source is in the result (and the panels' text), not the view
        goal = "estimated goal" if result.goal_source.startswith("goal estimation") else \
            "default goal"
        text = (f"reach and grasp to the {goal}: wrist {1000 * reach.position_error:.2f} mm, "
                f"{np.degrees(reach.rotation_error):.2f}° off"
                f"{'' if reach.reached else ' (not reached)'}")
        scene.add_label("rollout/label", text, corner=True)
        if result.animation is not None:
            scene.animation = result.animation


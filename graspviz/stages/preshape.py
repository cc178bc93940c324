"""Stage "preshape": seed 000's power-grasp preshape of the current hand on a cylinder.

Runs :func:`graspviz.preshape.optimize_power_grasp_3d` on the controller's hand and
cylinder (both basins of Eq. 1; the lower minimum); draws the hand at the optimum, its joint
centres in the paper's Figure 4 colours, each finger that does not wrap the object marked
at its tip and labelled so, and, as an animation, the hand at the best vertex of every
Nelder-Mead iteration of the optimum's runs. A cylinder the hand cannot wrap is refused
with a :class:`graspviz.errors.CannotWrapError`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError, StageError
from ..inputs import InputSpec
from ..pipeline import HAND_INPUTS, OBJECT_INPUTS, Stage, StageContext
from ..preshape import (
    ALPHA_DOMAIN,
    PreshapeResult3D,
    largest_wrappable_radius_3d,
    optimize_power_grasp_3d,
    wrap_hand_3d,
    wrap_shortfall,
)
from ..robots import HAND_NAMES
from ..scene import COLORS, FINGER_COLORS, Animation, AnimationFrame

#: Seconds per Nelder-Mead iteration in the animation.
FRAME_TIME = 0.08
#: The joint centres' beads are this much thicker than the hand's thickest link, m.
JOINT_BEAD_MARGIN = 0.002
#: With a robot, the optimum is drawn as a hand apart from the arm's own: this colour and
#: opacity (a ghost beside it).
GHOST_COLOR, GHOST_OPACITY = (0.55, 0.75, 1.0), 0.4

def wraps_a_cylinder(hand) -> bool:
    """Whether ``hand`` wraps some cylinder at all (:func:`largest_wrappable_radius_3d`
    finds one); the Psyonic hand's fingers, for one, wrap none of 10 mm or more."""
    try:
        largest_wrappable_radius_3d(hand)
    except InputError:
        return False
    return True


def _of_optimum(name: str, doc: str) -> property:
    return property(lambda self: getattr(self.optimum, name), doc=doc)


@dataclass
class PreshapeStageResult:
    """The 3-D optimum and, when the ``animate`` option is on, its Nelder-Mead animation.

    ``wrap``, ``history``, ``x`` (m), ``alpha`` (rad), ``objective`` (m),
    ``n_evaluations``, ``wrapped`` (per finger of ``wrap.finger_names``), ``minima``,
    ``on_bound`` and ``bound_reason`` read through to :attr:`optimum`.
    """

    optimum: PreshapeResult3D
    animation: Animation | None = None

    wrap = _of_optimum("wrap", "The hand closed on the cylinder at the optimum (Hand3DWrap).")
    history = _of_optimum("history", "Every Nelder-Mead simplex (NelderMeadHistory).")
    x = _of_optimum("x", "Optimal longitudinal position, m.")
    alpha = _of_optimum("alpha", "Optimal axis inclination, rad.")
    objective = _of_optimum("objective", "Eq. 1 at the optimum, m.")
    n_evaluations = _of_optimum("n_evaluations", "Objective evaluations Nelder-Mead used.")
    wrapped = _of_optimum("wrapped", "Per finger (wrap.finger_names order): does it wrap?")
    minima = _of_optimum("minima", "Every minimum the search found, lowest first.")
    on_bound = _of_optimum("on_bound", "Whether the optimum lies on a bound or a kink.")
    bound_reason = _of_optimum("bound_reason", "Why it is on a bound, in words.")


class PreshapeStage(Stage[PreshapeStageResult]):
    """Minimise Eq. 1 (sum of finger-joint distances to the axis) over ``(x, alpha)``."""

    name = "preshape"
    needs = "a cylinder, and a hand whose fingers wrap one (the human-like or the Allegro hand)"
    title = "Preshape optimisation (seed 000)"
    inputs = (*HAND_INPUTS, *OBJECT_INPUTS)
    option_specs = (
        InputSpec("include_thumb", False, choices=(False, True),
                  doc="the thumb's joints count in Eq. 1 too"),
        InputSpec("animate", True, choices=(False, True),
                  doc="animate the best vertex of every Nelder-Mead iteration"),
    )

    def applies(self, ctx: StageContext) -> bool:
        # a hand that wraps no cylinder (the Psyonic hand) has no power-grasp preshape
        if ctx.inputs["object"] != "cylinder":
            return False
        hand = ctx.hand
        wraps = ctx.cache.setdefault("wraps_a_cylinder", {})  # per controller, by hand
        if hand.name not in wraps:
            wraps[hand.name] = wraps_a_cylinder(hand)
        return wraps[hand.name]

    def run(self, ctx: StageContext) -> PreshapeStageResult:
        options, progress = ctx.options, ctx.progress
        obj = ctx.object
        if obj.kind != "cylinder":
            raise StageError(f"the power-grasp preshape needs a cylinder, not a {obj.kind}",
                             stage=self.name)
        progress(0.1, "Nelder-Mead over (x, alpha)...")
        optimum = optimize_power_grasp_3d(ctx.hand, obj,
                                          include_thumb=bool(options["include_thumb"]))
        animation = None
        if options["animate"]:
            best = optimum.history.best
            frames = []
            for k, (x, alpha) in enumerate(best):
                alpha = float(np.clip(alpha, -ALPHA_DOMAIN, ALPHA_DOMAIN))  # penalty region
                wrap = wrap_hand_3d(ctx.hand, obj, float(x), alpha)
                frames.append(AnimationFrame(time=k * FRAME_TIME, robots={"hand": wrap.q},
                                             transforms={"hand": wrap.T_hand_to_world}))
                if k % 10 == 0:
                    progress(0.5 + 0.5 * k / len(best), f"animation frame {k}/{len(best)}")
            animation = Animation(frames, title="Nelder-Mead: best vertex per iteration")
        return PreshapeStageResult(optimum, animation)

    def hand_state(self, ctx: StageContext, result: PreshapeStageResult):
        # the hand alone moves to the optimum (an arm would need inverse kinematics)
        if ctx.robot is not None:
            return None
        return result.wrap.q, result.wrap.T_hand_to_world

    def draw(self, ctx: StageContext, result: PreshapeStageResult, scene) -> None:
        wrap = result.wrap
        if ctx.robot is not None and ctx.hand.name in HAND_NAMES:
            # a robot's arm stays put: the optimum is a translucent hand of its own, said so
            scene.add_robot("preshape/hand", ctx.hand.name, wrap.q, wrap.T_hand_to_world,
                            color=GHOST_COLOR, opacity=GHOST_OPACITY)
        points, colors = [], []
        cmc = wrap.T_hand_to_world[:3, 3]
        points.append(cmc)
        colors.append(FINGER_COLORS["cmc"])
        for finger, chain in zip(wrap.finger_names, wrap.joints, strict=True):
            for p in chain[:-1]:  # joint centres; the tip is not a joint
                points.append(p)
                colors.append(FINGER_COLORS.get(finger, COLORS["grey"]))
        # beads a little thicker than the fingers, so that they show through the links
        bead = max(max(t) for t in ctx.hand.link_thickness.values()) + JOINT_BEAD_MARGIN
        scene.add_points("preshape/joints", np.array(points), np.array(colors), size=bead)
        # a finger that does not reach round the object: its tip marked, and said so
        loose = [k for k, ok in enumerate(wrap.finger_wrapped) if not ok]
        if loose:
            tips = np.array([wrap.joints[k, -1] for k in loose])
            scene.add_points("preshape/not_wrapped", tips,
                             np.tile(COLORS["red"], (len(loose), 1)), size=0.008)
        alpha = round(float(np.degrees(result.alpha)), 1) + 0.0  # + 0.0: no "-0.0°"
        text = (f"objective {1000 * result.objective:.0f} mm, α = {alpha:.1f}°, "
                f"{result.n_evaluations} evaluations")
        if ctx.robot is not None:
            text = f"preshape optimum (translucent: the arm keeps its hand), {text}"
        if result.on_bound:
            text += " — on a bound or kink (see bound_reason)"
        scene.add_label("preshape/label", text, corner=True)
        # each finger that does not wrap, a status line under the summary (its red tip marks
        # it): text over the hand would hide what it speaks of
        for k in loose:
            name = wrap.finger_names[k]
            if wrap.penetrating is not None and wrap.penetrating[k]:
                why = f"{name} does not wrap: the object cuts through it"
            else:
                why = f"{name} does not wrap ({wrap_shortfall(wrap.sweep[k])})"
            scene.add_label(f"preshape/not_wrapped/{name}", why, corner=True)
        if result.animation is not None and ctx.robot is None:
            scene.animation = result.animation

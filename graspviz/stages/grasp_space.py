"""Stage "grasp_space": seed 001 A's PCA grasp space of the current grasp type and hand.

Fits (or fetches, when nothing changed) ``q = m + K g`` from the controller's grasp
library: the built-in types from the **synthetic** demonstrations of
:func:`graspviz.demos.synthetic_demonstrations` (seed 0), custom types from what the
student recorded (the ``record`` action). The stage owns the inputs ``grasp_type`` and
``synergy``; once it has run, a new ``synergy`` moves the hand and a moved hand gets
new synergy coordinates. It publishes ``controller.grasp_space`` (the fitted space or
``None``) and ``controller.grasp_library``.

A ``synergy`` set while no grasp space is current (before the stage has run, or after a
change dropped its result) is a request, kept: when the stage runs, the hand takes that
posture, ``q = m + K g`` clipped into the joint limits, and ``synergy`` keeps the values
set. Posing the hand afterwards (``q``, ``set_joint``, ``record``) cancels the request;
without one, the fitted space starts at the hand's posture (``synergy`` becomes its
latent coordinates).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from .._checks import check_array, short_repr
from ..errors import InputError
from ..inputs import InputSpec
from ..pipeline import HAND_INPUTS, Stage, StageContext
from ..synergies import FITTED_ON, GRASP_TYPES, GraspLibrary, GraspSpace, mapped_hands

if TYPE_CHECKING:  # pragma: no cover
    from ..controller import Controller

#: A posture within this many degrees of the open hand at every joint counts as unposed.
UNPOSED_DEG = 1.0

#: Number of synergy coordinates the ``synergy`` input holds (seed 001: five).
N_SYNERGIES = 5
#: Largest magnitude of a ``synergy`` coordinate (rad). The grasp space's basis is
#: orthonormal, so a posture ``q`` inside the joint limits has ``|g_i| <= ||q - m|| <=
#: ||upper - lower||`` (6.2 rad for the human-like hand, 6.6 for the Allegro hand);
#: beyond this bound every posture would be clipped into the limits.
SYNERGY_LIMIT = 10.0


@dataclass
class GraspSpaceResult:
    """The fitted space, for which type and hand, and its explained variance."""

    space: GraspSpace
    grasp_type: str
    hand: str

    @property
    def explained_variance_ratio(self) -> np.ndarray:
        """Share of the variance of each of the five components, shape ``(5,)``."""
        return np.asarray(self.space.explained_variance_ratio)


def _latent(space: GraspSpace, q: np.ndarray) -> np.ndarray:
    g = np.array(np.ravel(space.to_latent(q)), dtype=float)
    g.flags.writeable = False
    return g


class GraspSpaceStage(Stage[GraspSpaceResult]):
    """PCA grasp space (5 synergies) of the current grasp type for the current hand."""

    name = "grasp_space"
    needs = "the human-like or the Allegro hand (the hands with grasp spaces)"
    title = "Grasp space (seed 001 A)"
    inputs = (*HAND_INPUTS, "grasp_type")
    # "library" changes when the student records a demonstration (the record action)
    events = ("library",)
    # a synergy moves the hand, a moved hand gets new synergy coordinates (follow)
    follows = ("synergy", "q")
    option_specs = (
        InputSpec("fitted_on", "trajectory", choices=tuple(FITTED_ON),
                  doc="which demonstration samples the PCA is fitted on"),
    )
    input_specs = (
        InputSpec("grasp_type", "surrounding", choices=GRASP_TYPES,
                  doc="grasp type (graspviz.synergies.GRASP_TYPES, or one you recorded)"),
        InputSpec("synergy", (0.0,) * N_SYNERGIES,
                  doc="five latent coordinates of the grasp space"),
    )
    attributes = ("grasp_space", "grasp_library")
    actions = ("record",)

    def applies(self, ctx: StageContext) -> bool:
        return ctx.hand.name in mapped_hands()

    def check_input(self, controller, name: str, value: Any) -> Any:
        if name == "grasp_type":
            choices = (*GRASP_TYPES, *self.library(controller).custom_types())
            if not isinstance(value, str) or value not in choices:
                raise InputError(f"grasp_type must be one of {list(choices)}, got "
                                 f"{short_repr(value)}", name, value)
            return value
        allowed = f"[{-SYNERGY_LIMIT:g}, {SYNERGY_LIMIT:g}]"
        try:
            g = check_array(name, value, (N_SYNERGIES,))
        except InputError as exc:
            reason = str(exc).removeprefix(f"{name} ")
            raise InputError(f"synergy must be five finite numbers in {allowed}, the grasp "
                             f"space's latent coordinates ({reason})", name, value) from None
        outside = np.flatnonzero(np.abs(g) > SYNERGY_LIMIT)
        if outside.size:
            i = int(outside[0])
            raise InputError(f"synergy[{i}] must be in {allowed} (a latent coordinate, rad: "
                             f"every posture inside a hand's joint limits has coordinates in "
                             f"this range), got {g[i]:.6g}", name, value)
        g.flags.writeable = False
        return g

    # ---------------------------------------------------------------- published state
    def library(self, controller: Controller | StageContext) -> GraspLibrary:
        """The controller's grasp library (built-in types, and what the student recorded)."""
        cache = controller.stage_cache(self.name)
        if "library" not in cache:
            cache["library"] = GraspLibrary()
        return cache["library"]

    def attribute(self, controller, name: str) -> Any:
        if name == "grasp_library":
            return self.library(controller)
        result = controller.results.get(self.name)
        return None if result is None else result.space

    # ---------------------------------------------------------------- running
    def run(self, ctx: StageContext) -> GraspSpaceResult:
        grasp_type = ctx.grasp_type
        ctx.progress(0.2, f"fitting the {grasp_type} grasp space (synthetic demonstrations)")
        space = self.library(ctx).space(grasp_type, ctx.hand.name, on=ctx.options["fitted_on"])
        return GraspSpaceResult(space, grasp_type, ctx.hand.name)

    def follow(self, ctx: StageContext, result: GraspSpaceResult,
               changed: Mapping[str, Any]) -> dict[str, Any]:
        if "synergy" in changed:
            # a new synergy, or one set before the space existed: the hand takes that posture
            q, _clipped = ctx.hand.clip(result.space.to_joints(changed["synergy"]))
            return {"q": q}
        # a posed hand, or after a run with no request: the sliders start where the hand is
        q = changed["q"] if "q" in changed else ctx.hand_q
        return {"synergy": _latent(result.space, q)}

    def record(self, controller, grasp_type: str) -> list[str]:
        """Record the human-like hand's current posture as a demonstration of ``grasp_type``.

        A new name creates a custom grasp type; a built-in name (they are fitted on
        synthetic demonstrations) and the hand's open posture, unposed (every joint within
        :data:`UNPOSED_DEG` of it), are refused. The grasp space is refitted on the spot
        and ``grasp_type`` switches to it; the student's posture stays. Returns the
        invalidated stages.
        """
        if controller.hand.name != "humanlike":
            raise InputError(f"recording poses the human-like hand; the current hand is "
                             f"{controller.hand.name!r} (set hand='humanlike', robot=None)",
                             "hand", controller.hand.name)
        if not isinstance(grasp_type, str) or not grasp_type.strip():
            raise InputError(f"a recorded grasp type needs a non-empty name, got "
                             f"{grasp_type!r}", "grasp_type", grasp_type)
        name = grasp_type.strip()
        if name in GRASP_TYPES:
            raise InputError(f"{name!r} is a built-in grasp type, fitted on synthetic "
                             f"demonstrations ({', '.join(GRASP_TYPES)}); record yours under a "
                             f"new name, e.g. 'my_{name}'", "grasp_type", name)
        q = controller.hand_q
        if np.degrees(np.max(np.abs(q - controller.hand.q_open))) < UNPOSED_DEG:
            raise InputError("the hand is in its open posture, as it starts: pose it with the "
                             "joint sliders (or a synergy) first, then record",
                             "q", short_repr(q))
        self.library(controller).record(name, q.copy())
        invalidated = controller.set(q=controller.hand_q.copy())  # the posture stays
        invalidated += controller.invalidate("library")
        invalidated += controller.set(grasp_type=name)
        if self.applies(controller):
            controller.run_stage(self.name)
        return invalidated

    def draw(self, ctx: StageContext, result: GraspSpaceResult, scene) -> None:
        ratio = result.explained_variance_ratio
        scene.add_label("grasp_space/label",
                        f"{result.grasp_type}: PC1 {100 * ratio[0]:.0f} %, "
                        f"PC1+2 {100 * ratio[:2].sum():.0f} % (synthetic data)", corner=True)

"""Stage "hypotheses": seed 002's grasp hypotheses from the grid of medial spheres.

Runs :func:`graspviz.hypotheses.generate` on the controller's object (in its own frame: the
hypotheses do not depend on where the object stands, so moving it reruns nothing here) for
the controller's hand (a robot's hand when a robot is selected). It applies when the input
``plan_grasps`` is ``True`` (it owns that input; off by default, so the earlier lessons'
pipelines stay as they are) and the object is a cylinder, box or sphere. Results are cached
per hand, object and options in the stage's cache.

It draws the paper's Figure 3 rays (green: index finger above the little finger, orange:
the other way round), the magenta hand orientations and the wrist positions as small
purple spheres (:data:`WRISTS`; the ``rate`` stage, once it has run, draws the wrists
sized by their rating instead) (:mod:`graspviz.hypotheses.figure3`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..hypotheses import (
    FIGURE3_COLORS,
    MIN_SPACING,
    Hypotheses,
    figure3,
    generate,
)
from ..inputs import InputSpec
from ..pipeline import HAND_INPUTS, Stage, StageContext

__all__ = ["MAX_DIRECTIONS", "MU_RANGE", "PLANNED_OBJECTS", "RESOLUTION_RANGE", "SPACING_RANGE",
           "WRISTS", "HypothesesStage", "HypothesesStageResult"]

#: Object types the planner runs on.
PLANNED_OBJECTS = ("cylinder", "box", "sphere")
#: The stage's ranges (graspviz's choice, bounding the work a student can ask for; the
#: work grows with the number of approaches, about n_directions / spacing²): the medial
#: grid (m); the approach spacing (m; on the default box at the default resolution, 1 cm
#: gives 768 approaches where the default 2 cm gives 192, and 2 mm or less keeps every one
#: of the 3888 centres' approaches); directions per centre (twice the default), so that
#: on that box the options ask for at most 8 times the default's approaches (1536); the
#: friction coefficient.
RESOLUTION_RANGE = (0.002, 0.01)
SPACING_RANGE = (MIN_SPACING, 0.1)  # the planner's own floor
MAX_DIRECTIONS = 16
MU_RANGE = (0.0, 2.0)
#: The scene item of the hypotheses' wrists (small purple spheres).
WRISTS = "hypotheses/wrists"


@dataclass
class HypothesesStageResult:
    """The hypotheses (object frame) and what they were made for."""

    hypotheses: Hypotheses
    hand: str
    object_kind: str

    def __len__(self) -> int:
        return len(self.hypotheses)


class HypothesesStage(Stage[HypothesesStageResult]):
    """Grasp hypotheses from medial spheres, in force closure (seed 002 Sec. III-A)."""

    name = "hypotheses"
    needs = "plan_grasps on, and a cylinder, a box or a sphere"
    title = "Grasp hypotheses (seed 002)"
    inputs = (*HAND_INPUTS, "object", "object_size", "plan_grasps")
    option_specs = (
        InputSpec("resolution", 0.004, *RESOLUTION_RANGE, unit="m",
                  doc="grid of the medial spheres"),
        InputSpec("spacing", 0.02, *SPACING_RANGE, unit="m",
                  doc="one approach centre per cell of this size"),
        InputSpec("n_directions", 8, 1, MAX_DIRECTIONS, integer=True,
                  doc="approach directions per centre"),
        InputSpec("mu", 0.5, *MU_RANGE, doc="friction coefficient of the force-closure test"),
        InputSpec("min_angle_deg", 120.0, 0.0, 180.0, unit="deg",
                  doc="medial spheres with a smaller object angle are dropped"),
    )
    input_specs = (
        InputSpec("plan_grasps", False, choices=(False, True),
                  doc="run seed 002's grasp planning stages (hypotheses, rate, select, "
                      "execute)"),
    )

    def applies(self, ctx: StageContext) -> bool:
        return bool(ctx.plan_grasps) and ctx.inputs["object"] in PLANNED_OBJECTS

    def run(self, ctx: StageContext) -> HypothesesStageResult:
        options, progress = ctx.options, ctx.progress
        obj = ctx.object_shape  # in its own frame: the hypotheses do not depend on its pose
        hand = ctx.hand
        key = (hand.name, ctx.inputs["object"], tuple(sorted(ctx.inputs["object_size"].items())),
               tuple(sorted(options.items())))
        cache = ctx.cache
        if key not in cache:
            cache[key] = generate(obj, hand, resolution=float(options["resolution"]),
                                  spacing=float(options["spacing"]),
                                  n_directions=int(options["n_directions"]),
                                  mu=float(options["mu"]),
                                  min_angle=np.radians(float(options["min_angle_deg"])),
                                  progress=lambda f, m: progress(0.05 + 0.9 * f, m))
        return HypothesesStageResult(cache[key], hand.name, obj.kind)

    def draw(self, ctx: StageContext, result: HypothesesStageResult, scene) -> None:
        hyps = result.hypotheses.hypotheses
        obj = ctx.object
        T = obj.T_object_to_world
        if not hyps:
            scene.add_label("hypotheses/label", "no grasp hypothesis in force closure",
                            corner=True)
            return
        fig = figure3(hyps, obj, T)
        for up, tag in ((True, "index_up"), (False, "index_down")):
            sel = fig.index_up == up
            if sel.any():
                scene.add_lines(f"hypotheses/rays_{tag}", fig.ray_starts[sel], fig.ray_ends[sel],
                                FIGURE3_COLORS[tag])
        scene.add_lines("hypotheses/orientations", fig.segment_starts, fig.segment_ends,
                        FIGURE3_COLORS["orientation"])
        scene.add_points(WRISTS, fig.wrists, FIGURE3_COLORS["wrist"], size=0.005)
        scene.add_label("hypotheses/label", f"{len(hyps)} hypotheses in force closure "
                        f"({result.hypotheses.tried} approaches)", corner=True)

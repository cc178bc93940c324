"""Stage "rate": seed 002's human-likeness rating (Eq. 3) of the hypotheses.

The human data are the labelled **synthetic** recordings of
:func:`graspviz.human.synthetic_recordings` (seed from the ``seed`` option, 0 by default)
for the object's kind, processed as the paper describes; the chosen ``participant``'s mean
grasp is scaled about the centre of mass to the controller's object and every hypothesis is
rated by ``criterion`` (``"d_z"``, the paper's; ``"euclidean"``; ``"nearest"``) and ranked.
It owns those two inputs and applies with ``plan_grasps`` on a cylinder or a box (the
paper's two objects, the only ones with human data).

It draws the human fingertips as black spheres and the wrists as purple spheres whose size
grows as the rating falls (the paper's Figure 3), in place of the ``hypotheses`` stage's
equal-sized wrists, labels the most human-like grasp, and, with no robot, puts the hand
there.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..human import (
    CRITERIA,
    HumanReference,
    Ranking,
    human_reference,
    paper_object,
    process,
    rank,
    synthetic_recordings,
)
from ..hypotheses import FIGURE3_COLORS, figure3
from ..inputs import InputSpec
from ..pipeline import Stage, StageContext
from .hypotheses import WRISTS, HypothesesStage

__all__ = ["RATED_OBJECTS", "RateStage", "RateStageResult", "WRIST_SIZE_CLASSES"]

#: The objects there are (synthetic) human grasps of.
RATED_OBJECTS = ("cylinder", "box")
#: Purple sphere sizes are drawn in this many classes (the scene has one size per item).
WRIST_SIZE_CLASSES = 6


@dataclass
class RateStageResult:
    """The ranking, the human reference it was rated against and the processed grasps."""

    ranking: Ranking
    human: HumanReference
    grasps: list
    criterion: str
    participant: int

    @property
    def best(self):
        """The most human-like hypothesis (or ``None``)."""
        return self.ranking.hypotheses[0] if len(self.ranking) else None


class RateStage(Stage[RateStageResult]):
    """Rate and rank the hypotheses by their likeness to one participant's grasps."""

    name = "rate"
    needs = "plan_grasps on, and the cylinder or the box (the objects with human data)"
    title = "Human-likeness rating (seed 002, Eq. 3)"
    inputs = ("object", "object_size", "plan_grasps", "criterion", "participant")
    after = (HypothesesStage,)
    option_specs = (
        InputSpec("seed", 0, 0, 2**32 - 1, integer=True,
                  doc="seed of graspviz.human.synthetic_recordings"),
        InputSpec("uniform_scaling", False, choices=(False, True),
                  doc="scale the human grasp uniformly (else per axis) to the object"),
    )
    input_specs = (
        InputSpec("criterion", "d_z", choices=CRITERIA,
                  doc="rating: 'd_z' (the paper's Eq. 3), 'euclidean', 'nearest'"),
        InputSpec("participant", 0, choices=(0, 1, 2, 3, 4),
                  doc="whose (synthetic) grasps to rate against"),
    )
    attributes = ("ranking",)

    def applies(self, ctx: StageContext) -> bool:
        return bool(ctx.plan_grasps) and ctx.inputs["object"] in RATED_OBJECTS

    def attribute(self, controller, name: str) -> Any:
        result = controller.results.get(self.name)
        return None if result is None else result.ranking

    def grasps(self, ctx: StageContext, kind: str, seed: int) -> list:
        """The processed synthetic grasps of the paper's ``kind`` (cached)."""
        cache = ctx.stage_cache(self.name)
        key = ("grasps", kind, seed)
        if key not in cache:
            cache[key] = [process(r) for r in synthetic_recordings(kind, seed=seed)]
        return cache[key]

    def run(self, ctx: StageContext) -> RateStageResult:
        options, progress = ctx.options, ctx.progress
        kind = ctx.inputs["object"]
        progress(0.1, "processing the synthetic human recordings")
        grasps = self.grasps(ctx, kind, int(options["seed"]))
        participant = int(ctx.participant)
        human = human_reference(grasps, paper_object(kind), participant=participant)
        human = human.scaled_to(ctx.object_shape, uniform=bool(options["uniform_scaling"]))
        hyps = ctx.result(HypothesesStage).hypotheses.hypotheses
        progress(0.8, f"rating {len(hyps)} hypotheses by {ctx.criterion}")
        ranking = rank(hyps, human, ctx.criterion)
        mine = [g for g in grasps if g.participant == participant]
        return RateStageResult(ranking, human, mine, ctx.criterion, participant)

    def hand_state(self, ctx: StageContext, result: RateStageResult):
        best = result.best
        if ctx.robot is not None or best is None:
            return None
        return best.q, best.T_hand_to_world(ctx.object.T_object_to_world)

    def draw(self, ctx: StageContext, result: RateStageResult, scene) -> None:
        # the hypotheses' equal wrists give way to these, sized by their rating
        scene.points = [item for item in scene.points if item.name != WRISTS]
        obj = ctx.object
        T = obj.T_object_to_world
        ranking = result.ranking
        fig = figure3(ranking.hypotheses, obj, T, ratings=ranking.ratings,
                      human=result.human.mean)
        if len(fig.human):
            scene.add_points("rate/human", fig.human, FIGURE3_COLORS["human"], size=0.008)
        if not len(ranking):
            return
        edges = np.linspace(fig.wrist_sizes.min(), fig.wrist_sizes.max() + 1e-12,
                            WRIST_SIZE_CLASSES + 1)
        cls = np.clip(np.searchsorted(edges, fig.wrist_sizes, side="right") - 1, 0,
                      WRIST_SIZE_CLASSES - 1)
        for c in range(WRIST_SIZE_CLASSES):
            sel = cls == c
            if sel.any():
                scene.add_points(f"rate/wrists/{c}", fig.wrists[sel], FIGURE3_COLORS["wrist"],
                                 size=float(fig.wrist_sizes[sel].mean()))
        seed = ctx.options_for(self.name)["seed"]
        scene.add_label("rate/label", f"most human-like: {result.criterion} = "
                        f"{1000 * ranking.ratings[0]:.1f} mm (synthetic human data: "
                        f"synthetic_recordings seed {seed}, participant {result.participant})",
                        corner=True)

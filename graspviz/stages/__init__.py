"""The stages of the default pipeline, one module each (see :mod:`graspviz.pipeline`).

Order follows the lessons: preshaping a power grasp (seed 000), fitting a grasp space
(seed 001 A), then the stages later lessons add.
Seed 002's four stages (hypotheses, rate, select, execute) apply only with ``plan_grasps=True``.
"""

from __future__ import annotations

from ..pipeline import Stage
from .execute import ExecuteStage, ExecuteStageResult
from .goal import GoalStage, GoalStageResult
from .grasp_space import GraspSpaceResult, GraspSpaceStage
from .hypotheses import HypothesesStage, HypothesesStageResult
from .preshape import PreshapeStage
from .rate import RateStage, RateStageResult
from .rollout import RolloutStage
from .select import SelectStage, SelectStageResult
from .warp import WarpStage

__all__ = ["GraspSpaceResult", "GraspSpaceStage", "PreshapeStage", "default_stages"]
__all__ += ["ExecuteStage", "ExecuteStageResult", "HypothesesStage", "HypothesesStageResult",
            "RateStage", "RateStageResult", "SelectStage", "SelectStageResult", "WarpStage"]
__all__ += ["GoalStage", "GoalStageResult"]


def default_stages() -> list[Stage]:
    """Fresh instances of the default pipeline's stages, in order."""
    return [
        PreshapeStage(),
        GraspSpaceStage(),
        WarpStage(),         # seed 001 B: contact warping (a mug)
        GoalStage(),         # seed 001 D: goal estimation (input estimate_goal=True)
        HypothesesStage(),   # seed 002 A: grasp hypotheses (input plan_grasps=True)
        RateStage(),         # seed 002 C: human-likeness, d_z
        SelectStage(),       # seed 002 D: the first reachable grasp (with a robot)
        ExecuteStage(),      # seed 002 D: pre-pose, grasp, close, lift
        RolloutStage(),      # seed 001 C: latent-DMP reach and grasp (an arm with a hand)
    ]

"""The stages of the default pipeline, one module each (see :mod:`graspviz.pipeline`).

Order follows the lessons: preshaping a power grasp (seed 000), fitting a grasp space
(seed 001 A), then the stages later lessons add.
"""

from __future__ import annotations

from ..pipeline import Stage
from .grasp_space import GraspSpaceResult, GraspSpaceStage
from .preshape import PreshapeStage
from .warp import WarpStage

__all__ = ["GraspSpaceResult", "GraspSpaceStage", "PreshapeStage", "default_stages"]


def default_stages() -> list[Stage]:
    """Fresh instances of the default pipeline's stages, in order."""
    return [PreshapeStage(), GraspSpaceStage(), WarpStage()]

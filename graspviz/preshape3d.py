"""The old path of the 3-D preshape, kept for old imports; it lives in graspviz.preshape.hand3d."""

from graspviz.preshape.hand3d import (
    Hand3DWrap,
    PreshapeResult3D,
    optimize_power_grasp_3d,
    wrap_hand_3d,
)

__all__ = ["Hand3DWrap", "PreshapeResult3D", "optimize_power_grasp_3d", "wrap_hand_3d"]

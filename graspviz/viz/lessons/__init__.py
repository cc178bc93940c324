"""Lesson panels: the widgets one lesson needs beyond the shared :class:`graspviz.viz.App`.

* :mod:`.preshaping` (lesson 02, seed 000): :class:`PreshapeExplorer`, the radius /
  inclination explorer of the planar model.
* :mod:`.synergies` (lesson 03, seed 001 A): :class:`SynergyComparison`, five synergy
  sliders on the human-like and the Allegro hand side by side.
* :mod:`.warping` (lesson 04, seed 001 B): :class:`WarpExplorer`, target-mug sliders
  bound to the warp stage.
"""

from .preshaping import PreshapeExplorer
from .synergies import SynergyComparison
from .warping import WarpExplorer

__all__ = ["PreshapeExplorer", "SynergyComparison", "WarpExplorer"]

"""Lesson panels: the widgets one lesson needs beyond the shared :class:`graspviz.viz.App`.

* :mod:`.answers`: :class:`AnswerBox`, number boxes, Check and a solution on request, so
  an exercise can be answered where no code can be typed (Voila).
* :mod:`.preshaping` (lesson 02, seed 000): :class:`PreshapeExplorer`, the radius /
  inclination explorer of the planar model.
* :mod:`.synergies` (lesson 03, seed 001 A): :class:`SynergyComparison`, five synergy
  sliders on the human-like and the Allegro hand side by side.

Lesson 01's panel is the App with the sections it needs:
``App(Controller(), sections=graspviz.viz.LESSON_01)``.
"""

from .answers import AnswerBox
from .preshaping import PreshapeExplorer
from .synergies import SynergyComparison

__all__ = ["AnswerBox", "PreshapeExplorer", "SynergyComparison"]

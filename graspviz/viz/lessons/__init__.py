"""Lesson panels: the widgets one lesson needs beyond the shared :class:`graspviz.viz.App`.

* :mod:`.answers`: :class:`AnswerBox`, number boxes, Check and a solution on request, so
  an exercise can be answered where no code can be typed (Voila); :class:`ChoiceBox` (a
  menu of answers) and :class:`CheckButton` (an exercise done in a panel) likewise.
  :mod:`graspviz.viz.exercises` builds each lesson's and puts it in the exercise slot of
  the lesson's panel (:meth:`graspviz.viz.LessonPanel.set_exercise`).
* :mod:`.preshaping` (lesson 02, seed 000): :class:`PreshapeExplorer`, the radius /
  inclination explorer of the planar model.
* :mod:`.synergies` (lesson 03, seed 001 A): :class:`SynergyComparison`, five synergy
  sliders on the human-like and the Allegro hand side by side.
* :mod:`.warping` (lesson 04, seed 001 B): :class:`WarpExplorer`, target-mug sliders
  bound to the warp stage.
* :mod:`.goal` (lesson 06, seed 001 D): :class:`GoalExplorer`, damping ``W`` and
  precision ``C`` sliders of Eq. 8, the convergence plot redrawn.
* :mod:`.dmp` (lesson 05, seed 001 C): :class:`DMPExplorer` (goal, start, duration and
  basis sliders on one DMP) and :class:`ReachExplorer` (the latent-DMP reach and grasp of
  Panda + Allegro in the 3-D view, with a Run button).
* :mod:`.medial` (lesson 07, seed 002 A): :class:`MedialExplorer`, the grid of medial
  spheres with resolution and filter sliders.
* :mod:`.selection` (lesson 08, seed 002 D): :class:`SelectionExplorer`, move the object
  until the selected grasp changes.

Lesson 01's panel is the App with the sections it needs:
``App(Controller(), sections=graspviz.viz.LESSON_01)``.
"""

from .answers import AnswerBox, CheckButton, ChoiceBox
from .dmp import DMPExplorer, ReachExplorer
from .goal import GoalExplorer
from .medial import MedialExplorer
from .preshaping import PreshapeExplorer
from .selection import SelectionExplorer
from .synergies import SynergyComparison
from .warping import WarpExplorer

__all__ = ["AnswerBox", "CheckButton", "ChoiceBox", "DMPExplorer", "GoalExplorer",
           "MedialExplorer", "PreshapeExplorer", "ReachExplorer", "SelectionExplorer",
           "SynergyComparison", "WarpExplorer"]

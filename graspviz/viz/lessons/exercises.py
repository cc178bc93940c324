"""Each lesson's exercise as answer widgets, for the exercise slot of the lesson's panel.

A lesson's exercise cell is one line, ``panel.set_exercise(*lesson_exercise(panel))``
style: the functions here build the lesson's :class:`~.answers.AnswerBox`,
:class:`~.answers.ChoiceBox` or :class:`~.answers.CheckButton` on the lesson's checker
(:mod:`graspviz.exercises`), with its worked solution hidden until asked for, and put it in
the panel's slot (:meth:`graspviz.viz.LessonPanel.set_exercise`): the same framed box,
under the view and the controls, in every panel. A student answers there, in Voila as in
JupyterLab, without typing code.

* lesson 01, :func:`meet_the_hands`: the index fingertip ``(x, y, z)`` in the palm frame,
  metres, in three number boxes;
* lesson 02, :func:`preshape_trend`: does the optimal ``|alpha|`` grow, shrink or stay as
  the cylinder thickens (a menu), in the preshape explorer's slot;
* lesson 03, :func:`record_grasp_type`: Check reads the grasp type the student recorded
  in the lesson's App (the name in its Record box).
"""

from __future__ import annotations

from typing import Any

from graspviz.exercises import (
    check_meet_the_hands,
    check_preshape_trend,
    check_record_exercise,
)
from graspviz.exercises.meet_the_hands import MEET_THE_HANDS_SOLUTION
from graspviz.exercises.preshaping import CHOICES, PRESHAPE_TREND_SOLUTION
from graspviz.exercises.synergies import RECORD_SOLUTION

from .answers import AnswerBox, CheckButton, ChoiceBox

__all__ = ["meet_the_hands", "preshape_trend", "record_grasp_type"]


def meet_the_hands(panel: Any) -> AnswerBox:
    """Lesson 01: put the fingertip exercise in ``panel``'s slot; returns its box."""
    box = AnswerBox(check_meet_the_hands, ["x (m)", "y (m)", "z (m)"],
                    solution=MEET_THE_HANDS_SOLUTION,
                    explanation="The angles add up along the chain; the palm faces "
                                "<code>-z</code>, so <code>z</code> is negative.")
    panel.set_exercise(box, title="the human-like hand's index fingertip at MCP 30°, "
                                  "PIP 45°, DIP 20°, in the palm frame (m)")
    return box


def preshape_trend(panel: Any) -> ChoiceBox:
    """Lesson 02: put the tilt-against-radius prediction in ``panel``'s slot (the preshape
    explorer's); returns its box."""
    box = ChoiceBox(check_preshape_trend, CHOICES, solution=PRESHAPE_TREND_SOLUTION,
                    explanation="Run the optimiser at each radius and compare the lower "
                                "minimum's <code>|α|</code>.")
    panel.set_exercise(box, title="as the cylinder gets thicker (25 → 35 → 45 mm), the "
                                  "optimal tilt |α| …")
    return box


def record_grasp_type(app: Any, hand: str = "allegro") -> CheckButton:
    """Lesson 03: put the Record exercise in ``app``'s slot (an :class:`~graspviz.viz.App`
    with the ``record`` section); Check reads the name in its Record box and the postures
    recorded under it, for ``hand``'s grasp space. Returns its button."""
    record = app.sections["record"]
    box = CheckButton(lambda: check_record_exercise(app, record.name_box.value, hand=hand),
                      solution=RECORD_SOLUTION,
                      explanation="What the joint sliders and the Record button call, from "
                                  "Python:")
    app.set_exercise(box, title="record a grasp type of your own (three postures or more), "
                                "then press Check")
    return box

"""Each lesson's exercise as answer widgets, for the exercise slot of the lesson's panel.

A lesson's exercise cell is one line, ``exercises.meet_the_hands(app)``: the functions
here build the lesson's :class:`~graspviz.viz.lessons.AnswerBox`,
:class:`~graspviz.viz.lessons.ChoiceBox` or :class:`~graspviz.viz.lessons.CheckButton` on
the lesson's checker
(:mod:`graspviz.exercises`), with its worked solution hidden until asked for, and put it in
the panel's slot (:meth:`graspviz.viz.LessonPanel.set_exercise`): the same framed box,
under the view and the controls, in every panel. A student answers there, in Voila as in
JupyterLab, without typing code.

* lesson 01, :func:`meet_the_hands`: the index fingertip ``(x, y, z)`` in the palm frame,
  metres, in three number boxes;
* lesson 02, :func:`preshape_trend`: does the optimal ``|alpha|`` grow, shrink or stay as
  the cylinder thickens (a menu), in the preshape explorer's slot;
* lesson 03, :func:`record_grasp_type`: Check reads the grasp type the student recorded
  in the lesson's App (the name in its Record box);
* lesson 04, :func:`normal_constraint_count`: the number of pairs more than 90° apart in
  the warp without the normal constraint, in the warp explorer's slot;
* lesson 05, :func:`forcing_value`: the forcing target at ``t = 1`` s (worked out by hand
  from the minimum-jerk formula), in the DMP explorer's slot;
* lesson 06, :func:`eq8_damping`: what a hundred times more damping does to Eq. 8's step
  (a menu), in the goal explorer's slot;
* lesson 07, :func:`medial_filter`: the filter's ``min_radius`` (mm) and ``min_angle``
  (degrees), in the medial explorer's slot (the checker takes metres and radians);
* lesson 08, :func:`d_z_value`: Eq. 3's ``d_z`` of a grasp given as a table (mm), in the
  selection explorer's slot.

Lessons 05, 06 and 08 also ask, in code, for the whole array or function; those code
cells are for JupyterLab.
"""

from __future__ import annotations

import math
from typing import Any

import ipywidgets as W

from graspviz.exercises import (
    check_medial_filter,
    check_meet_the_hands,
    check_normal_constraint_exercise,
    check_preshape_trend,
    check_record_exercise,
)
from graspviz.exercises.dmp import FORCING_AT, check_forcing_value
from graspviz.exercises.goal import DAMPING_CHOICES, DAMPING_FACTOR, check_eq8_damping
from graspviz.exercises.human_like_selection import D_Z_CASES, check_d_z_value
from graspviz.exercises.meet_the_hands import MEET_THE_HANDS_SOLUTION
from graspviz.exercises.preshaping import CHOICES, PRESHAPE_TREND_SOLUTION
from graspviz.exercises.synergies import RECORD_SOLUTION

from .lessons.answers import AnswerBox, CheckButton, ChoiceBox

__all__ = ["D_Z_SOLUTION", "EQ8_DAMPING_SOLUTION", "FORCING_VALUE_SOLUTION",
           "MEDIAL_FILTER_SOLUTION", "NORMAL_COUNT_SOLUTION", "d_z_value", "eq8_damping",
           "forcing_value", "medial_filter", "meet_the_hands", "normal_constraint_count",
           "preshape_trend", "record_grasp_type"]

#: Lesson 04's worked solution (shown only on request).
NORMAL_COUNT_SOLUTION = """\
import numpy as np
from graspviz.warping import SOURCE_MUG, mug_family, warp

free = warp(SOURCE_MUG, mug_family()["wide"], n_points=500, seed=0, normal_constraint=False)
my_count = int(np.sum(free.pair_angles > np.pi / 2))   # normals more than 90 degrees apart
print(check_normal_constraint_exercise(my_count))"""

#: Lesson 07's worked solution (shown only on request).
MEDIAL_FILTER_SOLUTION = """\
import numpy as np
# the axis and mid-plane spheres are the largest, with an object angle near 180 degrees;
# the sheets towards edges and corners have an angle near 90 degrees
print(check_medial_filter(0.012, np.radians(120)))   # passes
print(check_medial_filter(0.012, np.radians(60)))    # too small an angle: edges remain"""


#: Lesson 05's worked solution (shown only on request).
FORCING_VALUE_SOLUTION = """\
# at t = 1 s the minimum-jerk demonstration is half-way (s = t / tau = 0.5):
#   y   = 0.2 + 0.5 * (10 s^3 - 15 s^4 + 6 s^5)          = 0.45
#   dy  = 0.5 / tau * 30 s^2 (1 - s)^2                     = 0.46875 (m/s)
#   ddy = 0.5 / tau^2 * 60 s (1 - s)(1 - 2 s)              = 0
# f = (tau^2 ddy - alpha_z (beta_z (g - y) - tau dy)) / (g - y0)
#   = (4 * 0 - 25 * (6.25 * 0.25 - 2 * 0.46875)) / 0.5    = -31.25
print(check_forcing_value(-31.25))"""

#: Lesson 06's worked solution (shown only on request).
EQ8_DAMPING_SOLUTION = """\
import numpy as np
from graspviz.exercises import eq8_case
from graspviz.exercises.goal import eq8_step

case = eq8_case()
J, c, w, e = case["J"], case["c"], case["w"], case["e"]
print(np.linalg.norm(eq8_step(J, c, w, e)), np.linalg.norm(eq8_step(J, c, 100 * w, e)))
print(check_eq8_damping("shorter"))"""

#: Lesson 08's worked solution (shown only on request).
D_Z_SOLUTION = """\
import numpy as np

def my_d_z(grasp_fingertips, human_mean):
    return float(np.sqrt(np.sum((grasp_fingertips[:, 2] - human_mean[:, 2]) ** 2)))

# the table's heights differ by 10, 0, 20, 10 and 0 mm: sqrt(100 + 0 + 400 + 100 + 0)
print(check_d_z_value(np.sqrt(600.0)))
print(check_d_z(my_d_z))"""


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


def normal_constraint_count(panel: Any) -> AnswerBox:
    """Lesson 04: put the normal-constraint count in ``panel``'s slot (the warp
    explorer's); returns its box."""
    box = AnswerBox(lambda a: check_normal_constraint_exercise(_whole(a[0])),
                    ["pairs > 90°"], solution=NORMAL_COUNT_SOLUTION, step=1.0,
                    explanation="Warp without the constraint and count the pairs whose "
                                "angle exceeds π/2:")
    panel.set_exercise(box, title="without the normal constraint (the wide mug, 500 points, "
                                  "seed 0), how many pairs join normals more than 90° apart?")
    return box


def medial_filter(panel: Any) -> AnswerBox:
    """Lesson 07: put the filter thresholds in ``panel``'s slot (the medial explorer's);
    the boxes take millimetres and degrees. Returns its box."""
    box = AnswerBox(lambda a: check_medial_filter(a[0] / 1000, math.radians(a[1])),
                    ["min radius (mm)", "min object angle (deg)"], solution=MEDIAL_FILTER_SOLUTION,
                    step=0.5, explanation="Try thresholds in the explorer first; in code:")
    panel.set_exercise(box, title="thresholds that keep only the cylinder's axis and the "
                                  "box's mid-plane (five spheres or more each)")
    return box


def forcing_value(panel: Any) -> AnswerBox:
    """Lesson 05: put the forcing target at ``t = 1`` s in ``panel``'s slot (the DMP
    explorer's); returns its box."""
    box = AnswerBox(lambda a: check_forcing_value(float(a[0])),
                    [f"f_target at t = {FORCING_AT:g} s"], solution=FORCING_VALUE_SOLUTION,
                    step=0.01, explanation="By hand, from the minimum-jerk formula:")
    panel.set_exercise(box, title=f"the forcing target of the lesson's demonstration "
                                  f"(τ = 2 s, y0 = 0.2, g = 0.7, αz = 25, βz = 6.25) at "
                                  f"t = {FORCING_AT:g} s")
    return box


def eq8_damping(panel: Any) -> ChoiceBox:
    """Lesson 06: put the damping question in ``panel``'s slot (the goal explorer's);
    returns its box."""
    box = ChoiceBox(check_eq8_damping, DAMPING_CHOICES, solution=EQ8_DAMPING_SOLUTION,
                    explanation="Both steps on the lesson's case, in code:")
    panel.set_exercise(box, title=f"with the damping W {DAMPING_FACTOR:.0f} times larger, "
                                  "one step of Eq. 8 (from the same start) is …")
    return box


def d_z_value(panel: Any) -> AnswerBox:
    """Lesson 08: put Eq. 3 on a grasp given as a table in ``panel``'s slot (the selection
    explorer's); returns its box."""
    table = W.HTML(_d_z_table())
    box = AnswerBox(lambda a: check_d_z_value(float(a[0])), ["d_z (mm)"],
                    solution=D_Z_SOLUTION, step=0.01,
                    explanation="Eq. 3 on the table's heights, and the function in code:")
    panel.set_exercise(table, box, title="d_z (Eq. 3) of this grasp against this human mean "
                                         "(fingertips in mm, object frame)")
    return box


def _d_z_table() -> str:
    """The grasp and the human mean of lesson 08's exercise (the first of
    :data:`graspviz.exercises.D_Z_CASES`) as an HTML table, per finger, millimetres."""
    grasp, human, _ = D_Z_CASES[0]
    cell = "padding:1px 12px;text-align:right;font-variant-numeric:tabular-nums"

    def triple(p) -> str:
        return "(" + ", ".join(f"{1000 * v:.0f}" for v in p) + ")"

    rows = "".join(f"<tr><td style='{cell}'>{k + 1}</td><td style='{cell}'>{triple(g)}</td>"
                   f"<td style='{cell}'>{triple(h)}</td></tr>"
                   for k, (g, h) in enumerate(zip(grasp, human, strict=True)))
    head = "".join(f"<th style='{cell}'>{t}</th>" for t in ("finger", "grasp (x, y, z)",
                                                             "human mean (x, y, z)"))
    return (f"<table style='border-collapse:collapse;margin:2px 0'><tr>{head}</tr>{rows}"
            "</table>")


def _whole(x: float) -> float | int:
    """A box's number as an ``int`` when it is whole (a count), else as it is."""
    return int(x) if float(x).is_integer() else float(x)

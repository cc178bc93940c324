"""Lesson 07 in a real page (Voila + headless Chromium): the medial-sphere explorer's sliders
driven to both ends and back, and every object of its menu.

After each move the student (``student.py``) checks the page (no error box, no traceback),
the canvas (it changed when a new batch came) and the viewer's scene tree as the widget
reported it back to Python (exactly the current Scene's paths). The explorer's counts are
checked against :func:`graspviz.medial.medial_spheres` run here, headless, with the values
the sliders show.
"""

from __future__ import annotations

import re

import numpy as np
import pytest
from harness import AREA, REPO
from student import Student, answer_exercise, open_patient

pytestmark = pytest.mark.browser

SLIDERS = ["grid (mm)", "min radius (mm)", "min object angle (deg)"]


def shown_counts(st: Student) -> tuple[int, int]:
    """``(spheres, kept)`` as the explorer's summary states them."""
    text = st.page.locator(".widget-html", has_text="medial spheres (largest radius").first
    m = re.search(r"(\d+)\s+medial spheres.*the filter keeps\s+(\d+)", text.inner_text())
    assert m, text.inner_text()
    return int(m.group(1)), int(m.group(2))


def headless_counts(kind: str, grid_mm: float, radius_mm: float, angle_deg: float):
    from graspviz.human import paper_object
    from graspviz.medial import medial_spheres
    from graspviz.objects import Sphere

    obj = Sphere(radius=0.03) if kind == "sphere" else paper_object(kind)
    m = medial_spheres(obj, grid_mm / 1000)
    return len(m), len(m.filter(min_radius=radius_mm / 1000, min_angle=np.radians(angle_deg)))


def check_counts(st: Student, kind: str, what: str) -> None:
    values = [float(st.readout(label)) for label in SLIDERS]
    assert shown_counts(st) == headless_counts(kind, *values), f"after {what}: {values}"
    red = st.page.locator('div[style*="color:#a00"]')  # the explorer's own error area
    assert red.count() == 0, red.first.inner_text()


def drive(st: Student, label: str, kind: str) -> None:
    """Slider ``label`` to its right end, its left end, then back (typed), like
    :meth:`Student.drive_slider`, but expecting a new scene only where one is due: the
    filter's thresholds change the scene exactly when the kept set changes (the filter is
    monotone in them, so exactly when the kept count does; 120 and 180 deg keep the same
    15 spheres on the can's axis), the grid always does."""
    start = st.readout(label)
    handle = st.slider(label).locator(".noUi-handle")
    moves = []
    for key in ("End", "Home", None):
        values = [float(st.readout(x)) for x in SLIDERS]
        before = headless_counts(kind, *values)
        if key is None:
            st.type_value(label, start)
        else:
            handle.focus()
            st.page.keyboard.press(key)
        st.page.wait_for_timeout(30)
        now = [float(st.readout(x)) for x in SLIDERS]
        due = now != values and (label == SLIDERS[0] or headless_counts(kind, *now) != before)
        what = f"{label} -> {dict(End='right end', Home='left end').get(key, 'back')}"
        st.check(what, due, min_changed=0)
        check_counts(st, kind, what)
        if due:
            moves.append(st.last_changed)
    assert moves and max(moves) >= 1, f"{label}: the canvas never changed: {moves} px"


def test_medial_explorer_sliders_to_both_ends_and_back_and_every_object(lesson07_server,
                                                                        browser):
    st = open_patient(browser, lesson07_server.url)
    report = st.check("page opened")
    assert report["source"] == str(REPO / "graspviz"), report["source"]
    assert {"medial/object", "medial/all", "medial/kept", "medial/symmetry"} <= set(
        report["items"])
    assert st.options("object") == ["cylinder", "box", "sphere"]
    st.assert_framed(["/medial"], "lesson 07 at load")
    check_counts(st, "cylinder", "opening")
    st.view.scroll_into_view_if_needed()
    for label in SLIDERS:
        drive(st, label, "cylinder")
    # at the largest minimum radius (35 mm, above the can's 31.5 mm) nothing is kept
    st.type_value("min radius (mm)", "35")
    report = st.check("min radius -> 35 mm", scene_changes=True)
    assert shown_counts(st)[1] == 0
    assert "medial/kept" not in report["items"] and "medial/all" in report["items"]
    st.type_value("min radius (mm)", "10")
    st.check("min radius -> 10 mm", scene_changes=True)
    for kind in ("box", "sphere", "cylinder"):
        st.select("object", kind)
        st.check(f"object -> {kind}", scene_changes=True, min_changed=round(200 * AREA))
        check_counts(st, kind, f"object -> {kind}")
    # the exercise in the explorer's slot (mm and degrees): an angle too small, then right
    wrong, right = answer_exercise(st.page, [(("12", "60"), "Not yet"),
                                             (("12", "120"), "Correct")],
                                   solution_text="np.radians(120)")
    assert "min_angle" in wrong
    st.check("the exercise")
    print(f"\nlesson 07: page ready in {st.timings['page ready (s)']:.0f} s; {st.actions} "
          f"actions checked; {st.log}")
    st.page.close()

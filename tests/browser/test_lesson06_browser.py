"""Lesson 06 in a real page (Voila + headless Chromium): the goal explorer loads with its
3-D view at least 560 px wide beside its controls, and moving the damping ``W`` reruns
the goal stage: the slider's label, the summary's run and the convergence plot change,
a new scene is drawn, and no error box appears. Then the exercise in the panel's slot is
answered wrongly once and rightly once.

The student (``student.py``) checks the page after each action: no error box, no
traceback, the viewer's scene tree as the widget reported it back to Python (exactly the
current Scene's paths).
"""

from __future__ import annotations

import pytest
from harness import REPO, VIEWER
from student import Student, answer_exercise

pytestmark = pytest.mark.browser

LOAD_TIMEOUT_MS = 600_000

def figure_src(st: Student) -> str:
    """The convergence plot's image data (it is redrawn after every run)."""
    return st.page.locator(".graspviz-lesson-panel img").first.get_attribute("src") or ""


def test_lesson06_loads_wide_and_damping_reruns_the_goal(lesson06_server, browser):
    st = Student.open(browser, lesson06_server.url, load_timeout_ms=LOAD_TIMEOUT_MS,
                      settle_s=120)
    report = st.check("page opened")
    assert report["source"] == str(REPO / "graspviz"), report["source"]
    assert "goal/fingertips" in report["items"], report["items"]
    st.assert_framed(["/goal", "/hand", "/object", "/warp"], "lesson 06 at load")
    view = st.page.locator(f".graspviz-lesson-panel {VIEWER}").first
    box = view.bounding_box()
    assert box is not None and box["width"] >= 560, box  # the layout rule
    controls = st.slider("damping W").bounding_box()
    assert controls["x"] >= box["x"] + box["width"] - 1, (box, controls)  # beside the view
    red = st.page.locator('div[style*="color:#a00"]')
    assert red.count() == 0, red.first.inner_text()
    before = {"label": st.readout("damping W"), "plot": figure_src(st),
              "summary": st.page.locator("text=mean error").first.inner_text()}
    handle = st.slider("damping W").locator(".noUi-handle")
    handle.focus()
    st.page.keyboard.press("End")  # W: 1 -> 1000
    st.page.wait_for_function(
        """([src]) => { const img = document.querySelector('.graspviz-lesson-panel img');
                        return img && img.getAttribute('src') !== src; }""",
        arg=[before["plot"]], timeout=300_000)
    st.check("damping W -> right end", scene_changes=True, min_changed=0)
    assert st.readout("damping W") != before["label"]
    assert red.count() == 0, red.first.inner_text()
    st.page.wait_for_selector("text=mean error", timeout=30_000)
    assert figure_src(st) != before["plot"]
    # the exercise in the panel's slot: a wrong choice, then the right one
    wrong, right = answer_exercise(st.page, [("longer", "Not yet"), ("shorter", "Correct")],
                                   solution_text="eq8_step(J, c, 100 * w, e)")
    assert "inside the inverse" in wrong and "Correct" not in wrong
    assert "times)" in right  # the measured lengths of both steps
    st.check("the exercise")
    print(f"\nlesson 06: page ready in {st.timings['page ready (s)']:.0f} s; view "
          f"{box['width']:.0f} px wide; {st.actions} actions checked")
    st.page.close()

"""Lesson 03 in a real page (Voila + headless Chromium), driven the way a student does.

Two panels, each with its own 3-D view: the two-hand synergy view (every grasp type, each
synergy slider to both ends and back, Reset view) and the lesson's App (Step, every grasp
type, each synergy and joint slider to both ends and back, the Record exercise, Run,
Reset, Reset view), then the exercise's Check. After each action the student checks the
page (no error box, no traceback), the canvas of the view the action concerns (it changed
if the scene did) and that view's scene tree as the widget reports it back to Python
(exactly the current Scene's paths); see ``student.py``. (Slider -> redrawn canvas latency
of a synergy slider in each panel and of a joint slider: ``benchmarks/bench_latency.py``.)
"""

from __future__ import annotations

import re
import time
from dataclasses import dataclass

import pytest
from harness import REPO, VIEWER
from student import SLIDER, Student, boxes_once_drawn, done_seconds

pytestmark = pytest.mark.browser

PAIR, APP = ".gv-pair-view", ".gv-app-view"


@dataclass
class ViewStudent(Student):
    """A :class:`Student` watching one of several views (``sel``); labels that several
    panels share (``synergy 1``, ``grasp type``, ``Reset view``) mean the ``nth``
    (:class:`Student` finds a slider's readout so already; the locators here do too)."""

    settle_timeout_s: float = 60.0

    def _nth(self, locator):
        return locator.nth(self.nth) if locator.count() > 1 else locator.first

    def slider(self, label: str):
        exact = re.compile(rf"^\s*{re.escape(label)}\s*$")
        return self._nth(self.page.locator(SLIDER).filter(
            has=self.page.locator(".widget-label", has_text=exact)))

    def dropdown(self, description: str):
        exact = re.compile(rf"^\s*{re.escape(description)}\s*$")
        return self._nth(self.page.locator(".widget-dropdown").filter(
            has=self.page.locator(".widget-label", has_text=exact)).locator("select"))

    def button(self, text: str):
        return self._nth(self.page.locator("button.jupyter-button", has_text=re.compile(
            rf"^\s*{re.escape(text)}\s*$")))


def open_students(browser, url: str) -> tuple[ViewStudent, ViewStudent]:
    """The page, and one student per view: the two-hand view, then the App's."""
    st = Student.open(browser, url, width=1300, height=950)
    page = st.page
    page.wait_for_function(f"document.querySelectorAll('{VIEWER}').length === 2",
                           timeout=120_000)
    page.evaluate(f"""() => {{ const v = document.querySelectorAll('{VIEWER}');
        v[0].classList.add('{PAIR[1:]}'); v[1].classList.add('{APP[1:]}'); }}""")
    page.wait_for_selector(f"{APP}[data-graspviz-scene]", timeout=120_000)
    students = []
    for sel, nth in ((PAIR, 0), (APP, 1)):
        s = ViewStudent(page, sel=sel, nth=nth)
        s.page_errors = st.page_errors
        s.timings = st.timings
        s.settle()
        s.changed_pixels()
        s.update = s.update_id()
        students.append(s)
    return students[0], students[1]


HOOK = {"index · MCP flexion": 0.3, "index · PIP flexion": 1.3, "index · DIP flexion": 0.9,
        "middle · MCP flexion": 0.3, "middle · PIP flexion": 1.3, "middle · DIP flexion": 0.9,
        "ring · MCP flexion": 0.3, "ring · PIP flexion": 1.3, "ring · DIP flexion": 0.9,
        "little · MCP flexion": 0.3, "little · PIP flexion": 1.3, "little · DIP flexion": 0.9}


@pytest.fixture(scope="module")
def lesson03_students(lesson03_server, browser):
    """One page of lesson 03 for this module's tests, in file order (a page load starts a
    kernel and runs the whole notebook): the two-panel test first, on the fresh page, then
    every control. A test run alone gets a fresh page."""
    pair, app = open_students(browser, lesson03_server.url)
    yield pair, app
    pair.page.close()


def test_lesson03_two_panels_two_toolbars_and_the_exercise_in_the_apps_slot(
        lesson03_students, tmp_path):
    """The page holds two panels (the two-hand view and the App): each has one toolbar,
    and their Save HTML boxes offer different file names; the Record exercise's Check is
    in the App's exercise slot and answers there."""
    page = lesson03_students[0].page
    page.locator(".graspviz-exercise:visible").first.wait_for(timeout=240_000)
    panels = page.locator(".graspviz-lesson-panel")
    assert panels.count() == 2
    names = [panels.nth(i).locator(".graspviz-toolbar .graspviz-save-name input").input_value()
             for i in range(2)]
    assert all(panels.nth(i).locator(".graspviz-toolbar").count() == 1 for i in range(2))
    assert len(set(names)) == 2 and all(n.endswith(".html") for n in names), names
    app = page.locator(".graspviz-lesson-panel", has=page.locator("button", has_text="Record"))
    slot = app.locator(".graspviz-exercise")
    # the two-hand view has no exercise: its slot stays hidden
    assert page.locator(".graspviz-exercise:visible").count() == 1 and slot.count() == 1
    slot.scroll_into_view_if_needed()
    slot.locator("button", has_text="Check").click()
    slot.locator("text=Not answered yet").first.wait_for(timeout=30_000)
    assert "ctrl.record" not in slot.inner_text()  # the solution waits to be asked for
    slot.screenshot(path=str(tmp_path / "lesson03_exercise_slot.png"))


def test_lesson03_every_control(lesson03_students):
    t0 = time.monotonic()
    pair, app = lesson03_students
    page = pair.page
    body = page.locator("body").inner_text()
    # every lesson the page names exists (it once named a lesson 05 that did not), and it
    # links the next one
    for number in set(re.findall(r"[Ll]esson (\d\d)", body)):
        assert list((REPO / "notebooks").glob(f"{number}_*.ipynb")), f"lesson {number}"
    assert "Lesson 04" in body
    assert "Stages" in body and "PASSED" not in body
    assert app.report()["source"] == str(REPO / "graspviz")
    # each view framed on its subject: the two hands, and the App's hand and object
    pair.assert_framed(["/humanlike", "/allegro"], "lesson 03's two hands at load")
    app.assert_framed(["/hand", "/object"], "lesson 03's App at load")
    # one lesson, one panel: no model or object menu in the App
    for absent in ("model", "object"):
        assert app.page.locator(".widget-dropdown .widget-label",
                                has_text=re.compile(rf"^\s*{absent}\s*$")).count() == 0

    # the two-hand view: wide, both hands labelled and framed
    width = pair.view.bounding_box()["width"]
    assert width >= 540, f"the two-hand view is {width:.0f} px wide"
    assert set(pair.report()["items"]) == {"humanlike", "allegro", "label/humanlike",
                                          "label/allegro"}, pair.report()["items"]
    types = pair.options("grasp type")
    assert len(types) == 7 and types[0] == "multi"
    for grasp_type in types[1:] + types[:1]:
        pair.select("grasp type", grasp_type)
        pair.check(f"two-hand view: {grasp_type}", scene_changes=True)
    for k in range(1, 6):
        pair.drive_slider(f"synergy {k}")
    pair.type_value("synergy 1", "1")
    pair.check("synergy 1 = +1", scene_changes=True)
    clipped = pair.view.bounding_box()["width"]
    assert abs(clipped - width) < 2, f"the view narrowed from {width} to {clipped} px"
    pair.button("Reset view").click()
    pair.check("two-hand Reset view")
    pair.type_value("synergy 1", "0")
    pair.check("synergy 1 = 0", scene_changes=True)

    # the App: Step fits the grasp space, the synergy sliders unlock
    assert "○ grasp_space" in page.locator(".widget-html", has_text="Stages").last.inner_text()
    steps = {"Step (grasp_space multi)": done_seconds(app.press("Step"))}
    for k in range(1, 6):
        app.drive_slider(f"synergy {k}", min_changed=0 if k > 2 else 1)
    app_types = app.options("grasp type")
    assert app_types == types, app_types
    for grasp_type in app_types[1:] + app_types[:1]:
        before = app.update_id()
        app.select("grasp type", grasp_type)
        came = app.wait_for_batch(before, 300)  # until the batch, or at most 300 ms
        app.check(f"App: {grasp_type}", scene_changes=came)
    # every joint to both ends and back
    joints = [s for s in app.slider_labels() if " · " in s]
    assert len(joints) == 20 and joints[0].startswith("thumb"), joints
    for label in joints:
        app.drive_slider(label, min_changed=0)

    # the Record exercise: a hook, four times a little different
    name = page.locator(".widget-text", has_text="new type").locator("input").first
    name.fill("my_hook")
    name.press("Enter")
    for n in range(1, 5):
        for label, value in HOOK.items():
            app.type_value(label, f"{value + 0.04 * (n - 2) * (1 if 'PIP' in label else -1):.2f}")
        app.check(f"hook pose {n}", scene_changes=True)
        app.press("Record", f"Record {n}")
        expect = f"{n} of 3 recorded" if n < 3 else f"{n} recorded"
        # the click's effect, not a race with it: under load the kernel may take the click
        # after press() saw no busy marker yet (ci42: the note still read "1 of 3")
        deadline = time.monotonic() + 30
        while (expect not in (note := page.locator(".graspviz-recorded").first.inner_text())
               and time.monotonic() < deadline):
            page.wait_for_timeout(100)
        assert expect in note, note
        # the count sits right at the button, not far below it
        message, button = boxes_once_drawn(page, page.locator(".graspviz-recorded:visible").first,
                                           app.button("Record"))
        gap = message["y"] - button["y"]
        assert 0 < gap < 120, f"the Record message is {gap:.0f} px below the button"
        assert "my_hook" in app.options("grasp type")
    assert app.dropdown("grasp type").evaluate("s => s.value") == "my_hook"
    app.drive_slider("synergy 1")
    app.press("Reset")
    steps["Run (grasp_space my_hook)"] = done_seconds(app.press("Run"))
    app.button("Reset view").click()
    app.check("App Reset view")

    # the exercise: Check reads the app, the solution only on request
    page.locator("button.jupyter-button", has_text=re.compile(r"^\s*Check\s*$")).last.click()
    page.wait_for_selector("text=PASSED", timeout=60_000)
    assert "rng = np.random.default_rng(1)" not in page.locator("body").inner_text()
    app.button("Show solution").click()
    page.wait_for_selector("text=default_rng(1)", timeout=10_000)
    app.button("Hide solution").click()
    app.check("the exercise")

    print("\nlesson 03, as the panel reports it: "
          + ", ".join(f"{k} {v:.2f} s" for k, v in steps.items()))
    print(f"lesson 03: {pair.actions + app.actions} actions checked in "
          f"{time.monotonic() - t0:.1f} s (page ready {pair.timings['page ready (s)']:.1f} s; "
          f"checks: two-hand view {pair.phase_summary()}; App {app.phase_summary()})")


"""Lesson 08 in a real page (Voila + headless Chromium): the selection explorer's ``object x``
slider moves the box until the best-rated grasp becomes unreachable and the next one is
chosen; the 3-D view follows.

The expected selections come from an independent headless run of the same controller
(``Controller(robot="alex_psyonic", object="box", object_z=0.2, plan_grasps=True)``, as the
lesson builds it), built (and its selection at x = 0 made) in a thread while the page
loads; each further x is selected by the test when its walk reaches it. After each move the
student (``student.py``) checks the page (no error box, no traceback), the canvas (it
changed when a new batch came) and the viewer's scene tree as the widget reported it back
to Python (exactly the current Scene's paths).
"""

from __future__ import annotations

import re
from concurrent.futures import ThreadPoolExecutor

import pytest
from harness import AREA, REPO
from student import Student, answer_exercise, open_patient

pytestmark = pytest.mark.browser

X = "object x (m)"
#: The x values tried, m (the slider's step is 0.01 m).
STEPS = [round(0.10 + 0.02 * k, 2) for k in range(11)]
#: The page runs every cell of the lesson (hypotheses for two objects) before the explorer
#: shows; on a shared two-core machine that took minutes.
LOAD_TIMEOUT_MS = 900_000


class HeadlessRanks:
    """The selected hypothesis's rank (0-based) at an object x, without a browser: the same
    controller as the lesson's, each x selected once, when first asked for (the page's
    walk stops at the first change of choice: the x values after it are never computed)."""

    def __init__(self) -> None:
        from graspviz.controller import Controller

        self.controller = Controller(robot="alex_psyonic", object="box", object_z=0.2,
                                     plan_grasps=True)
        self.ranks: dict[float, int] = {}

    def __getitem__(self, x: float) -> int:
        if x not in self.ranks:
            c = self.controller
            c.set(object_x=x)
            c.run_stage("select")
            self.ranks[x] = c.selection.rank if c.selection.found else -1
        return self.ranks[x]


def headless_truth() -> HeadlessRanks:
    """:class:`HeadlessRanks` with the rank at x = 0 computed (while the page loads)."""
    truth = HeadlessRanks()
    truth[0.0]  # noqa: B018 - computed now, in the loader's thread
    return truth


def shown_rank(st: Student) -> int:
    """The rank (1-based) the explorer's summary names, or -1 when nothing was selected."""
    text = st.page.locator(".widget-html", has_text="selected: the hypothesis ranked")
    if text.count() == 0:
        return -1
    m = re.search(r"ranked\s+(\d+)\s+of\s+(\d+)", text.first.inner_text())
    assert m, text.first.inner_text()
    return int(m.group(1))


def no_explorer_error(st: Student) -> None:
    """The explorer writes engine errors in red into its own area (not .graspviz-error)."""
    red = st.page.locator('div[style*="color:#a00"]')
    assert red.count() == 0, red.first.inner_text()


def test_moving_the_box_changes_the_selected_grasp_and_the_view_follows(lesson08_server,
                                                                         browser):
    with ThreadPoolExecutor(1) as pool:
        truth_job = pool.submit(headless_truth)
        st = open_patient(browser, lesson08_server.url, LOAD_TIMEOUT_MS)
        truth = truth_job.result(timeout=900)
    report = st.check("page opened")
    assert report["source"] == str(REPO / "graspviz"), report["source"]  # this tree's code
    assert {"select/wrist", "robot", "object"} <= set(report["items"]), report["items"]
    # the stages' one-line summaries are status lines in the view's top-left corner, in
    # pipeline order, off the geometry (not sprites over the humanoid and the box)
    status = st.view.locator(".graspviz-status")
    lines = status.locator("div").all_inner_texts()
    assert len(lines) == 3 and "hypotheses in force closure" in lines[0], lines
    assert lines[1].startswith("most human-like") and lines[2].startswith("selected"), lines
    view_box, status_box = st.view.bounding_box(), status.bounding_box()
    assert status_box["x"] - view_box["x"] < 20 and status_box["y"] - view_box["y"] < 20
    # framed on the box and its grasp hypotheses (Figure 3), below the status lines
    st.assert_framed(["/hypotheses", "/object", "/rate"], "lesson 08 at load")
    # the lesson's last cell before the explorer puts the box back at x = 0
    assert float(st.readout(X)) == pytest.approx(0.0)
    assert shown_rank(st) == truth[0.0] + 1
    st.view.scroll_into_view_if_needed()

    first = None
    changed_at = None
    for x in STEPS:
        st.type_value(X, f"{x:.2f}")
        report = st.check(f"{X} -> {x:.2f}", scene_changes=True)
        no_explorer_error(st)
        assert float(st.readout(X)) == pytest.approx(x)
        rank = shown_rank(st)
        assert rank == truth[x] + 1, f"x = {x}: the page selected rank {rank}, headless " \
                                     f"{truth[x] + 1}"
        assert "select/wrist" in report["items"]
        if first is None:
            first = rank
        elif rank != first:
            changed_at = x
            break
    assert changed_at is not None, f"the selection never changed over x = {STEPS}: {st.log}"
    # the move that changed the choice redrew the arm at another grasp (measured: 164,160
    # px of the canvas changed; a move that keeps the choice also moves box and arm, and
    # its IK solution may change branch: 25,000 to 187,000 px, so no ratio is asserted)
    assert st.last_changed > 2000 * AREA, f"the view did not follow: {st.log}"
    assert "select/skipped" in report["items"]  # the skipped better-rated ones are drawn
    print(f"\nlesson 08: page ready in {st.timings['page ready (s)']:.0f} s; selection "
          f"changed from rank {first} to {shown_rank(st)} at x = {changed_at} m; {st.log}")

    # the explorer's other controls, as the lesson asks ("move the object ... or turn it"):
    # y and yaw to both ends and back, every criterion, then Execute
    for label in ("object y (m)", "object yaw (rad)"):
        st.drive_slider(label)
        no_explorer_error(st)
    criteria = st.options("criterion")
    assert criteria == ["d_z", "euclidean", "nearest"], criteria
    for criterion in [*criteria[1:], criteria[0]]:
        st.select("criterion", criterion)
        st.check(f"criterion {criterion}", scene_changes=True)
        no_explorer_error(st)
        summary = st.page.locator(".widget-html", has_text="selected:")
        if summary.count():  # the rating the summary quotes is the chosen criterion's
            assert f"({criterion} = " in summary.first.inner_text()
    st.button("Execute").click()
    report = st.check("Execute", scene_changes=True)
    no_explorer_error(st)
    assert "robot" in report["items"], report["items"]

    # the exercise in the explorer's slot: the table's d_z by hand, summed without the
    # squares first (named), then right; the solution only on request
    wrong, right = answer_exercise(st.page, [("40", "Not yet"), ("24.49", "Correct")],
                                   solution_text="def my_d_z")
    assert "squares the differences" in wrong and "Correct" not in wrong
    st.check("the exercise")
    st.page.close()

"""Every lesson panel has one toolbar (Reset view, Save HTML) and one exercise slot.

* every :class:`LessonPanel` subclass (found by walking ``__subclasses__``, so a new panel
  cannot escape the check) shows exactly one Reset view and one Save HTML, in its toolbar,
  and an exercise slot that is hidden while empty and shows what is put in it;
* lessons 01-03's exercises (:mod:`graspviz.viz.exercises`) land in their panel's
  slot with their behaviour: the checker's message on Check, the solution hidden until
  asked for, and a second run of the lesson's cell replaces the box instead of adding one;
* the 2-D views (lesson 02's SVG explorer, lesson 05's DMP plots): Save HTML saves the
  figure (the page carries exactly the drawn result's data, or the drawn PNGs, round
  trip), sends it as a download writing nothing, and Reset view redraws without moving a
  slider;
* lesson 03's page holds two panels (the two-hand view and the App): each has its own
  toolbar and offers its own file name, so the two Save HTML boxes are told apart.
"""

from __future__ import annotations

import base64
import json
import re

import ipywidgets as W
import numpy as np
import pytest

import graspviz.viz.lessons  # noqa: F401 - registers every lesson panel
from graspviz.controller import Controller
from graspviz.exercises.meet_the_hands import index_fingertip
from graspviz.stages.grasp_space import GraspSpaceStage
from graspviz.viz import LESSON_01, LESSON_03, App, LessonPanel, Viewer, exercises
from graspviz.viz.lesson_panel import EXERCISE_CLASS
from graspviz.viz.lessons import (
    CheckButton,
    DMPExplorer,
    GoalExplorer,
    MedialExplorer,
    PreshapeExplorer,
    ReachExplorer,
    SelectionExplorer,
    SynergyComparison,
    WarpExplorer,
)
from graspviz.viz.preshape_view import view_data


def _all_subclasses(cls: type) -> set[type]:
    out = set()
    for sub in cls.__subclasses__():
        out |= {sub, *_all_subclasses(sub)}
    return out


def _walk(widget):
    yield widget
    for child in getattr(widget, "children", ()):
        yield from _walk(child)


def _buttons(panel: LessonPanel, description: str) -> list:
    return [w for w in _walk(panel.widget)
            if isinstance(w, W.Button) and w.description == description]


PANELS = {
    App: lambda rv: App(Controller(stages=[]), Viewer(), sections=LESSON_01),
    PreshapeExplorer: lambda rv: PreshapeExplorer(),
    SynergyComparison: lambda rv: SynergyComparison("surrounding"),
    WarpExplorer: lambda rv: WarpExplorer(viewer=rv(), n_points=100),
    DMPExplorer: lambda rv: DMPExplorer(n_basis=10),
    ReachExplorer: lambda rv: ReachExplorer(viewer=rv()),
    GoalExplorer: lambda rv: GoalExplorer(viewer=rv(), n_points=100),
    MedialExplorer: lambda rv: MedialExplorer("cylinder", viewer=rv()),
    SelectionExplorer: lambda rv: SelectionExplorer(
        controller=Controller(robot="alex_psyonic", object="box", object_z=0.2,
                              plan_grasps=True, options={"hypotheses": {"spacing": 0.06}}),
        viewer=rv()),
}


def test_every_lesson_panel_class_is_checked_here():
    found = {c for c in _all_subclasses(LessonPanel) if not c.__name__.startswith("_")}
    assert found == set(PANELS), f"panels without a toolbar/slot check: {found - set(PANELS)}"


def _engine_off(*_args, **_kwargs):
    raise RuntimeError("the engine is off in this test")


@pytest.mark.parametrize("cls", list(PANELS), ids=lambda c: c.__name__)
def test_every_panel_has_one_toolbar_and_an_exercise_slot(cls, recording_viewer, monkeypatch):
    # the widgets only: no stage runs (a panel shows the refusal in its error area);
    # the toolbars' and exercises' behaviour on real results is tested below
    for name in ("run", "run_stage", "step"):
        monkeypatch.setattr(Controller, name, _engine_off)
    panel = PANELS[cls](recording_viewer)
    assert type(panel) is cls
    for description in ("Reset view", "Save HTML"):
        found = _buttons(panel, description)
        assert len(found) == 1, (cls.__name__, description, len(found))
        assert found[0] in panel.toolbar.children
    assert panel.widget.children[0] is panel.toolbar
    # the slot: in the panel, under the view and controls, hidden while empty
    assert panel.widget.children[-1] is panel.exercise_area
    assert EXERCISE_CLASS in panel.exercise_area._dom_classes
    assert panel.exercise == () and panel.exercise_area.layout.display == "none"
    box = CheckButton(lambda: None)
    panel.set_exercise(box, title="a question")
    assert panel.exercise == (box,) and panel.exercise_area.layout.display == "flex"
    assert box.widget in panel.exercise_area.children
    assert "Exercise · a question" in panel.exercise_area.children[0].value
    panel.set_exercise()
    assert panel.exercise == () and panel.exercise_area.layout.display == "none"


def test_panels_that_share_a_page_offer_different_file_names():
    names = [cls.save_default for cls in PANELS]
    assert len(set(names)) == len(names), names
    for name in names:
        assert name.endswith(".html") and LessonPanel.check_name(LessonPanel.__new__(
            LessonPanel), name) == name


# -- the lessons' exercises in their panel's slot ------------------------------------------
def test_lesson01_exercise_is_answered_in_the_apps_slot(recording_viewer):
    app = App(Controller(), recording_viewer(), sections=LESSON_01)
    box = exercises.meet_the_hands(app)
    assert app.exercise == (box,) and box.widget in app.exercise_area.children
    assert box.solution.layout.display == "none"
    tip = index_fingertip()
    for widget, value in zip(box.boxes, (tip[0], tip[1], -tip[2]), strict=True):
        widget.value = float(value)
    box.check_button.click()
    assert "sign of z" in box.result.value and "Correct" not in box.result.value
    box.boxes[2].value = float(tip[2])
    box.check_button.click()
    assert "Correct" in box.result.value
    assert "np.cumsum" not in "".join(w.value for w in _walk(app.widget)
                                      if isinstance(w, W.HTML) and w.layout.display != "none")
    box.solution_button.value = True
    assert box.solution.layout.display == "block" and "np.cumsum" in box.solution.value
    again = exercises.meet_the_hands(app)  # the cell run a second time
    assert app.exercise == (again,)
    assert sum(isinstance(w, W.FloatText) for w in _walk(app.exercise_area)) == 3


def test_lesson02_exercise_is_answered_in_the_explorers_slot():
    explorer = PreshapeExplorer()
    box = exercises.preshape_trend(explorer)
    assert explorer.exercise == (box,) and box.widget in explorer.exercise_area.children
    box.check_button.click()  # nothing chosen yet: asked to choose, in Voila as elsewhere
    assert "choose an answer in the menu" in box.result.value
    assert "Voila" not in box.result.value and "Correct" not in box.result.value
    box.menu.value = "grows"
    box.check_button.click()
    assert "not the trend" in box.result.value and "shrink" not in box.result.value
    box.menu.value = "shrinks"
    box.check_button.click()
    assert "Correct" in box.result.value
    assert box.solution.layout.display == "none"


def test_lesson03_exercise_checks_what_the_app_recorded(recording_viewer):
    app = App(Controller(stages=[GraspSpaceStage()], hand="humanlike", object="box"),
              recording_viewer(), sections=LESSON_03)
    button = exercises.record_grasp_type(app)
    assert app.exercise == (button,) and button.widget in app.exercise_area.children
    button.check_button.click()
    assert "Not answered yet" in button.result.value
    record = app.sections["record"]
    record.name_box.value = "my_hook"
    hand = app.controller.hand
    rng = np.random.default_rng(0)
    names = [n for n in hand.joint_names if "pip" in n or "dip" in n]
    for _ in range(4):
        q = hand.q_rest.copy() if hasattr(hand, "q_rest") else np.zeros(hand.nq)
        for n in names:
            q[hand.joint_names.index(n)] = rng.uniform(0.8, 1.3)
        app.controller.set(q=hand.clip(q)[0])
        record.button.click()
    assert not app.record_errors, app.record_errors
    button.check_button.click()
    assert "PASSED" in button.result.value, button.result.value


# -- the 2-D views' toolbar ------------------------------------------------------------------
@pytest.fixture(scope="module")
def planar():
    return PreshapeExplorer()


def _page_data(page: str) -> dict:
    m = re.search(r"const DATA = (\{.*?\});\n", page, re.S)
    assert m, "the page carries no data"
    return json.loads(m.group(1))


def test_save_html_of_the_svg_view_saves_the_drawn_result(planar, tmp_path):
    planar.radius.value = 30.0
    planar.save_mode, planar.html_dir = "file", tmp_path
    planar.save_name.value = "preshape.html"
    planar.save_button.click()
    assert planar.error_area.value == "" and "saved" in planar.save_result.value
    page = (tmp_path / "preshape.html").read_text()
    data = _page_data(page)
    expected = json.loads(json.dumps(view_data(planar.result)))
    assert {k: v for k, v in data.items() if k != "id"} == expected
    assert data["radius_mm"] == pytest.approx(30.0)
    assert "function render" in page and "function sideView" in page  # the view's own code
    assert planar.summary.value in page


def test_save_html_of_the_svg_view_downloads_and_writes_nothing(planar, tmp_path,
                                                                monkeypatch):
    monkeypatch.chdir(tmp_path)
    sent = []
    monkeypatch.setattr(planar.sender, "send", lambda msg, buffers=None: sent.append(
        (msg, buffers)))
    planar.save_mode = "download"
    try:
        planar.save_name.value = "a/b.html"
        planar.save_button.click()
        assert "path separator" in planar.error_area.value and not sent
        planar.save_name.value = "figure.html"
        planar.save_button.click()
    finally:
        planar.save_mode = "file"
    assert len(sent) == 1 and sent[0][0]["type"] == "download"
    assert sent[0][0]["name"] == "figure.html"
    assert _page_data(sent[0][1][0].decode())["radius_mm"] == pytest.approx(
        1000 * planar.result.radius)
    assert "to your browser" in planar.save_result.value
    assert list(tmp_path.iterdir()) == []


def test_save_html_of_the_svg_view_after_an_error_says_nothing_is_drawn(planar, tmp_path):
    planar.radius.value = 60.0  # the hand cannot wrap it
    try:
        assert planar.result is None
        planar.save_mode, planar.html_dir = "file", tmp_path
        planar.save_name.value = "none.html"
        planar.save_button.click()
        assert "nothing is drawn" in planar.error_area.value
        assert not (tmp_path / "none.html").exists()
    finally:
        planar.radius.value = 25.5


def test_reset_view_of_the_svg_view_redraws_and_moves_no_slider(planar):
    planar.radius.value = 35.0
    before = dict(planar.view.data)
    sliders = [planar.radius.value, planar.inclination.value, planar.palm.value]
    planar.reset_view_button.click()
    after = dict(planar.view.data)
    assert after["id"] == before["id"] + 1  # drawn again
    assert {k: v for k, v in after.items() if k not in ("id", "compute_ms")} == {
        k: v for k, v in before.items() if k not in ("id", "compute_ms")}
    assert [planar.radius.value, planar.inclination.value, planar.palm.value] == sliders


def test_save_html_of_the_dmp_plots_saves_both_pngs_and_the_summary(tmp_path):
    dmp = DMPExplorer(n_basis=10)
    dmp.goal.value = 1.5
    dmp.save_mode, dmp.html_dir = "file", tmp_path
    dmp.save_name.value = "dmp.html"
    dmp.save_button.click()
    assert dmp.error_area.value == "" and "saved" in dmp.save_result.value
    page = (tmp_path / "dmp.html").read_text()
    images = [base64.b64decode(s) for s in
              re.findall(r"src='data:image/png;base64,([A-Za-z0-9+/=]+)'", page)]
    assert images == [dmp.forcing_image.value, dmp.rollout_image.value]
    assert dmp.summary.value in page and "g = 1.50" in page
    goal = dmp.goal.value
    dmp.reset_view_button.click()
    assert dmp.error_area.value == "" and dmp.goal.value == goal


def _bare_panel() -> LessonPanel:
    panel = LessonPanel(Controller(stages=[]))
    panel.build([], view=W.HTML("a view"))
    return panel


def test_lesson04_exercise_is_answered_in_the_slot_with_what_is_wrong(monkeypatch):
    from graspviz.exercises import warping as ex

    # the reference counts stubbed (200 of 500 above 90°); the real ones: tests/warping
    monkeypatch.setattr(ex, "_counts", lambda target, n_points, seed: (200, 0, 500, 260))
    panel = _bare_panel()
    box = exercises.normal_constraint_count(panel)
    assert panel.exercise == (box,) and len(box.boxes) == 1
    for count, words in ((50, "too few"), (199, "close"), (0, "with* the constraint"),
                         (200, "Correct")):
        box.boxes[0].value = float(count)
        box.check_button.click()
        assert words in box.result.value, (count, box.result.value)
    assert box.solution.layout.display == "none" and "pair_angles" in box.solution.value


def test_lesson07_exercise_takes_millimetres_and_degrees_in_the_slot():
    panel = _bare_panel()
    box = exercises.medial_filter(panel)
    assert panel.exercise == (box,) and [b.description for b in box.boxes] == [
        "min radius (mm)", "min object angle (deg)"]
    box.boxes[0].value, box.boxes[1].value = 12.0, 60.0  # too small an angle
    box.check_button.click()
    assert "raise min_angle" in box.result.value and "Correct" not in box.result.value
    box.boxes[1].value = 120.0
    box.check_button.click()
    assert "Correct" in box.result.value
    assert box.solution.layout.display == "none"


@pytest.mark.parametrize("make, right, wrong, words", [
    ("forcing_value", -31.25, -15.625, "amplitude"),
    ("d_z_value", 24.49, 40.0, "squares the differences"),
])
def test_lessons_05_and_08_exercises_are_answered_by_hand_in_the_slot(make, right, wrong,
                                                                      words):
    panel = _bare_panel()
    box = getattr(exercises, make)(panel)
    assert box in panel.exercise and len(box.boxes) == 1
    box.boxes[0].value = wrong
    box.check_button.click()
    assert words in box.result.value and "Correct" not in box.result.value
    box.boxes[0].value = right
    box.check_button.click()
    assert "Correct" in box.result.value
    assert box.solution.layout.display == "none"  # the answer only on request


def test_lesson06_exercise_is_a_menu_in_the_slot():
    panel = _bare_panel()
    box = exercises.eq8_damping(panel)
    assert panel.exercise == (box,)
    box.menu.value = "longer"
    box.check_button.click()
    assert "Not yet" in box.result.value
    box.menu.value = "shorter"
    box.check_button.click()
    assert "Correct" in box.result.value

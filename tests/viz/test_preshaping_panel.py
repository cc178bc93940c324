"""Lesson 02's App: only the sections its idea needs; a headless run shows in the panel."""

from __future__ import annotations

from graspviz.controller import Controller
from graspviz.stages.preshape import PreshapeStage
from graspviz.viz import LESSON_02, LESSON_03, App
from graspviz.viz.panel import _refresh_live_apps


def _app() -> App:
    return App(Controller(stages=[PreshapeStage()], object="cylinder",
                          object_size={"radius": 0.0255, "height": 0.12}), sections=LESSON_02)


def test_lesson_panels_hold_their_sections_only():
    assert LESSON_02 == ("model", "object", "stages", "fingertips")
    assert LESSON_03 == ("grasp", "record", "stages", "joints")
    app = _app()
    assert list(app.sections) == list(LESSON_02)
    assert not hasattr(app, "synergy") and not hasattr(app, "record_button")


def test_a_headless_run_shows_in_the_panel_after_the_cell():
    app = _app()
    assert "next" in app.sections["stages"].stage_view.value
    tips_before = app.sections["fingertips"].view.value
    app.controller.run_stage("preshape")  # what lesson 02's headless cell does
    _refresh_live_apps()  # IPython's post_run_cell
    view = app.sections["stages"].stage_view.value
    assert "&#10003; preshape" in view and "next" not in view
    assert app.sections["fingertips"].view.value != tips_before
    assert any(i.name.startswith("preshape/") for i in app.viewer.last_scene.points)


def test_step_runs_and_a_hand_that_wraps_nothing_has_no_step():
    app = _app()
    app.sections["stages"].step_button.click()
    assert "done in" in app.sections["stages"].status.value and not app.errors
    app.sections["model"].dropdown.value = "Alex (Psyonic hands)"
    assert not app.errors and app.sections["stages"].step_button.disabled
    assert "no stage applies" in app.sections["stages"].stage_view.value

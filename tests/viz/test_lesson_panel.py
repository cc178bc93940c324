"""The one panel base (:class:`graspviz.viz.lesson_panel.LessonPanel`): every explorer has
the same toolbar, error area, layout rule and exercise slot, and its numbers are its
stage's result for the same inputs (an independent controller running the same stage)."""

from __future__ import annotations

import math

import ipywidgets as W
import numpy as np
import pytest

from graspviz.controller import Controller
from graspviz.stages.dmp_demo import DMPDemoStage
from graspviz.stages.medial import MedialStage
from graspviz.stages.planar_preshape import PlanarPreshapeStage
from graspviz.stages.synergy_pair import SynergyPairStage
from graspviz.viz import App, Viewer
from graspviz.viz.lesson_panel import MIN_VIEW_WIDTH, LessonPanel
from graspviz.viz.lessons import (
    CheckButton,
    DMPExplorer,
    MedialExplorer,
    PreshapeExplorer,
    SynergyComparison,
)


def _px(width: str) -> float:
    assert width.endswith("px"), width
    return float(width[:-2])


@pytest.fixture(scope="module")
def medial():
    return MedialExplorer("cylinder")


@pytest.fixture(scope="module")
def pair():
    return SynergyComparison("surrounding")


@pytest.fixture(scope="module")
def planar():
    return PreshapeExplorer()


@pytest.fixture(scope="module")
def dmp():
    return DMPExplorer(n_basis=20)


def check_layout(panel: LessonPanel) -> None:
    """The layout rule: toolbar, error area, then the view (>= 560 px, growing) and a
    fixed-width controls column that wraps below it when narrow, then the exercises."""
    top = panel.widget.children
    assert top[0] is panel.toolbar and top[1] is panel.error_area
    assert top[2] is panel.body and top[3] is panel.exercise_area
    view, controls = panel.body.children
    assert view is panel.view_widget and controls is panel.controls
    assert _px(view.layout.min_width) >= 560 and view.layout.min_width == MIN_VIEW_WIDTH
    assert view.layout.flex.startswith("1 1")  # it grows into what is free
    assert controls.layout.width == controls.layout.min_width  # a fixed column
    assert controls.layout.flex == "0 0 auto"
    assert "wrap" in panel.body.layout.flex_flow  # narrow: the controls go below


@pytest.mark.parametrize("name", ["medial", "pair", "planar", "dmp"])
def test_every_explorer_follows_the_layout_rule(name, request):
    check_layout(request.getfixturevalue(name))


def test_the_app_follows_the_same_layout_rule(tmp_path):
    app = App(Controller(stages=[]), Viewer(), html_dir=tmp_path)
    check_layout(app)
    assert isinstance(app, LessonPanel)


@pytest.mark.parametrize("name", ["medial", "pair"])
def test_3d_panels_have_reset_view_and_save_html(name, request, tmp_path):
    panel = request.getfixturevalue(name)
    bar = panel.toolbar.children
    assert bar[0] is panel.reset_view_button and bar[1] is panel.save_button
    assert [b.description for b in bar[:2]] == ["Reset view", "Save HTML"]
    panel.viewer.camera = {}
    panel.reset_view_button.click()
    assert panel.viewer.camera["radius"] > 0  # framed again
    panel.save_mode, panel.html_dir = "file", tmp_path
    panel.save_name.value = f"{name}.html"
    panel.save_button.click()
    assert panel.error_area.value == "" and "saved" in panel.save_result.value
    page = (tmp_path / f"{name}.html").read_text()
    assert "graspvizCommands" in page


def test_save_html_in_download_mode_sends_the_page_and_writes_nothing(medial, tmp_path,
                                                                       monkeypatch):
    monkeypatch.chdir(tmp_path)
    sent = []
    monkeypatch.setattr(medial.viewer.widget, "send",
                        lambda msg, buffers=None: sent.append((msg, buffers)))
    medial.save_mode = "download"
    try:
        medial.save_name.value = "../escape.html"
        medial.save_button.click()
        assert "path separator" in medial.error_area.value and not sent
        medial.save_name.value = "medial.html"
        medial.save_button.click()
    finally:
        medial.save_mode = "file"
    assert len(sent) == 1 and sent[0][0]["name"] == "medial.html"
    assert b"graspvizCommands" in sent[0][1][0]
    assert list(tmp_path.iterdir()) == []


def test_panels_with_a_2d_view_share_the_same_toolbar(planar, dmp):
    for panel in (planar, dmp):
        assert panel.viewer is None
        bar = panel.toolbar.children
        assert bar[0] is panel.reset_view_button and bar[1] is panel.save_button
        assert [b.description for b in bar[:2]] == ["Reset view", "Save HTML"]
        assert panel.sender in bar  # carries the download of the figure


def test_the_error_area_is_the_red_box_and_clears_on_success(medial):
    medial.min_angle.value = 120.0
    before = len(medial.errors)
    medial.controller.set(options={"medial": {"resolution": 0.004}})

    def bad():
        medial.controller.set(options={"medial": {"resolution": 1.0}})  # out of range

    ok, _ = medial.attempt(bad)
    assert not ok and 'style="color:#a00' in medial.error_area.value
    assert "medial.resolution" in medial.error_area.value and "1.0" in medial.error_area.value
    assert len(medial.errors) == before + 1
    medial.update()
    assert medial.error_area.value == ""


def test_the_exercise_slot_takes_the_answer_boxes(medial):
    box = CheckButton(lambda: None)
    medial.add_exercise(box, W.HTML("hint"))
    assert medial.exercise_area.children[-2] is box.widget
    assert medial.exercise_area.children[-1].value == "hint"


def test_the_slider_helper_makes_the_three_kinds():
    f = LessonPanel.slider("a", 5.0, 0.0, 1.0, 0.1)  # clipped into its range
    assert isinstance(f, W.FloatSlider) and f.value == 1.0 and not f.continuous_update
    i = LessonPanel.slider("n", 3, 1, 9, 1, kind="int")
    assert isinstance(i, W.IntSlider) and i.value == 3
    g = LessonPanel.slider("W", 10.0, -3, 3, 0.25, kind="log", continuous=True)
    assert isinstance(g, W.FloatLogSlider) and g.value == pytest.approx(10.0)
    with pytest.raises(Exception, match="'float', 'int' or 'log'"):
        LessonPanel.slider("x", 0, 0, 1, 1, kind="dial")


# -- each explorer's numbers are its stage's result for the same inputs -------------------
def test_preshape_explorer_result_is_the_stage_result(planar):
    planar.radius.value = 32.0
    planar.inclination.value = 10.0
    planar.palm.value = 20.0
    ref = Controller(stages=[PlanarPreshapeStage()], object="cylinder",
                     object_size={"radius": 0.032},
                     options={"planar_preshape": {"inclination": math.radians(10.0),
                                                  "palm_thickness": 0.020}})
    expected = ref.run_stage("planar_preshape")
    got = planar.result
    assert (got.x, got.alpha, got.objective) == pytest.approx(
        (expected.x, expected.alpha, expected.objective), abs=1e-12)
    assert got.radius == pytest.approx(0.032)


def test_synergy_comparison_postures_are_the_stage_result(pair):
    pair.grasp_type.value = "tripod"
    pair.sliders[0].value = 0.5
    pair.sliders[2].value = -1.0
    ref = Controller(stages=[SynergyPairStage(pair.poses)], grasp_type="tripod",
                     synergy_fraction=[0.5, 0.0, -1.0, 0.0, 0.0])
    expected = ref.run_stage("synergy_pair")
    for name in ("humanlike", "allegro"):
        np.testing.assert_allclose(pair.postures()[name][0], expected.postures[name][0])
        np.testing.assert_allclose(pair.latent(name), expected.latent[name])
    robots = {r.name: r.q for r in pair.viewer.last_scene.robots}
    np.testing.assert_allclose(robots["allegro"], expected.postures["allegro"][0])


def test_medial_explorer_numbers_are_the_stage_result(medial):
    medial.kind.value = "box"
    medial.resolution.value = 6.0
    medial.min_radius.value = 5.0
    medial.min_angle.value = 90.0
    ref = Controller(stages=[MedialStage()], medial_object="box",
                     options={"medial": {"resolution": 0.006, "min_radius": 0.005,
                                         "min_angle": math.radians(90.0)}})
    expected = ref.run_stage("medial")
    np.testing.assert_allclose(medial.kept.centres, expected.kept.centres)
    assert f"<b>{len(expected.spheres)}</b> medial spheres" in medial.info.value
    assert f"keeps <b>{len(expected.kept)}</b>" in medial.info.value
    assert medial.viewer.last_scene.names() == ref.scene(include_hand=False).names()[1:]


def test_dmp_explorer_numbers_are_the_stage_result(dmp):
    dmp.goal.value, dmp.start.value, dmp.tau.value, dmp.n_basis.value = 1.5, 0.5, 2.0, 12
    ref = Controller(stages=[DMPDemoStage()],
                     options={"dmp_demo": {"goal": 1.5, "start": 0.5, "tau": 2.0,
                                           "n_basis": 12}})
    expected = ref.run_stage("dmp_demo")
    np.testing.assert_allclose(dmp.trajectory.y, expected.trajectory.y)
    assert f"{100 * expected.rms:.3f} %" in dmp.summary.value
    assert f"<b>{expected.final_error:.1e}</b>" in dmp.summary.value


def test_the_checkbox_helper_keeps_its_label_whole():
    box = LessonPanel.checkbox("normal constraint (pairs at most 90° apart)", 1)
    assert box.value is True and box.indent is False and box.layout.width == "100%"

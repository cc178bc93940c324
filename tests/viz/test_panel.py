"""The widget panel, driven headless: each widget action is one controller call."""

import numpy as np
import pytest

from graspviz.controller import Controller
from graspviz.pipeline import Stage
from graspviz.viz import App, Viewer


class Boom(Stage):
    name = "boom"
    title = "Boom"

    def run(self, controller, options, progress):
        progress(0.5, "about to fail")
        raise RuntimeError("the engine failed on purpose")


@pytest.fixture
def app(tmp_path):
    return App(Controller(stages=[]), Viewer(), html_dir=tmp_path)


def test_pose_slider_moves_object_in_controller_and_scene(app):
    app.pose["object_x"].value = 0.2
    assert app.controller.object_x == pytest.approx(0.2)
    assert app.controller.scene().get("object").T_mesh_to_world[0, 3] == pytest.approx(0.2)
    assert app.error_area.value == ""


def test_joint_slider_moves_hand_and_fingertip_table(app):
    before = app.fingertip_view.value
    app.joint_sliders["index_mcp"].value = 1.2
    k = app.controller.hand.q_index("index_mcp")
    assert app.controller.hand_q[k] == pytest.approx(1.2)
    assert app.fingertip_view.value != before


def test_model_dropdown_switches_hand_and_rebuilds_joint_sliders(app):
    app.model.value = "Allegro hand"
    assert app.controller.hand.name == "allegro"
    assert set(app.joint_sliders) == set(app.controller.hand.joint_names)
    app.model.value = "Panda + Allegro"
    assert app.controller.robot == "panda+allegro"
    assert app.controller.scene().robots[0].model == "panda+allegro"


def test_engine_error_is_shown_next_to_step_not_raised(tmp_path):
    app = App(Controller(stages=[Boom()]), Viewer(), html_dir=tmp_path)
    app.step_button.click()  # must not raise
    stages = app.sections["stages"]
    assert "the engine failed on purpose" in stages.message.value  # under the buttons
    assert "graspviz-error" in stages.message.value and app.error_area.value == ""
    assert app.errors[-1] == "RuntimeError: the engine failed on purpose"
    assert app.progress.value == pytest.approx(0.5)
    assert "failed after" in app.stage_status.value
    assert not app.step_button.disabled  # the stage did not run: Step stays available


def test_synergy_sliders_disabled_until_grasp_space(app):
    assert all(s.disabled for s in app.synergy)
    assert "grasp space" in app.synergy_note.value


def test_save_html_writes_standalone_page(app, tmp_path):
    app.save_button.click()
    page = (tmp_path / "graspviz_scene.html").read_text()
    assert "<html" in page.lower() and len(page) > 100_000  # carries the viewer JS
    app.save_name.value = "scene.txt"
    app.save_button.click()
    assert "must end in .html" in app.error_area.value


def test_bad_object_size_error_names_value(app):
    app._guard(lambda: app.controller.set(object_size={"radius": -0.01}))()
    assert "radius must be a positive" in app.error_area.value and "-0.01" in app.error_area.value
    assert app.controller.object.radius > 0
    assert np.isfinite(app.controller.fingertips()).all()


def test_step_syncs_joint_sliders_to_the_stage_result(tmp_path):
    app = App(Controller(), Viewer(), html_dir=tmp_path)
    app.step_button.click()  # preshape: the hand closes on the cylinder
    assert app.controller.done == ["preshape"]
    for name, value in zip(app.controller.hand.joint_names, app.controller.hand_q, strict=True):
        assert app.joint_sliders[name].value == pytest.approx(value, abs=1e-9)
    assert "&#10003; preshape" in app.stage_view.value


def test_model_label_follows_a_robot_controller(tmp_path):
    app = App(Controller(robot="alex_psyonic", stages=[]), Viewer(), html_dir=tmp_path)
    assert app.model.value == "Alex (Psyonic hands)"

"""The App's sections, headless: each does what a student's action asks, shows the
controller's state after any call (its own or a notebook cell's), and ignores what the
browser's slider sends back on its own."""

from __future__ import annotations

import math

import numpy as np
import pytest

from graspviz import objects, robots
from graspviz.controller import Controller
from graspviz.exercises import check_record_exercise
from graspviz.viz import LESSON_01, App, Viewer
from graspviz.viz import panel as panel_module
from graspviz.viz.joints import hand_joint_order, joint_label


@pytest.fixture
def full(tmp_path):
    return App(Controller(), Viewer(), html_dir=tmp_path)


def test_lesson01_panel_holds_only_what_it_needs(tmp_path):
    app = App(Controller(), Viewer(), html_dir=tmp_path, sections=LESSON_01)
    assert list(app.sections) == list(LESSON_01)
    for absent in ("synergy", "record_button", "step_button", "grasp_type"):
        assert not hasattr(app, absent), absent
    assert app.reset_view_button.description == "Reset view"
    assert app.save_button.description == "Save HTML"
    with pytest.raises(ValueError, match="unknown sections"):
        App(Controller(), Viewer(), sections=("model", "wings"))


def test_joint_sliders_are_anatomical_and_readable():
    hand = robots.load_hand("allegro")
    order = hand_joint_order(hand)
    assert order[:4] == hand.finger_joints["thumb"] and order[4:8] == hand.finger_joints["index"]
    labels = [joint_label(j) for j in order]
    assert labels[:4] == ["thumb · opposition", "thumb · abduction",
                          "thumb · proximal flexion", "thumb · distal flexion"]
    assert labels[5] == "index · MCP flexion" and not any("joint_" in x for x in labels)
    human = robots.load_hand("humanlike")
    assert [joint_label(j) for j in hand_joint_order(human)][:2] == [
        "thumb · CMC abduction", "thumb · CMC flexion"]
    assert joint_label("panda_joint4", arm_index=4) == "arm 4 · elbow"
    assert joint_label("RightShoulderPitch", arm_index=4) == "arm 4 · right shoulder pitch"


def test_arm_sliders_move_the_palm_and_every_finger(full):
    full.sections["model"].dropdown.value = "Panda + Allegro"
    assert list(full.arm_sliders) == full.controller.robot_model.arm_joint_names
    before = full.fingertips().copy()
    row = full.sections["joints"].arm_rows["panda_joint1"]
    row.slider.value = 0.4
    after = full.fingertips()
    assert np.all(np.linalg.norm(after - before, axis=1) > 1e-3)  # every fingertip moved
    robot = full.controller.robot_model
    q = full.current_scene().get("robot").q
    assert q[robot.arm_q_indices[0]] == pytest.approx(0.4)
    assert row.degrees.value == f"{math.degrees(0.4):.1f}°"
    # the slider set the controller's input: the engine sees the arm where it is shown
    assert full.controller.arm_q[0] == pytest.approx(0.4)
    np.testing.assert_allclose(full.controller.robot_q, q)
    np.testing.assert_allclose(full.controller.fingertips(), after)
    # the same tips as Pinocchio's forward kinematics of the shown configuration
    T = full.controller.T_robot_base_to_world
    np.testing.assert_allclose(after, robot.fingertips(q) @ T[:3, :3].T + T[:3, 3])
    # a new model brings the arm home again
    full.sections["model"].dropdown.value = "UR5 + Allegro"
    full.sections["model"].dropdown.value = "Panda + Allegro"
    assert full.arm_sliders["panda_joint1"].value == pytest.approx(0.0)
    assert full.controller.inputs["arm_q"] is None


def test_degrees_beside_radians(full):
    row = full.sections["joints"].hand_rows["index_mcp"]
    row.slider.value = math.radians(30)
    assert row.degrees.value == "30.0°"
    assert full.controller.hand_q[full.controller.hand.q_index("index_mcp")] == pytest.approx(
        math.radians(30))


def test_front_end_echo_and_stale_values_do_not_move_the_controller(full):
    c = full.controller
    k = c.hand.q_index("index_pip")
    c.set_joint("index_pip", 0.3003)
    full.refresh()
    slider = full.joint_sliders["index_pip"]
    # the browser snaps 0.3003 to its 0.5-degree grid and sends it back: no move
    snapped = round(0.3003 / slider.step) * slider.step
    slider.set_state({"value": snapped})
    assert c.hand_q[k] == pytest.approx(0.3003)
    # the app moves the slider; the browser's queued old value arrives after it: ignored
    c.set_joint("index_pip", 0.9)
    full.refresh()
    slider.set_state({"value": snapped})
    assert c.hand_q[k] == pytest.approx(0.9) and slider.value == pytest.approx(0.9)
    # a student's move from Python (no browser involved) is never mistaken for one
    slider.value = 0.2
    assert c.hand_q[k] == pytest.approx(0.2)


def test_synergy_sliders_span_the_space_move_the_hand_and_stay(full):
    c = full.controller
    full.sections["stages"].step_button.click()
    full.sections["stages"].step_button.click()
    space = c.grasp_space
    assert space is not None and not any(s.disabled for s in full.sections["grasp"].synergy)
    assert [s.min for s in full.sections["grasp"].synergy] == pytest.approx(
        list(space.latent_lower))
    q0 = c.hand_q.copy()
    s1 = full.sections["grasp"].synergy[0]
    s1.value = s1.min  # the left end
    assert c.synergy[0] == pytest.approx(space.latent_lower[0])
    assert np.abs(c.hand_q - q0).max() > 0.05  # the hand moved
    full.refresh()
    assert s1.value == pytest.approx(space.latent_lower[0])  # no snap back
    expected, _ = c.hand.clip(space.to_joints(np.asarray(c.synergy)))
    np.testing.assert_allclose(c.hand_q, expected)
    # Reset: no result, sliders locked at the space's mean, progress cleared
    full.sections["stages"].reset_button.click()
    assert c.done == [] and all(s.disabled for s in full.sections["grasp"].synergy)
    assert all(s.value == pytest.approx(np.clip(0.0, s.min, s.max))
               for s in full.sections["grasp"].synergy)
    stages = full.sections["stages"]
    assert stages.progress.value == 0.0 and stages.progress_text.value == ""
    assert "&#10003;" not in full.sections["stages"].stage_view.value


def test_step_shows_busy_then_the_time_it_really_took(full):
    seen = []
    full.sections["stages"].status.observe(lambda ch: seen.append(ch["new"]), names="value")
    full.sections["stages"].step_button.click()
    assert "graspviz-busy" in seen[0] and "preshape" in seen[0]
    reported = float(seen[-1].split("done in ")[1].split(" s")[0])
    assert reported >= full.controller.timings["preshape"] - 0.005
    full.sections["stages"].step_button.click()
    stages = full.sections["stages"]
    assert stages.step_button.disabled and stages.run_button.disabled  # nothing left to run


def test_record_feedback_at_the_button_new_type_in_menu_checker_sees_failures(tmp_path):
    app = App(Controller(hand="humanlike", object="box"), Viewer(), html_dir=tmp_path)
    hand = app.controller.hand
    app.sections["record"].name_box.value = "my_hook"
    for n in range(1, 5):
        for finger in ("index", "middle", "ring", "little"):
            app.joint_sliders[f"{finger}_pip"].value = 1.2 + 0.05 * n
            app.joint_sliders[f"{finger}_dip"].value = 0.8 + 0.03 * n
        app.sections["record"].button.click()
        assert f"{n} of 3 recorded" in app.sections["record"].result.value or (
            n >= 3 and f"{n} recorded" in app.sections["record"].result.value), (
            app.sections["record"].result.value)
        menu = app.sections["grasp"].grasp_type
        assert "my_hook" in menu.options and menu.value == "my_hook"
    assert app.errors == [] and app.record_errors == []
    assert check_record_exercise(app, "my_hook").passed
    # a failed recording is shown at the button and fails the exercise
    app.sections["record"].name_box.value = "   "
    app.sections["record"].button.click()
    assert "graspviz-error" in app.sections["record"].message.value
    assert app.record_errors and not check_record_exercise(app, "my_hook").passed
    # the library alone (as before) still grades the postures
    assert check_record_exercise(app.controller.grasp_library, "my_hook").passed
    assert hand.name == "humanlike"


def test_a_cell_that_runs_the_pipeline_shows_in_the_panel(full):
    c = full.controller
    c.run()  # headless: no widget touched
    assert "&#9675; preshape" in full.sections["stages"].stage_view.value  # not yet refreshed...
    panel_module._refresh_live_apps()  # ...until the cell ends (IPython's post_run_cell)
    view = full.sections["stages"].stage_view.value
    assert "&#10003; preshape" in view and "next" not in view
    k = c.hand.q_index("index_mcp")
    assert full.joint_sliders["index_mcp"].value == pytest.approx(c.hand_q[k], abs=0.005)
    assert not full.sections["grasp"].synergy[0].disabled
    assert {"preshape/joints", "grasp_space/label"} <= set(full.viewer.last_scene.names())


def test_markers_go_when_the_hand_leaves_the_result(full):
    full.sections["stages"].step_button.click()
    assert "preshape/joints" in full.current_scene().names()
    full.joint_sliders["index_mcp"].value = 0.1
    scene = full.current_scene()
    assert not [n for n in scene.names() if n.startswith("preshape/")]
    assert scene.animation is None
    assert "the hand has moved since" in full.sections["stages"].stage_view.value


@pytest.mark.parametrize("kind", objects.OBJECT_TYPES)
def test_every_size_slider_end_is_a_valid_object(tmp_path, kind):
    app = App(Controller(object=kind), Viewer(), html_dir=tmp_path)
    section = app.sections["object"]
    for name, slider in section.sizes.items():
        for end in (slider.min, slider.max):
            section.sizes[name].value = end
            assert section.message.value == "", (kind, name, end, section.message.value)
            assert getattr(app.controller.object, name) == pytest.approx(end)
        section.sizes[name].value = (slider.min + slider.max) / 2
    labels = [s.description for s in section.sizes.values()]
    assert all(not lab.endswith("_") and "_" not in lab for lab in labels), labels


@pytest.mark.parametrize("kind", objects.OBJECT_TYPES)
def test_one_step_from_each_default_size_moves_the_object(tmp_path, kind):
    """Every default size lies on its slider's grid, so the first key a student presses
    (one step, as noUiSlider moves) is a move, not a snap the echo filter drops; and the
    readout shows the value, not a rounding of it (seed 000's 25.5 mm cylinder read
    0.025)."""
    app = App(Controller(object=kind), Viewer(), html_dir=tmp_path)
    section = app.sections["object"]
    for name, slider in section.sizes.items():
        default = getattr(app.controller.object, name)
        steps = (default - slider.min) / slider.step
        assert steps == pytest.approx(round(steps), abs=1e-6), (kind, name, default)
        assert float(format(default, slider.readout_format)) == pytest.approx(default), name
        up = slider.max > default + slider.step / 2
        slider.value = round(default + (slider.step if up else -slider.step), 6)
        assert getattr(app.controller.object, name) == pytest.approx(slider.value), (
            kind, name, default, slider.value)
        slider.value = default


def test_view_frames_what_is_drawn_on_model_and_object_changes(full):
    seq = full.viewer.camera["seq"]
    full.sections["model"].dropdown.value = "Alex (Psyonic hands)"
    cam = full.viewer.camera
    assert cam["seq"] > seq and full.viewer.frames()
    centre, r = np.asarray(cam["center"]), cam["radius"]
    pts = full.viewer.scene_points()
    assert np.all(np.linalg.norm(pts - centre, axis=1) <= r + 1e-9)
    full.sections["model"].dropdown.value = "human-like hand"
    small = full.viewer.camera["radius"]
    assert small < r  # a hand alone is framed closer than a humanoid
    seq = full.viewer.camera["seq"]
    full.sections["pose"].sliders["object_x"].value = 0.36
    full.sections["pose"].sliders["object_z"].value = 0.475  # issue 10: this object left the view
    assert full.viewer.frames() and full.viewer.camera["seq"] > seq
    seq = full.viewer.camera["seq"]
    full.reset_view_button.click()
    assert full.viewer.camera["seq"] == seq + 1


def test_record_refuses_a_built_in_name_and_the_unposed_hand_at_the_button(tmp_path):
    app = App(Controller(hand="humanlike", object="box"), Viewer(), html_dir=tmp_path)
    record = app.sections["record"]
    library = app.controller.grasp_library
    before = library.demonstrations("tripod").q.shape
    record.name_box.value = "mine"
    record.button.click()  # the hand as it starts: nothing posed yet
    assert "open posture" in record.message.value and "pose it" in record.message.value
    app.joint_sliders["index_pip"].value = 1.0
    record.name_box.value = "tripod"
    record.button.click()
    assert "built-in grasp type" in record.message.value and "my_tripod" in record.message.value
    assert library.demonstrations("tripod").q.shape == before  # the built-in type unchanged
    assert library.recorded("mine") is None and library.recorded("tripod") is None
    record.name_box.value = "my_tripod"
    record.button.click()
    assert "1 of 3 recorded" in record.result.value, record.result.value


def test_the_fingertip_table_is_in_the_palm_frame_as_the_exercise(tmp_path):
    # lesson 01's table: the hand's own fingertips (Hand.fingertips without a pose), not
    # the world's, wherever the hand is shown and for a robot at the end of its arm
    import re

    from graspviz.viz import LESSON_01

    app = App(Controller(), Viewer(), html_dir=tmp_path, sections=LESSON_01)
    table = app.sections["fingertips"]

    def shown() -> np.ndarray:
        cells = re.findall(r"<td style='text-align:right;padding:0 6px'>(-?[\d.]+)</td>",
                           table.view.value)
        return np.array(cells, dtype=float).reshape(-1, 3)

    c = app.controller
    assert "palm frame, mm" in table.view.value
    np.testing.assert_allclose(shown(), 1000 * c.hand.fingertips(c.hand_q), atol=0.051)
    assert np.abs(c.T_hand_to_world[:3, 3]).max() > 0.05  # the world is elsewhere
    app.sections["model"].dropdown.value = "Panda + Allegro"
    table.sync()
    np.testing.assert_allclose(shown(), 1000 * c.hand.fingertips(c.hand_q), atol=0.051)

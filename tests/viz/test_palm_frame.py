"""The palm frame the fingertip table is given in is drawn in the 3-D view: three bars
from the palm frame's origin along its x (red), y (green) and z (blue) axes, wherever the
hand or the arm puts the palm."""

from __future__ import annotations

import numpy as np
import pytest

from graspviz.controller import Controller
from graspviz.scene import COLORS, Scene
from graspviz.viz import LESSON_01, App, Viewer
from graspviz.viz.sections import PALM_AXES_LENGTH, PALM_FRAME_STATUS


def _world(item) -> np.ndarray:
    T = item.T_mesh_to_world
    return item.vertices @ T[:3, :3].T + T[:3, 3]


def test_axes_run_from_the_origin_along_each_axis_of_the_frame():
    c, s = np.cos(0.7), np.sin(0.7)  # a frame turned about z and moved
    T = np.array([[c, -s, 0, 0.1], [s, c, 0, -0.2], [0, 0, 1, 0.3], [0, 0, 0, 1.0]])
    scene = Scene()
    items = scene.add_axes("f", T, length=0.05, thickness=0.004)
    assert [i.name for i in items] == ["f/x", "f/y", "f/z"]
    assert [i.color for i in items] == [COLORS["red"], COLORS["green"], COLORS["blue"]]
    for k, item in enumerate(items):
        local = (_world(item) - T[:3, 3]) @ T[:3, :3]  # back in the frame
        # along axis k: from the origin to the length; across: the thickness, centred
        assert local[:, k].min() == pytest.approx(0.0, abs=1e-12)
        assert local[:, k].max() == pytest.approx(0.05)
        for j in {0, 1, 2} - {k}:
            assert local[:, j].min() == pytest.approx(-0.002)
            assert local[:, j].max() == pytest.approx(0.002)


@pytest.mark.parametrize("robot", [None, "panda+allegro"])
def test_lesson01_draws_the_palm_frame_of_its_fingertip_table(robot, tmp_path):
    controller = Controller(robot=robot)
    app = App(controller, Viewer(), html_dir=tmp_path, sections=LESSON_01)
    if robot is not None:  # an arm joint moved: the frame goes with the palm
        joints = app.sections["joints"]
        before = controller.T_hand_to_world.copy()
        name = controller.robot_model.arm_joint_names[1]
        joints.arm_rows[name].slider.value = joints.arm_rows[name].slider.value + 0.4
        assert np.abs(controller.T_hand_to_world - before).max() > 0.01
    scene = app.current_scene()
    T = controller.T_hand_to_world
    bars = {m.name: m for m in scene.meshes if m.name.startswith("palm_frame/")}
    assert sorted(bars) == ["palm_frame/x", "palm_frame/y", "palm_frame/z"]
    for k, axis in enumerate("xyz"):
        far = _world(bars[f"palm_frame/{axis}"])
        # the bar's far end lies at the frame's origin + length along its axis k
        tip = far[np.argmax(far @ T[:3, k])]
        assert np.linalg.norm(tip - (T[:3, 3] + PALM_AXES_LENGTH * T[:3, k])) < 0.003
    assert PALM_FRAME_STATUS in [label.text for label in scene.labels if label.corner]


def test_panels_without_the_table_draw_no_palm_frame(tmp_path):
    app = App(Controller(), Viewer(), html_dir=tmp_path, sections=("model", "object"))
    assert not [m for m in app.current_scene().meshes if m.name.startswith("palm_frame")]

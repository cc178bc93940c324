"""Lesson 03's two-hand view: labelled hands, framed at synergy 1 = -1 and +1, wide."""

from __future__ import annotations

import numpy as np
import pytest

from graspviz import robots
from graspviz.viz import framing


@pytest.fixture(scope="module")
def view():
    from graspviz.viz.lessons import SynergyComparison

    return SynergyComparison("surrounding")


def _inside(points: np.ndarray, camera: dict) -> bool:
    return framing.fits(points, camera)


def test_both_hands_are_labelled_in_3d(view):
    scene = view.viewer.last_scene
    labels = {lab.text: lab.position for lab in scene.labels}
    assert set(labels) == {"human-like hand", "Allegro hand"}
    # each label above its own hand: the human-like one on the left (smaller x)
    assert labels["human-like hand"][0] < labels["Allegro hand"][0]
    for name, text in (("humanlike", "human-like hand"), ("allegro", "Allegro hand")):
        # above the open hand: between its wrist and its fingertips, not at one end
        T = view.poses[name]
        tips = robots.load_hand(name).fingertips(robots.load_hand(name).q_open, T)
        span = np.vstack([T[:3, 3], tips])
        for k in (0, 1):
            lo, hi = span[:, k].min(), span[:, k].max()
            assert lo + 0.25 * (hi - lo) - 1e-9 <= labels[text][k] <= hi - 0.25 * (hi - lo) + 1e-9
        assert labels[text][2] > span[:, 2].max()


@pytest.mark.parametrize("grasp_type", ["surrounding", "tripod"])
def test_framed_with_synergy_1_at_both_ends(view, grasp_type):
    view.grasp_type.value = grasp_type
    camera = dict(view.viewer.camera)
    for end in (-1.0, 1.0, 0.0):
        view.sliders[0].value = end
        assert view.error_area.value == ""
        pts = view.viewer.scene_points(view.viewer.last_scene)
        assert _inside(pts, camera), (grasp_type, end)
        assert view.viewer.camera == camera  # the sliders do not move the camera
    # the framing is tight: it is the sphere round the two ends, not a huge one
    assert camera["radius"] < 0.4


def test_reset_view_frames_again_and_notes_do_not_narrow_the_view(view):
    view.viewer.camera = {}
    view.reset_view_button.click()
    assert view.viewer.camera["radius"] > 0
    controls = view.controls
    assert controls.layout.width == controls.layout.min_width  # a fixed column
    assert view.viewer.widget.layout.min_width == "560px"
    view.sliders[0].value = 1.0
    view.sliders[1].value = 1.0
    assert "human-like hand" in view.info.value and "Allegro hand" in view.info.value


def test_clipped_joints_are_named_in_words(view):
    # every slider at an end: some joint of some hand leaves its limits and is listed, by
    # its finger and role, never by a model name such as "joint_12.0"
    listed = ""
    for grasp_type in ("surrounding", "tripod", "lateral"):
        view.grasp_type.value = grasp_type
        for end in (1.0, -1.0):
            for s in view.sliders:
                s.value = end
            if "clipped at limits" in view.info.value:
                listed = view.info.value
    for s in view.sliders:
        s.value = 0.0
    assert "clipped at limits" in listed
    assert "joint_" not in listed and " · " in listed


def test_the_two_hands_never_overlap(view):
    # each hand's visual box over synergy 1 at both ends (the framing's range): the
    # human-like hand's reaches less far in x than where the Allegro hand's begins
    from graspviz.scene import Scene

    view.grasp_type.value = "surrounding"
    result = view._run()
    boxes = {}
    for name in ("humanlike", "allegro"):
        scene = Scene()
        for end, postures in result.ends.items():
            scene.add_robot(f"{name}/{end}", name, postures[name], view.poses[name])
        pts = view.viewer.scene_points(scene)
        boxes[name] = (pts[:, 0].min(), pts[:, 0].max())
    assert boxes["humanlike"][1] < boxes["allegro"][0] - 0.01, boxes

"""The "warp" stage through an unmodified controller: inputs, options, result, scene."""

import numpy as np
import pytest

from graspviz import Controller
from graspviz.errors import InputError
from graspviz.scene import COLORS, FINGER_COLORS
from graspviz.stages.warp import SOURCE_OFFSET, WarpStageResult
from graspviz.warping import reference_grasps


@pytest.fixture(scope="module")
def warped():
    ctrl = Controller(object="mug", object_x=0.05, object_yaw=0.4,
                      object_size={"radius": 0.044, "height": 0.1},
                      options={"warp": {"n_points": 400, "max_lines": 60}},
                      warp_grasp="hook")
    return ctrl, ctrl.run_stage("warp")


def test_the_stage_is_in_the_default_pipeline_for_mugs_only():
    ctrl = Controller()
    assert "warp" not in ctrl.stages  # a cylinder is no mug
    ctrl.set(object="mug")
    assert ctrl.stages == ["grasp_space", "warp"]
    assert ctrl.warp is None
    assert ctrl.inputs["warp_source"] == "source" and ctrl.inputs["warp_grasp"] == "surrounding"


def test_the_result_and_its_scene(warped):
    ctrl, result = warped
    assert isinstance(result, WarpStageResult) and ctrl.warp is result.warp
    w = result.warp
    assert len(w.source_points) == len(w.target_points) == 400
    assert result.fingers == reference_grasps("hook").fingers
    # the source mug is shown beside the target; the contacts come from its grasp
    target = ctrl.object
    assert np.allclose(result.T_source_display[:3, 3],
                       target.centre_of_mass - [SOURCE_OFFSET, 0.0, 0.0])
    assert np.allclose(result.source.signed_distance(result.source_contacts), 0.0, atol=1e-6)
    assert np.all(np.abs(target.signed_distance(result.contacts.points)) < 0.002)
    body, _handle = target.part_distances(result.contacts.points)
    assert np.all(np.abs(body) < 0.002)  # the hook's pads (through the handle) stay on the body
    scene = ctrl.scene()
    names = scene.names()
    for name in ("warp/source", "warp/source_hand", "warp/source_points", "warp/target_points",
                 "warp/correspondences", "warp/source_contacts", "warp/contacts"):
        assert name in names
    # Figure 4: a source point and its target partner share a colour; unassigned: grey
    src, tgt = scene.get("warp/source_points"), scene.get("warp/target_points")
    i, j = w.pairs.T
    assert np.allclose(src.colors[i], tgt.colors[j])
    assert np.allclose(src.colors[i], w.source_colors()[i])
    assert np.allclose(tgt.colors[w.unassigned_target], COLORS["grey"])
    assert np.allclose(src.colors[w.unassigned_source], COLORS["grey"])
    # a subset of the pairs as segments from source to target points
    lines = scene.get("warp/correspondences")
    assert len(lines.starts) == 60
    d_src = np.linalg.norm(lines.starts[:, None] - w.source_points[None], axis=2).min(axis=1)
    d_tgt = np.linalg.norm(lines.ends[:, None] - w.target_points[None], axis=2).min(axis=1)
    assert d_src.max() < 1e-12 and d_tgt.max() < 1e-12
    # warped contacts as large spheres in the fingers' colours
    contacts = scene.get("warp/contacts")
    assert contacts.size >= 0.01 > src.size
    assert np.allclose(contacts.colors, [FINGER_COLORS[f] for f in result.fingers])
    assert np.allclose(contacts.positions, result.contacts.points)


def test_changing_the_target_or_the_grasp_invalidates_the_warp(warped):
    ctrl, _ = warped
    ctrl.run_stage("warp")
    assert ctrl.set(object_size={"radius": 0.046, "height": 0.1}) == ["warp"]
    ctrl.run_stage("warp")
    assert ctrl.set(warp_grasp="tripod") == ["warp"]
    ctrl.run_stage("warp")
    assert ctrl.set(options={"warp": {"n_points": 300}}) == ["warp"]
    result = ctrl.run_stage("warp")
    assert len(result.warp.source_points) == 300


def test_another_grasp_type_maps_its_contacts_through_the_same_warp():
    """The correspondences depend on the two mugs and the options, not on the grasp: a
    new grasp type reuses the warp (the same object), and its contacts are those a fresh
    controller computes; a new mug or new options warp again."""
    ctrl = Controller(object="mug", options={"warp": {"n_points": 300}},
                      warp_grasp="hook")
    first = ctrl.run_stage("warp").warp
    ctrl.set(warp_grasp="tripod")
    result = ctrl.run_stage("warp")
    assert result.warp is first
    fresh = Controller(object="mug", options={"warp": {"n_points": 300}},
                       warp_grasp="tripod").run_stage("warp")
    assert fresh.warp is not first
    assert result.grasp_type == fresh.grasp_type == "tripod"
    assert np.array_equal(result.contacts.points, fresh.contacts.points)
    assert np.array_equal(result.contacts.normals, fresh.contacts.normals)
    ctrl.set(object_size={"radius": 0.046, "height": 0.1})
    assert ctrl.run_stage("warp").warp is not first
    ctrl.set(object_size={"radius": 0.04, "height": 0.095},
             options={"warp": {"n_points": 300, "seed": 1}})
    assert ctrl.run_stage("warp").warp is not first
    ctrl.set(options={"warp": {"n_points": 300, "seed": 0}})  # the first mug and options
    assert ctrl.run_stage("warp").warp is first


def test_another_source_mug_carries_the_reference_grasp_warped_onto_it():
    ctrl = Controller(object="mug", warp_source="big handle", warp_grasp="lateral",
                      options={"warp": {"n_points": 300}})
    result = ctrl.run_stage("warp")
    assert result.hand_q is None  # no hand pose on this mug: the grasp was warped onto it
    assert np.all(np.abs(result.source.signed_distance(result.source_contacts)) < 0.002)
    assert "warp/source_hand" not in ctrl.scene().names()


@pytest.mark.parametrize("inputs, match", [
    ({"warp_grasp": "pen"}, "warp_grasp must be one of"),
    ({"warp_source": "teapot"}, "warp_source must be one of"),
    ({"options": {"warp": {"n_points": 5}}}, r"warp.n_points must be an integer in \[10, 4000\]"),
    ({"options": {"warp": {"assignment": "greedy"}}}, "warp.assignment must be one of"),
    ({"options": {"warp": {"normal_constraint": 1}}}, "must be True or False"),
])
def test_bad_stage_inputs_and_options_are_named(inputs, match):
    ctrl = Controller(object="mug")
    with pytest.raises(InputError, match=match):
        ctrl.set(**inputs)

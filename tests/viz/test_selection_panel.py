"""Lesson 08's selection explorer, driven headless: move the object until the choice changes."""

import copy

import numpy as np
import pytest

from graspviz.controller import Controller


def _lesson08_controller() -> Controller:
    return Controller(robot="alex_psyonic", object="box", object_z=0.2, plan_grasps=True,
                      options={"hypotheses": {"spacing": 0.04}})


@pytest.fixture(scope="module")
def planned() -> Controller:
    """Lesson 08's controller with its hypotheses rated and a grasp selected; tests take a
    deep copy (the hypotheses are the expensive part, the same for every copy)."""
    c = _lesson08_controller()
    c.run_stage("select")
    return c


def test_moving_the_object_changes_the_selected_grasp_and_the_view_follows():
    from graspviz.viz.lessons import SelectionExplorer

    c = _lesson08_controller()  # fresh: the explorer runs the stages, as in the lesson
    view = SelectionExplorer(controller=c)
    assert view.error_area.value == "" and view.selection.found
    first = view.selection.rank

    def drawn_wrist():  # what a browser view would get for the selected grasp's marker
        view.viewer.flush()
        return {k: view.viewer.cache.get(k) for k in view.viewer.cache.keys()
                if k[1] == "/meshcat/select/wrist"}

    shown = drawn_wrist()
    assert shown
    ranks = []
    for x in np.round(np.arange(0.0, 0.61, 0.05), 2):
        view.x.value = float(x)
        ranks.append(view.selection.rank)
        assert c.inputs["object_x"] == pytest.approx(float(x))
    assert any(r != first for r in ranks)
    changed = next(k for k, r in enumerate(ranks) if r != first)
    assert view.history[changed + 1][3] == ranks[changed]
    view.x.value = float(np.round(np.arange(0.0, 0.61, 0.05), 2)[changed])
    if view.selection.found:
        assert drawn_wrist() != shown          # the 3-D view follows the new choice
    # the robot in the scene stands at the new selection
    s = view.selection
    if s.found:
        item = c.scene().get("robot")
        assert np.allclose(item.q, c.robot_model.with_hand_q(s.q, s.selected.q))
    view.criterion.value = "euclidean"
    assert c.ranking.criterion == "euclidean" and view.error_area.value == ""
    view.x.value = 0.0
    view.execute()
    assert view.error_area.value == "" and c.scene().animation is not None


def test_the_view_frames_the_object_and_its_hypotheses_not_the_humanoid(planned):
    from graspviz.viz import framing
    from graspviz.viz.lessons import SelectionExplorer
    from graspviz.viz.lessons.selection import figure3_part

    c = copy.deepcopy(planned)
    view = SelectionExplorer(controller=c)
    scene = c.scene()
    part = figure3_part(scene)
    assert not part.robots and not part.labels and part.meshes and part.lines
    cam = view.viewer.camera
    centre, radius = framing.bounding_sphere(view.viewer.scene_points(part))
    assert np.allclose(cam["center"], centre) and cam["radius"] == pytest.approx(radius)
    whole = framing.bounding_sphere(view.viewer.scene_points(scene))[1]
    assert radius < 0.5 * whole                 # the humanoid would shrink Figure 3
    # a small move keeps the student's camera; one that leaves the view frames again
    seq = cam["seq"]
    view.x.value = 0.02
    assert view.viewer.camera["seq"] == seq
    view.x.value = 0.6
    assert view.viewer.camera["seq"] == seq + 1 and view.viewer.frames(figure3_part(c.scene()))


def test_the_figure3_labels_are_status_lines_in_pipeline_order(planned):
    # the hypotheses', the rating's and the selection's one-line summaries are status
    # lines in the view's corner (never over the humanoid or the box), in pipeline order
    c = copy.deepcopy(planned)
    c.run_stage("select")
    labels = c.scene().labels
    assert [item.name for item in labels] == ["hypotheses/label", "rate/label",
                                              "select/label"]
    assert all(item.corner for item in labels)

"""Lesson 04's helpers: the plots draw, the exercise checker grades, the panel's sliders
redraw the correspondences headless (what the browser test will do with the mouse)."""

import numpy as np
import pytest
from matplotlib.figure import Figure

from graspviz import objects as O
from graspviz.exercises import ExerciseResult, check_normal_constraint_exercise
from graspviz.exercises.warping import NORMAL_EXERCISE, flipped_pairs
from graspviz.warping import SOURCE_MUG, mug_family, reference_grasps, warp


@pytest.fixture(scope="module")
def small_warp():
    return warp(SOURCE_MUG, O.Mug(radius=0.045), n_points=200)


def test_the_plots_draw(small_warp):
    from graspviz.plots import warping as plots

    w = small_warp
    grasp = reference_grasps("surrounding")
    c = w.map_contacts(grasp)
    free = warp(SOURCE_MUG, O.Mug(radius=0.045), n_points=200, normal_constraint=False)
    figures = [plots.figure4(w), plots.correspondences(w, max_lines=20),
               plots.contacts(w, grasp.contacts, c.points, grasp.fingers),
               plots.pair_angles({"with": w, "without": free}),
               plots.timings([250, 500], {"warp": [0.1, 0.2]}, target=(1000, 0.3))]
    for fig in figures:
        assert isinstance(fig, Figure)
        fig.canvas.draw()  # renders without error (Agg)
    assert len(figures[0].axes) == 6  # Figure 4: two rows, three coordinates
    assert "above 90" in figures[3].axes[0].get_legend().get_texts()[1].get_text()
    # lesson 04's histogram, under the exercise that asks for that count, leaves it out
    quiet = plots.pair_angles({"with": w, "without": free}, counts=False)
    assert [t.get_text() for t in quiet.axes[0].get_legend().get_texts()] == ["with", "without"]


def test_the_normal_constraint_checker_grades_and_names_mistakes():
    settings = NORMAL_EXERCISE
    target = mug_family()[settings["target"]]
    free = warp(SOURCE_MUG, target, n_points=settings["n_points"], seed=settings["seed"],
                normal_constraint=False)
    right = flipped_pairs(free)
    # independent count of pairs more than 90 degrees apart
    n = free.source_normals[free.pairs[:, 0]] @ free.T_source_to_target[:3, :3].T
    m = free.target_normals[free.pairs[:, 1]]
    assert right == int(np.sum(np.sum(n * m, axis=1) < 0)) > 0
    result = check_normal_constraint_exercise(right)
    assert isinstance(result, ExerciseResult) and result.passed
    assert result.value["with"] == 0 and result.value["pairs"] == len(free.pairs)
    assert not check_normal_constraint_exercise(None).answered
    assert "with* the constraint" in check_normal_constraint_exercise(0).summary
    assert "fraction" in check_normal_constraint_exercise(0.4).summary
    assert "every pair" in check_normal_constraint_exercise(len(free.pairs)).summary
    assert not check_normal_constraint_exercise(right + 1).passed
    assert not check_normal_constraint_exercise("many").passed  # never raises


def test_the_explorer_sliders_redraw_the_warp(recording_viewer):
    from graspviz.viz.lessons import WarpExplorer

    viewer = recording_viewer()
    panel = WarpExplorer(viewer=viewer, n_points=200)
    first = panel.result
    assert first is not None and "pairs" in panel.summary.value
    assert len(viewer.scenes) == 1 and "hand" not in viewer.scenes[0].names()
    lines = viewer.scenes[0].get("warp/correspondences")
    assert panel.controller.object.radius == pytest.approx(panel.radius.value / 1000)
    panel.radius.value = 46.0  # one slider move: the warp reruns and the view redraws
    assert len(viewer.scenes) == 2
    assert panel.controller.object.radius == pytest.approx(0.046)
    assert panel.result is not first
    moved = viewer.scenes[1].get("warp/correspondences")
    assert not np.allclose(moved.ends, lines.ends)  # the correspondences were redrawn
    partners = panel.result.warp.target_points[panel.result.warp.pairs[:, 1]]
    gap = np.linalg.norm(moved.ends[:, None] - partners[None], axis=2).min(axis=1)
    assert gap.max() < 1e-12  # each segment ends at a paired point of the new warp
    panel.height.value = 110.0
    panel.handle.value = 36.0
    mug = panel.controller.object
    assert (mug.height, mug.handle_radius) == pytest.approx((0.11, 0.036))
    panel.handle_shape.value = "square"
    assert panel.controller.object.handle_shape == "square"
    panel.n_points.value = 300
    assert len(panel.result.warp.source_points) == 300
    assert "normal constraint <b>on</b>" in panel.summary.value
    assert "<b>0</b> pairs more than 90° apart" in panel.summary.value  # what it forbids
    panel.normal_constraint.value = False
    assert panel.controller.options_for("warp")["normal_constraint"] is False
    flipped = int(np.sum(panel.result.warp.pair_angles > np.pi / 2))
    assert "normal constraint <b>off</b>" in panel.summary.value
    assert f"<b>{flipped}</b> pairs more than 90° apart" in panel.summary.value
    panel.grasp_type.value = "hook"
    assert panel.result.grasp_type == "hook"
    panel.height.value = 80.0
    drawn = len(viewer.scenes)
    panel.handle.value = 45.0  # too large for an 80 mm body: the engine says so
    assert "handle_radius" in panel.error_area.value and len(viewer.scenes) == drawn
    panel.handle.value = 30.0
    assert panel.error_area.value == "" and len(viewer.scenes) == drawn + 1

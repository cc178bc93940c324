"""Lesson 06's goal explorer (headless: a recording viewer stands in for Meshcat)."""

import numpy as np
import pytest


@pytest.fixture(scope="module")
def panel(recording_viewer):
    from graspviz.viz.lessons import GoalExplorer

    return GoalExplorer(viewer=recording_viewer(), n_points=200)


def test_the_panel_runs_the_goal_stage_and_draws(panel):
    assert panel.result is not None and "mean error" in panel.summary.value
    scene = panel.viewer.scenes[-1]
    assert "goal/fingertips" in scene.names() and scene.animation is not None
    assert panel.figure.value[:4] == b"\x89PNG"


def test_sliders_change_the_stage_options_and_the_plot_keeps_runs(panel):
    first = panel.result
    panel.damping.value = 100.0
    assert panel.controller.options_for("goal")["damping"] == pytest.approx(100.0)
    assert panel.result is not first and len(panel.runs) == 2
    panel.precisions[0].value = 1e2  # the thumb's contact counts less
    assert panel.controller.options_for("goal")["precision"]["thumb"] == pytest.approx(100.0)
    goal = panel.result.goal
    assert goal.fingers[0] == "thumb"
    panel.adaptive.value = False
    assert panel.controller.options_for("goal")["adaptive"] is False
    assert "the paper's fixed W" in panel.summary.value
    panel.grasp_type.value = "tripod"
    assert panel.result.grasp_type == "tripod"
    assert len(panel.runs) <= 4 and np.isfinite(panel.result.goal.mean_error)
    # each kept run is named by its grasp type and its damping, so a switch reads right
    last, *earlier = reversed(list(panel.runs))
    assert last.startswith("tripod, W=100 fixed")
    assert any(label.startswith("multi, ") and " adaptive" in label for label in earlier)


def test_per_finger_precisions_weight_the_contacts(panel):
    # a much lower precision on one contact lets its error grow relative to the others
    # (surrounding: four contacts, over-constrained; the tripod's three are met exactly)
    panel.grasp_type.value = "surrounding"
    c = panel.controller
    c.set(options={**c.inputs["options"],
                   "goal": {"precision": 1e4, "damping": 1.0, "adaptive": True}})
    even = c.run_stage("goal").goal
    c.set(options={**c.inputs["options"],
                   "goal": {"precision": {"middle": 1.0}, "damping": 1.0, "adaptive": True}})
    loose = c.run_stage("goal").goal
    k = loose.fingers.index("middle")
    assert loose.errors[k] > even.errors[k]


def test_latent_coordinates_at_their_bound_are_named_as_the_sliders_are():
    from graspviz.viz.lessons import goal as panel

    assert panel._at_bound((0, 1, 2, 3, 4)).startswith("g1, g2, g3, g4 and g5 sit at the edge")
    assert panel._at_bound((2,)).startswith("g3 sits at the edge")
    assert "[" not in panel._at_bound((0, 4))  # never a bare Python list

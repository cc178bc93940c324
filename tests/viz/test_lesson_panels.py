"""Lesson helpers: exercise checkers and the lesson-02 explorer, against independent references."""

import numpy as np
import pytest

from graspviz import preshape


def test_preshape_explorer_reruns_and_reports_unwrappable_radius():
    from graspviz.viz.lessons import PreshapeExplorer

    explorer = PreshapeExplorer()
    first = explorer.result
    assert first is not None and "optimum" in explorer.summary.value
    explorer.radius.value = 35.0
    assert explorer.result.radius == pytest.approx(0.035)
    assert explorer.result.x != first.x
    largest = preshape.largest_wrappable_radius()
    explorer.radius.value = 60.0  # beyond what the hand wraps
    assert "CannotWrapError" in explorer.error_area.value
    assert f"{1000 * largest:.1f}" in explorer.error_area.value
    explorer.radius.value = 30.0
    assert explorer.error_area.value == ""


def test_synergy_comparison_first_slider_closes_both_hands():
    from graspviz import synergies
    from graspviz.viz.lessons import SynergyComparison

    view = SynergyComparison("surrounding")
    view.sliders[0].value = -1.0
    opened = view.postures()
    view.sliders[0].value = 1.0
    closed = view.postures()
    for name, hand in view.hands.items():
        space = synergies.grasp_space("surrounding", name)
        assert np.allclose(view.latent(name)[0], space.latent_upper[0])
        flex = [i for i, j in enumerate(hand.joint_names)
                if j.endswith(("_mcp", "_pip", "joint_1.0", "joint_5.0", "joint_9.0"))]
        assert np.mean(closed[name][0][flex]) > np.mean(opened[name][0][flex]) + 0.2, name
    view.grasp_type.value = "tripod"
    assert view.error_area.value == ""
    assert "synthetic" in view.info.value

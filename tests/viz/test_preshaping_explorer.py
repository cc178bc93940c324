"""Lesson 02's preshape explorer: an error clears the old result; links touch the circle."""

from __future__ import annotations

import numpy as np
import pytest

from graspviz import preshape
from graspviz.plots import preshape as plots


def test_error_clears_the_previous_result():
    from graspviz.viz.lessons import PreshapeExplorer

    explorer = PreshapeExplorer()
    explorer.radius.value = 45.0
    assert explorer.result is not None and explorer.result.radius == pytest.approx(0.045)
    assert "45.0 mm" not in explorer.error_area.value and explorer.figure.value
    explorer.radius.value = 60.0  # beyond what the hand wraps
    assert "CannotWrapError" in explorer.error_area.value
    assert explorer.result is None
    assert explorer.summary.value == ""  # no x, alpha of the 45 mm result left
    assert explorer.figure.value == b"" and explorer.figure_box.children == ()
    explorer.radius.value = 30.0
    assert explorer.error_area.value == "" and explorer.figure_box.children == (explorer.figure,)
    assert explorer.result.radius == pytest.approx(0.030) and "optimum" in explorer.summary.value


def _capsule_gap(pts: np.ndarray, half: float, radius: float) -> float:
    """Smallest distance (m) from a 2-D capsule (segment pts[0]-pts[1], half-width half)
    to the circle of ``radius`` round the origin, by sampling the segment."""
    s = np.linspace(0.0, 1.0, 2001)[:, None]
    seg = pts[0] + s * (pts[1] - pts[0])
    return float(np.min(np.linalg.norm(seg, axis=1)) - half - radius)


@pytest.mark.parametrize("radius", [0.010, 0.0255, 0.045])
def test_touching_links_touch_the_circle_in_the_axis_view(radius):
    """At every radius, each finger's links, drawn as capsules of their thickness, touch
    the circle and never cross it (the drawing used to show centre lines only, r + t/2
    from the axis: at 10 mm they sat 3.5 to 12.5 mm off the circle); a joint that did not
    flex into contact sits at its 90 degree limit (drawn as a hollow square)."""
    res = preshape.optimize_power_grasp(radius)
    w = res.wrap
    touching = 0
    for k in range(4):
        gaps = [_capsule_gap(w.section[k, j:j + 2], w.bounds[k, j + 1] - radius, radius)
                for j in range(3)]
        assert min(gaps) > -1e-6, (k, gaps)  # no link inside the object
        if np.any(w.contact[k] == 1):  # a joint flexed until its chain touched
            touching += 1
            assert min(gaps) < 2e-5, (k, gaps)
        for j in np.flatnonzero(w.contact[k] == 0):
            assert w.joint_angles[k, j] == pytest.approx(np.pi / 2, abs=1e-6)
    assert touching == 4
    ax = plots.side_view(res).axes[0]
    assert len(ax.patches) == 1 + 4 * 3 * 2  # the object, a capsule (body, end) per link
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels[0] == f"object r = {1000 * radius:.1f} mm"
    assert ("joint at its flexion limit" in labels) == bool(np.any(w.contact == 0))

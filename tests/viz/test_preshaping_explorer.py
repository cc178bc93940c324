"""Lesson 02's preshape explorer: an error clears the old result; links touch the circle;
the browser drawing (:class:`PreshapeView`) is sent the result's own numbers, in mm."""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import pytest

from graspviz import preshape
from graspviz.plots import preshape as plots
from graspviz.viz.preshape_view import PreshapeView, view_data


def test_error_clears_the_previous_result():
    from graspviz.viz.lessons import PreshapeExplorer

    explorer = PreshapeExplorer()
    first = explorer.view.data["id"]
    explorer.radius.value = 45.0
    assert explorer.result is not None and explorer.result.radius == pytest.approx(0.045)
    assert explorer.view.data["radius_mm"] == pytest.approx(45.0) and explorer.view.drawn
    assert explorer.view.data["id"] == first + 1
    assert explorer.error_area.value == ""
    explorer.radius.value = 60.0  # beyond what the hand wraps
    assert "CannotWrapError" in explorer.error_area.value
    assert explorer.result is None
    assert explorer.summary.value == ""  # no x, alpha of the 45 mm result left
    # the drawing is cleared: nothing but the new update id, no number of the 45 mm result
    assert explorer.view.data == {"id": first + 2} and not explorer.view.drawn
    explorer.radius.value = 30.0
    assert explorer.error_area.value == "" and explorer.view.drawn
    assert explorer.view.data["radius_mm"] == pytest.approx(30.0)
    assert explorer.result.radius == pytest.approx(0.030) and "optimum" in explorer.summary.value


def test_every_control_redraws_with_its_value():
    from graspviz.viz.lessons import PreshapeExplorer

    explorer = PreshapeExplorer()
    explorer.inclination.value = 12.0
    explorer.palm.value = 30.0
    explorer.printed.value = True
    res = explorer.result
    params = replace(preshape.HandParams.table1(printed=True), palm_thickness=0.030)
    alone = preshape.optimize_power_grasp(0.0255, params, inclination=math.radians(12.0))
    assert np.degrees(res.inclination)[0] == pytest.approx(12.0)  # the index finger's
    assert res.params.palm_thickness == pytest.approx(0.030)
    assert res.objective == pytest.approx(alone.objective)
    assert (res.x, res.alpha) == pytest.approx((alone.x, alone.alpha))
    # the explorer checks the radius against the largest it wraps once per hand: the same
    # CannotWrapError as the engine's, for the hand of these sliders
    largest = preshape.largest_wrappable_radius(params)
    explorer.radius.value = math.ceil(1000 * largest / 0.5) * 0.5  # the first step above
    assert "CannotWrapError" in explorer.error_area.value and explorer.result is None
    with pytest.raises(preshape.CannotWrapError):
        preshape.optimize_power_grasp(explorer.radius.value / 1000, params)
    explorer.radius.value = math.floor(1000 * largest / 0.5) * 0.5  # the last step below
    assert explorer.result is not None and explorer.error_area.value == ""
    explorer.radius.value = 25.5
    res = explorer.result
    assert (res.x, res.alpha) == pytest.approx((alone.x, alone.alpha))
    data = explorer.view.data
    assert data["alpha_deg"] == pytest.approx(math.degrees(res.alpha), abs=1e-3)
    assert data["id"] == 7  # the first drawing and one per change


def _segment_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Distance (same unit as a, b) from the origin to segment a-b, closed form."""
    d = b - a
    t = np.clip(-(a @ d) / (d @ d), 0.0, 1.0)
    return float(np.linalg.norm(a + t * d))


@pytest.mark.parametrize("radius", [0.010, 0.0255, 0.045])
def test_view_data_is_the_result_in_mm(radius):
    """What the browser is sent: the result's joints in mm, and (exact reading) every joint
    sent in 3-D lies as far from the sent axis as in the sent section; each touching link,
    a capsule of the sent half width, touches the sent circle (never crosses it)."""
    res = preshape.optimize_power_grasp(radius)
    data = json.loads(json.dumps(view_data(res)))  # what the comm carries
    assert len(json.dumps(data)) < 4000  # a few kB per update, not a PNG
    assert data["radius_mm"] == pytest.approx(1000 * radius)
    assert data["titles"][0].startswith(f"r = {1000 * radius:.1f} mm: x = ")
    assert f"r = {1000 * radius:.1f} mm" in data["titles"][1]
    joints = np.array(data["joints"])
    section = np.array(data["section"])
    assert joints.shape == (4, 4, 3) and section.shape == (4, 4, 2)
    np.testing.assert_allclose(joints, 1000 * res.wrap.joints, atol=1e-3)
    np.testing.assert_allclose(data["cmc"], 1000 * res.wrap.cmc, atol=1e-3)
    e = np.array(data["axis_direction"])
    assert np.linalg.norm(e) == pytest.approx(1.0)
    rel = joints - np.array(data["axis_point"])
    to_axis = np.linalg.norm(rel - (rel @ e)[..., None] * e, axis=-1)
    np.testing.assert_allclose(to_axis, np.linalg.norm(section, axis=-1), atol=2e-3)
    half = np.array(data["half_width"])
    contact = np.array(data["contact"])
    for k in range(4):
        gaps = [_segment_distance(section[k, j], section[k, j + 1]) - half[k, j]
                - data["radius_mm"] for j in range(3)]
        assert min(gaps) > -2e-3, (k, gaps)  # mm: no link inside the object
        assert np.any(contact[k] == 1) and min(gaps) < 2e-2, (k, gaps)  # it touches
    assert data["wrapped"] == [bool(w) for w in res.wrapped]
    assert data["palm_y_mm"] == pytest.approx(1000 * res.wrap.section[0, 0, 1], abs=1e-3)
    other = res.minima[1]
    assert data["other"]["x_mm"] == pytest.approx(1000 * other.x, abs=1e-3)
    assert data["other"]["alpha_deg"] == pytest.approx(math.degrees(other.alpha), abs=1e-3)


def test_view_data_flags_a_finger_that_does_not_wrap():
    res = preshape.optimize_power_grasp(0.0255, preshape.HandParams.table1(printed=True))
    data = view_data(res)
    loose = [k for k in range(4) if not res.wrapped[k]]
    assert loose  # the printed t3 leaves the little finger short (lesson 02 shows it)
    for k in range(4):
        assert data["wrapped"][k] == (k not in loose)
        assert ("does not wrap" in data["labels"][k]) == (k in loose)
        # the label's "N° round" is the sweep sent, under the 90 degrees that wrap
        assert data["sweep_deg"][k] == pytest.approx(math.degrees(res.wrap.sweep[k]), abs=1e-3)
    assert any("does not wrap" in f for f in data["flags"])
    assert all(data["sweep_deg"][k] < 90 for k in loose)


def test_view_update_ids_count_up_and_clear_keeps_only_the_id():
    view = PreshapeView()
    res = preshape.optimize_power_grasp(0.03)
    assert view.show(res) == 1 and view.data["id"] == 1 and view.drawn
    assert view.clear() == 2 and view.data == {"id": 2} and not view.drawn
    assert view.show(res) == 3 and view.data["radius_mm"] == pytest.approx(30.0)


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


def test_figure_png_is_still_a_static_figure():
    from graspviz.viz.lessons.preshaping import figure_png

    png = figure_png(preshape.optimize_power_grasp(0.0255))
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000

"""Lesson 02's plots (graspviz.plots.preshape) and the preshape stage's scene: both minima
shown, and every finger that does not wrap drawn and labelled so."""

from __future__ import annotations

import math

import numpy as np
import pytest

from graspviz import preshape as ps
from graspviz.controller import Controller
from graspviz.plots import preshape as plots


@pytest.fixture(scope="module")
def small():
    """20 mm: the lower minimum leaves the little finger, the other the index, short."""
    return ps.optimize_power_grasp(0.02)


def _legend(ax) -> list[str]:
    return [t.get_text() for t in ax.get_legend().get_texts()]


def test_landscape_marks_both_minima_and_the_reading():
    res = ps.optimize_power_grasp(0.0255)
    ax = plots.landscape(res).axes[0]
    labels = _legend(ax)
    assert sum("lowest minimum" in t for t in labels) == 1
    assert sum("other minimum" in t for t in labels) == 1
    assert "exact reading" in ax.get_title()
    lowest = next(line for line in ax.get_lines() if line.get_label().startswith("lowest"))
    assert lowest.get_xdata()[0] == pytest.approx(1000 * res.x)
    assert lowest.get_ydata()[0] == pytest.approx(math.degrees(res.alpha))
    ylim = ax.get_ylim()  # the whole range of alpha, not the old +-45 degrees
    assert ylim[0] <= -89 and ylim[1] >= 89


def test_a_finger_that_does_not_wrap_is_drawn_and_labelled_so(small):
    low = small.minima[0]
    assert list(low.wrapped) == [True, True, True, False]
    for fig in (plots.joint_positions(low), plots.side_view(low)):
        ax = fig.axes[0]
        labels = _legend(ax)
        assert [t for t in labels if "does not wrap" in t] == [
            f"little (does not wrap: {math.degrees(low.wrap.sweep[3]):.0f}° round, needs > 90°)"]
        dashed = [line for line in ax.get_lines() if line.get_linestyle() == "--"]
        assert len(dashed) == 1  # the little finger's links
        assert tuple(dashed[0].get_color()[:3]) == plots.FIGURE4_COLORS["little"]
    wrapped = ps.optimize_power_grasp(0.0255)
    labels = _legend(plots.side_view(wrapped).axes[0])
    assert not any("does not wrap" in t for t in labels)


def test_side_view_draws_the_readings_own_plane():
    res = ps.optimize_power_grasp(0.0255, model="paper")
    ax = plots.side_view(res).axes[0]
    index = next(line for line in ax.get_lines() if line.get_label().startswith("index"))
    np.testing.assert_allclose(np.column_stack([index.get_xdata(), index.get_ydata()]),
                               1000 * res.wrap.section[0])
    assert "paper reading" in ax.get_title()


def test_alpha_profile_puts_each_readings_optimum_where_the_optimiser_does():
    ax = plots.alpha_profile(0.0255).axes[0]
    curves = {line.get_label(): line for line in ax.get_lines() if "reading" in line.get_label()}
    assert set(curves) == {"exact reading", "paper reading"}
    for model, line in curves.items():
        k = int(np.argmin(line.get_ydata()))
        res = ps.optimize_power_grasp(0.0255, model=model.split()[0])
        assert line.get_xdata()[k] == pytest.approx(math.degrees(res.alpha), abs=1.6)


def test_stage_marks_and_labels_each_finger_that_does_not_wrap():
    ctrl = Controller(object="cylinder", object_size={"radius": 0.02, "height": 0.12})
    result = ctrl.step()
    names = result.wrap.finger_names
    loose = [f for f, ok in zip(names, result.wrapped, strict=True) if not ok]
    assert "little" in loose  # as the planar model's lower minimum at 20 mm
    scene = ctrl.scene()
    marks = scene.get("preshape/not_wrapped")
    assert len(marks.positions) == len(loose)
    for f in loose:
        label = scene.get(f"preshape/not_wrapped/{f}")
        assert label.text.startswith(f"{f} does not wrap")
        assert label.corner  # a status line, never text over the hand
    assert "on a bound or kink" in scene.get("preshape/label").text
    # at 25.5 mm the four fingers wrap; the thumb, not in the objective, is cut by the
    # object at its open pose, and labelled so
    ok = Controller(object="cylinder", object_size={"radius": 0.0255, "height": 0.12})
    result = ok.step()
    thumb = result.wrap.finger_names.index("thumb")
    assert result.wrapped.sum() == 4 and result.wrap.penetrating[thumb]
    other = result.minima[1]  # the human diagonal: the thumb is not cut there
    assert other.human_diagonal and not other.wrap.penetrating[thumb]
    assert len(ok.scene().get("preshape/not_wrapped").positions) == 1
    assert ok.scene().get("preshape/not_wrapped/thumb").text.endswith("cuts through it")

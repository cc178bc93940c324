"""Lesson 02's printed tables (graspviz.plots.preshape_report) and its figure rows: the
numbers printed are the optimiser's, each finger's share sums to Eq. 1, and the 3-D hand's
Eq. 1 is the planar model's."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from graspviz import preshape as ps
from graspviz.objects import Cylinder
from graspviz.plots import preshape as plots
from graspviz.plots import preshape_report as report
from graspviz.robots import load_hand

NUMBER = r"(-?\d+\.\d+)"


@pytest.fixture(scope="module")
def table1():
    return ps.optimize_power_grasp(0.0255)


def test_minima_prints_each_minimum_s_own_numbers(table1):
    text = report.minima(table1)
    found = re.findall(rf"minimum: x = +{NUMBER} mm, alpha = +{NUMBER} deg, f = {NUMBER} m",
                       text)
    assert len(found) == len(table1.minima) == 2
    for (x, alpha, f), m in zip(found, table1.minima, strict=True):
        assert float(x) == pytest.approx(1000 * m.x, abs=0.006)
        assert float(alpha) == pytest.approx(math.degrees(m.alpha), abs=0.006)
        assert float(f) == pytest.approx(m.objective, abs=1e-6)
    assert text.splitlines()[0].startswith("lower minimum")
    assert table1.minima[1].grasp in text


def test_minima_flags_bounds_and_each_finger_that_does_not_wrap():
    small = ps.optimize_power_grasp(0.020)   # both minima leave a finger short
    lines = report.minima(small).splitlines()[::2]
    for line, m in zip(lines, small.minima, strict=True):
        loose = [f for f, ok in zip(ps.FINGER_NAMES, m.wrapped, strict=True) if not ok]
        assert loose and line.endswith("not wrapped: " + ", ".join(loose))
        assert ("ON A BOUND/KINK" in line) == bool(m.on_bound)


def test_human_diagonal_is_the_negative_alpha_minimum(table1):
    human = table1.human_diagonal_minimum
    text = report.human_diagonal(table1)
    x, alpha, pct = map(float, re.findall(NUMBER, text))
    assert alpha == pytest.approx(math.degrees(human.alpha), abs=0.006) and alpha < 0
    assert pct == pytest.approx(100 * (human.objective / table1.objective - 1), abs=6e-4)
    mirror_only = ps.optimize_power_grasp(0.0255, fix_alpha=0.5)
    assert all(m.alpha > 0 for m in mirror_only.minima or (mirror_only,))
    assert "no minimum with alpha < 0" in report.human_diagonal(mirror_only)


@pytest.mark.parametrize("model", ps.MODELS)
def test_finger_shares_sum_to_eq1(model):
    for alpha in (0.0, 0.3, -0.6):
        share = report.finger_share(0.02, alpha, 0.0255, model)
        assert share.shape == (4,)
        assert share.sum() == pytest.approx(1000 * ps.objective(0.02, alpha, 0.0255,
                                                                model=model), rel=1e-9)
    text = report.finger_shares(0.02, (0.0,), 0.0255, models=(model,))
    f = float(re.search(rf"f = {NUMBER}", text).group(1))
    assert f == pytest.approx(1000 * ps.objective(0.02, 0.0, 0.0255, model=model), abs=0.06)


def test_readings_by_radius_reports_a_radius_the_fingers_cannot_wrap():
    assert not ps.can_wrap(0.08)
    text = report.readings_by_radius((0.0255, 0.08), models=("exact",))
    assert text.count("r = ") == 2 and "r = 80.0 mm\n    the fingers cannot wrap it:" in text
    assert "Error" not in text  # said in words, not as an exception's name
    assert report.minima(ps.optimize_power_grasp(0.0255)) in text


def test_figure4_cases_are_the_optimiser_s_with_each_inclination():
    results = report.figure4_cases()
    assert len(results) == 4
    parallel = results["Figure 3: fingers parallel"]
    assert (parallel.x, parallel.alpha) == pytest.approx(
        (ps.optimize_power_grasp(0.0255).x, ps.optimize_power_grasp(0.0255).alpha))
    inclined = results["Figure 4: index at its MCP, −20°"]
    assert inclined.inclination[0] == pytest.approx(ps.FIGURE4_INCLINATION)
    assert report.cases(results).count("lower minimum") == 4
    fig = plots.figure4_grid(results)
    assert [ax.get_title() for ax in fig.axes] == list(results)
    assert all(ax.name == "3d" for ax in fig.axes)


def test_side_by_side_draws_one_panel_per_item(table1):
    fig = plots.side_by_side(plots.landscape, [table1, table1], size=(8, 3))
    assert len(fig.axes) >= 2 and fig.get_size_inches() == pytest.approx((8, 3))
    titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
    assert len(titles) == 2 and titles[0] == titles[1]


@pytest.fixture(scope="module")
def humanlike():
    return load_hand("humanlike")


def test_the_3d_human_like_hand_s_eq1_is_the_planar_one(humanlike):
    cylinder = Cylinder(radius=0.0255)
    gaps = report.planar_gap_3d(humanlike, cylinder, 0.0255, xs=[0.0, 0.025],
                                alphas=np.radians([-40.0, 10.0]))
    assert gaps.shape == (4,) and gaps.max() < 1e-6
    wrong = report.planar_gap_3d(humanlike, cylinder, 0.03, xs=[0.0], alphas=[0.0])
    assert wrong[0] > 1e-4  # a different cylinder in the planar model is seen


def test_thumb_closure_reads_the_3d_wrap(humanlike):
    res = ps.optimize_power_grasp_3d(humanlike, Cylinder(radius=0.0255))
    lines = report.thumb_closure(humanlike, res).splitlines()
    assert len(lines) == len(res.minima or (res,))
    w = (res.minima or (res,))[0].wrap
    i = humanlike.q_index("thumb_ip")
    shown = float(re.search(rf"thumb_ip {NUMBER}", lines[0]).group(1))
    assert shown == pytest.approx(math.degrees(w.q[i] - humanlike.q_open[i]), abs=0.06)
    assert f"cylinder through the thumb at rest: {bool(w.penetrating[0])}" in lines[0]
    text = report.minima(res)
    assert text.startswith("3-D lower minimum") and "objective = " in text

"""Lesson 05's printed tables (graspviz.plots.dmp_report): analytic cases (the short way
round from -170 to 170 degrees is 20 degrees, a stretched rollout), properties of the DMP
the tables show (more basis functions fit better, the offset left after t = tau), and the
reach summary on made-up numbers."""

from __future__ import annotations

import re
from types import SimpleNamespace

import numpy as np
import pytest

from graspviz import dmp
from graspviz.plots import dmp_report as report
from graspviz.synergies import grasp_space


@pytest.fixture(scope="module")
def demo():
    t = np.linspace(0.0, 1.0, 101)
    return t, (10 * t**3 - 15 * t**4 + 6 * t**5)[:, None]


def test_rms_of_known_differences():
    assert report.rms(np.array([3.0, -3.0]), np.zeros(2)) == 3.0
    assert report.rms(np.ones((4, 2)), np.ones((4, 2))) == 0.0


def test_reproduction_reaches_each_new_goal(demo):
    t, y = demo
    text = report.reproduction(dmp.DMP(1).fit(t, y), y, goals=(2.0, -0.5))
    lines = text.splitlines()
    assert len(lines) == 3 and float(re.search(r"error: (\S+)", lines[0]).group(1)) < 1e-2
    for line, goal in zip(lines[1:], ("+2.0", "-0.5"), strict=True):
        error, speed = map(float, re.findall(r"(\d\.\de[+-]\d+)", line))
        assert line.startswith(f"goal {goal}") and error < 0.05 and speed < 0.5


def test_more_basis_functions_fit_the_demonstration_better(demo):
    t, y = demo
    errors = report.basis_errors(t, y, n_basis=(5, 30), width_factors=(1.0,))
    assert errors.shape == (2, 1) and errors[1, 0] < errors[0, 0]
    table = report.basis_table(t, y, n_basis=(5, 30), width_factors=(1.0,))
    assert table.splitlines()[1] == f"N = 30: RMS error with width factor 1:  {errors[1, 0]:.1e}"


def test_a_longer_duration_is_the_same_movement_stretched(demo):
    t, y = demo
    one = dmp.DMP(1).fit(t, y)
    assert report.time_scaling(one, tau=2.0) == "tau = 2 is tau = 1 stretched: True"
    assert report.time_scaling(one, tau=3.0).endswith("True")


def test_after_t_tau_the_error_is_the_offset_the_forcing_term_leaves(demo):
    t, y = demo
    line = report.convergence(t, y, n_basis=(10,), goal=3.0)
    at_tau, at_3tau = map(float, re.findall(r"tau (\d\.\de[+-]\d+)", line))
    offset = float(re.search(r"= ([+-]\d\.\de[+-]\d+)\)", line).group(1))
    assert "at 3 tau" in line and at_tau < at_3tau
    assert at_3tau == pytest.approx(abs(offset), rel=0.05)


@pytest.fixture(scope="module")
def latent():
    demos = dmp.reach_demonstrations("tripod")
    return demos, dmp.LatentDMP(grasp_space("tripod", "allegro")).fit(demos)


def test_latent_summary_and_weighting(latent):
    demos, fitted = latent
    text = report.latent_summary(demos, fitted)
    assert f"{len(demos)} demonstrations" in text
    assert text.endswith("one canonical system for all: True")
    same = report.weighting_table(fitted, fitted, dims=2).splitlines()
    assert len(same) == 2 and all(line.endswith("means 0.000") for line in same)


def test_the_orientation_dmp_turns_the_short_way_round(latent, demo):
    _, fitted = latent
    t, y = demo
    text = report.orientation_turn(fitted, t, y, start_deg=-170, goal_deg=170)
    turn, sweep = map(float, re.findall(r"(\d+) degrees", text))
    assert turn == pytest.approx(20, abs=1) and sweep == pytest.approx(340, abs=1)
    assert text.endswith("all rotations: True")


def test_reach_summary_on_made_up_numbers():
    reach = SimpleNamespace(position_error=0.0012, rotation_error=np.radians(0.5),
                            max_tracking_error=0.004, q=np.array([[0.0, 1.0], [0.5, 1.5]]))
    result = SimpleNamespace(goal_source="goal from somewhere", reach=reach)
    model = SimpleNamespace(lowerPositionLimit=np.array([0.0, 1.0]),
                            upperPositionLimit=np.array([1.0, 1.5]))
    assert report.reach_summary(result, model) == (
        "goal from somewhere\nwrist at the grasp: 1.200 mm and 0.500 degrees from its goal; "
        "largest tracking error on the way 4.000 mm\nevery joint within its limits: True")
    model.upperPositionLimit = np.array([1.0, 1.4])
    assert report.reach_summary(result, model).endswith("limits: False")

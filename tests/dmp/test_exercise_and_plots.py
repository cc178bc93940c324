"""Lesson 05's checker (the forcing target) and plots."""

import matplotlib
import numpy as np
import pytest

from graspviz.dmp import DMP, LatentDMP, reach_demonstrations
from graspviz.exercises import FORCING_EXERCISE, check_forcing_target, forcing_exercise_demo
from graspviz.synergies import grasp_space

matplotlib.use("Agg")


def student_answer(tau_factor=True, divide=True, sign=-1.0):
    e = FORCING_EXERCISE
    t, y = forcing_exercise_demo()
    yd = np.gradient(y, t)
    ydd = np.gradient(yd, t)
    tau = e["tau"] if tau_factor else 1.0
    f = tau**2 * ydd - e["alpha_z"] * (e["beta_z"] * (e["goal"] - y) + sign * tau * yd)
    return f / (e["goal"] - e["y0"]) if divide else f


def test_a_right_answer_passes_with_plain_numpy_gradients():
    result = check_forcing_target(student_answer())
    assert result.passed and result.summary.startswith("Correct")


def test_the_reference_is_the_analytic_forcing_target():
    e = FORCING_EXERCISE
    t, y = forcing_exercise_demo()
    s = t / e["tau"]
    a = e["goal"] - e["y0"]
    yd = a * (30 * s**2 - 60 * s**3 + 30 * s**4)          # dy/ds
    ydd = a * (60 * s - 180 * s**2 + 120 * s**3)          # d2y/ds2
    exact = (ydd - 25.0 * (6.25 * (e["goal"] - y) - yd)) / a
    ref = check_forcing_target(None).value
    assert ref is None  # not answered: no value
    ref = check_forcing_target(exact).value
    assert np.allclose(ref[5:-5], exact[5:-5], atol=1e-2)
    assert check_forcing_target(exact).passed


@pytest.mark.parametrize("kwargs, hint", [
    ({"divide": False}, "divide by the amplitude"),
    ({"tau_factor": False}, "multiply ddy by tau"),
    ({"sign": 1.0}, "the damping term is - tau dy"),
])
def test_usual_mistakes_get_their_hint(kwargs, hint):
    result = check_forcing_target(student_answer(**kwargs))
    assert not result.passed and hint in result.summary


def test_bad_answers_never_raise():
    assert not check_forcing_target(None).answered
    assert "one value per sample" in check_forcing_target(np.zeros(3)).summary
    assert "array of numbers" in check_forcing_target("f").summary
    assert not check_forcing_target(np.zeros(FORCING_EXERCISE["n"])).passed


def test_plots_draw_what_they_say():
    from graspviz.plots import dmp as plots

    t = np.linspace(0.0, 1.0, 101)
    y = (10 * t**3 - 15 * t**4 + 6 * t**5)[:, None]
    dmp = DMP(1, n_basis=12).fit(t, y)
    fig = plots.forcing_and_basis(dmp, t, y)
    top, bottom = fig.axes
    assert len(bottom.lines) == 12
    assert np.allclose(top.lines[1].get_ydata(), dmp.forcing(dmp.forcing_target(t, y)[0])[:, 0])
    fig = plots.rollouts(t, y, [("goal 2", dmp.rollout(goal=[2.0]))])
    assert fig.axes[0].lines[1].get_ydata()[-1] == pytest.approx(2.0, abs=2e-3)
    ldmp = LatentDMP(grasp_space("tripod", "allegro")).fit(reach_demonstrations("tripod"))
    fig = plots.figure5(ldmp, max_demos=10)
    assert len(fig.axes) == 3
    red = fig.axes[0].lines[-2]
    assert np.allclose(red.get_ydata(), ldmp.shapes["latent"].mean[:, 0])

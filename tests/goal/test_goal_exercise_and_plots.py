"""Lesson 06's checker (one step of Eq. 8) and plots."""

import numpy as np
from matplotlib.figure import Figure

from graspviz.exercises import check_eq8_step, eq8_case
from graspviz.goal import LatentHand, estimate_goal
from graspviz.plots import goal as goal_plots
from graspviz.synergies import grasp_space


def test_the_right_step_passes_and_the_usual_mistakes_are_named():
    case = eq8_case()
    J, c, w, e = case["J"], case["c"], case["w"], case["e"]
    right = np.linalg.solve(J.T @ np.diag(c) @ J + np.diag(w), J.T @ np.diag(c) @ e)
    assert check_eq8_step(right).passed
    assert "sign" in check_eq8_step(-right).summary
    no_c = np.linalg.solve(J.T @ J + np.diag(w), J.T @ e)
    assert "C is missing" in check_eq8_step(no_c).summary
    inv_c = np.linalg.solve(J.T @ np.diag(1 / c) @ J + np.diag(w), J.T @ np.diag(1 / c) @ e)
    assert "inverted" in check_eq8_step(inv_c).summary
    no_w = np.linalg.solve(J.T @ np.diag(c) @ J, J.T @ np.diag(c) @ e)
    assert "W is missing" in check_eq8_step(no_w).summary
    assert not check_eq8_step(None).answered
    assert "shape" in check_eq8_step(np.zeros(3)).summary
    assert not check_eq8_step("abc").passed


def test_the_case_is_a_real_start_of_the_estimation(allegro):
    case = eq8_case()
    space = grasp_space("multi", "allegro")
    lh = LatentHand(allegro, space, range(4))
    tips, J = lh.fingertips_and_jacobian(case["y0"])
    assert np.allclose(J, case["J"])
    assert np.allclose(case["contacts"].reshape(-1) - tips.reshape(-1), case["e"])
    # the step of the checker is the optimiser's first step with fixed damping
    r = estimate_goal(allegro, space, case["contacts"], adaptive=False, max_iter=1,
                      restarts=0, weights=1.0, precisions=1e4)
    assert np.allclose(r.history[0], case["y0"])


def test_plots_return_figures(allegro):
    from graspviz.experiments import fingertip_error_table

    case = eq8_case()
    runs = {f"W={w:g}": estimate_goal(allegro, "multi", case["contacts"], weights=w,
                                      adaptive=False, max_iter=20, restarts=0)
            for w in (0.01, 1.0, 100.0)}
    fig = goal_plots.convergence(runs)
    assert isinstance(fig, Figure) and len(fig.axes[0].lines) == 6
    table = fingertip_error_table(n=1, seed=0, grasp_types=("multi", "tripod"))
    fig = goal_plots.table1(table, {"unbounded": table})
    assert isinstance(fig, Figure) and len(fig.axes[0].patches) == 6
    assert isinstance(goal_plots.finger_errors(table), Figure)

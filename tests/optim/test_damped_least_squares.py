"""Damped least squares against closed-form solutions."""

import numpy as np
import pytest

from graspviz.optim import damped_least_squares


def test_a_linear_system_is_solved_in_one_undamped_step():
    rng = np.random.default_rng(0)
    A = rng.normal(size=(4, 4))
    b = rng.normal(size=4)
    res = damped_least_squares(lambda x: (A @ x - b, A), np.zeros(4), damping=0.0, tol=1e-10)
    assert res.converged and res.iterations == 1
    assert np.allclose(res.x, np.linalg.solve(A, b))


def test_a_rank_deficient_system_undamped_takes_the_least_norm_step():
    """Undamped, ``J J^T`` is singular when two equations repeat: the step is the
    least-norm solution (the pseudo-inverse's), and the system is solved in one step."""
    rng = np.random.default_rng(1)
    row = rng.normal(size=3)
    A = np.vstack([row, row, rng.normal(size=3)])     # rank 2, three equations
    b = A @ rng.normal(size=3)                         # consistent
    res = damped_least_squares(lambda x: (A @ x - b, A), np.zeros(3), damping=0.0, tol=1e-10)
    assert res.converged and res.iterations == 1
    assert np.allclose(res.x, np.linalg.pinv(A) @ b)


def test_one_damped_step_is_the_damped_gauss_newton_formula():
    """``dx = -J^T (J J^T + lambda^2 I)^-1 r``, for a redundant system (2 equations, 5
    unknowns), against the same formula through the SVD."""
    rng = np.random.default_rng(2)
    J = rng.normal(size=(2, 5))
    b = rng.normal(size=2)
    lam = 0.3
    res = damped_least_squares(lambda x: (J @ x - b, J), np.zeros(5), damping=lam, tol=0.0,
                               max_iterations=1)
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    expected = Vt.T @ ((s / (s ** 2 + lam ** 2)) * (U.T @ b))   # -J^T (J J^T + l^2 I)^-1 r
    assert res.iterations == 1 and np.allclose(res.x, expected, rtol=1e-12, atol=1e-14)


def test_rosenbrock_residuals_converge_to_the_minimum():
    def r(x):
        return (np.array([10 * (x[1] - x[0] ** 2), 1 - x[0]]),
                np.array([[-20 * x[0], 10.0], [-1.0, 0.0]]))

    res = damped_least_squares(r, [-1.2, 1.0], damping=1e-3, tol=1e-12, max_iterations=50)
    assert res.converged and np.allclose(res.x, [1.0, 1.0])
    assert res.iterations <= 10
    assert res.norms[0] > res.norms[-1]


def test_two_link_arm_reaches_a_point_like_the_closed_form():
    l1, l2 = 0.4, 0.3
    target = np.array([0.45, 0.25])

    def r(q):
        a, b = q
        p = np.array([l1 * np.cos(a) + l2 * np.cos(a + b), l1 * np.sin(a) + l2 * np.sin(a + b)])
        J = np.array([[-l1 * np.sin(a) - l2 * np.sin(a + b), -l2 * np.sin(a + b)],
                      [l1 * np.cos(a) + l2 * np.cos(a + b), l2 * np.cos(a + b)]])
        return p - target, J

    res = damped_least_squares(r, [0.1, 0.5], damping=1e-4, tol=1e-10)
    c2 = (target @ target - l1 ** 2 - l2 ** 2) / (2 * l1 * l2)
    q2 = np.arccos(c2)  # elbow-down branch (q2 > 0), the one starting at q2 = 0.5 finds
    q1 = np.arctan2(target[1], target[0]) - np.arctan2(l2 * np.sin(q2), l1 + l2 * np.cos(q2))
    assert res.converged and np.allclose(res.x, [q1, q2], atol=1e-8)


def test_bounds_are_respected_and_an_out_of_reach_target_does_not_converge():
    A = np.eye(2)
    res = damped_least_squares(lambda x: (x - [2.0, -3.0], A), [0.0, 0.0], lower=-1.0,
                               upper=1.0, max_iterations=20)
    assert not res.converged and res.iterations == 20
    assert np.allclose(res.x, [1.0, -1.0])   # the nearest point of the box
    assert np.all(res.x <= 1.0) and np.all(res.x >= -1.0)


def test_damping_keeps_steps_finite_at_a_singularity():
    # r = [x0^2], J = [2 x0]: singular at 0; undamped steps halve x0, damped ones too but
    # stay finite from x0 = 0 exactly (no division by zero)
    res = damped_least_squares(lambda x: (np.array([x[0] ** 2 - 1e-12]), np.array([[2 * x[0]]])),
                               [0.0], damping=1e-3, max_iterations=3)
    assert np.all(np.isfinite(res.x))


def test_custom_integration_and_bad_arguments():
    seen = []

    def integrate(x, dx):
        seen.append(dx.copy())
        return x + dx

    damped_least_squares(lambda x: (x - 1.0, np.eye(1)), [0.0], integrate=integrate)
    assert seen
    with pytest.raises(ValueError, match="step"):
        damped_least_squares(lambda x: (x, np.eye(1)), [0.0], step=0.0)
    with pytest.raises(ValueError, match="lower must not exceed upper"):
        damped_least_squares(lambda x: (x, np.eye(1)), [0.0], lower=1.0, upper=0.0)

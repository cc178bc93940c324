"""The weighted form of graspviz.optim.damped_least_squares (seed 001's Eq. 8)."""

import numpy as np
from scipy.optimize import least_squares

from graspviz.optim import damped_least_squares


def test_weighted_undamped_step_is_the_weighted_least_squares_solution():
    rng = np.random.default_rng(1)
    A = rng.normal(size=(7, 3))
    b = rng.normal(size=7)
    c = rng.uniform(0.5, 4.0, size=7)
    res = damped_least_squares(lambda x: (A @ x - b, A), np.zeros(3), precisions=c,
                               damping_weights=np.zeros(3), tol=0.0, step_tol=1e-12,
                               max_iterations=3)
    expected = np.linalg.solve(A.T @ (c[:, None] * A), A.T @ (c * b))
    assert np.allclose(res.x, expected)
    assert res.converged  # the over-constrained residual is not zero: the step is


def test_weighted_form_with_unit_weights_equals_the_plain_step():
    rng = np.random.default_rng(2)
    A = rng.normal(size=(5, 5))
    b = rng.normal(size=5)
    plain = damped_least_squares(lambda x: (A @ x - b, A), np.zeros(5), damping=0.3,
                                 max_iterations=1)
    weighted = damped_least_squares(lambda x: (A @ x - b, A), np.zeros(5), damping=0.3,
                                    precisions=np.ones(5), max_iterations=1)
    assert np.allclose(plain.x, weighted.x)


def test_adaptive_damping_never_increases_the_weighted_cost_and_records_the_path():
    def r(x):
        return (np.array([10 * (x[1] - x[0] ** 2), 1 - x[0], 0.1 * x[1]]),
                np.array([[-20 * x[0], 10.0], [-1.0, 0.0], [0.0, 0.1]]))

    res = damped_least_squares(r, [-1.2, 1.0], damping_weights=np.ones(2), precisions=1.0,
                               adaptive=True, tol=0.0, step_tol=1e-10, record=True,
                               max_iterations=200)
    costs = np.array([np.sum(r(x)[0] ** 2) for x in res.path])
    assert np.all(np.diff(costs) <= 1e-15)
    assert res.converged and res.path.shape == (res.iterations + 1, 2)
    ref = least_squares(lambda x: r(x)[0], [-1.2, 1.0], jac=lambda x: r(x)[1], xtol=1e-14,
                        ftol=1e-14, gtol=1e-14)
    assert np.allclose(res.x, ref.x, atol=1e-6)  # the minimum of the over-constrained problem


def test_a_bound_that_the_step_pushes_against_is_held():
    A = np.eye(2)
    res = damped_least_squares(lambda x: (x - [2.0, 0.5], A), [0.0, 0.0], lower=-1.0,
                               upper=1.0, precisions=1.0, damping_weights=0.0, tol=1e-12,
                               step_tol=1e-12, max_iterations=10)
    assert np.allclose(res.x, [1.0, 0.5])

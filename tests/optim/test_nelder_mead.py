"""Tests of graspviz.optim.nelder_mead: Nelder-Mead exactly as MATLAB's fminsearch.

Independent references: MathWorks' fminsearch figures and scipy's Nelder-Mead, step for
step (on Rosenbrock and on seed 000's objective, which is not smooth everywhere).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize, rosen

from graspviz.optim import nelder_mead
from graspviz.preshape import objective


def test_nelder_mead_reproduces_mathworks_rosenbrock_figures():
    res = nelder_mead(rosen, [-1.2, 1.0])
    # MathWorks' fminsearch documentation: x = (1.0000, 1.0000), fval = 8.1777e-10;
    # references.md: x = (1.000022, 1.000042), 85 iterations, 159 evaluations in scipy.
    assert res.fun == pytest.approx(8.177661e-10, rel=1e-5)
    np.testing.assert_allclose(res.x, [1.000022, 1.000042], atol=1e-6)
    assert (res.nit, res.nfev) == (85, 159)
    assert res.success


@pytest.mark.parametrize(
    "fun, x0",
    [
        (rosen, [-1.2, 1.0]),
        (rosen, [0.0, 0.0]),  # zero coordinates: the 0.00025 initial steps
        (lambda v: objective(v[0], v[1], 0.0255), [0.0, 0.0]),
        (lambda v: objective(v[0], v[1], 0.035), [0.01, 0.2]),
    ],
)
def test_nelder_mead_matches_scipy_step_for_step(fun, x0):
    ours = nelder_mead(fun, x0)
    ref = minimize(fun, x0, method="Nelder-Mead", options={"xatol": 1e-4, "fatol": 1e-4})
    np.testing.assert_array_equal(ours.x, ref.x)
    assert ours.fun == ref.fun
    assert (ours.nit, ours.nfev) == (ref.nit, ref.nfev)
    np.testing.assert_array_equal(ours.history.simplices[-1], ref.final_simplex[0])


def test_initial_step_is_scipys_initial_simplex():
    x0, step = np.array([0.01, -0.4]), np.array([0.005, 0.1])

    def fun(v):
        return objective(v[0], v[1], 0.0255)

    ours = nelder_mead(fun, x0, initial_step=step)
    simplex = np.array([x0, x0 + [step[0], 0.0], x0 + [0.0, step[1]]])
    ref = minimize(fun, x0, method="Nelder-Mead",
                   options={"xatol": 1e-4, "fatol": 1e-4, "initial_simplex": simplex})
    np.testing.assert_array_equal(ours.x, ref.x)
    assert (ours.nit, ours.nfev) == (ref.nit, ref.nfev)
    np.testing.assert_array_equal(np.sort(ours.history.simplices[0], axis=0),
                                  np.sort(simplex, axis=0))
    with pytest.raises(ValueError, match="initial_step"):
        nelder_mead(fun, x0, initial_step=[0.0, 0.1])
    with pytest.raises(ValueError, match="maxiter"):
        nelder_mead(fun, x0, maxiter=0)

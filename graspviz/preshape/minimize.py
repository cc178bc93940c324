"""Nelder-Mead over ``(x, alpha)`` of the paper's planar model, for inputs already checked.

Seed 000 minimises Eq. 1 with MATLAB's ``fminsearch``; :func:`minimize_planar` runs
:func:`graspviz.optim.nelder_mead` (the same method) on
:func:`graspviz.preshape.planar.bounded_objective` and packs the optimum into a
:class:`PreshapeResult` (metres, radians). It checks nothing: its callers do,
:func:`graspviz.preshape.optimize_power_grasp` (which also refuses a cylinder the hand cannot
wrap) and :func:`graspviz.preshape.can_wrap` (which needs the optimum to decide that).
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence

import numpy as np

from graspviz.optim import NelderMeadHistory, nelder_mead

from .params import HandParams
from .planar import bounded_objective, objective_unchecked, wrap_hand
from .result import PreshapeConvergenceWarning, PreshapeResult

__all__ = ["minimize_planar"]


def minimize_planar(
    radius: float,
    params: HandParams,
    gammas: np.ndarray,
    start: np.ndarray,
    object_position: Sequence[float],
    alpha_max: float,
    fix_alpha: float | None,
    maxiter: int | None,
) -> PreshapeResult:
    """Minimise Eq. 1 over ``(x, alpha)``, or over ``x`` alone at ``alpha = fix_alpha``.

    Parameters
    ----------
    radius : float
        Cylinder radius, m, already checked (> 0, finite).
    params : HandParams
        Hand geometry.
    gammas : ndarray, shape (4,)
        Finger inclinations, rad, as :func:`graspviz.preshape.params.finger_inclinations`
        returns them.
    start : ndarray, shape (2,) or (1,)
        Starting ``(x [m], alpha [rad])``, or ``(x,)`` when ``fix_alpha`` is given.
    object_position : sequence of 3 floats
        Object centre of rotation, paper's CMC frame, m.
    alpha_max : float
        ``|alpha|`` bound of the penalty, rad, in ``[0, pi/2)``.
    fix_alpha : float or None
        Keep ``alpha`` at this value, rad (a 1-D Nelder-Mead over ``x``).
    maxiter : int or None
        Nelder-Mead iteration limit (default ``200 n`` as fminsearch).

    Returns
    -------
    PreshapeResult
        With a :class:`PreshapeConvergenceWarning` issued (pointing at the caller's caller)
        when Nelder-Mead stopped at a limit.
    """
    if fix_alpha is None:

        def f(v: np.ndarray) -> float:
            return bounded_objective(
                v[0], v[1], radius, params, gammas, object_position, alpha_max
            )

    else:
        a_fixed = fix_alpha

        def f(v: np.ndarray) -> float:
            return objective_unchecked(v[0], a_fixed, radius, params, gammas, object_position)

    res = nelder_mead(f, start, maxiter=maxiter)
    if fix_alpha is not None:  # report the history as (x, alpha) pairs all the same
        h = res.history
        sims = np.concatenate([h.simplices, np.full(h.simplices.shape, fix_alpha)], axis=2)
        res.history = NelderMeadHistory(sims, h.values, h.steps)
        res.x = np.array([res.x[0], fix_alpha])
    if not res.success:
        warnings.warn(
            f"optimize_power_grasp did not converge: {res.message}",
            PreshapeConvergenceWarning,
            stacklevel=3,
        )
    x_opt, a_opt = float(res.x[0]), float(np.clip(res.x[1], -alpha_max, alpha_max))
    if fix_alpha is not None:
        a_opt = fix_alpha
    wrap = wrap_hand(x_opt, a_opt, radius, params, gammas, object_position)
    return PreshapeResult(
        x=x_opt, alpha=a_opt,
        objective=objective_unchecked(x_opt, a_opt, radius, params, gammas, object_position),
        joints=wrap.joints, joint_angles=wrap.joint_angles, history=res.history,
        n_evaluations=res.nfev,
        n_iterations=res.nit, converged=res.success, message=res.message, radius=radius,
        inclination=gammas, wrap=wrap, params=params,
    )


"""The paper's optimisation: the power-grasp preshape of the planar model (seed 000, Sec. 3).

:func:`optimize_power_grasp` minimises Eq. 1 of the paper's planar model
(:mod:`graspviz.preshape.planar`) over the hand's position ``x`` (m) and the axis
inclination ``alpha`` (rad) with Nelder-Mead as MATLAB's ``fminsearch``
(:func:`graspviz.preshape.minimize.minimize_planar`), after checking its inputs and that the
hand can wrap the cylinder at all (:mod:`graspviz.preshape.wrappable`). It is the planar
solver only; a Pinocchio hand in 3-D is :func:`graspviz.preshape.optimize_power_grasp_3d`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from graspviz.errors import CannotWrapError

from .minimize import minimize_planar
from .params import (
    ALPHA_MAX,
    DEFAULT_ALPHA0,
    PAPER_OBJECT_POSITION,
    HandParams,
    check_radius,
    finger_inclinations,
)
from .result import PreshapeResult
from .wrappable import largest_wrappable_radius

__all__ = ["optimize_power_grasp"]


def optimize_power_grasp(
    radius: float = 0.0255,
    params: HandParams | None = None,
    inclination: float | Sequence[float] | np.ndarray = 0.0,
    x0: Sequence[float] | np.ndarray | None = None,
    *,
    object_position: Sequence[float] = PAPER_OBJECT_POSITION,
    alpha_max: float = ALPHA_MAX,
    fix_alpha: float | None = None,
    check_wrap: bool = True,
    maxiter: int | None = None,
) -> PreshapeResult:
    """Minimise Eq. 1 over ``(x, alpha)`` with Nelder-Mead as ``fminsearch`` (seed 000).

    Parameters
    ----------
    radius : float
        Cylinder radius, m (Table 1: 0.0255).
    params : HandParams, optional
        Hand geometry; default :meth:`HandParams.table1`.
    inclination : float or array_like, shape (4,)
        Finger inclinations, rad (a float inclines the index; Figure 4: 20 degrees).
    x0 : array_like, shape (2,), optional
        Starting ``(x [m], alpha [rad])``; default ``(0, -pi/8)``: the hand's initial position
        and a diagonal grasp half-way to ``-alpha_max`` (the axis from the hypothenar towards
        the index). ``alpha = 0`` is a saddle of Eq. 1 (symmetric fingers), on which
        Nelder-Mead from ``(0, 0)`` can stall.
    object_position : sequence of 3 floats
        Object centre of rotation, paper's CMC frame, m.
    alpha_max : float
        ``|alpha|`` is kept within ``alpha_max``, rad (default 45 degrees), by a linear penalty
        of 1 m/rad outside it (Eq. 1 keeps falling as the fingers turn along the axis, which
        is no power grasp; see :mod:`graspviz.preshape.params`).
    fix_alpha : float, optional
        Keep ``alpha`` at this value, rad, and optimise ``x`` only (a 1-D Nelder-Mead); e.g.
        ``0`` for fingers perpendicular to the axis (Figure 1a).
    check_wrap : bool
        Raise :class:`CannotWrapError` if the hand cannot wrap this radius.
    maxiter : int, optional
        Nelder-Mead iteration limit (default ``200 n`` as fminsearch).

    Returns
    -------
    PreshapeResult
        ``converged`` is ``False`` (and a :class:`PreshapeConvergenceWarning` is issued) when
        the optimiser hit its limits.

    Raises
    ------
    ValueError
        Non-positive or non-finite radius (an :class:`graspviz.errors.InputError`),
        non-finite ``x0``, bad inclination.
    CannotWrapError
        The cylinder is larger than :func:`largest_wrappable_radius`.
    """
    params = HandParams.table1() if params is None else params
    radius = check_radius(radius)
    gammas = finger_inclinations(inclination)
    n_var = 2 if fix_alpha is None else 1
    if x0 is None:
        start = np.array([0.0, DEFAULT_ALPHA0][:n_var])
    else:
        start = np.asarray(x0, dtype=float).ravel()
    if start.shape != (n_var,) or not np.all(np.isfinite(start)):
        what = "2 finite values (x [m], alpha [rad])" if n_var == 2 else "1 finite x [m]"
        raise ValueError(f"x0 must be {what}, got {x0}")
    alpha_max = float(alpha_max)
    if not 0.0 <= alpha_max < math.pi / 2:
        raise ValueError(f"alpha_max must be in [0, pi/2) rad, got {alpha_max}")
    if fix_alpha is not None:
        fix_alpha = float(fix_alpha)
        if not abs(fix_alpha) < math.pi / 2:
            raise ValueError(f"fix_alpha must be finite in (-pi/2, pi/2) rad, got {fix_alpha}")
    if check_wrap:
        largest = largest_wrappable_radius(params)
        if radius > largest:
            raise CannotWrapError(radius, largest)
    return minimize_planar(radius, params, gammas, start, object_position, alpha_max,
                           fix_alpha, maxiter)

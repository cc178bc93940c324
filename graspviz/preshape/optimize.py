"""The paper's optimisation: the power-grasp preshape of the planar model (seed 000, Sec. 3).

:func:`optimize_power_grasp` minimises Eq. 1 of the paper's planar model
(:mod:`graspviz.preshape.planar`, in either reading of :mod:`graspviz.preshape.models`) over
the hand's position ``x`` (m) and the axis inclination ``alpha`` (rad). By default it searches
both basins of Eq. 1 (:mod:`graspviz.preshape.search`) and returns the lower minimum, with
every minimum it found in ``result.minima``; given a start ``x0`` it runs one Nelder-Mead as
MATLAB's ``fminsearch`` from there, as the paper does. It checks every input first, and that
the hand can wrap the cylinder at all (:mod:`graspviz.preshape.wrappable`). It is the planar
solver only; a Pinocchio hand in 3-D is :func:`graspviz.preshape.optimize_power_grasp_3d`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from graspviz._checks import check_int, check_real
from graspviz.errors import CannotWrapError, InputError

from .minimize import minimize_planar
from .params import PAPER_OBJECT_POSITION, HandParams
from .planar import PlanarProblem
from .result import PreshapeResult
from .wrappable import largest_wrappable_radius

__all__ = ["check_alpha_max", "check_bool", "check_maxiter", "check_start",
           "optimize_power_grasp"]


def check_alpha_max(alpha_max: float | None) -> float | None:
    """``alpha_max`` as a float in ``(0, pi/2)`` rad, or None (else an ``InputError``)."""
    if alpha_max is None:
        return None
    value = check_real("alpha_max", alpha_max, low=0.0, high=math.pi / 2, unit="rad",
                       low_open=True)
    if value >= math.pi / 2:
        raise InputError(f"alpha_max must be in (0, pi/2) rad, got {alpha_max!r}",
                         "alpha_max", alpha_max)
    return value


def check_bool(name: str, value: object) -> bool:
    """``value`` if it is a bool (numpy's too), else an ``InputError`` naming ``name``."""
    if not isinstance(value, bool | np.bool_):
        raise InputError(f"{name} must be True or False, got {value!r}", name, value)
    return bool(value)


def check_maxiter(maxiter: int | None) -> int | None:
    """``maxiter`` as an int >= 1, or None (else an ``InputError``)."""
    return None if maxiter is None else check_int("maxiter", maxiter, low=1, high=10**6)


def check_start(x0: Sequence[float] | np.ndarray | None, n_var: int) -> np.ndarray | None:
    """``x0`` as a float array of shape ``(n_var,)``, finite, or None."""
    if x0 is None:
        return None
    what = "2 finite values (x [m], alpha [rad])" if n_var == 2 else "1 finite x [m]"
    try:
        start = np.asarray(x0, dtype=float).ravel()
    except (TypeError, ValueError):
        raise InputError(f"x0 must be {what}, got {x0!r}", "x0", x0) from None
    if start.shape != (n_var,) or not np.all(np.isfinite(start)) or np.any(abs(start) > 10):
        raise InputError(f"x0 must be {what} within 10 m / 10 rad, got {x0!r}", "x0", x0)
    return start


def optimize_power_grasp(
    radius: float = 0.0255,
    params: HandParams | None = None,
    inclination: float | Sequence[float] | np.ndarray = 0.0,
    x0: Sequence[float] | np.ndarray | None = None,
    *,
    object_position: Sequence[float] = PAPER_OBJECT_POSITION,
    alpha_max: float | None = None,
    fix_alpha: float | None = None,
    check_wrap: bool = True,
    maxiter: int | None = None,
    mcp_inclination: float | Sequence[float] | np.ndarray = 0.0,
    model: str = "exact",
) -> PreshapeResult:
    """Minimise Eq. 1 over ``(x, alpha)`` (seed 000): both basins, the lower one returned.

    Parameters
    ----------
    radius : float
        Cylinder radius, m, in ``(0, 1]`` (Table 1: 0.0255).
    params : HandParams, optional
        Hand geometry; default :meth:`HandParams.table1`.
    inclination : float or array_like, shape (4,)
        Finger inclinations at the MCP, rad (a float inclines the index), ``|.| < 80°``.
    x0 : array_like, shape (2,), optional
        A start ``(x [m], alpha [rad])`` (``(x,)`` with ``fix_alpha``): then one Nelder-Mead
        run as ``fminsearch`` from there (the paper's procedure), which finds one basin.
        Default: search both basins of Eq. 1 from a grid of seeds
        (:mod:`graspviz.preshape.search`).
    object_position : sequence of 3 floats
        Object centre of rotation, paper's CMC frame, m.
    alpha_max : float, optional
        Keep ``|alpha| <= alpha_max`` (rad, in ``(0, pi/2)``) by a linear penalty outside.
        Default: no bound but the range where every finger can wrap (``|alpha| <= 89.5°``).
        A result on the bound says so (``on_bound``).
    fix_alpha : float, optional
        Keep ``alpha`` at this value, rad, and optimise ``x`` only; e.g. ``0`` for fingers
        perpendicular to the axis (Figure 1a).
    check_wrap : bool
        Raise :class:`CannotWrapError` if the hand cannot wrap this radius.
    maxiter : int, optional
        Iteration limit of every Nelder-Mead run (default ``200 n`` as fminsearch).
    mcp_inclination : float or array_like, shape (4,)
        Inclinations of the CMC-MCP links at the CMC, rad (a float: the index), the paper's
        "MCP joints inclined with respect to the wrist CMC joint".
    model : str
        ``"exact"`` (default, graspviz's geometry) or ``"paper"`` (the paper's printed
        terms), see :mod:`graspviz.preshape.models`.

    Returns
    -------
    PreshapeResult
        The lower minimum; ``minima`` holds every minimum found, lowest first, ``on_bound``
        and ``bound_reason`` say whether it lies on a bound or a kink, ``wrapped`` which
        fingers wrap, ``human_diagonal`` whether it is the human grasp. ``converged`` is
        ``False`` (and a :class:`PreshapeConvergenceWarning` is issued) when a run hit its
        limits.

    Raises
    ------
    ValueError
        Any input out of its range (an :class:`graspviz.errors.InputError` naming it).
    CannotWrapError
        The cylinder is larger than :func:`largest_wrappable_radius`.
    """
    problem = PlanarProblem.checked(radius, params, inclination, object_position,
                                    mcp_inclination, model)
    if fix_alpha is not None:
        fix_alpha = check_real("fix_alpha", fix_alpha, unit="rad")
        lo, hi = problem.alpha_domain()
        if not lo < fix_alpha < hi:
            raise InputError(f"fix_alpha must be in ({lo:.4f}, {hi:.4f}) rad, where every "
                             f"finger crosses the axis, got {fix_alpha!r}", "fix_alpha",
                             fix_alpha)
    start = check_start(x0, 2 if fix_alpha is None else 1)
    alpha_max = check_alpha_max(alpha_max)
    maxiter = check_maxiter(maxiter)
    if check_bool("check_wrap", check_wrap):
        largest = largest_wrappable_radius(problem.params, model=problem.model)
        if problem.radius > largest:
            raise CannotWrapError(problem.radius, largest)
    return minimize_planar(problem, start, alpha_max, fix_alpha, maxiter)

"""Can the hand wrap a cylinder of this radius? (seed 000, beyond the paper).

The paper optimises one cylinder (Table 1: r = 25.5 mm); a student soon asks for a thicker
one, which four fingers of 45 + 25 + 23 mm cannot get round. This module judges it for the
paper's planar model (:func:`can_wrap`) and finds the largest radius that wraps
(:func:`largest_wrappable_radius`, m), which :func:`graspviz.preshape.optimize_power_grasp`
uses to refuse larger cylinders with a :class:`graspviz.errors.CannotWrapError`.

"Can the hand wrap it?"
    A cylinder counts as wrapped when every fingertip has passed the side of the cylinder,
    i.e. it is beyond the plane through the axis parallel to the palm (its angular sweep
    around the axis from the palm contact exceeds 90 degrees), so the fingers can press the
    object back into the palm. :func:`can_wrap` judges it for fingers perpendicular to the
    axis (they reach furthest round) at the best ``x``; :func:`largest_wrappable_radius`
    finds the largest such radius by bisection; larger cylinders raise
    :class:`~graspviz.errors.CannotWrapError`. Every result also carries ``wrap.wrapped`` at
    its optimum.
"""

from __future__ import annotations

import numpy as np

from .minimize import minimize_planar
from .params import ALPHA_MAX, PAPER_OBJECT_POSITION, HandParams, check_radius, finger_inclinations

__all__ = ["can_wrap", "largest_wrappable_radius"]


def can_wrap(radius: float, params: HandParams | None = None) -> bool:
    """Whether the hand wraps a cylinder of this radius.

    Judged for the grasp that reaches furthest round, fingers perpendicular to the axis
    (``alpha = 0``, no inclination; inclining a finger shortens its projection) at the ``x``
    that minimises Eq. 1: wrapped when every fingertip is past the cylinder's side (its
    sweep from the palm contact exceeds 90 degrees), so the fingers can press the object
    back into the palm, and no link penetrates.
    """
    params = HandParams.table1() if params is None else params
    # what optimize_power_grasp(radius, params, fix_alpha=0.0, check_wrap=False) runs
    res = minimize_planar(check_radius(radius), params, finger_inclinations(0.0),
                          np.array([0.0]), PAPER_OBJECT_POSITION, ALPHA_MAX, 0.0, None)
    return res.wrap.wrapped


def largest_wrappable_radius(
    params: HandParams | None = None, lo: float = 0.01, hi: float = 0.2, tol: float = 1e-5
) -> float:
    """Largest cylinder radius the hand wraps (see :func:`can_wrap`), m, by bisection.

    Parameters
    ----------
    params : HandParams, optional
        Hand geometry; default Table 1.
    lo, hi : float
        Bracket, m: the hand must wrap ``lo`` and not ``hi``.
    tol : float
        Bracket width at which to stop, m.

    The result is cached per process, keyed by every geometric parameter *and* the
    bracket and tolerance (a result found with another bracket is another answer), so it
    does not depend on which calls came first.
    """
    params = HandParams.table1() if params is None else params
    lo, hi, tol = float(lo), float(hi), float(tol)
    key = (*_params_key(params), lo, hi, tol)
    if key in _LARGEST_CACHE:
        return _LARGEST_CACHE[key]
    if not can_wrap(lo, params):
        raise ValueError(f"the hand does not wrap even radius lo = {lo} m")
    if can_wrap(hi, params):
        _LARGEST_CACHE[key] = hi
        return hi
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if can_wrap(mid, params):
            lo = mid
        else:
            hi = mid
    _LARGEST_CACHE[key] = lo
    return lo


_LARGEST_CACHE: dict[tuple, float] = {}


def _params_key(params: HandParams) -> tuple:
    return (
        params.palm_length, params.palm_thickness, *params.link_lengths.tolist(),
        *params.link_thickness.tolist(), *params.mcp_positions.ravel().tolist(),
        *params.flexion_upper.tolist(),
    )

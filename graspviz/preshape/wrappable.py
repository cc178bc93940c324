"""Can the hand wrap a cylinder of this radius? (seed 000, beyond the paper).

The paper optimises one cylinder (Table 1: r = 25.5 mm); a student soon asks for a thicker
one, which four fingers of 45 + 25 + 23 mm cannot get round. This module judges it for the
paper's planar model (:func:`can_wrap`, either reading) and finds the largest radius that
wraps (:func:`largest_wrappable_radius`, m), which
:func:`graspviz.preshape.optimize_power_grasp` uses to refuse larger cylinders with a
:class:`graspviz.errors.CannotWrapError`.

"Can the hand wrap it?"
    A finger wraps when its fingertip has passed the side of the cylinder, i.e. it is
    beyond the plane through the axis parallel to the palm (its angular sweep around the
    axis from the palm contact exceeds 90 degrees), so the fingers can press the object back
    into the palm. :func:`can_wrap` judges the grasp that reaches furthest round, fingers
    perpendicular to the axis (``alpha = 0``, no inclination), at the ``x`` that minimises
    Eq. 1: the hand wraps when every finger does. :func:`largest_wrappable_radius` finds the
    largest such radius by bisection. A cylinder the hand can wrap may still be grasped with
    a finger that does not wrap at the optimum (a diagonal grasp shortens the fingers'
    reach): every result says so per finger (``result.wrapped``).
"""

from __future__ import annotations

import math

from graspviz._checks import check_real
from graspviz.errors import InputError

from .minimize import minimize_planar
from .models import check_model
from .params import RADIUS_MAX, HandParams
from .planar import PlanarProblem

__all__ = ["can_wrap", "largest_wrappable_radius", "wrap_shortfall"]

#: A finger wraps when its sweep round the axis from its palm contact exceeds this (degrees).
WRAP_SWEEP_DEG = 90.0

#: Smallest bisection tolerance, m (a nanometre: far below any physical meaning).
_TOL_MIN = 1e-9


def wrap_shortfall(sweep: float) -> str:
    """How far round a finger that does not wrap got, in words, from its ``sweep`` (rad)
    round the axis from its palm contact: ``"40° round, needs > 90°"``. A negative sweep
    (the tip still behind the palm contact, on the side the fingers come from) is named
    so rather than shown as a negative angle round."""
    deg = math.degrees(float(sweep))
    if deg < 0:
        return (f"its tip stays {-deg:.0f}° behind its palm contact, needs > "
                f"{WRAP_SWEEP_DEG:.0f}° round")
    return f"{deg:.0f}° round, needs > {WRAP_SWEEP_DEG:.0f}°"


def can_wrap(radius: float, params: HandParams | None = None, *, model: str = "exact") -> bool:
    """Whether the hand wraps a cylinder of this radius (m), in reading ``model``.

    Judged for the grasp that reaches furthest round, fingers perpendicular to the axis
    (``alpha = 0``, no inclination; inclining a finger shortens its projection) at the ``x``
    that minimises Eq. 1: wrapped when every fingertip is past the cylinder's side (its
    sweep from the palm contact exceeds 90 degrees) and no link penetrates.
    """
    problem = PlanarProblem.checked(radius, params, model=model)
    # what optimize_power_grasp(radius, params, fix_alpha=0.0, check_wrap=False) runs
    res = minimize_planar(problem, None, None, 0.0, None, caller="can_wrap")
    return res.wrap.wrapped


def largest_wrappable_radius(
    params: HandParams | None = None, lo: float = 0.01, hi: float = 0.2, tol: float = 1e-5,
    *, model: str = "exact",
) -> float:
    """Largest cylinder radius the hand wraps (see :func:`can_wrap`), m, by bisection.

    Parameters
    ----------
    params : HandParams, optional
        Hand geometry; default Table 1.
    lo, hi : float
        Bracket, m, ``0 < lo < hi <= 1``: the hand must wrap ``lo``; if it wraps ``hi``,
        ``hi`` is returned.
    tol : float
        Bracket width at which to stop, m, in ``[1e-9, hi - lo]``.
    model : str
        ``"exact"`` or ``"paper"`` (:mod:`graspviz.preshape.models`).

    The result is cached per process, keyed by every geometric parameter, the reading *and*
    the bracket and tolerance (a result found with another bracket is another answer), so it
    does not depend on which calls came first.
    """
    params = HandParams.table1() if params is None else params
    model = check_model(model)
    lo = check_real("lo", lo, low=0.0, high=RADIUS_MAX, unit="m", low_open=True)
    hi = check_real("hi", hi, low=0.0, high=RADIUS_MAX, unit="m", low_open=True)
    if not lo < hi:
        raise InputError(f"the bracket must have lo < hi, got lo = {lo} m, hi = {hi} m",
                         "hi", hi)
    tol = check_real("tol", tol, low=_TOL_MIN, high=hi - lo, unit="m")
    key = (*_params_key(params), model, lo, hi, tol)
    if key in _LARGEST_CACHE:
        return _LARGEST_CACHE[key]
    if not can_wrap(lo, params, model=model):
        raise InputError(f"the hand does not wrap even radius lo = {lo} m", "lo", lo)
    if can_wrap(hi, params, model=model):
        _LARGEST_CACHE[key] = hi
        return hi
    for _ in range(math.ceil(math.log2((hi - lo) / tol)) + 1):  # bounded: never hangs
        if hi - lo <= tol:
            break
        mid = 0.5 * (lo + hi)
        if can_wrap(mid, params, model=model):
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

"""The search over ``(x, alpha)`` of the paper's planar model, for inputs already checked.

Seed 000 minimises Eq. 1 with MATLAB's ``fminsearch`` from one start. :func:`minimize_planar`
searches both basins of Eq. 1 (:func:`graspviz.preshape.search.search_minima`), or runs one
``fminsearch`` from a given start, on a :class:`~graspviz.preshape.planar.PlanarProblem` and
packs every minimum into a :class:`PreshapeResult` (metres, radians), lowest first.
:func:`alpha_range` is the range of ``alpha`` searched and what bounds it. Nothing here
checks inputs: its callers do, :func:`graspviz.preshape.optimize_power_grasp` (which also
refuses a cylinder the hand cannot wrap) and :func:`graspviz.preshape.can_wrap`.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import replace

import numpy as np

from .params import ALPHA_DOMAIN, FINGER_NAMES
from .planar import PlanarProblem
from .result import PreshapeConvergenceWarning, PreshapeResult
from .search import AlphaRange, FoundMinimum, search_minima, single_run

__all__ = ["alpha_range", "minimize_planar"]

#: Margin kept from an axis along a finger, rad (90 - 89.5 degrees).
_MARGIN = math.pi / 2 - ALPHA_DOMAIN


def alpha_range(domain: tuple[float, float], alpha_max: float | None) -> AlphaRange:
    """The closed range of ``alpha`` searched, rad: the open ``domain`` where every finger can
    wrap, less 0.5 degree at each end, within ``+-ALPHA_DOMAIN`` and ``+-alpha_max``."""
    lo, hi = max(domain[0] + _MARGIN, -ALPHA_DOMAIN), min(domain[1] - _MARGIN, ALPHA_DOMAIN)
    edge = ("the edge of the range searched (alpha within 0.5 deg of putting a finger along "
            "the axis, where no finger wraps)")
    lo_reason = hi_reason = edge
    if alpha_max is not None:
        bound = (f"the bound |alpha| <= alpha_max = {math.degrees(alpha_max):.2f} deg set by "
                 f"the caller: Eq. 1 still falls beyond it, so this is no minimum of Eq. 1")
        if -alpha_max >= lo:
            lo, lo_reason = -alpha_max, bound
        if alpha_max <= hi:
            hi, hi_reason = alpha_max, bound
    return AlphaRange(lo, hi, lo_reason, hi_reason)


def _at_limit(problem: PlanarProblem, wrap) -> str:
    """The joints at their flexion limit, e.g. "index MCP, little PIP" (or "")."""
    names = ("MCP", "PIP", "DIP")
    upper = problem.params.flexion_upper
    hits = [f"{finger} {names[j]}" for i, finger in enumerate(FINGER_NAMES) for j in range(3)
            if abs(wrap.joint_angles[i, j] - upper[j]) < 1e-6]
    return ", ".join(hits)


def _pack(problem: PlanarProblem, m: FoundMinimum) -> PreshapeResult:
    wrap = problem.wrap(m.x, m.alpha)
    if m.on_bound and "kink" in m.bound_reason:
        at_limit = _at_limit(problem, wrap)
        if at_limit:
            m = replace(m, bound_reason=f"{m.bound_reason} (here: {at_limit} at its "
                                        f"flexion limit)")
    return PreshapeResult(
        x=m.x, alpha=m.alpha, objective=m.value, joints=wrap.joints,
        joint_angles=wrap.joint_angles, history=m.history, n_evaluations=m.n_evaluations,
        n_iterations=m.n_iterations, converged=m.converged, message=m.message,
        radius=problem.radius, inclination=problem.gammas, wrap=wrap, params=problem.params,
        on_bound=m.on_bound, bound_reason=m.bound_reason, wrapped=wrap.finger_wrapped,
        model=problem.model, mcp_inclination=problem.betas,
        object_position=problem.object_position,
    )


def minimize_planar(
    problem: PlanarProblem,
    start: np.ndarray | None,
    alpha_max: float | None,
    fix_alpha: float | None,
    maxiter: int | None,
    caller: str = "optimize_power_grasp",
) -> PreshapeResult:
    """Minimise Eq. 1 of ``problem`` over ``(x, alpha)``, or over ``x`` at ``fix_alpha``.

    Parameters
    ----------
    problem : PlanarProblem
        The checked planar problem (radius, hand, inclinations, reading).
    start : ndarray, shape (2,) or (1,), or None
        ``None``: search both basins (:mod:`graspviz.preshape.search`). Otherwise one
        Nelder-Mead run as fminsearch from ``(x [m], alpha [rad])`` (``(x,)`` with
        ``fix_alpha``), the paper's procedure.
    alpha_max : float or None
        A bound ``|alpha| <= alpha_max`` (rad) the caller set, or None.
    fix_alpha : float or None
        Keep ``alpha`` at this value, rad.
    maxiter : int or None
        Iteration limit of every Nelder-Mead run (default ``200 n`` as fminsearch).
    caller : str
        Named in the convergence warning.

    Returns
    -------
    PreshapeResult
        The lowest minimum, with every minimum in ``minima`` (lowest first) and
        ``n_evaluations`` counting the whole search. A :class:`PreshapeConvergenceWarning`
        is issued (pointing at the caller's caller) when a run stopped at a limit.
    """
    rng = alpha_range(problem.alpha_domain(), alpha_max)
    if start is None:
        mcp = problem.mcp
        x_ref = problem.object_position[0] - float(mcp[1, 0])  # middle MCP over the axis
        y_mean = float(np.mean(mcp[:, 1]))  # relative to the CMC, at the object's y
        found, total = search_minima(problem.objective, rng, x_ref, y_mean, fix_alpha, maxiter)
    else:
        found = [single_run(problem.objective, rng, start, fix_alpha, maxiter)]
        total = found[0].n_evaluations
    minima = tuple(_pack(problem, m) for m in found)
    if not all(m.converged for m in minima):
        bad = next(m for m in minima if not m.converged)
        warnings.warn(f"{caller} did not converge: {bad.message}", PreshapeConvergenceWarning,
                      stacklevel=3)
    return replace(minima[0], n_evaluations=total, minima=minima)

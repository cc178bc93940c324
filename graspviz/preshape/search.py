"""Both basins of Eq. 1: a seeded Nelder-Mead in each half of ``alpha``, bounds and kinks told.

Eq. 1 has two mirror basins, ``alpha < 0`` and ``alpha > 0`` (seed 000 gives one start to
``fminsearch``, which finds one of them). :func:`search_minima` finds the lowest point of
each half for any objective ``f(x [m], alpha [rad]) -> m`` (the planar model's and the 3-D
hands'), and says of each whether it lies on a bound or where the objective is not smooth.
Used by :func:`graspviz.preshape.optimize_power_grasp` and
:func:`graspviz.preshape.optimize_power_grasp_3d`.

How each half is searched
    1. Seeds: a coarse grid over the half, ``alpha`` at 10, 30, 50, 70 and 90 % of its
       width and, for each, ``x`` at -30, -10, +10 and +30 mm from the point where the middle
       finger's MCP is over the axis, shifted by ``y_mean tan(alpha)`` (``y_mean``: the MCPs'
       mean lateral position, so that the mean MCP stays over the axis as it tilts): 20
       evaluations per half.
    2. Nelder-Mead as ``fminsearch`` (:func:`graspviz.optim.nelder_mead`: ``xatol = fatol =
       1e-4``) from the best seed, with an initial simplex of 5 mm and half the seeds'
       ``alpha`` spacing, so that it can leave the seed's cell. The run is kept in its half:
       past ``alpha = 0`` (and past the range's ends) the objective is continued by a linear
       penalty (slope :data:`~graspviz.preshape.params.ALPHA_PENALTY`), so Nelder-Mead stays
       unconstrained. A run that ends at ``alpha = 0`` found no minimum inside its half and
       is dropped, unless both halves end there (then ``alpha = 0`` is the minimum).
    3. If the point lies on a bound or a kink (below), where Nelder-Mead stalls and the
       valleys of Eq. 1 at small radii are kinked: restarts from the point it stopped at,
       with fminsearch's own initial simplex, until a restart improves the value by less
       than 1e-9 m (at most 2), and one more start from the next best seed, keeping the
       lower. A smooth minimum needs neither.
    With ``alpha`` fixed, the four seeds in ``x`` at that ``alpha``, then Nelder-Mead over
    ``x`` with its restarts. A test checks every minimum against a fine grid of its half,
    for radii of 10-60 mm in both readings (within 0.01 %).

What a minimum says about itself (``on_bound``, ``bound_reason``)
    * On a bound: its ``alpha`` is within 2e-4 rad (Nelder-Mead's tolerance is 1e-4) of a
      bound of the search, one the caller set with ``alpha_max`` or the edge of the range
      where every finger can wrap; it is then moved onto the bound. The objective still
      falls beyond the bound: this is no minimum of Eq. 1.
    * At a kink: the objective is not smooth there. Along ``x`` and along ``alpha`` (a kink
      line crosses one of them; steps ``h = 2 mm`` and ``2e-3 rad``) the second
      difference ``D(h) = f(p + h v) + f(p - h v) - 2 f(p)`` of a smooth function shrinks as
      ``h²``; across a kink it shrinks as ``h``. A kink is reported when
      ``D(h/4) > D(h)/8`` (halfway, on a log scale, between the two) with ``D(h) > 1e-10`` m
      (for an objective with a sampled contact, which scatters by about 1e-6 m, with a
      margin for that scatter).
      Nelder-Mead may stop short on a kink, and a student should know the optimum is a
      corner of the landscape (a joint switching between touching and its limit).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from graspviz.optim import NelderMeadHistory, NelderMeadResult, nelder_mead

from .params import ALPHA_PENALTY

__all__ = ["AlphaRange", "FoundMinimum", "kink_reason", "search_minima", "single_run"]

#: Seeds per half: fractions of the half's width in alpha, x offsets (m) from the reference.
_ALPHA_FRACTIONS = (0.1, 0.3, 0.5, 0.7, 0.9)
_X_OFFSETS = (-0.03, -0.01, 0.01, 0.03)
#: Initial simplex of the run from the best seed: x step (m) and fraction of the alpha spacing.
_X_STEP, _ALPHA_STEP = 0.005, 0.5
#: Further starts per half, from the next best seeds, when a run ends on a kink or a bound.
_KINK_STARTS = 1
#: Restarts after the first run, and the improvement (m) below which they stop.
_MAX_RESTARTS, _RESTART_GAIN = 2, 1e-9
#: Kink test: steps (m, rad) and thresholds.
_KINK_STEP = (2e-3, 2e-3)
_KINK_MIN = 1e-10
#: Distance (rad) from a bound within which a minimum lies on it (Nelder-Mead's xatol is
#: 1e-4): it is then moved onto the bound.
_ON_BOUND = 2e-4


@dataclass(frozen=True)
class AlphaRange:
    """The range of ``alpha`` searched, rad, and what each end is (for ``bound_reason``)."""

    lo: float
    hi: float
    lo_reason: str
    hi_reason: str


@dataclass
class FoundMinimum:
    """One minimum of the search: ``(x [m], alpha [rad])``, the objective there (m), every
    simplex of its Nelder-Mead runs, their counts and what the point is."""

    x: float
    alpha: float
    value: float
    history: NelderMeadHistory
    n_evaluations: int
    n_iterations: int
    converged: bool
    message: str
    on_bound: bool
    bound_reason: str


def _penalised(fun: Callable[[float, float], float], rng: AlphaRange
               ) -> Callable[[np.ndarray], float]:
    lo, hi = rng.lo, rng.hi

    def g(v: np.ndarray) -> float:
        x, a = float(v[0]), float(v[1])
        if a < lo:
            return fun(x, lo) + ALPHA_PENALTY * (lo - a)
        if a > hi:
            return fun(x, hi) + ALPHA_PENALTY * (a - hi)
        return fun(x, a)

    return g


def _join(runs: list[NelderMeadResult]) -> NelderMeadHistory:
    """One history of consecutive runs; each restart's first simplex is marked "restart"."""
    sims = [runs[0].history.simplices]
    vals = [runs[0].history.values]
    steps = list(runs[0].history.steps)
    for r in runs[1:]:
        sims.append(r.history.simplices)
        vals.append(r.history.values)
        steps += ["restart", *r.history.steps]
    return NelderMeadHistory(np.concatenate(sims), np.concatenate(vals), steps)


def kink_reason(fun: Callable[[float, float], float], x: float, alpha: float,
                fixed_alpha: bool = False, noise: float = 0.0) -> str:
    """Why ``(x [m], alpha [rad])`` is a kink of ``fun`` (see the module notes), or ``""``.

    ``noise`` (m): how much ``fun`` scatters from point to point (a sampled contact makes it
    a staircase); a kink then also needs ``D(h) > 50 noise`` and ``D(h/4) - 4 noise >
    D(h)/8``.
    """
    hx, ha = _KINK_STEP
    # a kink line crosses the x or the alpha direction (it cannot be parallel to both)
    dirs = [(1.0, 0.0)] if fixed_alpha else [(1.0, 0.0), (0.0, 1.0)]
    f0 = fun(x, alpha)
    if not math.isfinite(f0):
        return ""
    for dx, da in dirs:
        d = []
        for s in (1.0, 0.25):
            fp = fun(x + s * hx * dx, alpha + s * ha * da)
            fm = fun(x - s * hx * dx, alpha - s * ha * da)
            d.append(fp + fm - 2.0 * f0)
        if (math.isfinite(d[0]) and d[0] > max(_KINK_MIN, 50.0 * noise)
                and d[1] - 4.0 * noise > d[0] / 8.0):
            what = "x" if da == 0.0 else "alpha"
            # (measured by second differences that shrink as h, not h², module notes)
            return (f"at a kink of the objective: its slope along {what} jumps within "
                    f"{1e3 * hx:.0f} mm / {math.degrees(ha):.2f} deg of this point, where "
                    f"a joint switches between touching the object and its flexion limit; "
                    f"Nelder-Mead may stop short of the minimum at such a corner")
    return ""


def _bound_reason(alpha: float, rng: AlphaRange, fixed: bool) -> str:
    if fixed:
        return ""
    if alpha <= rng.lo + _ON_BOUND:
        return rng.lo_reason
    if alpha >= rng.hi - _ON_BOUND:
        return rng.hi_reason
    return ""


def _polish(g: Callable[[np.ndarray], float], first: NelderMeadResult, maxiter: int | None,
            post: Callable[[NelderMeadResult], NelderMeadResult] = lambda r: r,
            ) -> list[NelderMeadResult]:
    """``first`` and its restarts (see the module notes); ``post`` maps each run's result
    (a 1-D run over ``x`` to ``(x, alpha)``), ``g`` takes the run's own variables."""
    n = first.x.size
    runs = [post(first)]
    for _ in range(_MAX_RESTARTS if first.success else 0):
        again = post(nelder_mead(g, runs[-1].x[:n], maxiter=maxiter))
        gain = runs[-1].fun - again.fun
        runs.append(again)
        if not again.success or gain < _RESTART_GAIN:
            break
    return runs


def _finish(fun: Callable[[float, float], float], runs: list[NelderMeadResult],
            rng: AlphaRange, fixed_alpha: float | None, extra_evaluations: int = 0,
            noise: float = 0.0) -> FoundMinimum:
    """The best point of ``runs`` as a :class:`FoundMinimum`: moved onto a bound it lies on,
    tested for a kink; ``n_evaluations`` counts the runs, ``extra_evaluations`` and the
    evaluations of these tests."""
    count = [0]

    def counted(x: float, alpha: float) -> float:
        count[0] += 1
        return fun(x, alpha)

    best = min(runs, key=lambda r: r.fun)
    last = runs[-1]
    x = float(best.x[0])
    alpha = fixed_alpha if fixed_alpha is not None else float(
        np.clip(best.x[1], rng.lo, rng.hi))
    reason = _bound_reason(alpha, rng, fixed_alpha is not None)
    if reason:
        alpha = rng.lo if alpha <= rng.lo + _ON_BOUND else rng.hi
    else:
        reason = kink_reason(counted, x, alpha, fixed_alpha is not None, noise)
    value = counted(x, alpha)
    return FoundMinimum(
        x=x, alpha=alpha, value=value, history=_join(runs),
        n_evaluations=sum(r.nfev for r in runs) + extra_evaluations + count[0],
        n_iterations=sum(r.nit for r in runs), converged=all(r.success for r in runs),
        message=last.message, on_bound=bool(reason), bound_reason=reason,
    )


def single_run(fun: Callable[[float, float], float], rng: AlphaRange, start: np.ndarray,
               fixed_alpha: float | None = None, maxiter: int | None = None,
               noise: float = 0.0) -> FoundMinimum:
    """One Nelder-Mead run as ``fminsearch`` from ``start`` (``(x, alpha)``, or ``(x,)``
    with ``fixed_alpha``), no restart: the paper's procedure (``noise`` as in
    :func:`kink_reason`)."""
    if fixed_alpha is not None:
        a = fixed_alpha
        res = _with_alpha(nelder_mead(lambda v: fun(float(v[0]), a), start[:1],
                                      maxiter=maxiter), a)
    else:
        res = nelder_mead(_penalised(fun, rng), start, maxiter=maxiter)
    return _finish(fun, [res], rng, fixed_alpha, noise=noise)


def _with_alpha(res: NelderMeadResult, alpha: float) -> NelderMeadResult:
    """A 1-D run over x reported as (x, alpha) pairs."""
    h = res.history
    sims = np.concatenate([h.simplices, np.full(h.simplices.shape, alpha)], axis=2)
    res.history = NelderMeadHistory(sims, h.values, h.steps)
    res.x = np.array([res.x[0], alpha])
    return res


def search_minima(fun: Callable[[float, float], float], rng: AlphaRange, x_ref: float,
                  y_mean: float, fixed_alpha: float | None = None,
                  maxiter: int | None = None, noise: float = 0.0
                  ) -> tuple[list[FoundMinimum], int]:
    """The lowest point of each half of ``alpha`` (see the module notes), lowest first.

    Parameters
    ----------
    fun : callable
        ``fun(x [m], alpha [rad]) -> float`` (m), ``inf`` where undefined.
    rng : AlphaRange
        The range of ``alpha``; the halves are ``[lo, 0]`` and ``[0, hi]`` (one of them if
        the range lies on one side of 0).
    x_ref : float
        ``x`` (m) at which the middle finger's MCP lies over the axis at ``alpha = 0``.
    y_mean : float
        Mean lateral position of the MCPs relative to the object's centre, m (paper's ``y``).
    fixed_alpha : float, optional
        Search ``x`` alone at this ``alpha`` (one minimum).
    maxiter : int, optional
        Iteration limit of every Nelder-Mead run (default fminsearch's ``200 n``).
    noise : float
        Scatter of ``fun`` from point to point, m, for the kink test (:func:`kink_reason`).

    Returns
    -------
    minima : list of FoundMinimum
        One per half (two halves that end at the same point count once), lowest first.
    n_evaluations : int
        Every objective evaluation of the search (seeds, runs, restarts, the kink tests).
    """
    if fixed_alpha is not None:
        a = fixed_alpha
        shift = y_mean * math.tan(a)
        seeds = sorted((fun(x_ref + shift + dx, a), x_ref + shift + dx) for dx in _X_OFFSETS)

        def g1(v: np.ndarray) -> float:
            return fun(float(v[0]), a)

        first = nelder_mead(g1, [seeds[0][1]], maxiter=maxiter, initial_step=[_X_STEP])
        runs = _polish(g1, first, maxiter, lambda r: _with_alpha(r, a))
        found = _finish(fun, runs, rng, a, len(seeds), noise)
        return [found], found.n_evaluations
    halves = [(lo, hi) for lo, hi in ((rng.lo, 0.0), (0.0, rng.hi)) if hi - lo > 1e-9]
    found: list[FoundMinimum] = []
    at_zero: list[FoundMinimum] = []
    total = 0
    for lo, hi in halves:
        # the run is kept in its half (the penalty continues the objective past 0)
        half = AlphaRange(lo, hi, rng.lo_reason if lo < 0 else "", rng.hi_reason if hi > 0
                          else "")
        g = _penalised(fun, half)
        width = hi - lo
        alphas = [(lo if lo < 0 else hi) * (1.0 - f) for f in _ALPHA_FRACTIONS]
        seeds = []
        for a in alphas:
            shift = y_mean * math.tan(a)
            for dx in _X_OFFSETS:
                x = x_ref + shift + dx
                seeds.append((fun(x, a), x, a))
        total += len(seeds)
        seeds.sort()
        step_a = _ALPHA_STEP * width * (_ALPHA_FRACTIONS[1] - _ALPHA_FRACTIONS[0])
        m = None
        for _, x, a in seeds[:1 + _KINK_STARTS]:
            inward = step_a if a < 0.5 * (lo + hi) else -step_a
            first = nelder_mead(g, [x, a], maxiter=maxiter, initial_step=[_X_STEP, inward])
            candidate = _finish(fun, [first], half, None, noise=noise)
            total += candidate.n_evaluations
            if candidate.on_bound:  # stalled on a kink or a bound? restart
                runs = _polish(g, first, maxiter)
                candidate = _finish(fun, runs, half, None, noise=noise)
                total += candidate.n_evaluations - first.nfev
            if m is None or candidate.value < m.value:
                m = candidate
            if not m.on_bound:  # a smooth minimum: one start is enough
                break
        if abs(m.alpha) <= _ON_BOUND:  # stopped at alpha = 0, the edge of its half
            at_zero.append(m)
        elif not any(abs(m.x - o.x) < 1e-3 and abs(m.alpha - o.alpha) < 1e-3 for o in found):
            found.append(m)
    if not found and at_zero:  # both halves end at alpha = 0: the minimum is there
        found.append(min(at_zero, key=lambda m: m.value))
    found.sort(key=lambda m: m.value)
    return found, total

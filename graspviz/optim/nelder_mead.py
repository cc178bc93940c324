"""Nelder-Mead set up as MATLAB's ``fminsearch``, keeping every simplex (seed 000, Section 3).

Seed 000 minimises its Eq. 1 with MATLAB's ``fminsearch``. :func:`nelder_mead` is that
method step for step (the same iterates as ``scipy.optimize.minimize(...,
method="Nelder-Mead")``), and records the whole simplex of every iteration
(:class:`NelderMeadHistory`) so that a lesson can animate it. It knows nothing about hands:
``fun`` maps a point of shape ``(n,)`` to a float, in whatever units the caller optimises
(for the preshape, ``(x [m], alpha [rad])`` to metres).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["NelderMeadHistory", "NelderMeadResult", "nelder_mead"]


@dataclass
class NelderMeadHistory:
    """Every simplex of a Nelder-Mead run.

    Attributes
    ----------
    simplices : ndarray, shape (n_iter + 1, n + 1, n)
        The simplex after each iteration, vertices sorted best first; entry 0 is the initial
        simplex. Units those of the optimised variables (for the preshape ``(x [m],
        alpha [rad])``).
    values : ndarray, shape (n_iter + 1, n + 1)
        Objective values at those vertices.
    steps : list of str, length n_iter
        What each iteration did: ``"reflect"``, ``"expand"``, ``"contract outside"``,
        ``"contract inside"`` or ``"shrink"``.
    """

    simplices: np.ndarray
    values: np.ndarray
    steps: list[str]

    @property
    def best(self) -> np.ndarray:
        """Best vertex of each iteration, shape (n_iter + 1, n)."""
        return self.simplices[:, 0, :]

    @property
    def best_values(self) -> np.ndarray:
        """Objective at the best vertex of each iteration, shape (n_iter + 1,)."""
        return self.values[:, 0]


@dataclass
class NelderMeadResult:
    """Outcome of :func:`nelder_mead` (fields as scipy's ``OptimizeResult``)."""

    x: np.ndarray
    fun: float
    nit: int
    nfev: int
    success: bool
    message: str
    history: NelderMeadHistory


class _Budget(Exception):
    """Raised inside :func:`nelder_mead` when the evaluation budget ``maxfev`` is spent."""


def nelder_mead(
    fun: Callable[[np.ndarray], float],
    x0: Sequence[float] | np.ndarray,
    xatol: float = 1e-4,
    fatol: float = 1e-4,
    maxiter: int | None = None,
    maxfev: int | None = None,
    initial_step: Sequence[float] | np.ndarray | None = None,
) -> NelderMeadResult:
    """Nelder-Mead set up as MATLAB's ``fminsearch``, recording every simplex.

    This is step for step ``scipy.optimize.minimize(fun, x0, method="Nelder-Mead",
    options=dict(xatol=xatol, fatol=fatol))`` (scipy >= 1.10: same initial simplex, same
    coefficients, same sorting, same stopping rules, so the same iterates, ``nit`` and
    ``nfev``; a test checks it). We keep the loop here because scipy's callback only sees the
    best vertex and the lesson animates the whole simplex. fminsearch's settings: initial
    simplex ``x0`` plus, per coordinate, 5 % of it (0.00025 if it is zero); reflection 1,
    expansion 2, contraction 0.5, shrink 0.5 (``adaptive=False``); stop when every vertex is
    within ``xatol`` of the best (max norm) and every value within ``fatol``
    (``TolX = TolFun = 1e-4``), or after ``200 n`` iterations or evaluations.

    Parameters
    ----------
    fun : callable
        ``fun(x) -> float`` with ``x`` of shape (n,).
    x0 : array_like, shape (n,)
        Starting point.
    xatol, fatol : float
        Absolute tolerances on the vertices and on the values.
    maxiter, maxfev : int, optional
        Iteration and evaluation limits, default ``200 n`` each.
    initial_step : array_like, shape (n,), optional
        The initial simplex's vertex ``k`` is ``x0`` plus ``initial_step[k]`` along
        coordinate ``k`` (non-zero values), instead of fminsearch's 5 % rule (scipy's
        ``initial_simplex`` with those vertices).

    Returns
    -------
    NelderMeadResult
    """
    x0 = np.asarray(x0, dtype=float).ravel()
    if not np.all(np.isfinite(x0)):
        raise ValueError(f"x0 must be finite, got {x0}")
    n = x0.size
    maxiter = 200 * n if maxiter is None else int(maxiter)
    maxfev = 200 * n if maxfev is None else int(maxfev)
    if maxiter < 1 or maxfev < 1:
        raise ValueError(f"maxiter and maxfev must be >= 1, got {maxiter} and {maxfev}")
    if initial_step is not None:
        step = np.asarray(initial_step, dtype=float).ravel()
        if step.shape != (n,) or not np.all(np.isfinite(step)) or np.any(step == 0):
            raise ValueError(f"initial_step must be {n} finite non-zero values, got "
                             f"{initial_step}")
    rho, chi, psi, sigma = 1.0, 2.0, 0.5, 0.5
    sim = np.empty((n + 1, n))
    sim[0] = x0
    for k in range(n):
        y = x0.copy()
        if initial_step is not None:
            y[k] = y[k] + step[k]
        else:
            y[k] = 1.05 * y[k] if y[k] != 0 else 0.00025
        sim[k + 1] = y
    fsim = np.full(n + 1, np.inf)
    nfev = 0

    def f(point: np.ndarray) -> float:
        nonlocal nfev
        if nfev >= maxfev:
            raise _Budget
        nfev += 1
        return float(fun(point))

    try:
        for k in range(n + 1):
            fsim[k] = f(sim[k])
    except _Budget:
        pass
    ind = np.argsort(fsim)
    sim, fsim = sim[ind], fsim[ind]
    simplices = [sim.copy()]
    values = [fsim.copy()]
    steps: list[str] = []
    iterations = 1
    while nfev < maxfev and iterations < maxiter:
        step = ""
        try:
            if (
                np.max(np.abs(sim[1:] - sim[0])) <= xatol
                and np.max(np.abs(fsim[0] - fsim[1:])) <= fatol
            ):
                break
            xbar = np.add.reduce(sim[:-1], 0) / n
            xr = (1 + rho) * xbar - rho * sim[-1]
            fxr = f(xr)
            if fxr < fsim[0]:
                xe = (1 + rho * chi) * xbar - rho * chi * sim[-1]
                fxe = f(xe)
                if fxe < fxr:
                    sim[-1], fsim[-1], step = xe, fxe, "expand"
                else:
                    sim[-1], fsim[-1], step = xr, fxr, "reflect"
            elif fxr < fsim[-2]:
                sim[-1], fsim[-1], step = xr, fxr, "reflect"
            else:
                shrink = False
                if fxr < fsim[-1]:
                    xc = (1 + psi * rho) * xbar - psi * rho * sim[-1]
                    fxc = f(xc)
                    if fxc <= fxr:
                        sim[-1], fsim[-1], step = xc, fxc, "contract outside"
                    else:
                        shrink = True
                else:
                    xcc = (1 - psi) * xbar + psi * sim[-1]
                    fxcc = f(xcc)
                    if fxcc < fsim[-1]:
                        sim[-1], fsim[-1], step = xcc, fxcc, "contract inside"
                    else:
                        shrink = True
                if shrink:
                    step = "shrink"
                    for j in range(1, n + 1):
                        sim[j] = sim[0] + sigma * (sim[j] - sim[0])
                        fsim[j] = f(sim[j])
            iterations += 1
        except _Budget:
            step = step or "stopped"
        ind = np.argsort(fsim)
        sim, fsim = sim[ind], fsim[ind]
        simplices.append(sim.copy())
        values.append(fsim.copy())
        steps.append(step)
    if nfev >= maxfev:
        success, message = False, f"Maximum number of function evaluations ({maxfev}) exceeded."
    elif iterations >= maxiter:
        success, message = False, f"Maximum number of iterations ({maxiter}) exceeded."
    else:
        success, message = True, "Optimization terminated successfully."
    history = NelderMeadHistory(np.array(simplices), np.array(values), steps)
    return NelderMeadResult(
        x=sim[0].copy(), fun=float(np.min(fsim)), nit=iterations, nfev=nfev,
        success=success, message=message, history=history,
    )

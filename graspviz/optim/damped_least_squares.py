"""Damped least squares (Levenberg-Marquardt steps) for nonlinear equations, with bounds.

Solves ``r(x) = 0`` for ``x`` in a box ``[lower, upper]``, given the residual ``r (m,)`` and
its Jacobian ``J (m, n)``: each iteration takes the damped Gauss-Newton step

    dx = -J^T (J J^T + lambda^2 I)^-1 r

(Wampler 1986; Nakamura and Hanafusa 1986), scaled by ``step``, applies it with
``integrate(x, dx)`` (``x + dx`` by default; a Lie-group update such as ``pinocchio.integrate``
for configurations) and projects the result into the bounds. The damping ``lambda`` keeps
steps finite near singular Jacobians (where plain Gauss-Newton steps blow up) at the price
of slower convergence far from them; with full steps a well-posed problem converges in a
handful of iterations. Stops when ``|r| <= tol`` (converged) or after ``max_iterations``.

It knows nothing about robots: the robot-specific inverse kinematics of seed 002
(:func:`graspviz.hypotheses.solve_ik`) builds ``r`` and ``J`` from Pinocchio, and seed 001's
goal estimation can reuse it. Units are the caller's (for inverse kinematics: radians
in ``x``, metres and radians in ``r``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .._checks import check_int, check_real
from ..errors import InputError

__all__ = ["DampedLeastSquaresResult", "damped_least_squares"]


@dataclass(frozen=True)
class DampedLeastSquaresResult:
    """Outcome of :func:`damped_least_squares`.

    Attributes
    ----------
    x : ndarray, shape (n,)
        The last iterate (within the bounds).
    residual : ndarray, shape (m,)
        ``r(x)``.
    converged : bool
        ``|r(x)| <= tol``.
    iterations : int
        Steps taken.
    norms : ndarray, shape (iterations + 1,)
        ``|r|`` at the start and after each step.
    """

    x: np.ndarray
    residual: np.ndarray
    converged: bool
    iterations: int
    norms: np.ndarray

    @property
    def residual_norm(self) -> float:
        """``|r(x)|``."""
        return float(np.linalg.norm(self.residual))


def _bounds(value, n: int, name: str, fill: float) -> np.ndarray:
    if value is None:
        return np.full(n, fill)
    b = np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy()
    if np.any(np.isnan(b)):
        raise InputError(f"{name} must not contain NaN", name, value)
    return b


def damped_least_squares(
    residual: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]],
    x0: np.ndarray,
    lower: np.ndarray | float | None = None,
    upper: np.ndarray | float | None = None,
    damping: float = 1e-3,
    step: float = 1.0,
    tol: float = 1e-9,
    max_iterations: int = 100,
    integrate: Callable[[np.ndarray, np.ndarray], np.ndarray] | None = None,
) -> DampedLeastSquaresResult:
    """Solve ``r(x) = 0`` by damped least squares within ``[lower, upper]``.

    Parameters
    ----------
    residual : callable
        ``residual(x) -> (r (m,), J (m, n))``.
    x0 : ndarray, shape (n,)
        Start (projected into the bounds first).
    lower, upper : ndarray (n,) or float, optional
        Bounds (default unbounded).
    damping : float
        ``lambda >= 0``, in the units of ``r``.
    step : float
        Fraction of each step taken, in ``(0, 1]``.
    tol : float
        Converged when ``|r| <= tol``.
    max_iterations : int
    integrate : callable, optional
        ``integrate(x, dx) -> x'`` (default ``x + dx``).
    """
    x = np.array(x0, dtype=float).reshape(-1)
    if not np.all(np.isfinite(x)):
        raise InputError("x0 must be finite", "x0", x0)
    n = x.size
    lo = _bounds(lower, n, "lower", -np.inf)
    hi = _bounds(upper, n, "upper", np.inf)
    if np.any(lo > hi):
        raise InputError("lower must not exceed upper", "lower", lower)
    lam = check_real("damping", damping, 0.0, None)
    step = check_real("step", step, 0.0, 1.0, low_open=True)
    tol = check_real("tol", tol, 0.0, None)
    max_iterations = check_int("max_iterations", max_iterations, 0, 1_000_000)
    add = integrate or (lambda a, b: a + b)
    x = np.clip(x, lo, hi)
    r, J = residual(x)
    r = np.asarray(r, dtype=float).reshape(-1)
    norms = [float(np.linalg.norm(r))]
    k = 0
    while norms[-1] > tol and k < max_iterations:
        J = np.asarray(J, dtype=float).reshape(r.size, n)
        A = J @ J.T + lam ** 2 * np.eye(r.size)
        dx = -J.T @ np.linalg.lstsq(A, r, rcond=None)[0]
        x = np.clip(add(x, step * dx), lo, hi)
        r, J = residual(x)
        r = np.asarray(r, dtype=float).reshape(-1)
        norms.append(float(np.linalg.norm(r)))
        k += 1
    return DampedLeastSquaresResult(x, r, norms[-1] <= tol, k, np.array(norms))

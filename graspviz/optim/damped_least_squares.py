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

Weighted form (seed 001's Eq. 8): given ``precisions`` ``c (m,)`` and/or per-unknown
``damping_weights`` ``w (n,)``, the step is

    dx = -(J^T C J + W)^-1 J^T C r,    C = diag(c),  W = diag(w)

(``c = 1`` and ``w = lambda^2`` give the step above). An over-constrained problem
(``m > n``) has a residual that need not vanish: ``step_tol`` then also ends the
iteration as converged when the step's largest component is at most ``step_tol``
(a stationary point of the weighted squared residual). ``record=True`` keeps every
iterate in ``path``. ``adaptive=True`` (weighted form) damps by ``mu W`` with a factor
``mu`` adapted as in Levenberg-Marquardt: a step that does not decrease ``r^T C r`` is retried with
``mu * ADAPT_UP`` (up to ``MAX_RETRIES`` times; if none decreases it, the iteration
stops there, a local minimum, reported as converged), an accepted one divides ``mu`` by
``ADAPT_DOWN`` (not below ``MU_MIN``); ``mu`` starts at 1. In the weighted form an
unknown at a bound that the step would push further out is held at it (the step is
solved for the others: a projected Gauss-Newton step).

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

__all__ = ["MAX_RETRIES", "DampedLeastSquaresResult", "damped_least_squares"]

#: Adaptive damping: most retries per step, factors up and down, smallest factor.
MAX_RETRIES = 12
ADAPT_UP, ADAPT_DOWN, MU_MIN = 4.0, 3.0, 1e-6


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
    path : ndarray, shape (iterations + 1, n), or None
        Every iterate, the start first (only with ``record=True``).
    """

    x: np.ndarray
    residual: np.ndarray
    converged: bool
    iterations: int
    norms: np.ndarray
    path: np.ndarray | None = None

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


def _weights(name: str, value, n: int) -> np.ndarray:
    w = np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy() if np.ndim(value) == 0 \
        else np.asarray(value, dtype=float)
    if w.shape != (n,):
        raise InputError(f"{name} must be a number or have shape ({n},), got shape {w.shape}",
                         name, value)
    if not np.all(np.isfinite(w)) or np.any(w < 0):
        raise InputError(f"{name} must be finite and >= 0, got {w}", name, value)
    return w


def _weighted_step(A: np.ndarray, b: np.ndarray, w: np.ndarray, x: np.ndarray,
                   lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """``-(A + diag(w))^-1 b``, with the unknowns at a bound that the step would push out
    of it held there (their rows and columns dropped: a projected Gauss-Newton step)."""
    H = A.copy()
    H.flat[::len(w) + 1] += w
    dx = -_solve(H, b)
    held = ((x <= lo) & (dx < 0)) | ((x >= hi) & (dx > 0))
    if held.any():
        free = np.flatnonzero(~held)
        dx = np.zeros_like(dx)
        dx[free] = -_solve(H[np.ix_(free, free)], b[free])
    return dx


def _norm(r: np.ndarray) -> float:
    """``|r|`` (``numpy.linalg.norm``'s value for a real vector, without its overhead)."""
    return float(np.sqrt(r @ r))


def _clip(v: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """``numpy.clip(v, lo, hi)`` for finite bounds or infinite ones, without its overhead."""
    return np.minimum(np.maximum(v, lo), hi)


def _solve(H: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``H^-1 b`` (a least-squares solution if ``H`` is singular)."""
    try:
        return np.linalg.solve(H, b)
    except np.linalg.LinAlgError:
        return np.linalg.lstsq(H, b, rcond=None)[0]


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
    precisions: np.ndarray | None = None,
    damping_weights: np.ndarray | None = None,
    step_tol: float | None = None,
    record: bool = False,
    adaptive: bool = False,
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
    precisions : ndarray, shape (m,), optional
        ``c >= 0``: weights of the residual's components (``C`` of the weighted form).
    damping_weights : ndarray, shape (n,), optional
        ``w >= 0``: damping per unknown (``W``; replaces ``damping`` when given).
    step_tol : float, optional
        Also converged when ``max |dx| <= step_tol``.
    record : bool
        Keep every iterate in ``path``.
    adaptive : bool
        Scale ``W`` by a factor adapted per step (weighted form only; see above).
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
    if step_tol is not None:
        step_tol = check_real("step_tol", step_tol, 0.0, None)
    w = None if damping_weights is None else _weights("damping_weights", damping_weights, n)
    add = integrate or (lambda a, b: a + b)
    x = np.clip(x, lo, hi)
    r, J = residual(x)
    r = np.asarray(r, dtype=float).reshape(-1)
    c = None if precisions is None else _weights("precisions", precisions, r.size)
    weighted = c is not None or w is not None or adaptive
    if weighted:
        c = np.ones(r.size) if c is None else c
        w = np.full(n, lam ** 2) if w is None else w
    norms = [_norm(r)]
    path = [x.copy()] if record else None
    k = 0
    mu = 1.0
    small_step = False
    damping_matrix = None if weighted else lam ** 2 * np.eye(r.size)
    while norms[-1] > tol and not small_step and k < max_iterations:
        J = np.asarray(J, dtype=float).reshape(r.size, n)
        if weighted:
            JC = J.T * c
            dx = _weighted_step(JC @ J, JC @ r, mu * w, x, lo, hi)
        else:
            A = J @ J.T + damping_matrix
            # with lambda > 0, A is symmetric positive definite: a solve is exact and cheap;
            # undamped, A may be singular and lstsq gives the least-norm step
            dx = -J.T @ (_solve(A, r) if lam > 0 else np.linalg.lstsq(A, r, rcond=None)[0])
        alpha = step
        x_new = _clip(add(x, alpha * dx), lo, hi)
        r_new, J_new = residual(x_new)
        r_new = np.asarray(r_new, dtype=float).reshape(-1)
        if adaptive:
            cost = float(r @ (c * r))
            tries = 0
            while float(r_new @ (c * r_new)) >= cost and tries < MAX_RETRIES:
                mu *= ADAPT_UP
                tries += 1
                dx = _weighted_step(JC @ J, JC @ r, mu * w, x, lo, hi)
                x_new = _clip(add(x, alpha * dx), lo, hi)
                r_new, J_new = residual(x_new)
                r_new = np.asarray(r_new, dtype=float).reshape(-1)
            if float(r_new @ (c * r_new)) >= cost:  # no decrease: a local minimum
                small_step = True
                break
            mu = max(mu / ADAPT_DOWN, MU_MIN)
        x, r, J = x_new, r_new, J_new
        norms.append(_norm(r))
        if path is not None:
            path.append(x.copy())
        small_step = step_tol is not None and float(np.max(np.abs(alpha * dx))) <= step_tol
        k += 1
    return DampedLeastSquaresResult(x, r, norms[-1] <= tol or small_step, k, np.array(norms),
                                    None if path is None else np.array(path))

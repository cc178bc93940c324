"""Is the origin strictly inside the convex hull of a point set? Exact, for many sets at once.

For points ``w_1 .. w_N`` in ``R^d`` (the wrenches of one grasp), the origin lies in the
*interior* of their convex hull exactly when

1. the points span ``R^d`` (rank ``d``), and
2. some strictly positive weights balance them: ``sum_j lambda_j w_j = 0`` with every
   ``lambda_j >= 1`` (scaling makes ``> 0`` and ``>= 1`` the same).

(If the origin is on the boundary or outside, a direction ``u`` has ``w_j . u <= 0`` for
every point and ``< 0`` for one at least, by rank ``d``; then ``sum_j lambda_j w_j . u < 0``
for every positive ``lambda``.) Condition 2 is a linear feasibility problem,
``A mu = b, mu >= 0`` with ``A = W^T``, ``b = -W^T 1``, ``lambda = 1 + mu``; it is solved by
the phase-1 simplex method on a dense tableau. Pivoting follows Dantzig's
rule (most negative reduced cost), switching to Bland's rule, which cannot cycle, after
``3 (N + d)`` pivots. The answer is exact up to the tolerance ``tol`` on the phase-1
optimum, relative to the largest point norm.

The simplex runs one problem at a time as loops over its ``(d + 1) x (N + d + 1)`` tableau
(about 2.6 kB for 40 points in ``R^6``: it stays in cache), compiled through
:func:`graspviz._jit.njit` (``nogil``: chunks of problems run on threads side by side;
``tests/quality/lockstep.py`` holds the same simplex in numpy lock step as the tests'
oracle). The rank test takes the eigenvalues of the ``d x d`` Gram matrices, falling back
to the SVD for the rare sets whose Gram matrix cannot decide (``sigma_min / sigma_max``
below ``1e-6``, where its round-off could matter): the same decisions as the SVD alone.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from .._jit import njit

__all__ = ["origin_inside_hull", "rank_full", "split_run"]

#: Pivot, reduced-cost and optimum tolerance, relative to each set's largest point norm.
TOL = 1e-9
#: Threads that take chunks of problems side by side by default (the compiled loops release
#: the GIL; the answer does not depend on it), and the fewest items a thread gets.
WORKERS = min(2, os.cpu_count() or 1)
#: ``lambda_min / lambda_max`` of the Gram matrix above which a set has full rank for sure.
GRAM_DECIDES = 1e-12
MIN_CHUNK = 256


def rank_full(points: np.ndarray, tol: float = TOL, gram: bool = False) -> np.ndarray:
    """Whether each set of ``points (G, N, d)`` spans ``R^d``: ``(G,)`` bool.

    The test is ``sigma_min > tol * sigma_max`` on the singular values (batched SVD).
    ``gram=True`` decides first from the eigenvalues of ``W^T W`` (``sigma^2``, computed
    to about ``1e-15 sigma_max^2``): a set with ``lambda_min > 1e-12 lambda_max`` has
    ``sigma_min / sigma_max`` above ``1e-6``, far above ``tol``; only the others get the
    SVD. Same answers, faster.
    """
    W = np.asarray(points, dtype=float)
    G, N, d = W.shape
    if N < d:
        return np.zeros(G, dtype=bool)
    out = np.zeros(G, dtype=bool)
    todo = np.arange(G)
    if gram:
        lam = np.linalg.eigvalsh(np.matmul(np.swapaxes(W, 1, 2), W))   # ascending
        out = lam[:, 0] > GRAM_DECIDES * np.maximum(lam[:, -1], 1e-300)
        todo = np.flatnonzero(~out)
    if todo.size:
        s = np.linalg.svd(W[todo], compute_uv=False)     # (g, d), descending
        out[todo] = s[:, -1] > tol * np.maximum(s[:, 0], 1e-300)
    return out


def split_run(fn: Callable[[slice], np.ndarray], n_items: int, workers: int) -> np.ndarray:
    """``fn`` on ``workers`` contiguous slices of ``range(n_items)`` side by side (threads:
    the compiled functions release the GIL), concatenated. Each item's result depends only
    on the item, so the answer does not depend on ``workers``."""
    n = max(1, min(int(workers), n_items // MIN_CHUNK))
    if n == 1:
        return fn(slice(0, n_items))
    edges = np.linspace(0, n_items, n + 1).astype(int)
    pieces = [slice(int(a), int(b)) for a, b in zip(edges[:-1], edges[1:], strict=True)]
    with ThreadPoolExecutor(max_workers=n) as pool:
        return np.concatenate(list(pool.map(fn, pieces)))


@njit(cache=True, nogil=True)
def _phase_one(A: np.ndarray, b: np.ndarray, tol: float, T: np.ndarray,
               basis: np.ndarray) -> float:
    """Optimal phase-1 objective of ``A mu = b, mu >= 0`` (``A (d, N)``): 0 if feasible."""
    d, N = A.shape
    n_cols = N + d
    for i in range(d + 1):
        for j in range(n_cols + 1):
            T[i, j] = 0.0
    for i in range(d):
        sign = -1.0 if b[i] < 0.0 else 1.0
        for j in range(N):
            T[i, j] = A[i, j] * sign
            T[d, j] -= A[i, j] * sign      # reduced costs of the structural columns
        T[i, N + i] = 1.0
        T[i, n_cols] = b[i] * sign
        T[d, n_cols] -= b[i] * sign        # minus the objective value
        basis[i] = N + i
    bland_after = 3 * n_cols
    for it in range(50 * n_cols):
        enter = -1
        if it >= bland_after:              # Bland: the first improving column
            for j in range(n_cols):
                if T[d, j] < -tol:
                    enter = j
                    break
        else:                              # Dantzig: the most negative reduced cost
            low = -tol
            for j in range(n_cols):
                if T[d, j] < low:
                    low, enter = T[d, j], j
        if enter < 0:                      # optimal
            return -T[d, n_cols]
        best = np.inf
        for i in range(d):
            if T[i, enter] > tol:
                best = min(best, T[i, n_cols] / T[i, enter])
        if best == np.inf:                 # no pivot row (round-off only)
            return -T[d, n_cols]
        leave, smallest = -1, 1 << 62
        for i in range(d):                 # Bland among tied rows: the smallest basic
            c = T[i, enter]
            if c > tol and T[i, n_cols] / c <= best + tol * (1.0 + abs(best)):
                if basis[i] < smallest:
                    leave, smallest = i, basis[i]
        pivot = T[leave, enter]
        for j in range(n_cols + 1):
            T[leave, j] /= pivot
        for i in range(d + 1):
            if i != leave:
                f = T[i, enter]
                if f != 0.0:
                    for j in range(n_cols + 1):
                        T[i, j] -= f * T[leave, j]
        basis[leave] = enter
    return -T[d, n_cols]


@njit(cache=True, nogil=True)
def phase_one_objectives(A: np.ndarray, b: np.ndarray, tol: float) -> np.ndarray:
    """:func:`_phase_one` of each problem ``A (G, d, N)``, ``b (G, d)``: ``(G,)``."""
    G, d, N = A.shape
    T = np.empty((d + 1, N + d + 1))
    basis = np.empty(d, dtype=np.int64)
    out = np.empty(G)
    for g in range(G):
        out[g] = max(_phase_one(A[g], b[g], tol, T, basis), 0.0)
    return out


def origin_inside_hull(points: np.ndarray, tol: float = TOL,
                       workers: int | None = None) -> np.ndarray:
    """Whether the origin is strictly inside the convex hull of each set ``points (G, N, d)``.

    Returns ``(G,)`` bool; see the module docstring for the method. Zero rows are allowed
    (they change nothing). ``workers``: threads (default :data:`WORKERS`), each pivoting
    its share of the problems.
    """
    W = np.asarray(points, dtype=float)
    if W.ndim != 3:
        raise ValueError(f"points must have shape (G, N, d), got {W.shape}")
    if W.shape[1] == 0:
        return np.zeros(W.shape[0], dtype=bool)
    scale = np.max(np.linalg.norm(W, axis=-1), axis=1)
    scale = np.where(scale > 0.0, scale, 1.0)
    W = W / scale[:, None, None]
    full = rank_full(W, tol, gram=True)
    out = np.zeros(W.shape[0], dtype=bool)
    if not full.any():
        return out
    A = np.ascontiguousarray(np.swapaxes(W[full], 1, 2))   # (g, d, N)
    b = -A.sum(axis=2)
    n = WORKERS if workers is None else max(1, int(workers))
    objective = split_run(lambda k: phase_one_objectives(A[k], b[k], tol), len(A), n)
    out[full] = objective <= tol * (1.0 + np.abs(b).sum(axis=1))
    return out

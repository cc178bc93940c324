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
the phase-1 simplex method on a dense tableau, all problems in lock step (numpy arrays of
shape ``(G, d + 1, N + d + 1)``, no Python loop per problem). Pivoting follows Dantzig's
rule (most negative reduced cost), switching to Bland's rule, which cannot cycle, after
``3 (N + d)`` pivots. The answer is exact up to the tolerance ``tol`` on the phase-1
optimum, relative to the largest point norm.

By default (``backend="compiled"``, when numba is installed) the same simplex runs one
problem at a time as compiled loops (:mod:`._simplex_compiled`), and the rank test takes
the eigenvalues of the ``d x d`` Gram matrices, falling back to the SVD for the rare sets
whose Gram matrix cannot decide (``sigma_min / sigma_max`` below ``1e-6``, where its
round-off could matter): the same decisions, about twice as fast (0.09 s instead of
0.17 s for the benchmark's 10,000 grasps).
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from ._backend import resolve, split_run

__all__ = ["origin_inside_hull", "rank_full"]

#: Pivot, reduced-cost and optimum tolerance, relative to each set's largest point norm.
TOL = 1e-9
#: Problems pivoted together (a block's tableaux stay in cache: about 2.7 MB for 40 points
#: in R^6) and the threads that take blocks side by side by default (numpy releases the GIL
#: inside its array operations; the answer does not depend on either).
BLOCK = 1024
WORKERS = min(2, os.cpu_count() or 1)
#: ``lambda_min / lambda_max`` of the Gram matrix above which a set has full rank for sure.
GRAM_DECIDES = 1e-12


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


def _phase_one(A: np.ndarray, b: np.ndarray, tol: float) -> np.ndarray:
    """Optimal phase-1 objective of ``A mu = b, mu >= 0`` per problem: ``(G,)``, 0 if feasible.

    ``A (G, d, N)``, ``b (G, d)``; minimises the sum of artificial variables.
    """
    G, d, N = A.shape
    sign = np.where(b < 0.0, -1.0, 1.0)
    A = A * sign[..., None]
    b = b * sign
    n_cols = N + d
    T = np.zeros((G, d + 1, n_cols + 1))
    T[:, :d, :N] = A
    T[:, :d, N:n_cols] = np.eye(d)
    T[:, :d, -1] = b
    T[:, d, :N] = -A.sum(axis=1)          # reduced costs of the structural columns
    T[:, d, -1] = -b.sum(axis=1)          # minus the objective value
    basis = np.broadcast_to(N + np.arange(d), (G, d)).copy()
    objective = np.full(G, np.inf)
    ids = np.arange(G)   # the problems still pivoting; T and basis hold only those
    bland_after = 3 * n_cols
    for it in range(50 * n_cols):
        reduced = T[:, d, :n_cols]
        negative = reduced < -tol
        has = negative.any(axis=1)
        if not has.all():  # optimal: record and drop
            objective[ids[~has]] = -T[~has, d, -1]
            ids, T, basis, reduced, negative = (ids[has], T[has], basis[has], reduced[has],
                                                negative[has])
        if ids.size == 0:
            break
        g = np.arange(ids.size)
        enter = negative.argmax(axis=1) if it >= bland_after else reduced.argmin(axis=1)
        col = T[g, :d, enter]                                  # (g, d)
        ok = col > tol
        stuck = ~ok.any(axis=1)  # no pivot row (round-off only: phase 1 is bounded)
        if stuck.any():
            objective[ids[stuck]] = -T[stuck, d, -1]
            keep = ~stuck
            ids, T, basis, enter, col, ok = (ids[keep], T[keep], basis[keep], enter[keep],
                                             col[keep], ok[keep])
            if ids.size == 0:
                break
            g = np.arange(ids.size)
        rhs = T[:, :d, -1]
        ratio = np.where(ok, rhs / np.where(ok, col, 1.0), np.inf)
        best = ratio.min(axis=1, keepdims=True)
        ties = ok & (ratio <= best + tol * (1.0 + np.abs(best)))
        # Bland: among tied rows, the smallest basic variable leaves
        leave = np.where(ties, basis, np.iinfo(np.int64).max).argmin(axis=1)
        piv_row = T[g, leave] / col[g, leave][:, None]
        T -= T[g, :, enter][:, :, None] * piv_row[:, None, :]
        T[g, leave] = piv_row
        basis[g, leave] = enter
    # problems still pivoting after the limit keep their current (upper-bound) objective
    objective[ids] = -T[:, d, -1]
    return np.maximum(objective, 0.0)


def origin_inside_hull(points: np.ndarray, tol: float = TOL,
                       workers: int | None = None, backend: str | None = None) -> np.ndarray:
    """Whether the origin is strictly inside the convex hull of each set ``points (G, N, d)``.

    Returns ``(G,)`` bool; see the module docstring for the method. Zero rows are allowed
    (they change nothing). ``workers``: threads (default :data:`WORKERS`), each pivoting
    its share of the problems. ``backend``: ``"compiled"`` (default with numba) or
    ``"numpy"`` (lock step, blocks of :data:`BLOCK` problems); the same answers.
    """
    backend = resolve(backend)
    W = np.asarray(points, dtype=float)
    if W.ndim != 3:
        raise ValueError(f"points must have shape (G, N, d), got {W.shape}")
    if W.shape[1] == 0:
        return np.zeros(W.shape[0], dtype=bool)
    scale = np.max(np.linalg.norm(W, axis=-1), axis=1)
    scale = np.where(scale > 0.0, scale, 1.0)
    W = W / scale[:, None, None]
    full = rank_full(W, tol, gram=backend == "compiled")
    out = np.zeros(W.shape[0], dtype=bool)
    if not full.any():
        return out
    A = np.ascontiguousarray(np.swapaxes(W[full], 1, 2))   # (g, d, N)
    b = -A.sum(axis=2)
    n = WORKERS if workers is None else max(1, int(workers))
    if backend == "compiled":
        from ._simplex_compiled import phase_one_objectives

        objective = split_run(lambda k: phase_one_objectives(A[k], b[k], tol), len(A), n)
    else:
        blocks = [slice(a, a + BLOCK) for a in range(0, len(A), BLOCK)]

        def run(k: slice) -> np.ndarray:
            return _phase_one(A[k], b[k], tol)

        if n > 1 and len(blocks) > 1:
            with ThreadPoolExecutor(max_workers=min(n, len(blocks))) as pool:
                objective = np.concatenate(list(pool.map(run, blocks)))
        else:
            objective = np.concatenate([run(k) for k in blocks])
    out[full] = objective <= tol * (1.0 + np.abs(b).sum(axis=1))
    return out

"""The phase-1 simplex of :mod:`graspviz.quality.positive_span`, one problem after another,
compiled by numba.

The same tableau, pivot rules (Dantzig's, then Bland's after ``3 (N + d)`` pivots) and
tolerances as the lock-step numpy code there, as loops over one problem's ``(d + 1) x
(N + d + 1)`` tableau (about 2.6 kB for 40 points in ``R^6``: it stays in cache).
``nogil``: chunks of problems run on threads side by side. Compiled on first use and
cached beside this file (``cache=True``).
"""

from __future__ import annotations

import numpy as np
from numba import njit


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

"""The polar walks of :mod:`graspviz.quality.polar`, one grasp after another, compiled.

The same algorithm as the lock-step numpy code there (start vertices from the directions
of smallest support function, norm-climbing walks on simplex tableaux updated by rank-one
steps, a walk stops at a vertex an earlier walk of its grasp visited, each end vertex
solved again on the exact wrenches, the support function on the exact wrenches as the
bound), written as loops over one grasp's ``(N, d)`` wrenches and compiled by numba
(``nogil``: chunks of grasps run on threads side by side). A lock-step numpy step touches
every live walk's ``d x N`` tableau in several passes through memory; here a walk's
tableau (about 2 kB) stays in the CPU's cache. The walks of one grasp run one after the
other, so a walk that meets an earlier one's vertex stops (the numpy code, with all walks
in step, stops whichever arrives second): the same vertices are climbed to, and the two
agree to round-off (``tests/quality/test_backends.py``; against Qhull:
``tests/quality/test_polar.py``).

numba compiles these functions on first use (a few seconds) and caches the machine code
beside this file (``cache=True``); later processes load it.
"""

from __future__ import annotations

import numpy as np
from numba import njit

# the statuses of a walk (as in polar._climb)
_STOPPED, _LOCAL_MAX, _UNBOUNDED, _MERGED, _FAILED = 0, 1, 2, 3, 4


@njit(cache=True, nogil=True)
def _invert(B: np.ndarray, out: np.ndarray) -> bool:
    """``out = B^-1`` by Gauss-Jordan elimination with partial pivoting; False if a pivot
    is exactly 0 (a singular basis)."""
    d = B.shape[0]
    A = B.copy()
    for i in range(d):
        for j in range(d):
            out[i, j] = 1.0 if i == j else 0.0
    for c in range(d):
        p, big = c, abs(A[c, c])
        for r in range(c + 1, d):
            if abs(A[r, c]) > big:
                p, big = r, abs(A[r, c])
        if big == 0.0:
            return False
        if p != c:
            for j in range(d):
                A[c, j], A[p, j] = A[p, j], A[c, j]
                out[c, j], out[p, j] = out[p, j], out[c, j]
        f = 1.0 / A[c, c]
        for j in range(d):
            A[c, j] *= f
            out[c, j] *= f
        for r in range(d):
            if r != c and A[r, c] != 0.0:
                m = A[r, c]
                for j in range(d):
                    A[r, j] -= m * A[c, j]
                    out[r, j] -= m * out[c, j]
    return True


@njit(cache=True, nogil=True)
def _norm(v: np.ndarray) -> float:
    s = 0.0
    for i in range(v.size):
        s += v[i] * v[i]
    return np.sqrt(s)


@njit(cache=True, nogil=True)
def _key(basis: np.ndarray, N: int, tmp: np.ndarray) -> int:
    """One integer per vertex: the sorted basis in base ``N`` (insertion sort: d <= 6)."""
    d = basis.size
    for i in range(d):
        tmp[i] = basis[i]
    for i in range(1, d):
        v, j = tmp[i], i - 1
        while j >= 0 and tmp[j] > v:
            tmp[j + 1] = tmp[j]
            j -= 1
        tmp[j + 1] = v
    key, power = 0, 1
    for i in range(d):
        key += tmp[i] * power
        power *= N
    return key


@njit(cache=True, nogil=True)
def _seen(key: int, visited: np.ndarray, n: int) -> bool:
    for i in range(n):
        if visited[i] == key:
            return True
    return False


@njit(cache=True, nogil=True)
def _products(WT: np.ndarray, v: np.ndarray, out: np.ndarray) -> None:
    """``out_j = w_j . v`` for ``WT (d, N)`` (the inner loop runs along the wrenches)."""
    d, N = WT.shape
    for j in range(N):
        out[j] = 0.0
    for i in range(d):
        vi = v[i]
        for j in range(N):
            out[j] += WT[i, j] * vi


@njit(cache=True, nogil=True)
def _to_vertex(WT, u, fallback, tol, basis, ws_N, ws_N2, tight, Q, v, w) -> bool:
    """From ``y = 0`` along ``u``, then along its projection onto the tight rows' null
    space, until ``d`` wrenches (columns of ``WT (d, N)``) are tight; fills ``basis``.
    False if a direction meets no constraint (the polar is unbounded: no force closure)."""
    d, N = WT.shape
    slack, s = ws_N, ws_N2
    for j in range(N):
        slack[j] = 1.0
        tight[j] = False
    for k in range(d):
        for i in range(d):
            v[i] = u[i]
        for r in range(k):           # v = u minus its part in the tight rows' span
            dot = 0.0
            for i in range(d):
                dot += Q[r, i] * u[i]
            for i in range(d):
                v[i] -= dot * Q[r, i]
        nv = _norm(v)
        if k and nv < 1e-9:          # u in that span (non-generic): another direction
            for i in range(d):
                v[i] = fallback[i]
            for r in range(k):
                dot = 0.0
                for i in range(d):
                    dot += Q[r, i] * fallback[i]
                for i in range(d):
                    v[i] -= dot * Q[r, i]
            nv = _norm(v)
        v /= max(nv, 1e-300)
        _products(WT, v, s)
        # ratio test by the inverse ratios (s - tol) / slack: the largest blocks first
        best, jb = -np.inf, -1
        for j in range(N):
            r = 0.0 if tight[j] else (s[j] - tol) / max(slack[j], 1e-200)
            if r > best:
                best, jb = r, j
        if not best > 0.0:
            return False
        step = slack[jb] / s[jb]
        for j in range(N):
            slack[j] = max(slack[j] - step * s[j], 0.0)
        basis[k] = jb
        tight[jb] = True
        for i in range(d):
            w[i] = WT[i, jb]
        for r in range(k):
            dot = 0.0
            for i in range(d):
                dot += Q[r, i] * w[i]
            for i in range(d):
                w[i] -= dot * Q[r, i]
        nw = max(_norm(w), 1e-300)
        for i in range(d):
            Q[k, i] = w[i] / nw
    return True


@njit(cache=True, nogil=True)
def _factor(WT, basis, E, S, y, Wy, B, Binv) -> bool:
    """The tableau of the vertex ``basis``: edges ``E (d, d)`` (rows), ``S = E W^T``,
    ``y = B^-1 1`` and ``W y``."""
    d, N = WT.shape
    for k in range(d):
        for i in range(d):
            B[k, i] = WT[i, basis[k]]
    if not _invert(B, Binv):
        return False
    for k in range(d):
        for i in range(d):
            E[k, i] = -Binv[i, k]
    for i in range(d):
        y[i] = np.sum(Binv[i])
    for k in range(d):
        _products(WT, E[k], S[k])
    _products(WT, y, Wy)
    return True


@njit(cache=True, nogil=True)
def _climb(WT, basis, tol, max_pivots, refactor, visited, n_visited, track, ws):
    """Climb from the vertex ``basis`` to farther adjacent vertices while there is one
    (see :func:`graspviz.quality.polar._climb`); returns ``(status, n_visited)``, the end
    vertex in ``ws.y`` and its basis in ``basis``."""
    d, N = WT.shape
    E, S, y, Wy, B, Binv, inv, J, T, norm2, in_basis, e, s_k, col, tmp = ws
    if not _factor(WT, basis, E, S, y, Wy, B, Binv):
        return _FAILED, n_visited
    for it in range(max_pivots):
        if it and it % refactor == 0:
            if not _factor(WT, basis, E, S, y, Wy, B, Binv):
                return _FAILED, n_visited
        for j in range(N):
            in_basis[j] = False
        for k in range(d):
            in_basis[basis[k]] = True
        for j in range(N):
            inv[j] = 0.0 if in_basis[j] else 1.0 / max(max(1.0 - Wy[j], 0.0), 1e-200)
        cur = 0.0
        for i in range(d):
            cur += y[i] * y[i]
        unbounded = False
        for k in range(d):
            en2, ey = 0.0, 0.0
            for i in range(d):
                en2 += E[k, i] * E[k, i]
                ey += E[k, i] * y[i]
            t = tol * np.sqrt(en2)
            best, jb = -np.inf, 0
            for j in range(N):
                r = (S[k, j] - t) * inv[j]
                if r > best:
                    best, jb = r, j
            J[k] = jb
            if best > 0.0:
                T[k] = max(1.0 - Wy[jb], 0.0) / S[k, jb]
            else:
                T[k] = 0.0
                unbounded = True
            norm2[k] = cur + T[k] * (2.0 * ey + T[k] * en2)
        kb = 0
        for k in range(1, d):
            if norm2[k] > norm2[kb]:
                kb = k
        if unbounded:
            return _UNBOUNDED, n_visited
        if norm2[kb] <= cur * (1.0 + 1e-12):
            return _LOCAL_MAX, n_visited
        # pivot: the edge kb to its far end, the wrench jb joins the basis
        jb, step = J[kb], T[kb]
        for i in range(d):
            e[i] = E[kb, i]
            col[i] = S[i, jb]
        for j in range(N):
            s_k[j] = S[kb, j]
        col[kb] += 1.0
        pivot = S[kb, jb]
        for i in range(d):
            col[i] /= pivot
            y[i] += step * e[i]
        for j in range(N):
            Wy[j] += step * s_k[j]
        for m in range(d):
            c = col[m]
            for i in range(d):
                E[m, i] -= c * e[i]
            for j in range(N):
                S[m, j] -= c * s_k[j]
        basis[kb] = jb
        if track:
            key = _key(basis, N, tmp)
            if _seen(key, visited, n_visited):
                return _MERGED, n_visited
            visited[n_visited] = key
            n_visited += 1
    return _STOPPED, n_visited


@njit(cache=True, nogil=True)
def _support_distance(WT: np.ndarray, Y: np.ndarray, h: np.ndarray) -> float:
    """``max_j w_j . Y / |Y|`` (inf for a zero or non-finite ``Y``)."""
    n = _norm(Y)
    if not (np.isfinite(n) and n > 0.0):
        return np.inf
    _products(WT, Y, h)
    return h.max() / n


@njit(cache=True, nogil=True)
def _starts(WT: np.ndarray, DT: np.ndarray, M: int, acc: np.ndarray, h: np.ndarray,
            starts: np.ndarray) -> float:
    """The support function ``h_a = max_j w_j . u_a`` of ``WT (d, N)`` on the directions
    ``DT (d, n)`` (into ``h``), the indices of its ``M`` smallest values, smallest first,
    ties by index (numpy's stable argsort; into ``starts``); returns ``min h``."""
    d, N = WT.shape
    n = DT.shape[1]
    for a in range(n):
        h[a] = -np.inf
    for j in range(N):
        for a in range(n):
            acc[a] = 0.0
        for i in range(d):
            w = WT[i, j]
            for a in range(n):
                acc[a] += w * DT[i, a]
        for a in range(n):
            h[a] = max(h[a], acc[a])
    for m in range(M):
        best, ab = np.inf, -1
        for a in range(n):
            if h[a] < best:
                taken = False
                for q in range(m):
                    if starts[q] == a:
                        taken = True
                        break
                if not taken:
                    best, ab = h[a], a
        starts[m] = ab
    return h[starts[0]]


@njit(cache=True, nogil=True)
def polar_bounds(W: np.ndarray, jog: np.ndarray, ids: np.ndarray, DT: np.ndarray, M: int,
                 tol: float, max_pivots: int, refactor: int, track: bool,
                 fallback: np.ndarray) -> np.ndarray:
    """Normalised epsilon bound of the closing grasps ``ids`` of ``W (G, N, d)``: ``(g,)``.

    ``jog (G, N)``: the walks' scaling of each wrench; ``DT (d, n)``: unit directions (as
    columns); ``M`` walks per grasp, from the ``M`` directions of smallest support
    function.
    """
    G, N, d = W.shape
    n_dirs = DT.shape[1]
    out = np.zeros(ids.size)
    visited = np.empty(M * (max_pivots + 1), dtype=np.int64)
    basis = np.empty(d, dtype=np.int64)
    Binv = np.empty((d, d))
    B = np.empty((d, d))
    Y = np.empty(d)
    u = np.empty(d)
    ws_N, ws_N2 = np.empty(N), np.empty(N)
    tight = np.zeros(N, dtype=np.bool_)
    Q, v, w = np.zeros((d, d)), np.empty(d), np.empty(d)
    Wg, Wjg = np.empty((d, N)), np.empty((d, N))
    acc, h = np.empty(n_dirs), np.empty(n_dirs)
    starts = np.empty(M, dtype=np.int64)
    ws = (np.empty((d, d)), np.empty((d, N)), np.empty(d), np.empty(N), np.empty((d, d)),
          np.empty((d, d)), np.empty(N), np.empty(d, dtype=np.int64), np.empty(d),
          np.empty(d), np.zeros(N, dtype=np.bool_), np.empty(d), np.empty(N), np.empty(d),
          np.empty(d, dtype=np.int64))
    y = ws[2]
    for q in range(ids.size):
        g = ids[q]
        for j in range(N):                  # this grasp's wrenches as columns
            for i in range(d):
                Wg[i, j] = W[g, j, i]
                Wjg[i, j] = W[g, j, i] * jog[g, j]
        bound = _starts(Wg, DT, M, acc, h, starts)
        n_visited = 0
        for s_i in range(M):
            for i in range(d):
                u[i] = DT[i, starts[s_i]]
            if not _to_vertex(Wjg, u, fallback, tol, basis, ws_N, ws_N2, tight, Q, v, w):
                continue
            if track:
                key = _key(basis, N, ws[14])
                if _seen(key, visited, n_visited):
                    continue
                visited[n_visited] = key
                n_visited += 1
            status, n_visited = _climb(Wjg, basis, tol, max_pivots, refactor, visited,
                                       n_visited, track, ws)
            if status != _LOCAL_MAX and status != _STOPPED:
                continue
            bound = min(bound, _support_distance(Wg, y, ws_N))
            for k in range(d):              # the end basis solved on the exact wrenches
                for i in range(d):
                    B[k, i] = Wg[i, basis[k]]
            if _invert(B, Binv):
                for i in range(d):
                    Y[i] = np.sum(Binv[i])
                bound = min(bound, _support_distance(Wg, Y, ws_N))
        out[q] = max(bound, 0.0)
    return out

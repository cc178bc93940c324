"""The Ferrari-Canny epsilon by walks on the vertices of the polar polytope, many grasps at once.

For wrenches ``w_1 .. w_N`` in ``R^d`` (one grasp) with the origin strictly inside
``P = conv(w)``, let ``Q = {y : w_j . y <= 1 for all j}`` be its **polar** (bounded exactly
when the origin is strictly inside ``P``). A vertex ``y`` of ``Q`` (``d`` linearly
independent constraints tight: a *basis*) is a facet ``{x : y . x = 1}`` of ``P``, at
distance ``1 / |y|`` from the origin; so epsilon, the smallest facet distance, is
``1 / max |y|`` over ``Q``: the maximum of a convex function over a polytope, which has
local maxima. An exact method enumerates the facets (Qhull, :func:`graspviz.quality.
hull_epsilon`); this module does a local search, per grasp:

1. the support function ``h(u) = max_j w_j . u`` (an upper bound on epsilon for every unit
   ``u``) on a fixed, seeded set of ``n_directions`` directions;
2. from each of the ``n_starts`` directions with the smallest ``h``: move from ``y = 0``
   along it, then along its projection onto the tight constraints' null space, until ``d``
   constraints are tight (a vertex);
3. **climb**: follow all ``d`` edges of the vertex to their far ends (a ratio test each),
   move to the farthest neighbour while it is farther, stop at a vertex none of whose
   neighbours is (a locally nearest facet of ``P``). Each walk keeps the simplex method's
   tableau (its edge directions ``E (d, d)``, their products with every wrench
   ``S (d, N)``, the vertex and its slacks), so a pivot is a rank-one update, no matrix
   product; the tableau is computed afresh every ``REFACTOR`` pivots. A walk stops early
   at a vertex an earlier walk of its grasp visited (the climb from a vertex is determined
   by the vertex, so it would only repeat that walk).

Each vertex visited is a facet, so the answer (the smallest over the walks and the sampled
``h``) is an **upper bound** on epsilon, exact when one walk ends on the nearest facet; a
walk can stop on a local maximum of ``|y|`` instead (``random_grasps(12, 500, 5)`` grasp
340 at mu = 0.5 in ``tests/quality``: 0.176643 against Qhull's 0.175985).
:func:`graspviz.quality.epsilon` therefore proves each bound
(:mod:`graspviz.quality.certificate`, from the best end vertex that :func:`polar_walks`
returns) or takes Qhull's value. Grasp polars
are highly degenerate (a facet often holds one contact's whole friction cone), so the walks
run on wrenches scaled by ``1 + joggle * U(0, 1)`` (seeded), and each end basis is solved
again on the exact wrenches. The value reported is the support function ``h`` on the exact
wrenches in the walks' end directions: a bound whatever round-off did to a walk.

The kernels are loops over one grasp's ``(N, d)`` wrenches (a walk's tableau stays in the
CPU's cache), compiled through :func:`graspviz._jit.njit` (``nogil``: chunks of grasps run
on threads side by side). ``tests/quality/lockstep.py`` holds the same algorithm in numpy
lock step as the tests' oracle.
"""

from __future__ import annotations

import os

import numpy as np

from .._jit import njit
from .positive_span import split_run

__all__ = ["DEFAULT_DIRECTIONS", "DEFAULT_STARTS", "JOGGLE", "direction_set", "invert",
           "polar_epsilon", "polar_walks", "walk_setup"]

#: Tolerance on ratios, relative to the largest wrench norm (scaled to 1).
TOL = 1e-9
#: Walks per grasp and the directions they are chosen from (see :func:`polar_epsilon`).
DEFAULT_STARTS = 12
DEFAULT_DIRECTIONS = 64
#: Relative scaling noise that makes the walks' vertices simple.
JOGGLE = 1e-7
#: Pivots after which a walk stops (its vertex is still a facet: an upper bound).
MAX_PIVOTS = 200
#: Threads :func:`polar_epsilon` uses by default (two at most: the chunks share memory
#: bandwidth, and a machine's other cores are often busy).
WORKERS = min(2, os.cpu_count() or 1)
#: Pivots between refactorisations of the basis inverse (rank-one updates drift).
REFACTOR = 12


def direction_set(n: int, d: int, seed: int = 0) -> np.ndarray:
    """``n`` unit directions in ``R^d``, ``(n, d)``: the ``2 d`` axis directions, then seeded
    Gaussian ones (numpy ``default_rng(seed)``) normalised."""
    axes = np.vstack([np.eye(d), -np.eye(d)])
    rng = np.random.default_rng(seed)
    extra = rng.normal(size=(max(n - 2 * d, 0), d))
    extra /= np.linalg.norm(extra, axis=1, keepdims=True)
    return np.vstack([axes, extra])[:n]


def _normalised(W: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    W = np.asarray(W, dtype=float)
    scale = np.max(np.linalg.norm(W, axis=-1), axis=1)
    scale = np.where(scale > 0.0, scale, 1.0)
    return W / scale[:, None, None], scale


def _normalised(W: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    W = np.asarray(W, dtype=float)
    scale = np.max(np.linalg.norm(W, axis=-1), axis=1)
    scale = np.where(scale > 0.0, scale, 1.0)
    return W / scale[:, None, None], scale


#: The end of a walk (:func:`_climb`): stopped at ``MAX_PIVOTS``, at a local maximum, on an
#: unbounded edge, at a vertex an earlier walk visited, on a singular basis.
_STOPPED, _LOCAL_MAX, _UNBOUNDED, _MERGED, _FAILED = 0, 1, 2, 3, 4


@njit(cache=True, nogil=True)
def invert(B: np.ndarray, out: np.ndarray) -> bool:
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
def _minus_span(Q: np.ndarray, k: int, x: np.ndarray, out: np.ndarray) -> None:
    """``out = x`` minus its components along the orthonormal rows ``Q[:k]`` (Gram-Schmidt,
    one row after another)."""
    d = x.size
    for i in range(d):
        out[i] = x[i]
    for r in range(k):
        dot = 0.0
        for i in range(d):
            dot += Q[r, i] * out[i]
        for i in range(d):
            out[i] -= dot * Q[r, i]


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
        _minus_span(Q, k, u, v)      # v = u minus its part in the tight rows' span
        nv = _norm(v)
        if k and nv < 1e-9:          # u in that span (non-generic): another direction
            _minus_span(Q, k, fallback, v)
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
        _minus_span(Q, k, WT[:, jb], w)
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
    if not invert(B, Binv):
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
    (step 3 of the module notes); returns ``(status, n_visited)``, the end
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
                 fallback: np.ndarray, best: np.ndarray) -> np.ndarray:
    """Normalised epsilon bound of the closing grasps ``ids`` of ``W (G, N, d)``: ``(g,)``.

    ``jog (G, N)``: the walks' scaling of each wrench; ``DT (d, n)``: unit directions (as
    columns); ``M`` walks per grasp, from the ``M`` directions of smallest support
    function. ``best (g, d)`` receives, per grasp, the end basis whose vertex (solved on
    the exact wrenches) has the smallest support distance (-1 where no walk ended): the
    apex :func:`graspviz.quality.certificate.certify` starts from.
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
        apex = np.inf
        for k in range(d):
            best[q, k] = -1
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
            if invert(B, Binv):
                for i in range(d):
                    Y[i] = np.sum(Binv[i])
                at = _support_distance(Wg, Y, ws_N)
                bound = min(bound, at)
                if at < apex:
                    apex = at
                    for k in range(d):
                        best[q, k] = basis[k]
        out[q] = max(bound, 0.0)
    return out


def walk_setup(W: np.ndarray, closed: np.ndarray, n_starts: int, n_directions: int,
               joggle: float, seed: int) -> tuple:
    """What the walks of :func:`polar_epsilon` start from: the wrenches ``W (G, N, d)``
    scaled to a largest norm of 1 and the scales ``(G,)``, the grasps to walk on (closing,
    and ``N > d``; else none), the directions ``D``, the walks per grasp ``M`` and the
    seeded joggle factors ``(G, N)``."""
    W, scale = _normalised(W)
    G, N, d = W.shape
    go = np.flatnonzero(closed) if N > d else np.zeros(0, dtype=np.int64)
    D = direction_set(max(n_directions, n_starts), d, seed)
    M = min(n_starts, len(D))
    rng = np.random.default_rng(seed)
    jog = 1.0 + joggle * rng.uniform(size=(G, N))
    return W, scale, go, D, M, jog


def polar_walks(W: np.ndarray, closed: np.ndarray, n_starts: int = DEFAULT_STARTS,
                n_directions: int = DEFAULT_DIRECTIONS, joggle: float = JOGGLE,
                seed: int = 0, workers: int | None = None) -> tuple:
    """The walks of :func:`polar_epsilon`, with what a proof needs.

    Returns ``(Wn, scale, go, bounds, bases)``: the wrenches scaled to a largest norm of 1
    ``(G, N, d)`` and the scales ``(G,)``, the grasps walked on ``go (g,)``, their
    normalised bounds ``(g,)`` (epsilon is at most ``bounds * scale[go]``) and the basis of
    each one's best end vertex ``(g, d)`` (``polar_bounds``'s ``best``).
    """
    Wn, scale, go, D, M, jog = walk_setup(W, closed, n_starts, n_directions, joggle, seed)
    N, d = Wn.shape[1:]
    bases = np.full((go.size, d), -1, dtype=np.int64)
    if go.size == 0:
        return Wn, scale, go, np.zeros(0), bases
    n = WORKERS if workers is None else max(1, int(workers))
    Wn = np.ascontiguousarray(Wn)
    DT = np.ascontiguousarray(D.T)
    fallback = direction_set(2 * d + 1, d, seed=1)[-1]
    track = N ** d < 2 ** 62     # the vertex keys are exact integers
    bounds = split_run(lambda k: polar_bounds(Wn, jog, go[k], DT, M, TOL, MAX_PIVOTS,
                                              REFACTOR, track, fallback, bases[k]),
                       go.size, n)
    return Wn, scale, go, bounds, bases


def polar_epsilon(W: np.ndarray, closed: np.ndarray, n_starts: int = DEFAULT_STARTS,
                  n_directions: int = DEFAULT_DIRECTIONS, joggle: float = JOGGLE,
                  seed: int = 0, workers: int | None = None) -> np.ndarray:
    """Smallest facet distance found by ``n_starts`` norm-climbing walks per grasp.

    Parameters
    ----------
    W : ndarray, shape (G, N, d)
        Wrenches of each grasp.
    closed : ndarray of bool, shape (G,)
        Force closure of each grasp (the others get 0).
    n_starts, n_directions
        Walks per grasp, started from the ``n_starts`` directions of smallest support
        function out of :func:`direction_set` ``(n_directions, d, seed)``.
    joggle : float
        The walks run on the wrenches scaled by ``1 + joggle * U(0, 1)`` (seeded), which
        makes the many degenerate vertices of grasp polars (a contact's cone edges share
        facets) simple; each end vertex's facet is then recomputed on the exact wrenches.
    workers : int, optional
        Threads that process parts of the grasps side by side (the compiled loops release
        the GIL); default :data:`WORKERS`. The result
        does not depend on it (the grasps are independent, the joggle is drawn first).
    Returns
    -------
    ndarray, shape (G,)
        For each closing grasp, an upper bound on its epsilon: the smallest support function
        ``h(u) = max_j w_j . u`` (on the exact wrenches, so a bound whatever the walks did)
        over the sampled directions and the directions of each walk's end vertex, joggled
        and solved again on the exact wrenches. At a vertex of the exact ``Q``, ``h`` is
        its facet distance, so the value is epsilon when a walk ends on the nearest facet.
    """
    _Wn, scale, go, bounds, _bases = polar_walks(W, closed, n_starts, n_directions, joggle,
                                                 seed, workers)
    out = np.zeros(len(scale))
    out[go] = bounds * scale[go]
    return out

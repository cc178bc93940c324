"""The Ferrari-Canny epsilon by walks on the vertices of the polar polytope, many grasps at once.

For wrenches ``w_1 .. w_N`` in ``R^d`` (one grasp) with the origin strictly inside
``P = conv(w)``, let ``Q = {y : w_j . y <= 1 for all j}`` be its **polar** (bounded exactly
when the origin is strictly inside ``P``). A vertex ``y`` of ``Q`` (``d`` linearly
independent constraints tight: a *basis*) is a facet ``{x : y . x = 1}`` of ``P``, at
distance ``1 / |y|`` from the origin; so epsilon, the smallest facet distance, is
``1 / max |y|`` over ``Q``: the maximum of a convex function over a polytope, which has
local maxima. A vectorised exact method would have to enumerate facets (Qhull finds about
1,600 on the benchmark's 5-contact, 40-wrench grasps); this module does a local search:

1. the support function ``h(u) = max_j w_j . u`` (an upper bound on epsilon for every unit
   ``u``) on a fixed, seeded set of ``n_directions`` directions, by one matrix product;
2. from each of the ``n_starts`` directions with the smallest ``h``: move from ``y = 0``
   along it, then along its projection onto the tight constraints' null space, until ``d``
   constraints are tight (a vertex);
3. **climb**: follow all ``d`` edges of the vertex to their far ends (a ratio test each),
   move to the farthest neighbour while it is farther, stop at a vertex none of whose
   neighbours is (a locally nearest facet of ``P``). Each walk keeps the simplex method's
   tableau (its edge directions, their products with every wrench, the vertex and its
   slacks), so a pivot is a rank-one update, no matrix product; the tableau is computed
   afresh every ``REFACTOR`` pivots.

The walks run in lock step, ``(walks, d, N)`` arrays, no Python loop per grasp; a walk
leaves the arrays when it ends, and also when it reaches a vertex that another walk of its
grasp is at or has been at (the climb from a vertex is determined by the vertex, so it
would only repeat that walk). Chunks of ``PROBLEMS_PER_CHUNK`` walks run on ``WORKERS``
threads. Each vertex visited is a facet, so the answer (the smallest over the walks and
the sampled ``h``) is an **upper bound** on epsilon, exact when one walk ends on the
nearest facet. How often that happens is measured, not proved: see
:func:`graspviz.quality.closure.epsilon` for the figures and ``tests/quality/test_polar.py``
for the check against Qhull. Grasp polars are highly degenerate (on the benchmark's grasps
most end vertices have 11 tight wrenches: a facet that holds one contact's whole friction
cone and 3 more), so the walks run on wrenches scaled by ``1 + joggle * U(0, 1)``
(seeded), and each end basis is solved again on the exact wrenches. The value reported is
the support function ``h`` on the exact wrenches in the walks' end directions: a bound
whatever round-off did to a walk.

Two implementations (``backend``): ``"compiled"`` (the default,
:mod:`._polar_compiled`) runs the walks of one grasp after another as numba-compiled loops,
so a walk's tableau stays in the CPU's cache; ``"numpy"`` runs them in lock step as
described here. They agree to round-off (6e-12 relative on the benchmark's grasps). The
compiled walks take 0.27 s wall on two threads for the benchmark's 10,000 grasps (0.52 s
CPU; about three quarters of it reaching the start vertices, a quarter the climbs), the
lock-step ones about 1.1 s on a quiet machine. In lock step (figures from
``benchmarks/bench_hypotheses.py``, 10,000 grasps, 8,062 closing, 12
starts, measured): 96,744 walks, 376,765 walk-pivot steps (ratio tests of a live walk) in
19 lock-step pivots per chunk on average (24 at most); 73,284 walks stop at a vertex
another walk of their grasp has visited (after 4 steps, median), the other 23,460 (2.9 per
grasp) at a local maximum (after 3, median; 11 for 1 %). Every array operation of a step
touches the ``d x N`` tableau of each live walk, so the climbs cost about three quarters
of the time (one CPU, about 5 microseconds per walk-pivot step), reaching the start
vertices about a sixth, the sampled support function 2 %.
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from ._backend import resolve, split_run

__all__ = ["DEFAULT_DIRECTIONS", "DEFAULT_STARTS", "JOGGLE", "direction_set", "polar_epsilon"]

#: Tolerance on ratios, relative to the largest wrench norm (scaled to 1).
TOL = 1e-9
#: Walks per grasp and the directions they are chosen from (see :func:`polar_epsilon`).
DEFAULT_STARTS = 12
DEFAULT_DIRECTIONS = 64
#: Relative scaling noise that makes the walks' vertices simple.
JOGGLE = 1e-7
#: Pivots after which a walk stops (its vertex is still a facet: an upper bound).
MAX_PIVOTS = 200
#: Walks processed together (memory: about 20 kB each).
PROBLEMS_PER_CHUNK = 4096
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


def _inv(B: np.ndarray) -> np.ndarray:
    """Batched inverse; an exactly singular basis gets its pseudo-inverse."""
    try:
        return np.linalg.inv(B)
    except np.linalg.LinAlgError:
        out = np.empty_like(B)
        singular = np.linalg.det(B) == 0.0        # the same LU factorisation as inv's
        out[~singular] = np.linalg.inv(B[~singular])
        out[singular] = np.linalg.pinv(B[singular])
        return out


def _grouped(W: np.ndarray, v: np.ndarray, M: int) -> np.ndarray:
    """``w_j . v`` for ``W (g, N, d)`` and ``v (g * M, d)``, walk ``p`` on grasp ``p // M``:
    ``(g * M, N)``, one matrix product per grasp."""
    g, N, d = W.shape
    return np.matmul(W, v.reshape(g, M, d).transpose(0, 2, 1)).transpose(0, 2, 1).reshape(-1, N)


def _to_vertex(W: np.ndarray, u: np.ndarray):
    """From ``y = 0`` move along ``u (g * M, d)`` (``M`` directions per grasp of
    ``W (g, N, d)``), then along its projection onto the tight constraints' null space,
    until ``d`` constraints are tight: a vertex of ``Q``.

    Returns ``(y (P, d), basis (P, d) int, ray (P,) bool)``, ``P = g * M``; ``ray`` marks
    problems where a direction met no constraint (``Q`` unbounded: not in force closure).
    """
    g, N, d = W.shape
    P = len(u)
    M = P // g
    y = np.zeros((P, d))
    basis = np.zeros((P, d), dtype=np.int64)
    Qb = np.zeros((P, d, d))            # orthonormal basis of the tight rows' span
    ray = np.zeros(P, dtype=bool)
    slack = np.ones((P, N))
    inv = np.ones((P, N))               # 1 / slack, 0 on the tight rows
    rows = np.arange(P)
    grp = rows // M
    fallback = direction_set(2 * d + 1, d, seed=1)[-1:]  # one generic direction
    v = u.copy()
    for k in range(d):
        if k:
            q = Qb[:, :k]                                           # (P, k, d)
            v = u - np.einsum("pkd,pk->pd", q, np.einsum("pkd,pd->pk", q, u))
            weak = np.linalg.norm(v, axis=1) < 1e-9
            if weak.any():  # u in the tight rows' span (non-generic): another direction
                alt = np.broadcast_to(fallback, (int(weak.sum()), d))
                qw = q[weak]
                v[weak] = alt - np.einsum("pkd,pk->pd", qw, np.einsum("pkd,pd->pk", qw, alt))
        v /= np.maximum(np.linalg.norm(v, axis=1, keepdims=True), 1e-300)
        s = _grouped(W, v, M)
        # ratio test by the inverse ratios (s - tol) / slack: the largest blocks first
        R = (s - TOL) * inv
        j = R.argmax(axis=1)
        blocked = R[rows, j] > 0.0
        ray |= ~blocked
        step = np.where(blocked, slack[rows, j] / np.where(blocked, s[rows, j], 1.0), 0.0)
        y += step[:, None] * v
        slack -= step[:, None] * s
        np.maximum(slack, 0.0, out=slack)
        inv = 1.0 / np.maximum(slack, 1e-200)
        basis[:, k] = j
        inv[rows[:, None], basis[:, :k + 1]] = 0.0
        w = W[grp, j]
        if k:
            w = w - np.einsum("pkd,pk->pd", Qb[:, :k], np.einsum("pkd,pd->pk", Qb[:, :k], w))
        Qb[:, k] = w / np.maximum(np.linalg.norm(w, axis=1, keepdims=True), 1e-300)
    return y, basis, ray


def _keys(grp: np.ndarray, basis: np.ndarray, N: int) -> np.ndarray:
    """One integer per (grasp, vertex): the grasp and the sorted basis in base ``N``."""
    d = basis.shape[1]
    return grp * N ** d + (np.sort(basis, axis=1) * N ** np.arange(d)).sum(axis=1)


def _seen(grp: np.ndarray, basis: np.ndarray, N: int, visited: np.ndarray) -> np.ndarray:
    """Walks at a vertex in the sorted ``visited`` keys, or at the vertex of an earlier
    walk of the same grasp in this batch: ``(p,)`` bool."""
    key = _keys(grp, basis, N)
    _, first = np.unique(key, return_index=True)
    out = np.ones(key.size, dtype=bool)
    out[first] = False
    if visited.size:
        at = np.minimum(np.searchsorted(visited, key), visited.size - 1)
        out |= visited[at] == key
    return out


def _add(visited: np.ndarray, grp: np.ndarray, basis: np.ndarray, N: int,
         which: np.ndarray) -> np.ndarray:
    """``visited`` with the keys of the walks ``which`` inserted (it stays sorted)."""
    new = np.sort(_keys(grp[which], basis[which], N))
    return np.insert(visited, np.searchsorted(visited, new), new)


def _climb(W: np.ndarray, basis: np.ndarray, group: np.ndarray
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """From the vertices ``basis (P, d)`` of ``Q`` (walk ``p`` on the wrenches
    ``W[group[p]]``, ``W (g, N, d)``), move to the adjacent vertex of largest
    norm while it is larger (all ``d`` edges are followed to their far ends at each step).

    Each walk keeps a tableau: the ``d`` edge directions ``E (d, d)`` (rows ``e_k``), their
    products with every wrench ``S (d, N)``, ``S_kj = e_k . w_j``, the vertex ``y`` and
    ``W y``; a pivot is one rank-one update of each (the simplex method's tableau update),
    so no matrix product per pivot. Walks of the same ``group (P,)`` (the same grasp) that
    meet at a vertex go on as one. Returns ``(y (P, d), status (P,), basis (P, d))``:
    status 1 a vertex no neighbour of which is farther, 2 an unbounded edge (``Q``
    unbounded), 3 merged into another walk (``y`` = 0), 0 stopped at ``MAX_PIVOTS``.
    """
    _, N, d = W.shape
    P = len(basis)
    status = np.zeros(P, dtype=np.int8)
    y_out = np.zeros((P, d))
    b_out = np.zeros((P, d), dtype=np.int64)
    ids = np.arange(P)
    WT = np.swapaxes(W, 1, 2)                                   # (g, d, N)
    basis = basis.copy()
    grp = np.asarray(group, dtype=np.int64)
    R_buf = np.empty((P, d, N))                                 # scratch, sliced to [:p]
    U_buf = np.empty((P, d, N))

    def factor(grp, basis):
        Binv = _inv(W[grp[:, None], basis])                     # B: the basis wrenches
        E = -np.swapaxes(Binv, 1, 2)                            # rows: the edges e_k
        y = Binv.sum(axis=2)                                    # y = B^-1 1
        return (np.ascontiguousarray(E), np.matmul(E, WT[grp]), y,
                np.matmul(W[grp], y[:, :, None])[:, :, 0])

    E, S, y, Wy = factor(grp, basis)
    visited = np.empty(0, dtype=np.int64)           # keys (grasp, basis) of vertices seen
    # the keys are exact integers while (grasps) * N^d fits in int64 (5 contacts with up to
    # 40 cone edges each); beyond, the walks run without meeting (slower, same bound)
    track = (int(grp.max(initial=0)) + 1) * N ** d < 2 ** 62
    drop = _seen(grp, basis, N, visited) if track else np.zeros(P, dtype=bool)
    if track:
        visited = _add(visited, grp, basis, N, ~drop)
    for it in range(MAX_PIVOTS):
        # walks at a vertex another walk of their grasp is at or has been at (the climb
        # from a vertex is determined by it) were marked in ``drop``: one compaction
        if drop.any():
            status[ids[drop]] = np.where(status[ids[drop]] == 0, 3, status[ids[drop]])
            keep = ~drop
            ids, basis, E, S, y, Wy, grp = (ids[keep], basis[keep], E[keep], S[keep],
                                            y[keep], Wy[keep], grp[keep])
            if ids.size == 0:
                return y_out, status, b_out
        if it and it % REFACTOR == 0:
            E, S, y, Wy = factor(grp, basis)
        p = ids.size
        rows = np.arange(p)
        # ratio test by the inverse ratios (S - tol) / slack, the largest blocking first
        # (constraints with S <= tol never block); the basis rows (slack 0, S = -1 or 0)
        # are left out; the step is then slack / S of the blocking constraint
        slack = np.maximum(1.0 - Wy, 0.0)
        inv = 1.0 / np.maximum(slack, 1e-200)
        inv[rows[:, None], basis] = 0.0
        en2 = np.einsum("pkd,pkd->pk", E, E)
        R = np.subtract(S, (TOL * np.sqrt(en2))[:, :, None], out=R_buf[:p])
        R *= inv[:, None, :]
        J = R.argmax(axis=2)                                    # (p, d)
        blocked = np.take_along_axis(R, J[:, :, None], axis=2)[:, :, 0] > 0.0
        unbounded = ~blocked.all(axis=1)
        S_J = np.take_along_axis(S, J[:, :, None], axis=2)[:, :, 0]
        T = np.where(blocked, slack[rows[:, None], J] / np.where(blocked, S_J, 1.0), 0.0)
        cur = np.einsum("pi,pi->p", y, y)
        norm2 = cur[:, None] + T * (2.0 * np.einsum("pki,pi->pk", E, y) + T * en2)
        k = norm2.argmax(axis=1)
        done = (norm2[rows, k] <= cur * (1.0 + 1e-12)) | unbounded
        if done.any():
            status[ids[done]] = np.where(unbounded[done], 2, 1)
            y_out[ids[done]] = y[done]
            b_out[ids[done]] = basis[done]
        j = J[rows, k]
        e = E[rows, k]                                           # (p, d)
        s_k = S[rows, k]                                         # (p, N): e . w_j
        col = S[rows, :, j]                                      # (p, d): e_m . w_j
        col[rows, k] += 1.0
        col /= np.where(done, 1.0, S[rows, k, j])[:, None]
        col[done] = 0.0                                          # finished: unchanged
        step = np.where(done, 0.0, T[rows, k])
        y += step[:, None] * e
        Wy += step[:, None] * s_k
        E -= col[:, :, None] * e[:, None, :]
        S -= np.multiply(col[:, :, None], s_k[:, None, :], out=U_buf[:p])
        basis[rows, k] = np.where(done, basis[rows, k], j)
        drop = done | _seen(grp, basis, N, visited) if track else done
        if track:
            visited = _add(visited, grp, basis, N, ~drop)
    y_out[ids] = y
    b_out[ids] = basis
    return y_out, status, b_out


def _chunk(W: np.ndarray, Wj: np.ndarray, D: np.ndarray, M: int) -> np.ndarray:
    """Normalised epsilon bound of the closing grasps ``W (g, N, d)`` (``Wj`` joggled)."""
    g, N, d = W.shape
    # one small product per grasp: a single large one would start BLAS threads, whose
    # spinning afterwards costs more CPU than the product
    h = np.matmul(W, D.T).max(axis=1)                                   # (g, dirs)
    starts = np.argsort(h, axis=1, kind="stable")[:, :M]
    best = h.min(axis=1)
    rep = np.repeat(np.arange(g), M)
    y, basis, ray = _to_vertex(Wj, D[starts.reshape(-1)])
    Y = np.zeros((2, rep.size, d))           # end vertices: joggled, and solved exactly
    live = np.flatnonzero(~ray)
    if live.size:
        yv, status, bv = _climb(Wj, basis[live], rep[live])
        ended = (status != 2) & (status != 3)
        fine = live[ended]
        Y[0, fine] = yv[ended]
        Y[1, fine] = _inv(W[rep[fine][:, None], bv[ended]]).sum(axis=2)
    # the support function on the exact wrenches in those directions: a bound
    Y = Y.reshape(2, g, M, d).transpose(1, 0, 2, 3).reshape(g, 2 * M, d)
    norm = np.linalg.norm(Y, axis=2)
    good = np.isfinite(norm) & (norm > 0.0)
    Y = np.where(good[:, :, None], Y, 0.0)
    hw = np.matmul(W, Y.transpose(0, 2, 1)).max(axis=1)                 # (g, 2 M)
    dist = np.where(good, hw / np.where(good, norm, 1.0), np.inf)
    return np.maximum(np.minimum(best, dist.min(axis=1)), 0.0)


def _compiled(W: np.ndarray, jog: np.ndarray, ids: np.ndarray, D: np.ndarray,
              M: int) -> np.ndarray:
    """:func:`_chunk` of the grasps ``ids`` of ``W (G, N, d)`` by the compiled walks
    (:mod:`._polar_compiled`)."""
    from ._polar_compiled import polar_bounds

    _, N, d = W.shape
    fallback = direction_set(2 * d + 1, d, seed=1)[-1]
    track = N ** d < 2 ** 62     # the vertex keys are exact integers
    return polar_bounds(W, jog, ids, np.ascontiguousarray(D.T), M, TOL, MAX_PIVOTS,
                        REFACTOR, track, fallback)


def polar_epsilon(W: np.ndarray, closed: np.ndarray, n_starts: int = DEFAULT_STARTS,
                  n_directions: int = DEFAULT_DIRECTIONS, joggle: float = JOGGLE,
                  seed: int = 0, workers: int | None = None,
                  backend: str | None = None) -> np.ndarray:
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
        Threads that process parts of the grasps side by side (the compiled loops and
        numpy's array operations release the GIL); default :data:`WORKERS`. The result
        does not depend on it (the grasps are independent, the joggle is drawn first).
    backend : {"compiled", "numpy"}, optional
        ``"compiled"`` (default when numba is installed): the walks of one grasp after
        another as compiled loops (:mod:`._polar_compiled`); ``"numpy"``: all walks in lock
        step, in chunks of ``PROBLEMS_PER_CHUNK`` walks. The same algorithm: the two agree
        to round-off.

    Returns
    -------
    ndarray, shape (G,)
        For each closing grasp, an upper bound on its epsilon: the smallest support function
        ``h(u) = max_j w_j . u`` (on the exact wrenches, so a bound whatever the walks did)
        over the sampled directions and the directions of each walk's end vertex, joggled
        and solved again on the exact wrenches. At a vertex of the exact ``Q``, ``h`` is
        its facet distance, so the value is epsilon when a walk ends on the nearest facet.
    """
    backend = resolve(backend)
    W, scale = _normalised(W)
    G, N, d = W.shape
    out = np.zeros(G)
    go = np.flatnonzero(closed)
    if go.size == 0 or N <= d:
        return out
    D = direction_set(max(n_directions, n_starts), d, seed)
    M = min(n_starts, len(D))
    rng = np.random.default_rng(seed)
    jog = 1.0 + joggle * rng.uniform(size=(G, N))
    n = WORKERS if workers is None else max(1, int(workers))
    if backend == "compiled":
        W = np.ascontiguousarray(W)
        out[go] = split_run(lambda k: _compiled(W, jog, go[k], D, M), go.size, n) * scale[go]
        return out
    per = max(1, PROBLEMS_PER_CHUNK // M)
    chunks = [go[a:a + per] for a in range(0, go.size, per)]

    def run(g: np.ndarray) -> np.ndarray:
        return _chunk(W[g], W[g] * jog[g][:, :, None], D, M)

    if n > 1 and len(chunks) > 1:
        with ThreadPoolExecutor(max_workers=min(n, len(chunks))) as pool:
            values = list(pool.map(run, chunks))
    else:
        values = [run(g) for g in chunks]
    for g, v in zip(chunks, values, strict=True):
        out[g] = v * scale[g]
    return out

"""The numpy lock-step reference of graspviz.quality's compiled kernels (a test oracle).

The same algorithms as :mod:`graspviz.quality.polar` (the epsilon walks) and
:mod:`graspviz.quality.positive_span` (the phase-1 simplex), written a second way: every
grasp of a batch in lock step in numpy arrays, no Python loop per grasp. The package
runs only its compiled kernels; the tests check that they decide as this code does and
give the same epsilon to round-off.
"""

from __future__ import annotations

import numpy as np

from graspviz.quality.polar import MAX_PIVOTS, REFACTOR, TOL, direction_set, walk_setup
from graspviz.quality.positive_span import TOL as SIMPLEX_TOL
from graspviz.quality.positive_span import rank_full

#: Walks processed together in :func:`lockstep_epsilon` (memory: about 20 kB each).
PROBLEMS_PER_CHUNK = 4096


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




def lockstep_origin_inside_hull(points: np.ndarray, tol: float = SIMPLEX_TOL) -> np.ndarray:
    """:func:`graspviz.quality.origin_inside_hull` in lock step (rank by SVD only)."""
    W = np.asarray(points, dtype=float)
    if W.shape[1] == 0:
        return np.zeros(W.shape[0], dtype=bool)
    scale = np.max(np.linalg.norm(W, axis=-1), axis=1)
    W = W / np.where(scale > 0.0, scale, 1.0)[:, None, None]
    full = rank_full(W, tol)
    out = np.zeros(W.shape[0], dtype=bool)
    if full.any():
        A = np.swapaxes(W[full], 1, 2)
        b = -A.sum(axis=2)
        out[full] = _phase_one(A, b, tol) <= tol * (1.0 + np.abs(b).sum(axis=1))
    return out


def lockstep_polar_epsilon(W: np.ndarray, closed: np.ndarray, n_starts: int = 12,
                           n_directions: int = 64, joggle: float = 1e-7,
                           seed: int = 0) -> np.ndarray:
    """:func:`graspviz.quality.polar.polar_epsilon` with all walks in lock step."""
    W, scale, go, D, M, jog = walk_setup(W, closed, n_starts, n_directions, joggle, seed)
    out = np.zeros(W.shape[0])
    per = max(1, PROBLEMS_PER_CHUNK // M)
    for a in range(0, go.size, per):
        g = go[a:a + per]
        out[g] = _chunk(W[g], W[g] * jog[g][:, :, None], D, M) * scale[g]
    return out

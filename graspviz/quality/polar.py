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
3. **climb**: follow all ``d`` edges of the vertex to their far ends (a ratio test each,
   the basis inverse kept by Sherman-Morrison updates), move to the farthest neighbour
   while it is farther, stop at a vertex none of whose neighbours is (a locally nearest
   facet of ``P``).

Every walk, ``(G * n_starts, N, d)`` arrays in lock step, no Python loop per grasp. Each
vertex visited is a facet, so the answer (the smallest over the walks and the sampled
``h``) is an **upper bound** on epsilon, exact when one walk ends on the nearest facet.
How often that happens is measured, not proved: see :func:`graspviz.quality.closure.epsilon`
for the figures and ``tests/quality/test_polar.py`` for the check against Qhull. Grasp
polars are highly degenerate (on the benchmark's grasps most end vertices have 11 tight
wrenches: a facet that holds one contact's whole friction cone and 3 more), so the walks
run on wrenches scaled by ``1 + joggle * U(0, 1)`` (seeded), and each end basis is solved
again on the exact wrenches. The value reported is the support function ``h`` on the
exact wrenches in the walks' end directions: a bound whatever round-off did to a walk.
"""

from __future__ import annotations

import numpy as np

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


def _matvec(W: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``W (P, N, d) @ v (P, d) -> (P, N)``."""
    return np.matmul(W, v[:, :, None])[:, :, 0]


def _harris(slack: np.ndarray, S: np.ndarray, ok: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Ratio test along the last axis with Harris's rule: among the constraints whose ratio
    ``slack / S`` is within ``TOL`` of the smallest, the one with the largest ``S`` (a
    large pivot keeps the basis well conditioned where many constraints are tight).

    Returns ``(index, step)``; the step is ``inf`` where no constraint blocks.
    """
    slack = np.broadcast_to(slack, S.shape)
    relaxed = np.full(S.shape, np.inf)
    np.divide(slack + TOL, S, out=relaxed, where=ok)
    bound = relaxed.min(axis=-1, keepdims=True)
    # ratio <= bound, without dividing again (S > 0 where ok)
    J = np.where(ok & (slack <= bound * S), S, -np.inf).argmax(axis=-1)
    S_J = np.take_along_axis(S, J[..., None], axis=-1)[..., 0]
    sl_J = np.take_along_axis(slack, J[..., None], axis=-1)[..., 0]
    T = np.where(np.isfinite(bound[..., 0]), sl_J / np.where(S_J > 0, S_J, 1.0), np.inf)
    return J, T


def _support(W: np.ndarray, y: np.ndarray) -> np.ndarray:
    """``h(y / |y|) = max_j w_j . y / |y|`` for ``W (P, N, d)``, ``y (P, d)``: an upper bound
    on epsilon for any ``y != 0`` (``inf`` for ``y = 0`` or non-finite ``y``), equal to the
    facet distance ``1 / |y|`` when ``y`` is a vertex of ``Q``."""
    norm = np.linalg.norm(y, axis=1)
    good = np.isfinite(norm) & (norm > 0.0)
    out = np.full(len(y), np.inf)
    if good.any():
        out[good] = _matvec(W[good], y[good]).max(axis=1) / norm[good]
    return out


def _inv(B: np.ndarray) -> np.ndarray:
    """Batched inverse; a (round-off) singular basis gets its pseudo-inverse."""
    try:
        return np.linalg.inv(B)
    except np.linalg.LinAlgError:
        return np.linalg.pinv(B)


def _to_vertex(W: np.ndarray, u: np.ndarray):
    """From ``y = 0`` move along ``u (P, d)``, then along its projection onto the tight
    constraints' null space, until ``d`` constraints are tight: a vertex of ``Q``.

    Returns ``(y (P, d), basis (P, d) int, ray (P,) bool)``; ``ray`` marks problems where a
    direction met no constraint (``Q`` unbounded: not in force closure).
    """
    P, N, d = W.shape
    y = np.zeros((P, d))
    basis = np.zeros((P, d), dtype=np.int64)
    Qb = np.zeros((P, d, d))            # orthonormal basis of the tight rows' span
    ray = np.zeros(P, dtype=bool)
    slack = np.ones((P, N))
    tight = np.zeros((P, N), dtype=bool)
    rows = np.arange(P)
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
        s = _matvec(W, v)
        ok = (s > TOL) & ~tight
        ray |= ~ok.any(axis=1)
        j, t = _harris(np.maximum(slack, 0.0), s, ok)
        step = np.where(ray, 0.0, t)
        y += step[:, None] * v
        slack -= step[:, None] * s
        tight[rows, j] = True
        basis[:, k] = j
        w = W[rows, j]
        if k:
            w = w - np.einsum("pkd,pk->pd", Qb[:, :k], np.einsum("pkd,pd->pk", Qb[:, :k], w))
        Qb[:, k] = w / np.maximum(np.linalg.norm(w, axis=1, keepdims=True), 1e-300)
    return y, basis, ray


def _climb(W: np.ndarray, basis: np.ndarray, group: np.ndarray | None = None
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """From the vertices ``basis (P, d)`` of ``Q``, move to the adjacent vertex of largest
    norm while it is larger (all ``d`` edges are followed to their far ends at each step).

    Walks of the same ``group (P,)`` (the same grasp) that meet at a vertex go on as one.
    Returns ``(y (P, d), status (P,), basis (P, d))``: status 1 a vertex no neighbour of
    which is farther, 2 an unbounded edge (``Q`` unbounded), 3 merged into another walk
    (``y`` = 0), 0 stopped at ``MAX_PIVOTS``.
    """
    P, N, d = W.shape
    status = np.zeros(P, dtype=np.int8)
    y_out = np.zeros((P, d))
    b_out = np.zeros((P, d), dtype=np.int64)
    ids = np.arange(P)
    WT = np.ascontiguousarray(np.swapaxes(W, 1, 2))             # (P, d, N)
    basis = basis.copy()
    Binv = _inv(np.take_along_axis(W, basis[:, :, None], axis=1))
    y = Binv.sum(axis=2)
    grp = np.zeros(P, dtype=np.int64) if group is None else np.asarray(group, dtype=np.int64)
    for it in range(MAX_PIVOTS):
        if it and it % REFACTOR == 0:
            Binv = _inv(np.swapaxes(np.take_along_axis(WT, basis[:, None, :], axis=2), 1, 2))
            y = Binv.sum(axis=2)
        if ids.size > 1:   # walks at the same vertex: keep one
            key = grp * N ** d + (np.sort(basis, axis=1) * N ** np.arange(d)).sum(axis=1)
            _, first = np.unique(key, return_index=True)
            if first.size < ids.size:
                keep = np.zeros(ids.size, dtype=bool)
                keep[first] = True
                status[ids[~keep]] = 3
                ids, WT, basis, Binv, y, grp = (ids[keep], WT[keep], basis[keep],
                                                Binv[keep], y[keep], grp[keep])
        ET = -np.swapaxes(Binv, 1, 2)                    # rows: the d edge directions
        S = np.matmul(ET, WT)                            # (p, d, N): e_k . w_j
        slack = np.maximum(1.0 - np.matmul(y[:, None, :], WT)[:, 0], 0.0)
        enorm = np.sqrt(np.einsum("pkd,pkd->pk", ET, ET))
        ok = S > (TOL * enorm)[:, :, None]             # basis rows have e_k . w_i <= 0
        J, T = _harris(slack[:, None, :], S, ok)
        unbounded = ~np.isfinite(T).all(axis=1)
        T = np.where(np.isfinite(T), T, 0.0)
        cur = np.einsum("pi,pi->p", y, y)
        norm2 = (cur[:, None] + 2.0 * T * np.einsum("pki,pi->pk", ET, y)
                 + T * T * enorm * enorm)
        k = norm2.argmax(axis=1)
        rows = np.arange(ids.size)
        done = (norm2[rows, k] <= cur * (1.0 + 1e-12)) | unbounded
        if done.any():
            status[ids[done]] = np.where(unbounded[done], 2, 1)
            y_out[ids[done]] = y[done]
            b_out[ids[done]] = basis[done]
            keep = ~done
            ids, WT, basis, Binv, y, ET, S, J, T, k, grp = (
                ids[keep], WT[keep], basis[keep], Binv[keep], y[keep], ET[keep],
                S[keep], J[keep], T[keep], k[keep], grp[keep])
            if ids.size == 0:
                return y_out, status, b_out
            rows = np.arange(ids.size)
        j = J[rows, k]
        e = ET[rows, k]
        y = y + T[rows, k][:, None] * e
        u = np.einsum("pi,pij->pj", WT[rows, :, j], Binv)
        u[rows, k] -= 1.0                                # (w_j - w_k)^T Binv
        # Sherman-Morrison, row k of B replaced by w_j: Binv e_k = -e, denominator -s_j
        Binv = Binv - e[:, :, None] * u[:, None, :] / S[rows, k, j][:, None, None]
        basis[rows, k] = j
    y_out[ids] = y
    b_out[ids] = basis
    return y_out, status, b_out


def polar_epsilon(W: np.ndarray, closed: np.ndarray, n_starts: int = DEFAULT_STARTS,
                  n_directions: int = DEFAULT_DIRECTIONS, joggle: float = JOGGLE,
                  seed: int = 0) -> np.ndarray:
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

    Returns
    -------
    ndarray, shape (G,)
        For each closing grasp, an upper bound on its epsilon: the smallest support function
        ``h(u) = max_j w_j . u`` (on the exact wrenches, so a bound whatever the walks did)
        over the sampled directions and the directions of each walk's end vertex, joggled
        and solved again on the exact wrenches. At a vertex of the exact ``Q``, ``h`` is
        its facet distance, so the value is epsilon when a walk ends on the nearest facet.
    """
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
    per = max(1, PROBLEMS_PER_CHUNK // M)
    for a in range(0, go.size, per):
        g = go[a:a + per]
        Wg = W[g]
        h = np.matmul(Wg, D.T).max(axis=1)                         # (g, n_dirs)
        starts = np.argsort(h, axis=1, kind="stable")[:, :M]
        best = h.min(axis=1)
        rep = np.repeat(np.arange(g.size), M)
        Wj = Wg[rep] * jog[g][rep][:, :, None]
        y, basis, ray = _to_vertex(Wj, D[starts.reshape(-1)])
        dist = np.full(rep.size, np.inf)
        live = np.flatnonzero(~ray)
        if live.size:
            yv, status, bv = _climb(Wj[live], basis[live], rep[live])
            Wl = Wg[rep[live]]
            # the same bases solved on the exact wrenches
            B = np.take_along_axis(Wl, bv[:, :, None], axis=1)
            ye = np.einsum("pij,pj->pi", _inv(B), np.ones((live.size, d)))
            fine = (status != 2) & (status != 3)
            dist[live[fine]] = np.minimum(_support(Wl[fine], yv[fine]),
                                          _support(Wl[fine], ye[fine]))
        best = np.minimum(best, dist.reshape(g.size, M).min(axis=1))
        out[g] = np.maximum(best, 0.0) * scale[g]
    return out

"""A proof that no facet is nearer than the one the polar walks found (Tuy's conical cuts).

The walks of :mod:`graspviz.quality.polar` end at a vertex ``y*`` of the polar
``Q = {y : w_j . y <= 1}`` (a facet of ``P = conv(w)`` at distance ``1 / |y*|``) and report
``eps* >= epsilon``, the smallest support function they met. ``eps*`` is epsilon exactly
when ``Q`` lies inside the ball of radius ``R = 1 / eps*``; a local search cannot tell. This
module proves it, or says it could not, by the conical branch and bound of Tuy (1964) for
maximising a convex function (here ``|y|``) over a polytope:

1. ``Q`` lies in the cone ``y* + cone(g_1 .. g_d)`` of ``y*``'s basis: the edge directions
   ``g_k = -B^-1 e_k`` (``B`` the basis wrenches as rows), since ``y - y* = sum_k t_k g_k``
   with ``t_k = 1 - w_k . y >= 0`` for every ``y`` in ``Q``.
2. For a cone with apex ``y*`` and unit generators ``g_k``, let ``tau_k > 0`` be where the
   ray ``y* + tau g_k`` leaves the ball of radius ``R_c = (1 + delta) R``. The simplex
   ``conv(y*, y* + tau_k g_k)`` lies in that ball (a ball is convex), and it holds every
   point of the cone with ``sum_k t_k / tau_k <= 1``.
3. A linear programme (dense simplex tableau, ``t >= 0``, the rows ``w_j . (y* + G t) <= 1``)
   gives ``max sum_k t_k / tau_k`` over ``Q`` in the cone. At most 1: the cone is done.
   Above 1 at a point ``y'``: if ``|y'| > R_c``, ``Q`` reaches beyond the ball, so the walks
   overestimated epsilon (:data:`BEYOND`); otherwise the cone is split along the ray
   through ``y'`` (each generator with ``t_k > 0`` in turn replaced by it) and the parts are
   examined in the same way.

When every cone is done, ``Q`` lies in the ball of radius ``R_c``: no facet of ``P`` is
nearer than ``eps* / (1 + delta)``, so ``eps*`` is epsilon to a relative ``delta`` (up to the
linear programmes' round-off, ``tol``). The search gives up (:data:`UNDECIDED`) after
``max_cones`` cones or on a singular basis; :func:`graspviz.quality.epsilon` then takes
Qhull's facets, as it does for :data:`BEYOND`.
"""

from __future__ import annotations

import numpy as np

from .._jit import njit
from .polar import WORKERS, invert
from .positive_span import split_run

__all__ = ["BEYOND", "CERTIFIED", "DELTA", "MAX_CONES", "UNDECIDED", "certify"]

#: Outcomes of :func:`certify` per grasp.
UNDECIDED, CERTIFIED, BEYOND = 0, 1, 2
#: Relative slack of the proved bound: epsilon >= eps* / (1 + DELTA).
DELTA = 1e-9
#: Cones examined per grasp before :func:`certify` gives up.
MAX_CONES = 1000
#: Tolerance of the linear programmes (pivots, reduced costs, the optimum against 1).
TOL = 1e-10
#: Pivots per linear programme; Bland's rule (which cannot cycle) after BLAND_AFTER.
MAX_LP_PIVOTS = 500
BLAND_AFTER = 50
#: A wrench is tight at the apex when ``w . y >= 1 - TIGHT``; subsets of the tight ones
#: tried for the apex's cone.
TIGHT = 1e-9
MAX_SUBSETS = 1000


@njit(cache=True, nogil=True)
def _lp_max(T: np.ndarray, bs: np.ndarray, nb: np.ndarray, tol: float) -> bool:
    """Maximise over the condensed tableau ``T (m + 1, n + 1)`` in place.

    Row ``i < m``: basic variable ``bs[i] = T[i, n] - sum_k T[i, k] x_nb[k]``; row ``m``:
    the objective ``z = T[m, n] - sum_k T[m, k] x_nb[k]``; all variables ``>= 0`` and the
    start feasible (``T[:m, n] >= 0``). Dantzig's rule, then Bland's. False when unbounded
    or out of pivots; else the optimum is ``T[m, n]``.
    """
    m, n = T.shape[0] - 1, T.shape[1] - 1
    for it in range(MAX_LP_PIVOTS):
        kb = -1
        if it < BLAND_AFTER:
            low = -tol
            for k in range(n):
                if T[m, k] < low:
                    low, kb = T[m, k], k
        else:
            for k in range(n):
                if T[m, k] < -tol and (kb < 0 or nb[k] < nb[kb]):
                    kb = k
        if kb < 0:
            return True
        rb, best = -1, np.inf
        for i in range(m):
            if T[i, kb] > tol:
                r = max(T[i, n], 0.0) / T[i, kb]
                if r < best or (r == best and bs[i] < bs[rb]):
                    rb, best = i, r
        if rb < 0:
            return False
        p = T[rb, kb]
        for i in range(m + 1):
            if i != rb and T[i, kb] != 0.0:
                f = T[i, kb] / p
                for j in range(n + 1):
                    if j != kb:
                        T[i, j] -= f * T[rb, j]
                T[i, kb] = -f
        for j in range(n + 1):
            if j != kb:
                T[rb, j] /= p
        T[rb, kb] = 1.0 / p
        bs[rb], nb[kb] = nb[kb], bs[rb]
    return False


@njit(cache=True, nogil=True)
def _inward_basis(WT: np.ndarray, basis: np.ndarray, y: np.ndarray, B: np.ndarray,
                  Binv: np.ndarray) -> None:
    """Replace ``basis`` by the ``d`` of ``y``'s tight wrenches whose cone's unit edges point
    most inward (largest ``min_k -g_k . y``); ``B`` and ``Binv`` end as that basis's.

    A grasp polar's vertex often has more than ``d`` tight wrenches (a contact's cone edges
    on one facet); every ``d`` independent ones give a cone that holds ``Q``, but edges that
    point outward (``g . y >= 0``) leave the ball at once and make the cuts useless. Up to
    :data:`MAX_SUBSETS` subsets are tried; the walk's own basis is kept when none is better.
    """
    d, N = WT.shape
    tight = np.empty(N, dtype=np.int64)
    n_t = 0
    for j in range(N):
        s = 0.0
        for i in range(d):
            s += WT[i, j] * y[i]
        if s >= 1.0 - TIGHT:
            tight[n_t] = j
            n_t += 1
    best_basis = basis.copy()
    best = _inwardness(WT, basis, y, B, Binv)
    if n_t <= d:
        _inwardness(WT, best_basis, y, B, Binv)
        return
    idx = np.arange(d)
    cand = np.empty(d, dtype=np.int64)
    for _ in range(MAX_SUBSETS):
        for k in range(d):
            cand[k] = tight[idx[k]]
        score = _inwardness(WT, cand, y, B, Binv)
        if score > best:
            best = score
            best_basis[:] = cand
        k = d - 1                        # the next combination of d out of n_t
        while k >= 0 and idx[k] == n_t - d + k:
            k -= 1
        if k < 0:
            break
        idx[k] += 1
        for m in range(k + 1, d):
            idx[m] = idx[m - 1] + 1
    basis[:] = best_basis
    _inwardness(WT, basis, y, B, Binv)


@njit(cache=True, nogil=True)
def _inwardness(WT: np.ndarray, basis: np.ndarray, y: np.ndarray, B: np.ndarray,
                Binv: np.ndarray) -> float:
    """``min_k -g_k . y / |g_k|`` for the basis's edges ``g_k = -B^-1 e_k`` (-inf when
    singular); leaves ``B`` and ``Binv``."""
    d = basis.size
    for k in range(d):
        for i in range(d):
            B[k, i] = WT[i, basis[k]]
    if not invert(B, Binv):
        return -np.inf
    worst = np.inf
    for k in range(d):
        gy, gg = 0.0, 0.0
        for i in range(d):
            gy -= Binv[i, k] * y[i]
            gg += Binv[i, k] * Binv[i, k]
        worst = min(worst, -gy / np.sqrt(gg))
    return worst


@njit(cache=True, nogil=True)
def _certify_one(WT: np.ndarray, basis: np.ndarray, radius: float, tol: float,
                 max_cones: int) -> int:
    """:func:`certify` for one grasp: ``WT (d, N)``, apex ``basis (d,)``, ``radius`` R_c."""
    d, N = WT.shape
    for k in range(d):
        if basis[k] < 0:
            return UNDECIDED
    B, Binv = np.empty((d, d)), np.empty((d, d))
    for k in range(d):
        for i in range(d):
            B[k, i] = WT[i, basis[k]]
    if not invert(B, Binv):
        return UNDECIDED
    y = np.empty(d)
    for i in range(d):
        y[i] = np.sum(Binv[i])
    basis = basis.copy()
    _inward_basis(WT, basis, y, B, Binv)
    if _inwardness(WT, basis, y, B, Binv) == -np.inf:
        return UNDECIDED
    for i in range(d):                   # the same vertex, solved on the basis chosen
        y[i] = np.sum(Binv[i])
    yy = 0.0
    for i in range(d):
        yy += y[i] * y[i]
    room = radius * radius - yy
    if not room > 0.0:
        return UNDECIDED
    b = np.empty(N)                      # slacks at the apex (clipped: a relaxation)
    for j in range(N):
        s = 1.0
        for i in range(d):
            s -= WT[i, j] * y[i]
        b[j] = max(s, 0.0)
    cap = max_cones * d + 1
    stack = np.empty((cap, d, d))
    for k in range(d):                   # the basis cone, unit generators
        nk = 0.0
        for i in range(d):
            nk += Binv[i, k] * Binv[i, k]
        nk = np.sqrt(nk)
        for i in range(d):
            stack[0, k, i] = -Binv[i, k] / nk
    top = 1
    T = np.empty((N + 1, d + 1))
    bs, nb = np.empty(N, dtype=np.int64), np.empty(d, dtype=np.int64)
    tau, t, r = np.empty(d), np.empty(d), np.empty(d)
    done = 0
    while top > 0:
        top -= 1
        done += 1
        if done > max_cones:
            return UNDECIDED
        G = stack[top].copy()
        for k in range(d):
            gy = 0.0
            for i in range(d):
                gy += G[k, i] * y[i]
            tau[k] = -gy + np.sqrt(gy * gy + room)
        for j in range(N):
            for k in range(d):
                a = 0.0
                for i in range(d):
                    a += WT[i, j] * G[k, i]
                T[j, k] = a
            T[j, d] = b[j]
            bs[j] = d + j
        for k in range(d):
            T[N, k] = -1.0 / tau[k]
            nb[k] = k
        T[N, d] = 0.0
        if not _lp_max(T, bs, nb, tol):
            return UNDECIDED
        if T[N, d] <= 1.0 + tol:
            continue
        for k in range(d):
            t[k] = 0.0
        for i in range(N):
            if bs[i] < d:
                t[bs[i]] = max(T[i, d], 0.0)
        rr, far = 0.0, 0.0
        for i in range(d):
            v = 0.0
            for k in range(d):
                v += t[k] * G[k, i]
            r[i] = v
            rr += v * v
            far += (y[i] + v) ** 2
        if far > radius * radius:
            return BEYOND
        rn = np.sqrt(rr)
        for k in range(d):
            if t[k] > tol * rn:
                if top >= cap:
                    return UNDECIDED
                for m in range(d):
                    for i in range(d):
                        stack[top, m, i] = r[i] / rn if m == k else G[m, i]
                top += 1
    return CERTIFIED


@njit(cache=True, nogil=True)
def certify_bounds(W: np.ndarray, ids: np.ndarray, bases: np.ndarray, bounds: np.ndarray,
                   delta: float, tol: float, max_cones: int) -> np.ndarray:
    """:func:`certify` on the normalised wrenches ``W (G, N, d)`` of the grasps ``ids``."""
    G, N, d = W.shape
    out = np.zeros(ids.size, dtype=np.int64)
    WT = np.empty((d, N))
    for q in range(ids.size):
        g = ids[q]
        if not bounds[q] > 0.0:
            continue
        for j in range(N):
            for i in range(d):
                WT[i, j] = W[g, j, i]
        out[q] = _certify_one(WT, bases[q], (1.0 + delta) / bounds[q], tol, max_cones)
    return out


def certify(W: np.ndarray, ids: np.ndarray, bases: np.ndarray, bounds: np.ndarray,
            delta: float = DELTA, max_cones: int = MAX_CONES,
            workers: int | None = None) -> np.ndarray:
    """Whether the walks' bounds are epsilon (see the module docstring).

    Parameters
    ----------
    W : ndarray, shape (G, N, d)
        Wrenches, scaled to a largest norm of 1 per grasp (as the walks use them).
    ids : ndarray of int, shape (g,)
        The grasps to examine.
    bases : ndarray of int, shape (g, d)
        Each grasp's apex: the basis of a vertex of its polar (``polar_bounds``'s ``best``).
    bounds : ndarray, shape (g,)
        The walks' upper bounds ``eps*`` (normalised).
    delta : float
        Relative slack of the proof.
    max_cones : int
        Cones examined per grasp before giving up.
    workers : int, optional
        Threads (default: up to 2); the answer does not depend on it.

    Returns
    -------
    ndarray of int, shape (g,)
        :data:`CERTIFIED` (``eps* / (1 + delta) <= epsilon <= eps*``), :data:`BEYOND` (a
        point of the polar beyond ``(1 + delta) / eps*``: ``eps*`` overestimates) or
        :data:`UNDECIDED`.
    """
    W = np.ascontiguousarray(W, dtype=float)
    ids = np.ascontiguousarray(ids, dtype=np.int64)
    if ids.size == 0:
        return np.zeros(0, dtype=np.int64)
    bases = np.ascontiguousarray(bases, dtype=np.int64)
    bounds = np.ascontiguousarray(bounds, dtype=float)
    n = WORKERS if workers is None else max(1, int(workers))
    return split_run(lambda k: certify_bounds(W, ids[k], bases[k], bounds[k], float(delta),
                                              TOL, int(max_cones)), ids.size, n)

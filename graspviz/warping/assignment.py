r"""Step 2 of seed 001 B: correspondences by optimal assignment, exactly as the paper states it.

With source points ``x_i`` (already aligned to the target) and target points ``y_j``,
``d_ij = |x_i - y_j|`` and ``c_ij = n_i . m_j`` (cosine of the angle between their unit
normals), the paper's Eqs. 1-6 are the linear program

.. math::

    \min_a \; \sum_{i,j} d_{ij} a_{ij} + \sum_i d_{i0} a_{i0} + \sum_j d_{0j} a_{0j}
    \quad \text{s.t.} \quad \sum_{j \ge 0} a_{ij} = 1 \;\forall i, \quad
    \sum_{i \ge 0} a_{ij} = 1 \;\forall j, \quad c_{ij} a_{ij} \ge 0, \quad a_{ij} \ge 0,

where ``x_0`` and ``y_0`` are the imaginary (dummy) points with ``c_0j = c_i0 = 0`` and a
cost ``d_i0 = d_0j = L`` "larger than all real distances". A source point assigned to
``y_0`` (or a target point to ``x_0``) is *unassigned*. The constraint matrix is totally
unimodular, so the LP has an integral optimum: it is a linear assignment problem. The
paper solves it with an interior-point method; graspviz solves it exactly, two ways.

* ``method="dense"``: every unassigned point costs ``L``, so the objective is
  ``sum over pairs (d_ij - 2 L) + L (N_s + N_t)``. Minimising
  ``C_ij = d_ij - 2 L`` over one-to-one partial matchings, with ``C_ij = 0`` ("leave both
  unassigned") where ``c_ij < 0`` or ``d_ij >= 2 L``, is one
  :func:`scipy.optimize.linear_sum_assignment` on the ``N_s x N_t`` matrix ``C``: pairs
  with ``C_ij = 0`` in its answer are left unassigned.
* ``method="sparse"``: the same problem on candidate pairs only, the ``k`` nearest
  neighbours each way that pass the normal test, solved exactly with
  :func:`scipy.sparse.csgraph.min_weight_full_bipartite_matching` on ``N_s`` rows and
  ``N_t + N_s`` columns: column ``N_t + i`` is source ``i``'s dummy, cost ``2 L`` (its own
  ``L`` plus the ``L`` of the target point it leaves over, which gives the same optimum),
  so a full matching always exists. Then a certificate: dual potentials of that optimum
  are computed (longest paths in its residual graph, by vectorised Bellman-Ford), and
  every compatible pair *not* among the candidates is checked for a negative reduced
  cost. Pairs that fail are added to the candidates and the problem is solved again,
  until none fails: the answer is then provably the optimum of the dense problem. A
  pair with ``d_ij >= u_i`` (``u_i`` the source's potential) cannot fail, so the check
  looks only inside a radius per source point.

Why the certificate: the one-to-one constraint makes the assignment a transport problem.
Between two different mugs the optimum moves points far along the surface: we measured
optimal partners ranked up to 200th nearest (1000 + 1000 points, a mug and a reshaped
mug), so nearest-neighbour candidates alone (k = 16 or 32) gave a different, costlier
answer. Measured on the same point sets (``benchmarks/bench_warping.py``, table 2), both
methods and the paper's literal ``2N x 2N`` matrix gave identical assignments at N = 250
to 2000, and the sparse method was the slower one throughout (at N = 2000 one sparse
solve on the candidates alone took longer than the whole dense solve; so did the whole
sparse solve at 1000 to 5000 points, ``benchmarks/bench_limits.py``), so
:func:`graspviz.warping.warp` solves densely.

**Memory.** The dense method holds one ``N_s x N_t`` matrix of float64 (``8 N_s N_t``
bytes: 800 MB at 10,000 x 10,000) and builds it in place, row block by row block. Both
methods refuse sets larger than :data:`graspviz.warping.surflets.MAX_POINTS` points each,
naming the limit. The sparse method keeps at most ``MAX_CANDIDATES_PER_POINT (N_s + N_t)``
candidate pairs and checks the certificate a block of rows at a time; when the
certificate asks for more candidates than that, it solves densely instead (the same
optimum).

``dummy_cost`` defaults to ``DUMMY_MARGIN`` times the diagonal of both point sets'
bounding box, an upper bound of every real distance: the paper's rule. Smaller values
make the dummy reject far pairs (a graspviz alternative the lesson shows).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.optimize import linear_sum_assignment
from scipy.sparse.csgraph import min_weight_full_bipartite_matching
from scipy.spatial import cKDTree
from scipy.spatial.distance import cdist

from .._checks import check_int, check_real
from ..errors import InputError, WarpError
from .surflets import MAX_POINTS, as_surflets

__all__ = ["DUMMY_MARGIN", "MAX_CANDIDATES_PER_POINT", "MAX_POINTS", "METHODS", "Assignment",
           "assign", "assignment_cost", "default_dummy_cost"]

#: The default dummy cost is this factor times an upper bound of every real distance.
DUMMY_MARGIN = 1.05
#: Assignment methods (see the module docstring).
METHODS = ("sparse", "dense")
#: Candidate neighbours per point, each way, of the sparse method's first round.
DEFAULT_NEIGHBOURS = 32
#: Failing pairs added per source point and certificate round (the worst first).
ADD_PER_ROW = 8
#: Rounds of the certificate before the sparse method gives up and solves densely.
MAX_ROUNDS = 30
#: Tolerance of the reduced-cost check, metres.
TOLERANCE = 1e-10
#: The sparse method's candidate budget per point (source and target points together);
#: beyond it the dense solve is cheaper in memory.
MAX_CANDIDATES_PER_POINT = 400
#: Rows of the dense matrix prepared at once, and of the sparse certificate's check.
ROW_BLOCK = 256


@dataclass(frozen=True)
class Assignment:
    """An optimal assignment (see the module docstring).

    Attributes
    ----------
    pairs : ndarray of int, shape (M, 2)
        ``(source index, target index)`` of each correspondence, sorted by source.
    unassigned_source, unassigned_target : ndarray of int
        Points the dummy absorbed.
    cost : float
        The paper's objective (Eq. 6) at this assignment, metres.
    dummy_cost : float
        ``L``, metres.
    method : str
        ``"dense"`` or ``"sparse"``.
    n_candidates : int
        Pairs the solver considered (dense: all compatible pairs).
    rounds : int
        Solves of the sparse method (its certificate rounds); 1 for dense.
    exact : bool
        The assignment is proven optimal for the whole (dense) problem.
    """

    pairs: np.ndarray
    unassigned_source: np.ndarray
    unassigned_target: np.ndarray
    cost: float
    dummy_cost: float
    method: str
    n_candidates: int
    rounds: int
    exact: bool


def default_dummy_cost(source_points: np.ndarray, target_points: np.ndarray) -> float:
    """``DUMMY_MARGIN`` times the diagonal of both sets' joint bounding box, metres: larger
    than every real distance, as the paper asks."""
    both = np.vstack([source_points, target_points])
    return DUMMY_MARGIN * float(np.linalg.norm(np.ptp(both, axis=0)))


def assignment_cost(pairs: np.ndarray, source_points: np.ndarray, target_points: np.ndarray,
                    dummy_cost: float) -> float:
    """Eq. 6 of an assignment: the pairs' distances plus ``L`` per unassigned point (m)."""
    pairs = np.asarray(pairs, dtype=int).reshape(-1, 2)
    d = np.linalg.norm(source_points[pairs[:, 0]] - target_points[pairs[:, 1]], axis=1)
    unassigned = len(source_points) + len(target_points) - 2 * len(pairs)
    return float(d.sum() + dummy_cost * unassigned)


def _result(pairs, x, y, L, method, n_candidates, rounds, exact) -> Assignment:
    pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)
    pairs = pairs[np.argsort(pairs[:, 0], kind="stable")]
    return Assignment(
        pairs=pairs,
        unassigned_source=np.setdiff1d(np.arange(len(x)), pairs[:, 0]),
        unassigned_target=np.setdiff1d(np.arange(len(y)), pairs[:, 1]),
        cost=assignment_cost(pairs, x, y, L), dummy_cost=float(L), method=method,
        n_candidates=int(n_candidates), rounds=int(rounds), exact=bool(exact))


def _dense(x, n, y, m, L, constrained) -> Assignment:
    # C_ij = d_ij - 2 L where allowed, else 0, built in place a block of rows at a time
    # (one N_s x N_t float64 matrix, no temporaries of its size)
    C = cdist(x, y)
    n_allowed = 0
    for start in range(0, len(x), ROW_BLOCK):
        block = C[start:start + ROW_BLOCK]
        bad = block >= 2.0 * L
        if constrained:
            bad |= (n[start:start + ROW_BLOCK] @ m.T) < 0.0
        block -= 2.0 * L
        block[bad] = 0.0
        n_allowed += int(bad.size - np.count_nonzero(bad))
    rows, cols = linear_sum_assignment(C)
    keep = C[rows, cols] < 0.0   # allowed entries are d - 2 L < 0, forbidden ones 0
    pairs = np.column_stack([rows[keep], cols[keep]])
    return _result(pairs, x, y, L, "dense", n_allowed, 1, True)


def _candidates(x, n, y, m, L, k, constrained):
    """Candidate pairs ``(i, j)``: ``k`` nearest each way, compatible and shorter than 2 L."""
    Ns, Nt = len(x), len(y)
    ks, kt = min(k, Nt), min(k, Ns)
    _, j1 = cKDTree(y).query(x, k=ks)
    _, i2 = cKDTree(x).query(y, k=kt)
    i = np.concatenate([np.repeat(np.arange(Ns), ks), np.ravel(i2)])
    j = np.concatenate([np.ravel(j1), np.repeat(np.arange(Nt), kt)])
    return _filter(i, j, x, n, y, m, L, constrained)


def _filter(i, j, x, n, y, m, L, constrained):
    key = np.unique(i.astype(np.int64) * len(y) + j)
    i, j = key // len(y), key % len(y)
    ok = np.linalg.norm(x[i] - y[j], axis=1) < 2.0 * L
    if constrained:
        ok &= np.sum(n[i] * m[j], axis=1) >= 0.0
    return i[ok], j[ok]


def _solve_rectangular(i, j, x, y, L):
    """Row-perfect matching of sources to targets or own dummies; ``(col of row (Ns,),
    edge rows, edge cols, edge weights)``, weights offset by ``L`` (no zero weights)."""
    Ns, Nt = len(x), len(y)
    d = np.linalg.norm(x[i] - y[j], axis=1)
    rows = np.concatenate([i, np.arange(Ns)])
    cols = np.concatenate([j, Nt + np.arange(Ns)])
    w = np.concatenate([d, np.full(Ns, 2.0 * L)]) + L
    B = sp.csr_matrix((w, (rows, cols)), shape=(Ns, Nt + Ns))
    r, c = min_weight_full_bipartite_matching(B)
    col_of_row = np.empty(Ns, dtype=np.int64)
    col_of_row[r] = c
    return col_of_row, rows, cols, w


def _potentials(col_of_row, rows, cols, w, n_cols):
    """Row potentials ``u (Ns,)`` and column potentials ``v (n_cols,)`` of a row-perfect
    optimal matching: ``u_i + v_c <= w_ic`` on every edge, equal on matched edges,
    ``v_c <= 0``, and ``v_c = 0`` on unmatched columns (the LP's dual; module docstring).

    Of all such duals, the one with the smallest ``u`` (so the smallest check radii):
    ``u_r >= w_r,sigma(r)`` (``v <= 0``) and ``u_r >= u_i - w_ic + w_rc`` for every edge
    ``(i, c)`` with ``c`` matched to ``r``, raised by vectorised Bellman-Ford (longest
    paths; an optimal matching has no positive cycle). Edges to unmatched columns need
    ``u_i <= w_ic``, which optimality also guarantees; it is checked.
    """
    Ns = len(col_of_row)
    row_of_col = np.full(n_cols, -1, dtype=np.int64)
    row_of_col[col_of_row] = np.arange(Ns)
    matched_edge = col_of_row[rows] == cols
    w_matched = np.zeros(n_cols)
    w_matched[cols[matched_edge]] = w[matched_edge]
    free = row_of_col[cols] < 0
    arcs = ~free & ~matched_edge
    a_from, a_to = rows[arcs], row_of_col[cols[arcs]]
    a_len = w_matched[cols[arcs]] - w[arcs]
    u = w_matched[col_of_row].copy()
    for _ in range(Ns + 1):
        new = u.copy()
        np.maximum.at(new, a_to, u[a_from] + a_len)
        if np.all(new <= u + TOLERANCE):
            break
        u = new
    else:  # pragma: no cover - only for a matching that is not optimal
        raise WarpError("internal: the sparse assignment is not optimal (positive cycle)",
                        "assignment")
    if np.any(u[rows[free]] > w[free] + 1e-9):  # pragma: no cover - likewise
        raise WarpError("internal: the sparse assignment is not optimal (dual infeasible)",
                        "assignment")
    v = np.zeros(n_cols)
    m = row_of_col >= 0
    v[m] = w_matched[m] - u[row_of_col[m]]
    return u, v


def _violations(x, n, y, m, L, u, v, constrained, known, tree):
    """Compatible pairs outside ``known`` with a negative reduced cost, the worst
    ``ADD_PER_ROW`` per source point: ``(i, j)``."""
    radius = u - L  # weights carry the offset L; v <= 0, so only d_ij < u_i - L can fail
    all_rows = np.nonzero(radius > 0)[0]
    none = np.empty(0, np.int64), np.empty(0, np.int64)
    found_i, found_j = [], []
    for start in range(0, len(all_rows), ROW_BLOCK):  # bounded lists of neighbours
        rows = all_rows[start:start + ROW_BLOCK]
        i, j = _violations_of(rows, x, n, y, m, L, u, v, constrained, known, tree, radius)
        found_i.append(i)
        found_j.append(j)
    if not found_i:
        return none
    return np.concatenate(found_i), np.concatenate(found_j)


def _violations_of(rows, x, n, y, m, L, u, v, constrained, known, tree, radius):
    """:func:`_violations` for the source points ``rows``."""
    none = np.empty(0, np.int64), np.empty(0, np.int64)
    near = tree.query_ball_point(x[rows], r=radius[rows])
    lengths = np.fromiter((len(js) for js in near), dtype=np.int64, count=len(near))
    if lengths.sum() == 0:
        return none
    i = np.repeat(rows, lengths)
    j = np.concatenate([np.asarray(js, dtype=np.int64) for js in near if js])
    d = np.linalg.norm(y[j] - x[i], axis=1)
    red = d + L - u[i] - v[j]
    bad = (red < -TOLERANCE) & (d < 2.0 * L)  # pairs of 2 L or more are no edges
    if constrained:
        bad &= np.sum(n[i] * m[j], axis=1) >= 0.0
    i, j, red = i[bad], j[bad], red[bad]
    new = ~np.isin(i * len(y) + j, known)
    i, j, red = i[new], j[new], red[new]
    if len(i) == 0:
        return none
    order = np.lexsort((red, i))            # by source, the worst first
    i, j = i[order], j[order]
    start = np.searchsorted(i, i, side="left")
    keep = np.arange(len(i)) - start < ADD_PER_ROW
    return i[keep], j[keep]


def _sparse(x, n, y, m, L, constrained, k, certify) -> Assignment:
    Ns, Nt = len(x), len(y)
    i, j = _candidates(x, n, y, m, L, k, constrained)
    tree = cKDTree(y) if certify else None
    for rounds in range(1, MAX_ROUNDS + 1):
        col_of_row, rows, cols, w = _solve_rectangular(i, j, x, y, L)
        real = col_of_row < Nt
        pairs = np.column_stack([np.nonzero(real)[0], col_of_row[real]])
        if not certify:
            return _result(pairs, x, y, L, "sparse", len(i), rounds, False)
        u, v = _potentials(col_of_row, rows, cols, w, Nt + Ns)
        known = np.sort(i * Nt + j)
        add_i, add_j = _violations(x, n, y, m, L, u, v[:Nt], constrained, known, tree)
        if len(add_i) == 0:
            return _result(pairs, x, y, L, "sparse", len(i), rounds, True)
        i, j = _filter(np.concatenate([i, add_i]), np.concatenate([j, add_j]),
                       x, n, y, m, L, constrained)
        if len(i) > MAX_CANDIDATES_PER_POINT * (Ns + Nt):
            break  # the candidates would outgrow the dense matrix: solve densely
    dense = _dense(x, n, y, m, L, constrained)
    return _result(dense.pairs, x, y, L, "sparse", dense.n_candidates, rounds + 1, True)


def assign(source, target, dummy_cost: float | None = None, normal_constraint: bool = True,
           method: str = "sparse", neighbours: int = DEFAULT_NEIGHBOURS,
           certify: bool = True) -> Assignment:
    """The paper's optimal assignment between two surflet sets (module docstring).

    Parameters
    ----------
    source, target : (points (N, 3), normals (N, 3))
        Surflets in one frame (the source already aligned), metres and unit normals; the
        sets may differ in size (the dummies take the excess).
    dummy_cost : float, optional
        ``L`` in metres; default :func:`default_dummy_cost` (larger than every distance).
    normal_constraint : bool
        Forbid pairs whose normals differ by more than 90 degrees (the paper's Eq. 5).
    method : {"sparse", "dense"}
        See the module docstring; both give the same optimum (``sparse`` with ``certify``).
    neighbours : int
        Candidate neighbours per point and direction of the sparse method's first round.
    certify : bool
        Sparse method: check optimality against every pair and add failing pairs until
        none fails. ``False`` returns the optimum over the first candidates only.

    Raises
    ------
    WarpError
        For bad sets or settings, and for a set of more than
        :data:`graspviz.warping.surflets.MAX_POINTS` surflets.
    """
    x, n = as_surflets("source", source, min_points=1)
    y, m = as_surflets("target", target, min_points=1)
    if method not in METHODS:
        raise WarpError(f"method must be one of {list(METHODS)}, got {method!r}", "method",
                        method, " or ".join(METHODS))
    if not isinstance(normal_constraint, bool | np.bool_):
        raise WarpError(f"normal_constraint must be True or False, got {normal_constraint!r}",
                        "normal_constraint", normal_constraint, "True or False")
    try:
        k = check_int("neighbours", neighbours, 1, 10_000)
        L = (default_dummy_cost(x, y) if dummy_cost is None
             else check_real("dummy_cost", dummy_cost, 0.0, None, unit="m", low_open=True))
    except InputError as exc:
        raise WarpError(str(exc), exc.name or "", exc.value) from None
    if method == "dense":
        return _dense(x, n, y, m, L, bool(normal_constraint))
    return _sparse(x, n, y, m, L, bool(normal_constraint), k, bool(certify))

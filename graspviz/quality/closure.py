"""Force closure and the Ferrari-Canny epsilon of point-contact grasps (seed 002, Sec. III-A).

A grasp is in **force closure** when its contact forces, each inside its friction cone, can
balance any external wrench: the origin of wrench space lies strictly inside the convex hull
of the contacts' edge wrenches. Its **epsilon** (Ferrari and Canny 1992, the L1 variant
GraspIt! and Dex-Net report) is the radius of the largest ball about the origin inside that
hull: the smallest wrench, over all directions, that the grasp can resist when the contact
normal forces sum to 1.

Conventions (see :mod:`graspviz.quality.wrenches`): outward ``normals``, fingers pushing
along ``-normals``; friction-cone edges with normal component 1, ``n_edges = 8`` by default;
wrench ``[f, (p - c) x f / rho]`` with torque reference ``c`` (default: contact centroid)
and torque scale ``rho`` (default: the largest ``|p - c|``). Published epsilon values depend
on the edge count, the torque scale and the cone's orientation: quote all three.

Both functions take one grasp (``points (K, D)``) or many (``(G, K, D)``), ``D = 3``, or
``D = 2`` for planar grasps (wrench ``[fx, fy, tau / rho]``). :func:`force_closure` is
exact (:mod:`graspviz.quality.positive_span`: a rank test and a phase-1 simplex).
:func:`epsilon` has two methods, both exact. ``method="qhull"``: the facets of each closing
grasp's hull from ``scipy.spatial.ConvexHull`` (Qhull), one call per grasp in force closure
(others are 0 without a hull); it is the reference. ``method="polar"`` (the default):
walks on the vertices of the polar polytope (:mod:`graspviz.quality.polar`; simplex
tableaux updated by rank-one steps) give an upper bound, a local search that can stop on a
facet that is not the nearest; :mod:`graspviz.quality.certificate` then proves that no
facet is nearer (Tuy's conical cuts: linear programmes over cones of the polar), and a
grasp whose proof fails, or which the proof shows the walks overestimated, gets Qhull's
value. Sampling directions alone is not enough (a sampled support function only bounds
epsilon from above, and in 6-D many directions are needed to come near the minimum), so
the walks refine them.

The simplex and the walks run one grasp after another as compiled loops
(:func:`graspviz._jit.njit`), the grasps split between up to two threads.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from .._checks import check_int
from ..errors import InputError
from .certificate import CERTIFIED, certify
from .polar import DEFAULT_DIRECTIONS, DEFAULT_STARTS, polar_walks
from .positive_span import origin_inside_hull, rank_full
from .wrenches import DEFAULT_EDGES, contact_wrenches

__all__ = ["METHODS", "epsilon", "force_closure", "hull_epsilon"]

#: Ways :func:`epsilon` computes the value: ``"polar"`` (vectorised walks and a proof, Qhull
#: where the proof fails; the default) and ``"qhull"`` (one ``scipy.spatial.ConvexHull``
#: per closing grasp, the reference). Both are exact.
METHODS = ("polar", "qhull")


def _wrenches(points, normals, mu, n_edges, centre, torque_scale, torsion, valid):
    W = contact_wrenches(points, normals, mu, n_edges=n_edges, centre=centre,
                         torque_scale=torque_scale, torsion=torsion, valid=valid)
    single = W.ndim == 2
    return (W[None] if single else W), single


def force_closure(points: np.ndarray, normals: np.ndarray, mu: float,
                  n_edges: int = DEFAULT_EDGES, centre: np.ndarray | None = None,
                  torque_scale: float | np.ndarray | None = None, torsion: float = 0.0,
                  valid: np.ndarray | None = None,
                  workers: int | None = None) -> bool | np.ndarray:
    """Whether each grasp is in force closure (exact, vectorised; see the module docstring).

    Parameters
    ----------
    points, normals : ndarray, shape (K, D) or (G, K, D), D = 3 or 2
        Contact points (m) and the object's **outward** unit surface normals there.
    mu : float
        Coulomb friction coefficient (>= 0).
    n_edges : int
        Friction-cone edges (3-D).
    centre, torque_scale
        Torque reference point (m) and scale (m); they do not change the answer.
    torsion : float
        Soft-finger torsional friction, m (0: hard fingers).
    valid : ndarray of bool, shape (K,) or (G, K), optional
        Contacts that touch (others are ignored).
    workers : int, optional
        Threads for the simplex (default: up to 2; the answer does not depend on it).

    Returns
    -------
    bool, or ndarray of bool with shape (G,)
    """
    W, single = _wrenches(points, normals, mu, n_edges, centre, torque_scale, torsion, valid)
    out = origin_inside_hull(W, workers=workers)
    return bool(out[0]) if single else out


def hull_epsilon(W: np.ndarray, joggle: bool = False) -> float:
    """Radius of the largest ball about the origin inside ``conv(W)``, ``W (N, d)``.

    0 when the origin is not strictly inside (or the set spans less than ``R^d``); Qhull's
    errors on degenerate sets are caught and mean 0. Facet offsets come from
    ``ConvexHull(...).equations`` (``normal . x + offset <= 0`` inside). ``joggle`` passes
    Qhull's ``QJ`` (it perturbs the input by about 1e-11 instead of merging nearly
    coplanar facets): faster on grasp wrenches, and within 1e-10 of the exact value there.
    """
    W = np.asarray(W, dtype=float)
    W = W[np.any(W != 0.0, axis=1)]
    d = W.shape[1]
    if len(W) <= d or not rank_full(W[None])[0]:
        return 0.0
    try:
        hull = ConvexHull(W, qhull_options="QJ" if joggle else None)
    except QhullError:
        return 0.0
    radius = float(np.min(-hull.equations[:, -1]))
    # an origin on a facet comes out as a round-off residue (~1e-17): that is 0
    return radius if radius > 1e-12 * float(np.max(np.abs(W))) else 0.0


def _closing_hull_epsilon(W: np.ndarray, joggle: bool) -> float:
    """:func:`hull_epsilon` of a grasp known to be in force closure. Qhull can stop with a
    topology error (``QH6271``, a "dupridge") on large, nearly degenerate sets, such as
    the 1,664 wrenches of a whole hand's touching points; that is not a hull without
    interior, so it is tried again with ``QJ``."""
    value = hull_epsilon(W, joggle)
    return value if value > 0.0 or joggle else hull_epsilon(W, True)


def epsilon(points: np.ndarray, normals: np.ndarray, mu: float, n_edges: int = DEFAULT_EDGES,
            centre: np.ndarray | None = None, torque_scale: float | np.ndarray | None = None,
            torsion: float = 0.0, valid: np.ndarray | None = None, joggle: bool = False,
            method: str = "polar", n_starts: int = DEFAULT_STARTS,
            n_directions: int = DEFAULT_DIRECTIONS,
            workers: int | None = None) -> float | np.ndarray:
    """Ferrari-Canny epsilon (L1) of each grasp: 0 exactly when not in force closure.

    Same parameters and conventions as :func:`force_closure`. The value is dimensionless
    (a wrench ``[f, tau / rho]`` per unit of summed normal force). It is 0, not an error,
    for a degenerate (rank-deficient) wrench set. Whether it is positive is decided by the
    exact :func:`force_closure` test for both methods, so ``epsilon > 0`` and force closure
    agree exactly.

    ``method="qhull"``: exact (Qhull's facets); ``joggle`` passes Qhull's ``QJ`` (see
    :func:`hull_epsilon`). ``method="polar"`` (default): vectorised walks on the polar
    polytope, ``n_starts`` per grasp from the ``n_starts`` of ``n_directions`` sampled
    directions with the smallest support function
    (:func:`graspviz.quality.polar.polar_walks`), an upper bound ``eps*``; then a proof
    (:func:`graspviz.quality.certificate.certify`) that ``epsilon >= eps* / (1 + 1e-9)``,
    and Qhull's value (:func:`hull_epsilon`, with ``joggle``) for every grasp whose proof
    fails or finds the polar reaching beyond ``1 / eps*`` (the walks stopped on a facet
    that is not the nearest). Where Qhull stops with a topology error on a closing grasp
    (large, nearly degenerate sets), both methods retry with ``QJ`` (about 1e-10 off).
    So both methods give epsilon to a relative ``1e-9``;
    ``n_starts`` only changes how often the proof succeeds at once. ``workers`` threads
    (default: up to 2) share the walks, the proofs and the closure test, with the same
    result. ``tests/quality/test_certificate.py`` checks it against Qhull on seeded random,
    paper-box and planar grasps; ``benchmarks/bench_hypotheses.py`` reports how many proofs
    succeed and what the rest cost. The first call in a fresh checkout waits for numba to
    compile the loops (``python -m graspviz.warm_up`` does that once; numba caches them).

    Returns
    -------
    float, or ndarray with shape (G,)
    """
    if method not in METHODS:
        raise InputError(f"method must be one of {METHODS}, got {method!r}", "method", method)
    n_starts = check_int("n_starts", n_starts, 1, 1024)
    n_directions = check_int("n_directions", n_directions, 1, 100_000)
    W, single = _wrenches(points, normals, mu, n_edges, centre, torque_scale, torsion, valid)
    closed = origin_inside_hull(W, workers=workers)
    if method == "polar":
        Wn, scale, go, bounds, bases = polar_walks(W, closed, n_starts=n_starts,
                                                   n_directions=n_directions,
                                                   workers=workers)
        status = certify(Wn, go, bases, bounds, workers=workers)
        out = np.zeros(len(W))
        out[go] = bounds * scale[go]
        for g in go[status != CERTIFIED]:
            out[g] = _closing_hull_epsilon(W[g], joggle)
    else:
        out = np.zeros(len(W))
        for g in np.flatnonzero(closed):
            out[g] = _closing_hull_epsilon(W[g], joggle)
    return float(out[0]) if single else out

"""Grasp quality: force closure and the Ferrari-Canny epsilon (seed 002, Sec. III-A).

* :mod:`.wrenches`: friction-cone edges and contact wrenches (the conventions: outward
  normals, edges with normal component 1, ``n_edges = 8``, torque scale ``rho``).
* :mod:`.positive_span`: whether the origin is strictly inside a point set's hull, exact
  and batched (rank test, then a compiled phase-1 simplex per set).
* :mod:`.polar`: compiled walks on the vertices of the polar polytope (an upper bound on
  epsilon, a local search).
* :mod:`.certificate`: the proof that no facet is nearer than the walks' (Tuy's conical
  cuts), or that the walks overestimated.
* :mod:`.closure`: :func:`force_closure` (exact, vectorised) and :func:`epsilon`
  (``method="polar"``, the default: walks, proof, Qhull where the proof fails; or
  ``"qhull"``: one ``ConvexHull`` per grasp). Both exact.
"""

from .closure import METHODS, epsilon, force_closure, hull_epsilon
from .positive_span import origin_inside_hull, rank_full
from .wrenches import (
    DEFAULT_EDGES,
    MAX_MU,
    check_mu,
    contact_wrenches,
    friction_cone_edges,
    tangent_basis,
)

__all__ = ["DEFAULT_EDGES", "MAX_MU", "METHODS", "check_mu", "contact_wrenches", "epsilon",
           "force_closure", "friction_cone_edges", "hull_epsilon", "origin_inside_hull",
           "rank_full", "tangent_basis"]

"""Step 3 of seed 001 B: the correspondences interpolated into a continuous map.

The paper: "point correspondences are interpolated to obtain a continuous (but possibly
non-smooth) mapping of points from the source domain to the target domain", without
saying how. graspviz's choice has two stages.

1. **Smoothing** (optional, ``smoothing = sigma`` metres): each correspondence's
   displacement ``delta_i`` is replaced by the Gaussian-weighted mean of the
   displacements of the correspondences around it (weights ``exp(-r^2 / 2 sigma^2)``
   over those within ``SMOOTHING_CUTOFF * sigma``). Why: the paper's assignment
   minimises the sum of *distances*, a transport cost under which a long jump costs as
   much as many short shifts, so between two samplings the optimal partners scatter.
   Measured between the source mug and the same mug scaled by 0.9, 1.1 and 1.2 about its
   centre of mass (1000 points each, three seeds, the 31 reference contacts): the raw
   displacements differed from their smoothed values by 8.5 mm RMS; contacts mapped with
   the raw displacements were 5.6 mm from where the scaling puts them on average (max 22
   mm; 59 of 63 handle contacts stayed on the handle), smoothed with
   :func:`graspviz.warping.warp`'s default (sigma = 6.5 % of the target's size, 10 to 13
   mm here) 3.7 mm (max 15 mm; 63 of 63). ``smoothing = 0`` keeps the raw
   correspondences.
2. **Interpolation**: modified Shepard interpolation (Franke and Nielson 1980) of the
   (smoothed) displacements over the ``k`` nearest correspondences:

.. math::

    w(p) = p + \\frac{\\sum_{l=1}^{k} w_l \\, \\delta_l}{\\sum_{l=1}^{k} w_l}, \\qquad
    w_l = \\left(\\frac{(R - d_l)_+}{R \\, d_l}\\right)^2,

where ``d_1 <= ... <= d_k`` are the distances from ``p`` to its ``k`` nearest source
points of correspondences (after the rigid alignment), ``delta_l`` their displacements
and ``R = d_{k+1}`` the distance to the next one. It is

* **interpolating**: at a correspondence's source point ``d_l = 0`` and the map returns
  its (smoothed) displacement exactly (below ``EXACT_DISTANCE`` the point counts as on
  it), so with ``smoothing = 0`` it returns the target partner exactly;
* **continuous**: when the set of the ``k`` nearest changes, the point leaving it is at
  distance ``R`` and has weight 0, so nothing jumps; it is not smooth where that happens
  (the paper's "possibly non-smooth");
* **local**: only ``k`` correspondences matter at each point (fast with a k-d tree).

The plain alternative, inverse distances ``1 / d_l^2`` over the ``k`` nearest, jumps
where the neighbour set changes (the tests show it); radial basis functions would be
smooth but need a dense ``M x M`` solve. Metres throughout.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
from scipy.spatial import cKDTree

from .._checks import check_int, check_points, check_real
from ..errors import InputError, WarpError

__all__ = ["DEFAULT_NEIGHBOURS", "EXACT_DISTANCE", "SMOOTHING_CUTOFF", "ShepardMap"]

#: Correspondences that shape the map at each point.
DEFAULT_NEIGHBOURS = 8
#: A point this close (metres) to a correspondence's source point maps to its partner.
EXACT_DISTANCE = 1e-12
#: The smoothing ignores correspondences farther than this many ``sigma`` (weight below
#: 0.2 %).
SMOOTHING_CUTOFF = 3.5


@dataclass
class ShepardMap:
    """Modified Shepard interpolation of displacements (module docstring).

    Parameters
    ----------
    points : ndarray, shape (M, 3)
        Source points of the correspondences (aligned frame), metres.
    displacements : ndarray, shape (M, 3)
        Their target partners minus themselves, metres.
    k : int
        Correspondences per evaluation, at least 2 (with ``k = 1`` the weights would be
        0 / 0 where the nearest changes: the map would be nearest-neighbour and jump);
        at most ``M - 1``. With a single correspondence the map is the translation by
        its displacement.
    smoothing : float
        Width ``sigma`` (metres) of the Gaussian smoothing of the displacements; 0: none.

    Attributes
    ----------
    displacements : ndarray, shape (M, 3)
        The displacements interpolated (smoothed when ``smoothing > 0``).
    raw_displacements : ndarray, shape (M, 3)
        The displacements as given.
    """

    points: np.ndarray
    displacements: np.ndarray
    k: int = DEFAULT_NEIGHBOURS
    smoothing: float = 0.0
    raw_displacements: np.ndarray = field(init=False, repr=False)
    _tree: cKDTree = field(init=False, repr=False)

    def __post_init__(self) -> None:
        try:
            self.points = check_points("points", self.points)
            self.displacements = check_points("displacements", self.displacements)
            self.k = check_int("k", self.k, 2, 1000)
            self.smoothing = check_real("smoothing", self.smoothing, 0.0, 1.0, unit="m")
        except InputError as exc:
            raise WarpError(str(exc), exc.name or "", exc.value) from None
        if self.points.shape != self.displacements.shape:
            raise WarpError(f"points {self.points.shape} and displacements "
                            f"{self.displacements.shape} must have the same shape",
                            "displacements", self.displacements.shape, "one per point")
        self.k = min(self.k, max(len(self.points) - 1, 1))
        self._tree = cKDTree(self.points)
        self.raw_displacements = self.displacements
        if self.smoothing > 0 and len(self.points) > 1:
            near = self._tree.sparse_distance_matrix(
                self._tree, SMOOTHING_CUTOFF * self.smoothing, output_type="coo_matrix")
            off = near.row != near.col  # the self pairs are added once, below
            g = sp.coo_matrix((np.exp(-0.5 * (near.data[off] / self.smoothing) ** 2),
                               (near.row[off], near.col[off])), shape=near.shape)
            g = g.tocsr() + sp.identity(len(self.points), format="csr")
            self.displacements = (g @ self.raw_displacements) / np.asarray(
                g.sum(axis=1)).reshape(-1, 1)

    def displacement(self, p: np.ndarray) -> np.ndarray:
        """The interpolated displacement ``(K, 3)`` at points ``p (K, 3)``, metres."""
        p = check_points("points", p)
        if len(self.points) == 1:
            return np.repeat(self.displacements, len(p), axis=0)
        d, j = self._tree.query(p, k=self.k + 1)
        return self._shepard(d.reshape(len(p), -1), j.reshape(len(p), -1))

    def _shepard(self, d: np.ndarray, j: np.ndarray) -> np.ndarray:
        """Modified Shepard weights over distances ``d (K, k + 1)`` (sorted; the last is
        ``R``) and indices ``j``."""
        R = d[:, -1:]
        d, j = d[:, :-1], j[:, :-1]
        w = (np.maximum(R - d, 0.0) / (R * np.maximum(d, EXACT_DISTANCE))) ** 2
        total = w.sum(axis=1, keepdims=True)
        out = np.einsum("kl,klc->kc", w, self.displacements[j]) / np.where(total > 0, total, 1)
        # on a correspondence (d_1 ~ 0): exactly its displacement; all weights 0 (every
        # neighbour at distance R, a tie of measure zero): the nearest one's
        exact = (d[:, 0] <= EXACT_DISTANCE) | (total[:, 0] <= 0)
        out[exact] = self.displacements[j[exact, 0]]
        return out

    def __call__(self, p: np.ndarray) -> np.ndarray:
        """``p + displacement(p)``: the mapped points ``(K, 3)``."""
        p = check_points("points", p)
        return p + self.displacement(p)

"""Local symmetry of a grid of medial spheres by principal component analysis (seed 002,
Sec. III-A): symmetry axes of cylinder-like parts and symmetry planes of box-like parts.

For each sphere, the centres within ``neighbourhood`` (m) of its own are analysed: with
covariance eigenvalues ``l1 >= l2 >= l3`` and eigenvectors ``e1, e2, e3``,

* ``l2 < ratio * l1``: the centres lie along a line, a local **symmetry axis** along ``e1``
  (the medial axis of a cylinder);
* otherwise ``l3 < ratio * l2``: they lie on a sheet, a local **symmetry plane** with normal
  ``e3`` (the medial sheet of a box, half-way between its two widest faces);
* otherwise ``"volume"`` (no local symmetry), and ``"point"`` when fewer than three centres
  are near (a sphere's medial axis is its centre).

``ratio`` defaults to 0.1. The neighbourhood defaults to three grid cells; a band of medial
centres is one cell thick (:mod:`graspviz.medial.spheres`), so its thickness barely adds to
``l3`` at that size.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from .._checks import check_real
from .spheres import MedialSpheres

__all__ = ["SYMMETRY_KINDS", "LocalSymmetry", "local_symmetry"]

#: The kinds of local symmetry, in :attr:`LocalSymmetry.kinds`.
SYMMETRY_KINDS = ("axis", "plane", "volume", "point")


@dataclass(frozen=True)
class LocalSymmetry:
    """Per medial sphere, its local symmetry.

    Attributes
    ----------
    kinds : ndarray of str, shape (N,)
        One of :data:`SYMMETRY_KINDS`.
    directions : ndarray, shape (N, 3)
        Unit axis direction (``"axis"``) or plane normal (``"plane"``), object frame; the
        least-variance direction otherwise. Signs are fixed so the largest component of
        each direction is positive.
    eigenvalues : ndarray, shape (N, 3)
        ``l1 >= l2 >= l3`` of the neighbours' covariance, m^2.
    frames : ndarray, shape (N, 3, 3)
        Columns ``e1, e2, e3`` (principal directions, right-handed).
    counts : ndarray of int, shape (N,)
        Number of centres in each neighbourhood (itself included).
    """

    kinds: np.ndarray
    directions: np.ndarray
    eigenvalues: np.ndarray
    frames: np.ndarray
    counts: np.ndarray

    def __len__(self) -> int:
        return len(self.kinds)

    def count(self, kind: str) -> int:
        """How many spheres have local symmetry ``kind``."""
        return int(np.sum(self.kinds == kind))


def _canonical(v: np.ndarray) -> np.ndarray:
    k = np.argmax(np.abs(v), axis=-1)
    sign = np.sign(np.take_along_axis(v, k[..., None], axis=-1))
    return v * np.where(sign == 0, 1.0, sign)


def local_symmetry(spheres: MedialSpheres, neighbourhood: float | None = None,
                   ratio: float = 0.1) -> LocalSymmetry:
    """The local symmetry of every sphere of ``spheres`` (see the module docstring).

    Parameters
    ----------
    spheres : MedialSpheres
        Usually filtered first (``spheres.filter(...)``), so that edges and corners do not
        bend the axes and planes.
    neighbourhood : float, optional
        Radius of each neighbourhood, m (default ``3 * spheres.resolution``).
    ratio : float
        Eigenvalue ratio below which a direction counts as flat, in ``(0, 1)``.
    """
    rad = 3.0 * spheres.resolution if neighbourhood is None else check_real(
        "neighbourhood", neighbourhood, 0.0, None, unit="m", low_open=True)
    ratio = check_real("ratio", ratio, 0.0, 1.0, low_open=True)
    C = spheres.centres
    N = len(C)
    eig = np.zeros((N, 3))
    frames = np.tile(np.eye(3), (N, 1, 1))
    counts = np.zeros(N, dtype=int)
    if N:
        tree = cKDTree(C)
        groups = tree.query_ball_point(C, rad)
        counts = np.array([len(g) for g in groups])
        width = counts.max()
        idx = np.full((N, width), -1)
        for i, g in enumerate(groups):  # ragged neighbour lists into one padded array
            idx[i, :len(g)] = g
        mask = idx >= 0
        pts = C[np.where(mask, idx, 0)]
        w = mask / counts[:, None]
        mean = np.einsum("nk,nkd->nd", w, pts)
        dev = (pts - mean[:, None, :]) * mask[..., None]
        cov = np.einsum("nkd,nke->nde", dev, dev) / counts[:, None, None]
        val, vec = np.linalg.eigh(cov)               # ascending
        eig = val[:, ::-1].clip(min=0.0)
        frames = vec[:, :, ::-1].copy()
        frames[:, :, 2] = np.cross(frames[:, :, 0], frames[:, :, 1])
    l1, l2, l3 = eig.T
    kinds = np.full(N, "volume", dtype="<U6")
    axis = l2 < ratio * l1
    plane = ~axis & (l3 < ratio * l2)
    kinds[axis] = "axis"
    kinds[plane] = "plane"
    kinds[counts < 3] = "point"
    directions = np.where(axis[:, None], frames[:, :, 0], frames[:, :, 2])
    return LocalSymmetry(kinds, _canonical(directions), eig, frames, counts)

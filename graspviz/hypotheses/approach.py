"""Approach directions and hand orientations from the local symmetry of the medial spheres
(seed 002, Sec. III-A and IV-B).

"Approach directions and orientations of the hand are generated in a way that the robot
hand is able to wrap around the local symmetry axis or that the thumb and the other
fingers touch the object at opposing sides in case of a local symmetry plane." And, for
the paper's objects: "approach directions and hand orientations are inside the object's
biggest symmetry plane" (the box); "approach directions perpendicular to the symmetry axis
and hand orientations parallel to the symmetry axis" (the can).

graspviz's rules, for a medial centre ``c`` with local symmetry:

* **axis** ``a``: ``n_directions`` approach directions ``d`` evenly round ``a`` (at right
  angles to it), orientation ``o = +-a``: the fingers close round the axis.
* **plane** with normal ``m`` and in-plane principal axes ``e1, e2``: ``n_directions``
  directions ``d`` evenly round ``m`` in the plane (``+-e1, +-e2``, ... ), orientation
  ``o = +-(m x d)`` in the plane too: fingers and thumb close across the plane, on its
  two sides.
* **point** (an isolated sphere): the six axis directions of the object frame, each with
  an orientation at right angles to it.

Both signs of ``o`` are kept: the hand turned half round its approach (index finger at one
end of the axis or at the other). Centres are thinned to one per cell of ``spacing``
metres (the one nearest the cell's centre) before directions are made. Everything is in
the object frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._checks import check_int, check_real
from ..medial import LocalSymmetry, MedialSpheres

__all__ = ["MAX_SPACING", "MIN_SPACING", "Approach", "approaches", "thin"]

#: Smallest approach-centre ``spacing`` accepted, m (graspviz's bound). Below the medial
#: grid's cell every sphere is its own centre and the approaches stop thinning; on the
#: paper's box (4 mm grid, default filter) 0.02 m gives 192 approaches, 0.01 m gives 768
#: and 0.005 m 2816, each closed by ``generate``, whose time grows with their number. 0.01 m
#: keeps that within four times the stage's default of 0.02 m.
MIN_SPACING = 0.01
#: Largest ``spacing`` accepted, m: a cell of a metre already holds any graspable object.
MAX_SPACING = 1.0


@dataclass(frozen=True)
class Approach:
    """One approach: aim the hand's grasp centre at ``centre`` along ``direction``.

    Attributes
    ----------
    centre : ndarray, shape (3,)
        A medial sphere's centre, object frame, m.
    direction : ndarray, shape (3,)
        Unit approach direction (from the hand towards the object).
    orientation : ndarray, shape (3,)
        Unit hand orientation (the hand's lateral axis), at right angles to ``direction``.
    kind : str
        The local symmetry it comes from: ``"axis"``, ``"plane"`` or ``"point"``.
    radius : float
        The medial sphere's radius, m.
    """

    centre: np.ndarray
    direction: np.ndarray
    orientation: np.ndarray
    kind: str
    radius: float


def thin(centres: np.ndarray, spacing: float) -> np.ndarray:
    """Indices of one centre per cubic cell of ``spacing`` m: the one nearest the cell's
    centre (ties by index), in increasing order."""
    cells = np.floor(centres / spacing)
    off = np.linalg.norm(centres - (cells + 0.5) * spacing, axis=1)
    order = np.lexsort((np.arange(len(centres)), off, *cells.T[::-1]))
    keys = cells[order]
    first = np.ones(len(order), dtype=bool)
    first[1:] = np.any(keys[1:] != keys[:-1], axis=1)
    return np.sort(order[first])


def _perpendicular(a: np.ndarray) -> np.ndarray:
    e = np.array([1.0, 0.0, 0.0]) if abs(a[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(a, e)
    return u / np.linalg.norm(u)


def approaches(spheres: MedialSpheres, symmetry: LocalSymmetry, spacing: float = 0.01,
               n_directions: int = 8) -> list[Approach]:
    """Approaches from filtered medial spheres and their local symmetry (see the module
    docstring); ``spacing`` in ``[MIN_SPACING, MAX_SPACING]`` m."""
    spacing = check_real("spacing", spacing, MIN_SPACING, MAX_SPACING, unit="m")
    n_directions = check_int("n_directions", n_directions, 1, 360)
    out: list[Approach] = []
    theta = 2.0 * np.pi * np.arange(n_directions) / n_directions
    for i in thin(spheres.centres, spacing) if len(spheres) else []:
        c, kind, r = spheres.centres[i], symmetry.kinds[i], float(spheres.radii[i])
        pairs: list[tuple[np.ndarray, np.ndarray]] = []
        if kind == "axis":
            a = symmetry.directions[i]
            u = _perpendicular(a)
            v = np.cross(a, u)
            pairs = [(np.cos(t) * u + np.sin(t) * v, a) for t in theta]
        elif kind == "plane":
            m = symmetry.directions[i]
            e1 = symmetry.frames[i][:, 0]
            e2 = np.cross(m, e1)
            for t in theta:
                d = np.cos(t) * e1 + np.sin(t) * e2
                pairs.append((d, np.cross(m, d)))
        elif kind == "point":
            for d in np.vstack([np.eye(3), -np.eye(3)]):
                pairs.append((d, _perpendicular(d)))
        for d, o in pairs:
            d = d / np.linalg.norm(d)
            o = o - d * (o @ d)
            o = o / np.linalg.norm(o)
            out.append(Approach(c.copy(), d, o, str(kind), r))
            out.append(Approach(c.copy(), d, -o, str(kind), r))
    return out

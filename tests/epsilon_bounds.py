"""A cheap lower bound of a large contact set's epsilon, for tests (imported as
``epsilon_bounds``: ``tests/`` is on the path through ``tests/conftest.py``)."""

from __future__ import annotations

import numpy as np

from graspviz import quality


def epsilon_at_least(points: np.ndarray, normals: np.ndarray, mu: float = 0.5,
                     most: int = 30, groups: np.ndarray | None = None) -> float:
    """A lower bound of ``quality.epsilon(points (K, 3), normals (K, 3), mu)``.

    The epsilon of every k-th contact (about ``most`` of them; with ``groups (K,)``, every
    k-th of each group, so that every group keeps a contact), its torques taken about the
    whole set's centroid and scaled by the whole set's radius (epsilon's defaults for the
    whole set). Fewer wrenches span a smaller convex hull, whose largest ball about the
    origin is no larger, so a bound above a threshold shows the whole set's epsilon is
    above it. (A hand's sampled touching set has tens to hundreds of points; its epsilon
    costs up to seconds.)
    """
    centre = points.mean(axis=0)
    rho = float(np.max(np.linalg.norm(points - centre, axis=1)))
    k = -(-len(points) // most)
    if groups is None:
        keep = np.arange(0, len(points), k)
    else:
        keep = np.sort(np.concatenate([np.flatnonzero(groups == g)[::k]
                                       for g in np.unique(groups)]))
    return quality.epsilon(points[keep], normals[keep], mu, centre=centre, torque_scale=rho)

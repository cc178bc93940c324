"""The elements of the paper's Figure 3 (seed 002, Sec. IV-B), as plain arrays, so the 3-D
scene and the matplotlib plot draw the same thing.

"Green and orange rays towards the object describe approach directions of the hand. Magenta
lines at the end of the approach directions indicate the respective hand orientations ...
Black spheres indicate the fingertip positions from the human grasping experiments. Purple
spheres located at the approach directions describe the final wrist positions of the hand
during grasp planning. The bigger these spheres, the bigger the similarity of the respective
grasps to the data from the human grasping experiments."

The paper does not say what separates green from orange rays; graspviz colours a ray green
when the grasp has the index finger above the little finger (as the humans held the
objects) and orange when the hand is turned the other way round. The purple spheres sit at
each hypothesis' ``tcp``, the hand's point on its approach line (its grasp centre, where the
paper's planner puts its "wrist"; the palm frame's origin, ``GraspHypothesis.wrist``, is
off that line on the Psyonic hand). A ray runs along the approach line from ``ray_length``
outside the ``tcp`` to where the line enters the object; the magenta segment,
``segment_length`` long, is centred at that end. Purple sphere diameters fall linearly with
the rating from ``sizes[1]`` (the smallest rating) to ``sizes[0]`` (the largest).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["FIGURE3_COLORS", "Figure3", "figure3", "surface_entry"]

#: The figure's colours (RGB in [0, 1]).
FIGURE3_COLORS = {
    "index_up": (0.1, 0.7, 0.2),      # green ray
    "index_down": (1.0, 0.55, 0.0),   # orange ray
    "orientation": (0.85, 0.1, 0.85),  # magenta segment
    "human": (0.05, 0.05, 0.05),      # black spheres
    "wrist": (0.5, 0.1, 0.75),        # purple spheres
    "selected": (0.85, 0.1, 0.1),     # graspviz: the selected grasp
}


@dataclass(frozen=True)
class Figure3:
    """Figure 3's elements in the world frame (m).

    Attributes
    ----------
    ray_starts, ray_ends : ndarray, shape (N, 3)
    ray_colors : ndarray, shape (N, 3)
    index_up : ndarray of bool, shape (N,)
    segment_starts, segment_ends : ndarray, shape (N, 3)
    wrists : ndarray, shape (N, 3)
        The hypotheses' ``tcp`` (the purple spheres).
    wrist_sizes : ndarray, shape (N,)
        Sphere diameters, m (all ``sizes[0]`` without ratings).
    human : ndarray, shape (F, 3)
        The human fingertips (empty without a human reference).
    """

    ray_starts: np.ndarray
    ray_ends: np.ndarray
    ray_colors: np.ndarray
    index_up: np.ndarray
    segment_starts: np.ndarray
    segment_ends: np.ndarray
    wrists: np.ndarray
    wrist_sizes: np.ndarray
    human: np.ndarray


def surface_entry(obj, centre: np.ndarray, direction: np.ndarray, far: float = 0.5,
                  iterations: int = 40) -> np.ndarray:
    """Where the line ``centre - s direction`` (``s >= 0``) leaves ``obj`` (object frame):
    bisection on the signed distance between ``centre`` (inside) and ``far`` metres out."""
    lo, hi = 0.0, far
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        if obj.signed_distance((centre - mid * direction)[None])[0] < 0.0:
            lo = mid
        else:
            hi = mid
    return centre - hi * direction


def _index_up(h) -> bool:
    names = list(h.finger_names)
    if "index" not in names:
        return True
    other = "little" if "little" in names else names[-1]
    return bool(h.fingertips[names.index("index"), 2] >= h.fingertips[names.index(other), 2])


def figure3(hypotheses: Sequence, obj, T_object_to_world: np.ndarray,
            ratings: np.ndarray | None = None, human: np.ndarray | None = None,
            ray_length: float = 0.08, segment_length: float = 0.03,
            sizes: tuple[float, float] = (0.004, 0.016)) -> Figure3:
    """Figure 3's elements for ``hypotheses`` on ``obj`` (see the module docstring).

    ``obj`` in its own frame or posed (its pose is ignored); ``ratings (N,)`` in the order
    of ``hypotheses``; ``human (F, 3)`` object-frame fingertips.
    """
    T = np.asarray(T_object_to_world, dtype=float)
    R, p = T[:3, :3], T[:3, 3]
    local = obj.with_pose(np.eye(4))
    n = len(hypotheses)
    ends = np.array([surface_entry(local, h.centre, h.approach) for h in hypotheses]) \
        if n else np.zeros((0, 3))
    wrists = np.array([h.tcp for h in hypotheses]) if n else np.zeros((0, 3))
    approach = np.array([h.approach for h in hypotheses]) if n else np.zeros((0, 3))
    orient = np.array([h.orientation for h in hypotheses]) if n else np.zeros((0, 3))
    up = np.array([_index_up(h) for h in hypotheses], dtype=bool)
    colors = np.array([FIGURE3_COLORS["index_up" if u else "index_down"] for u in up]) \
        if n else np.zeros((0, 3))
    starts = wrists - ray_length * approach
    seg_a = ends - 0.5 * segment_length * orient
    seg_b = ends + 0.5 * segment_length * orient
    if ratings is None or n == 0:
        size = np.full(n, sizes[0])
    else:
        r = np.asarray(ratings, dtype=float)
        span = r.max() - r.min()
        frac = (r.max() - r) / span if span > 0 else np.ones(n)
        size = sizes[0] + (sizes[1] - sizes[0]) * frac
    world = lambda x: x @ R.T + p  # noqa: E731
    hum = np.zeros((0, 3)) if human is None else np.asarray(human, dtype=float)
    hum = hum[np.all(np.isfinite(hum), axis=1)]
    return Figure3(world(starts), world(ends), colors, up, world(seg_a), world(seg_b),
                   world(wrists), size, world(hum))

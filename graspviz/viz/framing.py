"""Where the camera looks: the bounding box of a scene and the sphere the view frames.

The notebook widget frames a sphere (centre, radius) from a fixed viewing direction: its
front end aims meshcat's orbit controls at the centre and backs the camera off until the
sphere fits the view's narrower field of view (``viewer_extras.js``). Here: the box that
holds everything drawn (labels by their anchor: they keep their size on screen), the sphere
around it, and whether a box still fits inside a framed sphere.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from graspviz.scene import RobotItem, Scene

#: Viewing direction (world, from the target towards the camera): from the side of the
#: hand (-y), a little in front (+x) and above (+z).
DEFAULT_VIEW = (0.55, -1.0, 0.6)
#: Smallest radius framed (m), so that a single small object is not blown up.
MIN_RADIUS = 0.08
#: Radius added around the box's sphere, as a fraction (a margin on screen).
MARGIN = 0.04


def _box_corners(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    signs = np.array([[i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)], dtype=float)
    return lo + signs * (hi - lo)


def scene_points(scene: Scene, robot_corners: Callable[[RobotItem], np.ndarray]) -> np.ndarray:
    """``(N, 3)`` world points (m) whose box holds every item of ``scene`` (labels by
    their anchor).

    ``robot_corners(item)`` gives a robot item's world bounding-box corners.
    """
    pts: list[np.ndarray] = []
    for m in scene.meshes:
        if len(m.vertices):
            T = m.T_mesh_to_world
            corners = _box_corners(m.vertices.min(axis=0), m.vertices.max(axis=0))
            pts.append(corners @ T[:3, :3].T + T[:3, 3])
    for r in scene.robots:
        pts.append(robot_corners(r))
    for p in scene.points:
        pts.append(p.positions)
    for line in scene.lines:
        pts += [line.starts, line.ends]
    for t in scene.trajectories:
        pts.append(t.positions)
    for label in scene.labels:  # its anchor at least: the text keeps its size on screen
        if not label.corner:  # a status line sits in the view's corner, not in the world
            pts.append(np.asarray(label.position, dtype=float).reshape(1, 3))
    pts = [p for p in pts if len(p)]
    return np.concatenate(pts) if pts else np.zeros((0, 3))


def bounding_sphere(points: np.ndarray, min_radius: float = MIN_RADIUS,
                    margin: float = MARGIN) -> tuple[np.ndarray, float]:
    """Centre ``(3,)`` and radius (m) of the sphere around the box of ``points (N, 3)``.

    No points: a sphere of ``min_radius`` at the origin.
    """
    if len(points) == 0:
        return np.zeros(3), float(min_radius)
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre = (lo + hi) / 2.0
    radius = max(float(np.linalg.norm(hi - lo)) / 2.0 * (1.0 + margin), min_radius)
    return centre, radius


def fits(points: np.ndarray, camera: dict[str, Any]) -> bool:
    """True if every point of ``points (N, 3)`` lies inside the framed sphere ``camera``."""
    if not camera or "center" not in camera or len(points) == 0:
        return not len(points)
    d = np.linalg.norm(points - np.asarray(camera["center"], dtype=float), axis=1)
    return bool(np.all(d <= float(camera["radius"]) * 1.02))

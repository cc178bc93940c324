"""Where the camera looks: the points of a scene, their outline, box and sphere.

The notebook widget frames a scene's outline (the convex hull of its points) from a fixed
viewing direction: its front end centres it on screen and comes as close as lets every
point show inside the view, below the status lines (``viewer_extras.js``; the box's
corners, or a sphere, centre and radius, where no outline is given). Here: the points that
hold everything drawn (labels by their anchor: they keep their size on screen), their
outline, box and sphere, and whether points still lie in a framing.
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
#: The least a framed outline's view shows above and below its target (m): the same
#: guard when the widget fits the outline itself.
MIN_HALF_HEIGHT = 0.04
#: Radius added around the box's sphere, as a fraction (a margin on screen).
MARGIN = 0.04
#: At most about this many vertices of each mesh are framed (every k-th beyond it).
MAX_MESH_POINTS = 5000
#: How far a point may stray outside a framed box and still count as in the view, as a
#: fraction of the box's diagonal (the view shows a little more than the box: a margin, and
#: more across its wider side).
FIT_SLACK = 0.1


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
        if len(m.vertices):  # its vertices (a box's corners claim more than is drawn)
            T = m.T_mesh_to_world
            v = m.vertices[::max(1, len(m.vertices) // MAX_MESH_POINTS)]
            pts.append(v @ T[:3, :3].T + T[:3, 3])
    for r in scene.robots:
        pts.append(robot_corners(r))
    for p in scene.points:  # each sphere's centre and its extent along each axis
        offsets = np.vstack([np.zeros(3), np.eye(3), -np.eye(3)]) * (p.size / 2.0)
        pts.append((p.positions[:, None, :] + offsets[None]).reshape(-1, 3))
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


def outline(points: np.ndarray) -> list[list[float]]:
    """The vertices of the convex hull of ``points (N, 3)`` (m, to 0.1 mm), as lists: what
    the view must show of them from any direction, in few points (the widget's camera
    trait). Fewer than four points, or all in a plane: the corners of their box."""
    from scipy.spatial import ConvexHull, QhullError

    points = np.asarray(points, dtype=float).reshape(-1, 3)
    if len(points) == 0:
        return []
    try:
        hull = points[ConvexHull(points).vertices] if len(points) >= 4 else None
    except QhullError:  # flat or degenerate: the box's corners hold it as well
        hull = None
    if hull is None:
        hull = _box_corners(points.min(axis=0), points.max(axis=0))
    return np.round(hull, 4).tolist()


def bounding_box(points: np.ndarray) -> list[list[float]]:
    """``[lo (3,), hi (3,)]`` (m) of ``points (N, 3)``, as lists (the widget's camera
    trait); no points: the origin."""
    if len(points) == 0:
        return [[0.0] * 3, [0.0] * 3]
    return [[float(v) for v in points.min(axis=0)], [float(v) for v in points.max(axis=0)]]


def fits(points: np.ndarray, camera: dict[str, Any]) -> bool:
    """True if every point of ``points (N, 3)`` lies in the framing ``camera``: inside its
    box (with :data:`FIT_SLACK` of its diagonal around it) where it frames one, else
    inside its sphere."""
    if not camera or "center" not in camera or len(points) == 0:
        return not len(points)
    if "box" in camera:
        lo, hi = (np.asarray(b, dtype=float) for b in camera["box"])
        slack = FIT_SLACK * float(np.linalg.norm(hi - lo)) + 1e-9
        return bool(np.all(points >= lo - slack) and np.all(points <= hi + slack))
    d = np.linalg.norm(points - np.asarray(camera["center"], dtype=float), axis=1)
    return bool(np.all(d <= float(camera["radius"]) * 1.02))

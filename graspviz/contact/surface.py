"""Points on an object's surface from its signed distance alone: outward normals by central
differences of the distance field, and projection of nearby points onto the surface.

Works for every :class:`graspviz.objects.Shape` (any object with ``signed_distance``),
in the world frame, metres.
"""

from __future__ import annotations

import numpy as np

from .._checks import check_points, check_real

__all__ = ["project_to_surface", "surface_normals"]

#: Finite-difference step of the normals, metres (well below every object's features).
NORMAL_STEP = 1e-5


def surface_normals(obj, points: np.ndarray, step: float = NORMAL_STEP) -> np.ndarray:
    """Unit gradients of ``obj.signed_distance`` at ``points (N, 3)``: outward normals
    ``(N, 3)`` on the surface (and the direction away from it elsewhere)."""
    p = check_points("points", points)
    h = check_real("step", step, 0.0, 1e-2, unit="m", low_open=True)
    offsets = np.vstack([np.eye(3), -np.eye(3)]) * h  # (6, 3)
    d = obj.signed_distance((p[:, None, :] + offsets[None]).reshape(-1, 3)).reshape(-1, 6)
    grad = (d[:, :3] - d[:, 3:]) / (2.0 * h)
    norm = np.linalg.norm(grad, axis=1, keepdims=True)
    return grad / np.where(norm > 0.0, norm, 1.0)


def project_to_surface(obj, points: np.ndarray, iterations: int = 4
                       ) -> tuple[np.ndarray, np.ndarray]:
    """``points (N, 3)`` moved onto the surface along the distance gradient, and the
    outward normals there: ``(surface points (N, 3), normals (N, 3))``.

    Each iteration steps ``-d(p) n(p)``; for points within a few millimetres of a smooth
    surface two iterations reach it to well below a micrometre.
    """
    p = check_points("points", points).copy()
    for _ in range(int(iterations)):
        p -= obj.signed_distance(p)[:, None] * surface_normals(obj, p)
    return p, surface_normals(obj, p)

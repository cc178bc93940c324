"""A closed triangle mesh as an object with a signed distance, so that medial spheres (and
anything else that needs ``signed_distance``) work on meshes too.

:class:`TriangleMesh` computes the exact Euclidean distance to the nearest triangle
(closest point on a triangle as in Ericson, *Real-Time Collision Detection*, 5.1.5,
vectorised over points and triangles) and its sign from the generalised winding number
(Jacobson et al. 2013: the sum of the triangles' signed solid angles over 4 pi; inside when
above one half), which is robust for meshes whose faces are consistently oriented and
closed. Metres; the mesh's own frame is the object frame (``T_object_to_world`` places it).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .._checks import check_points, check_transform
from ..errors import InputError

__all__ = ["TriangleMesh", "closest_points_on_triangles"]

#: Points per chunk when distances are evaluated (bounds memory: chunk x faces x 3).
CHUNK = 2048


def closest_points_on_triangles(p: np.ndarray, a: np.ndarray, b: np.ndarray,
                                c: np.ndarray) -> np.ndarray:
    """Closest points ``(P, T, 3)`` on triangles ``(a, b, c)`` (each ``(T, 3)``) to points
    ``p (P, 3)`` (Ericson's Voronoi-region method, all pairs at once)."""
    p = p[:, None, :]
    ab, ac = b - a, c - a
    ap = p - a
    d1, d2 = np.einsum("ptk,tk->pt", ap, ab), np.einsum("ptk,tk->pt", ap, ac)
    bp = p - b
    d3, d4 = np.einsum("ptk,tk->pt", bp, ab), np.einsum("ptk,tk->pt", bp, ac)
    cp = p - c
    d5, d6 = np.einsum("ptk,tk->pt", cp, ab), np.einsum("ptk,tk->pt", cp, ac)
    va = d3 * d6 - d5 * d4
    vb = d5 * d2 - d1 * d6
    vc = d1 * d4 - d3 * d2
    denom = va + vb + vc
    safe = np.where(np.abs(denom) > 1e-30, denom, 1.0)
    v = vb / safe
    w = vc / safe
    out = a + ab * v[..., None] + ac * w[..., None]          # inside the face
    # edge regions (later assignments win, so vertex regions come last)
    with np.errstate(divide="ignore", invalid="ignore"):
        t_ab = np.clip(d1 / (d1 - d3), 0.0, 1.0)
        t_ac = np.clip(d2 / (d2 - d6), 0.0, 1.0)
        t_bc = np.clip((d4 - d3) / ((d4 - d3) + (d5 - d6)), 0.0, 1.0)
    on_ab = (vc <= 0) & (d1 >= 0) & (d3 <= 0)
    on_ac = (vb <= 0) & (d2 >= 0) & (d6 <= 0)
    on_bc = (va <= 0) & ((d4 - d3) >= 0) & ((d5 - d6) >= 0)
    out = np.where(on_ab[..., None], a + ab * np.nan_to_num(t_ab)[..., None], out)
    out = np.where(on_ac[..., None], a + ac * np.nan_to_num(t_ac)[..., None], out)
    out = np.where(on_bc[..., None], b + (c - b) * np.nan_to_num(t_bc)[..., None], out)
    out = np.where(((d1 <= 0) & (d2 <= 0))[..., None], a, out)
    out = np.where(((d3 >= 0) & (d4 <= d3))[..., None], b, out)
    out = np.where(((d6 >= 0) & (d5 <= d6))[..., None], c, out)
    return out


def _winding_number(p: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Generalised winding number ``(P,)`` of the triangles about points ``p (P, 3)``
    (Van Oosterom and Strackee's solid angle)."""
    A, B, C = a[None] - p[:, None], b[None] - p[:, None], c[None] - p[:, None]
    la, lb, lc = (np.linalg.norm(X, axis=-1) for X in (A, B, C))
    det = np.einsum("ptk,ptk->pt", A, np.cross(B, C))
    den = (la * lb * lc + np.einsum("ptk,ptk->pt", A, B) * lc
           + np.einsum("ptk,ptk->pt", B, C) * la + np.einsum("ptk,ptk->pt", C, A) * lb)
    return (2.0 * np.arctan2(det, den)).sum(axis=1) / (4.0 * np.pi)


@dataclass
class TriangleMesh:
    """A closed, consistently oriented (outward normals) triangle mesh, metres.

    Parameters
    ----------
    vertices : ndarray, shape (V, 3)
    faces : ndarray of int, shape (F, 3)
        Counter-clockwise seen from outside.
    """

    vertices: np.ndarray
    faces: np.ndarray
    T_object_to_world: np.ndarray = field(default_factory=lambda: np.eye(4), kw_only=True)
    kind = "mesh"

    def __post_init__(self) -> None:
        self.vertices = check_points("vertices", self.vertices, min_rows=4)
        faces = np.asarray(self.faces)
        if faces.ndim != 2 or faces.shape[1] != 3 or len(faces) < 4:
            raise InputError(f"faces must have shape (F, 3) with F >= 4, got {faces.shape}",
                             "faces", self.faces)
        if not np.issubdtype(faces.dtype, np.integer) or faces.min() < 0 or \
                faces.max() >= len(self.vertices):
            raise InputError(f"faces must index vertices 0..{len(self.vertices) - 1}",
                             "faces", self.faces)
        self.faces = faces.astype(np.int64)
        self.T_object_to_world = check_transform("T_object_to_world", self.T_object_to_world)

    @classmethod
    def from_shape(cls, shape, resolution: int = 48) -> TriangleMesh:
        """The display mesh of a :class:`graspviz.objects.Shape` (object frame), at its pose."""
        vertices, faces = shape.mesh(resolution)
        return cls(vertices, faces, T_object_to_world=shape.T_object_to_world)

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Axis-aligned bounds ``(low (3,), high (3,))`` in the object frame, m."""
        return self.vertices.min(axis=0), self.vertices.max(axis=0)

    @property
    def centre_of_mass(self) -> np.ndarray:
        """Centre of mass ``(3,)`` of the uniform solid, world frame (signed tetrahedra)."""
        a, b, c = (self.vertices[self.faces[:, k]] for k in range(3))
        vol = np.einsum("tk,tk->t", a, np.cross(b, c)) / 6.0
        com = (vol[:, None] * (a + b + c) / 4.0).sum(axis=0) / vol.sum()
        T = self.T_object_to_world
        return T[:3, :3] @ com + T[:3, 3]

    def with_pose(self, T_object_to_world: np.ndarray) -> TriangleMesh:
        """A copy at another pose."""
        return TriangleMesh(self.vertices, self.faces, T_object_to_world=T_object_to_world)

    def nearest_surface_points(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(signed distance (N,), nearest surface point (N, 3))`` for world points
        ``(N, 3)``: m, negative inside; the points in the world frame."""
        T = self.T_object_to_world
        p = (check_points("points", points, min_rows=0) - T[:3, 3]) @ T[:3, :3]
        a, b, c = (self.vertices[self.faces[:, k]] for k in range(3))
        dist = np.empty(len(p))
        near = np.empty((len(p), 3))
        for start in range(0, len(p), CHUNK):
            chunk = p[start:start + CHUNK]
            q = closest_points_on_triangles(chunk, a, b, c)
            d = np.linalg.norm(q - chunk[:, None, :], axis=-1)
            k = d.argmin(axis=1)
            rows = np.arange(len(chunk))
            inside = _winding_number(chunk, a, b, c) > 0.5
            dist[start:start + CHUNK] = np.where(inside, -d[rows, k], d[rows, k])
            near[start:start + CHUNK] = q[rows, k]
        return dist, near @ T[:3, :3].T + T[:3, 3]

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        """Signed distance ``(N,)`` m from world points ``(N, 3)``; negative inside."""
        return self.nearest_surface_points(points)[0]

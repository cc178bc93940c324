"""A closed triangle mesh as an object with a signed distance, so that medial spheres (and
anything else that needs ``signed_distance``) work on meshes too.

:class:`TriangleMesh` computes the exact Euclidean distance to the nearest triangle
(closest point on a triangle as in Ericson, *Real-Time Collision Detection*, 5.1.5). A
k-d tree over the triangles' centroids (``scipy.spatial.cKDTree``) finds the candidates:
with ``u`` the exact distance to the triangle of the nearest centroid, a triangle of
centroid ``g`` and circumscribing radius ``R`` (about ``g``) can be nearer only if
``|p - g| - R <= u``; only those get the exact distance, so the result is the
brute-force minimum over all triangles (the same arithmetic per point and triangle; ties
go to the lowest face index, as ``argmin`` does). Memory grows with the candidates per
point, not with points times faces.

The sign comes from the angle-weighted pseudonormal (Baerentzen and Aanaes 2005) of the
nearest feature: the face's normal where the nearest point is inside a face, the sum of
the two faces' normals on an edge, the angle-weighted sum of the faces' normals at a
vertex; the point is inside where ``(p - q) . n < 0``. This is exact for a closed mesh
whose faces are consistently oriented, which is why the constructor checks that (every
edge shared by exactly two faces, once in each direction, after merging coincident
vertices and ignoring faces of zero area) and refuses other meshes; an inside-out mesh
(negative volume) has its faces turned (``reoriented``). Metres; the mesh's own frame is
the object frame (``T_object_to_world`` places it).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import chain

import numpy as np
from scipy.spatial import cKDTree

from .._checks import check_points, check_transform
from ..errors import InputError

__all__ = ["MAX_FACES", "TriangleMesh", "closest_points_on_triangles"]

#: Points per chunk of a distance query (bounds the candidate lists held at once).
CHUNK = 2048
#: Up to this many point-face pairs per chunk every face is a candidate (no tree search:
#: faster for small meshes, and the same result, the minimum over all faces).
DIRECT_PAIRS = 65_536
#: Most faces a mesh may have (graspviz's bound; the k-d tree keeps queries fast, this
#: keeps its construction and the per-face arrays small).
MAX_FACES = 200_000


def closest_points_on_triangles(p: np.ndarray, a: np.ndarray, b: np.ndarray,
                                c: np.ndarray) -> np.ndarray:
    """Closest points ``(P, T, 3)`` on triangles ``(a, b, c)`` (each ``(T, 3)``) to points
    ``p (P, 3)`` (Ericson's Voronoi-region method, all pairs at once)."""
    q, _region = _closest(p[:, None, :], a[None], b[None], c[None])
    return q


def _closest(p: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray
             ) -> tuple[np.ndarray, np.ndarray]:
    """Closest points on triangles ``(a, b, c)`` to points ``p``, all broadcast to one
    shape ``(..., 3)``, and the Voronoi region of each: 0 the face, 1 edge ab, 2 edge ac,
    3 edge bc, 4 vertex a, 5 vertex b, 6 vertex c."""
    def dot(x, y):
        return x[..., 0] * y[..., 0] + x[..., 1] * y[..., 1] + x[..., 2] * y[..., 2]

    ab, ac = b - a, c - a
    ap = p - a
    d1, d2 = dot(ap, ab), dot(ap, ac)
    bp = p - b
    d3, d4 = dot(bp, ab), dot(bp, ac)
    cp = p - c
    d5, d6 = dot(cp, ab), dot(cp, ac)
    va = d3 * d6 - d5 * d4
    vb = d5 * d2 - d1 * d6
    vc = d1 * d4 - d3 * d2
    denom = va + vb + vc
    safe = np.where(np.abs(denom) > 1e-30, denom, 1.0)
    v = vb / safe
    w = vc / safe
    out = a + ab * v[..., None] + ac * w[..., None]          # inside the face
    region = np.zeros(out.shape[:-1], dtype=np.int8)
    # edge regions (later assignments win, so vertex regions come last)
    with np.errstate(divide="ignore", invalid="ignore"):
        t_ab = np.clip(d1 / (d1 - d3), 0.0, 1.0)
        t_ac = np.clip(d2 / (d2 - d6), 0.0, 1.0)
        t_bc = np.clip((d4 - d3) / ((d4 - d3) + (d5 - d6)), 0.0, 1.0)
    on_ab = (vc <= 0) & (d1 >= 0) & (d3 <= 0)
    on_ac = (vb <= 0) & (d2 >= 0) & (d6 <= 0)
    on_bc = (va <= 0) & ((d4 - d3) >= 0) & ((d5 - d6) >= 0)
    at_a = (d1 <= 0) & (d2 <= 0)
    at_b = (d3 >= 0) & (d4 <= d3)
    at_c = (d6 >= 0) & (d5 <= d6)
    out = np.where(on_ab[..., None], a + ab * np.nan_to_num(t_ab)[..., None], out)
    out = np.where(on_ac[..., None], a + ac * np.nan_to_num(t_ac)[..., None], out)
    out = np.where(on_bc[..., None], b + (c - b) * np.nan_to_num(t_bc)[..., None], out)
    out = np.where(at_a[..., None], a, out)
    out = np.where(at_b[..., None], b, out)
    out = np.where(at_c[..., None], c, out)
    for code, mask in enumerate((on_ab, on_ac, on_bc, at_a, at_b, at_c), start=1):
        region[mask] = code
    return out, region


def _topology(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Merged vertex index per vertex ``(V,)`` and a mask of faces of non-zero area
    ``(F,)``; an :class:`InputError` unless the mesh is closed and consistently oriented
    (every edge of those faces shared by exactly two of them, once in each direction)."""
    _unique, merged = np.unique(vertices, axis=0, return_inverse=True)
    merged = merged.reshape(-1)
    f = merged[faces]
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    area2 = np.linalg.norm(np.cross(b - a, c - a), axis=1)
    solid = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2]) & (area2 > 0)
    if not solid.any():
        raise InputError("faces: every face has zero area", "faces", faces)
    fs = f[solid]
    directed = np.concatenate([fs[:, [0, 1]], fs[:, [1, 2]], fs[:, [2, 0]]])
    n = int(merged.max()) + 1
    key = directed[:, 0] * n + directed[:, 1]
    rkey = directed[:, 1] * n + directed[:, 0]
    undirected, counts = np.unique(np.minimum(key, rkey), return_counts=True)
    if np.any(counts == 1):
        e = int(undirected[np.argmax(counts == 1)])
        raise InputError(f"the mesh is not closed: {int(np.sum(counts == 1))} edges belong to "
                         f"one face only (a hole), e.g. between vertices {e // n} and "
                         f"{e % n} (merged); medial spheres and the sign of the distance "
                         f"need a closed mesh", "faces", faces)
    if np.any(counts > 2):
        raise InputError(f"the mesh is not a surface: {int(np.sum(counts > 2))} edges belong "
                         f"to three faces or more; every edge must join exactly two faces",
                         "faces", faces)
    dkeys, dcounts = np.unique(key, return_counts=True)
    if np.any(dcounts > 1):
        e = int(dkeys[np.argmax(dcounts > 1)])
        raise InputError(f"the faces are not consistently oriented: {int(np.sum(dcounts > 1))}"
                         f" edges are used twice in the same direction, e.g. from vertex "
                         f"{e // n} to {e % n} (merged); order every face counter-clockwise "
                         f"seen from outside", "faces", faces)
    return merged, solid


@dataclass
class TriangleMesh:
    """A closed, consistently oriented (outward normals) triangle mesh, metres.

    Parameters
    ----------
    vertices : ndarray, shape (V, 3)
    faces : ndarray of int, shape (F, 3)
        Counter-clockwise seen from outside (a mesh whose faces are all clockwise is
        turned, and ``reoriented`` is then ``True``); at most :data:`MAX_FACES`.

    Raises
    ------
    InputError
        A mesh that is not closed (an edge with one face), not a surface (an edge with
        three faces or more) or not consistently oriented (see the module docstring).
    """

    vertices: np.ndarray
    faces: np.ndarray
    T_object_to_world: np.ndarray = field(default_factory=lambda: np.eye(4), kw_only=True)
    kind = "mesh"
    reoriented: bool = field(default=False, init=False)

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
        if len(faces) > MAX_FACES:
            raise InputError(f"faces: {len(faces)} faces, at most {MAX_FACES}", "faces",
                             len(faces))
        self.faces = faces.astype(np.int64)
        self.T_object_to_world = check_transform("T_object_to_world", self.T_object_to_world)
        merged, solid = _topology(self.vertices, self.faces)
        a, b, c = (self.vertices[self.faces[:, k]] for k in range(3))
        if np.einsum("tk,tk->", a, np.cross(b, c)) < 0.0:  # inside out: turn every face
            self.faces = self.faces[:, ::-1].copy()
            self.reoriented = True
        self._index(merged, solid)

    def _index(self, merged: np.ndarray, solid: np.ndarray) -> None:
        """The k-d tree of face centroids, the faces' circumscribing radii and the
        pseudonormals of faces, edges and vertices (module docstring)."""
        a, b, c = (self.vertices[self.faces[:, k]] for k in range(3))
        self._abc = (a, b, c)
        centroid = (a + b + c) / 3.0
        self._radius = np.max(np.linalg.norm(np.stack([a, b, c]) - centroid, axis=-1), axis=0)
        self._centroid = centroid
        self._tree = cKDTree(centroid)
        # faces grouped by size (radii within a factor of 2), a tree each: a few large faces
        # (a cap's fan) then do not widen every small face's search
        size_class = np.floor(np.log2(np.maximum(self._radius, 1e-300))).astype(int)
        self._groups = []
        for k in np.unique(size_class):
            ids = np.flatnonzero(size_class == k)
            self._groups.append((ids, cKDTree(centroid[ids]), float(self._radius[ids].max())))
        self._solid = solid
        self._solid_ids = np.flatnonzero(solid)
        self._solid_tree = cKDTree(centroid[solid]) if not solid.all() else self._tree
        cross = np.cross(b - a, c - a)
        area2 = np.linalg.norm(cross, axis=1)
        normal = np.where(solid[:, None], cross / np.where(area2 > 0, area2, 1.0)[:, None], 0.0)
        f = merged[self.faces]
        n_v = int(merged.max()) + 1
        # edges ab, ac, bc of each face (the regions 1, 2, 3 of _closest)
        ends = ((0, 1), (0, 2), (1, 2))
        edge_normal = np.zeros((len(f), 3, 3))
        key = np.stack([np.minimum(f[:, i], f[:, j]) * n_v + np.maximum(f[:, i], f[:, j])
                        for i, j in ends], axis=1)
        uniq, inverse = np.unique(key[solid], return_inverse=True)
        total = np.zeros((len(uniq), 3))
        np.add.at(total, inverse.reshape(-1), np.repeat(normal[solid], 3, axis=0))
        edge_normal[solid] = total[inverse.reshape(-1, 3)]
        # vertices: angle-weighted sums of the faces' normals
        corners = np.stack([a, b, c], axis=1)
        vertex_total = np.zeros((n_v, 3))
        for k in range(3):
            u = corners[:, (k + 1) % 3] - corners[:, k]
            v = corners[:, (k + 2) % 3] - corners[:, k]
            cos = np.einsum("tk,tk->t", u, v) / np.maximum(
                np.linalg.norm(u, axis=1) * np.linalg.norm(v, axis=1), 1e-300)
            angle = np.arccos(np.clip(cos, -1.0, 1.0))
            np.add.at(vertex_total, f[solid, k], angle[solid, None] * normal[solid])
        vertex_normal = vertex_total[f]                     # (F, 3 corners, 3)
        # pseudonormal per face and region 0..6 (face, edges ab ac bc, vertices a b c)
        self._pseudo = np.concatenate([normal[:, None], edge_normal, vertex_normal], axis=1)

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
        """A copy at another pose (sharing the checked faces and the index)."""
        out = object.__new__(TriangleMesh)
        out.__dict__.update(self.__dict__)
        out.T_object_to_world = check_transform("T_object_to_world", T_object_to_world)
        return out

    def nearest_surface_points(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(signed distance (N,), nearest surface point (N, 3))`` for world points
        ``(N, 3)``: m, negative inside; the points in the world frame."""
        T = self.T_object_to_world
        p = (check_points("points", points, min_rows=0) - T[:3, 3]) @ T[:3, :3]
        dist = np.empty(len(p))
        near = np.empty((len(p), 3))
        for start in range(0, len(p), CHUNK):
            d, q = self._local_nearest(p[start:start + CHUNK])
            dist[start:start + CHUNK], near[start:start + CHUNK] = d, q
        return dist, near @ T[:3, :3].T + T[:3, 3]

    def _local_nearest(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Signed distance ``(P,)`` and nearest point ``(P, 3)`` of object-frame points."""
        a, b, c = self._abc
        P, F = len(p), len(a)
        if P == 0:
            return np.empty(0), np.empty((0, 3))
        if P * F <= DIRECT_PAIRS:
            rows, faces = np.repeat(np.arange(P), F), np.tile(np.arange(F), P)
        else:
            rows, faces = self._candidates(p)
        q, region = _closest(p[rows], a[faces], b[faces], c[faces])
        d = np.linalg.norm(q - p[rows], axis=1)
        # per point: the smallest distance, ties to the lowest face index (argmin's rule)
        order = np.lexsort((faces, d, rows))
        first = np.ones(len(order), dtype=bool)
        first[1:] = rows[order][1:] != rows[order][:-1]
        best = order[first]                                 # one per point, in row order
        # the sign from the nearest face of non-zero area (its distance is the same)
        solid = self._solid[faces]
        order_s = np.lexsort((faces, d, ~solid, rows))
        first_s = np.ones(len(order_s), dtype=bool)
        first_s[1:] = rows[order_s][1:] != rows[order_s][:-1]
        k = order_s[first_s]
        normal = self._pseudo[faces[k], region[k]]
        side = np.einsum("pk,pk->p", p - q[k], normal)
        dist = d[best]
        return np.where(side < 0.0, -dist, dist), q[best]

    def _candidates(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Point-face pairs ``(rows, faces)`` that hold each point's nearest face (module
        docstring): the k-d trees' candidates within the upper bound."""
        a, b, c = self._abc
        P = len(p)
        # an upper bound: the exact distance to the face of the nearest centroid (of the
        # faces of non-zero area, which the sign needs)
        _g, j0 = self._solid_tree.query(p)
        j0 = self._solid_ids[j0]
        q0, _r = _closest(p, a[j0], b[j0], c[j0])
        upper = np.linalg.norm(q0 - p, axis=1)
        all_rows, all_faces = [], []
        for ids, tree, radius in self._groups:
            lists = tree.query_ball_point(p, upper + radius, return_sorted=False)
            counts = np.fromiter((len(x) for x in lists), dtype=np.int64, count=P)
            all_rows.append(np.repeat(np.arange(P), counts))
            all_faces.append(ids[np.fromiter(chain.from_iterable(lists), dtype=np.int64,
                                             count=int(counts.sum()))])
        rows, faces = np.concatenate(all_rows), np.concatenate(all_faces)
        centroid = self._centroid[faces]
        lower = np.linalg.norm(p[rows] - centroid, axis=1) - self._radius[faces]
        keep = lower <= upper[rows] * (1.0 + 1e-12) + 1e-15
        return rows[keep], faces[keep]

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        """Signed distance ``(N,)`` m from world points ``(N, 3)``; negative inside."""
        return self.nearest_surface_points(points)[0]

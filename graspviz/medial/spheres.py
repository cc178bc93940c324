"""The grid of medial spheres (seed 002, Sec. III-A): inscribed spheres of maximal radius on
a regular grid, with each sphere's object angle, and the filter that removes edges and
corners.

graspviz's method (a distance-field variant of the medial axis transform, documented here
because the paper refers to its reference [28] for how the spheres are computed and does not
say it):

1. A grid of cell size ``resolution`` (m) in the object frame, aligned so that the object's
   origin (its centre of mass) is a grid point, covering the object's bounds.
2. Each grid point ``c`` inside the object (``signed_distance < 0``) is the centre of an
   inscribed sphere of radius ``r = -signed_distance(c)``, exact for analytic shapes. Its
   nearest surface point is ``q = c + r n``, ``n`` the distance field's gradient.
3. ``c`` is **medial** (its sphere touches the surface at two or more distinct points, so it
   cannot grow) when the medial surface passes within ``s = resolution / 2`` of it along
   ``-n``: there ``r(c - s n) < r + s`` (on a segment from a surface point to the medial
   surface, the distance grows exactly as fast as one moves, and slower beyond it), or
   ``n`` is undefined (the gradient's finite differences straddle the medial surface,
   ``|grad| < 1/2``). The medial grid points are thus a band one cell thick around the
   medial axis: the grid of medial spheres.
4. The **object angle** ``alpha`` of a medial sphere is the largest angle between two
   vectors from its centre to its nearest surface points. The candidates are the nearest
   surface points of 26 probes at distance ``s`` around ``c`` (and ``q``), kept when
   within ``r + 2 s`` of ``c`` (as near as one cell's band allows; probes on a medial
   surface, whose nearest point is not unique, are skipped). Far from edges
   ``alpha`` is 180 deg (a cylinder's axis, a box's mid-plane); on the bisector sheets
   towards a box's edges it is 90 deg.

:meth:`MedialSpheres.filter` discards small spheres and small object angles, removing the
sheets towards edges and corners as the paper does. Centres are in the object frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._checks import check_real
from ..errors import InputError

__all__ = ["MedialSpheres", "medial_spheres", "probe_directions"]

#: Largest number of grid points a call may evaluate (keeps memory and time bounded).
MAX_GRID_POINTS = 2_000_000


def probe_directions() -> np.ndarray:
    """The 26 unit directions ``(26, 3)`` to a grid point's neighbours (faces, edges, corners)."""
    d = np.array([[i, j, k] for i in (-1, 0, 1) for j in (-1, 0, 1) for k in (-1, 0, 1)
                  if (i, j, k) != (0, 0, 0)], dtype=float)
    return d / np.linalg.norm(d, axis=1, keepdims=True)


@dataclass(frozen=True)
class MedialSpheres:
    """A grid of medial spheres of one object (see the module docstring).

    Attributes
    ----------
    centres : ndarray, shape (N, 3)
        Sphere centres, object frame, m.
    radii : ndarray, shape (N,)
        Inscribed radii, m (the paper's diameter ``d`` is ``2 r``).
    angles : ndarray, shape (N,)
        Object angles ``alpha_o``, rad, in ``[0, pi]``.
    resolution : float
        Grid cell size, m.
    kind : str
        The object's kind (``"cylinder"``, ``"box"``, ``"mesh"``, ...).
    """

    centres: np.ndarray
    radii: np.ndarray
    angles: np.ndarray
    resolution: float
    kind: str = "shape"

    def __len__(self) -> int:
        return len(self.radii)

    def __repr__(self) -> str:
        top = f", largest radius {1e3 * self.radii.max():.1f} mm" if len(self) else ""
        return (f"MedialSpheres({self.kind}, {len(self)} spheres, resolution "
                f"{1e3 * self.resolution:.1f} mm{top})")

    @property
    def diameters(self) -> np.ndarray:
        """Sphere diameters ``d = 2 r`` ``(N,)``, m (the paper's parameter)."""
        return 2.0 * self.radii

    def subset(self, keep: np.ndarray) -> MedialSpheres:
        """The spheres selected by a boolean mask or index array."""
        return MedialSpheres(self.centres[keep], self.radii[keep], self.angles[keep],
                             self.resolution, self.kind)

    def filter(self, min_radius: float = 0.0, min_angle: float = 0.0) -> MedialSpheres:
        """Keep the spheres with ``radius >= min_radius`` (m) and ``angle >= min_angle``
        (rad, in ``[0, pi]``): the paper's removal of edges and corners."""
        r = check_real("min_radius", min_radius, 0.0, None, unit="m")
        a = check_real("min_angle", min_angle, 0.0, np.pi, unit="rad")
        return self.subset((self.radii >= r) & (self.angles >= a))

    def to_world(self, T_object_to_world: np.ndarray) -> np.ndarray:
        """Centres ``(N, 3)`` in the world for an object pose ``(4, 4)``."""
        T = np.asarray(T_object_to_world, dtype=float)
        return self.centres @ T[:3, :3].T + T[:3, 3]


def _local(obj):
    """``(signed distance in the object frame, low (3,), high (3,), kind)``."""
    if not hasattr(obj, "signed_distance") or not hasattr(obj, "bounds"):
        raise InputError(f"medial spheres need an object with signed_distance and bounds "
                         f"(a graspviz.objects.Shape or graspviz.medial.TriangleMesh), got "
                         f"{type(obj).__name__}", "obj", obj)
    local = obj.with_pose(np.eye(4))
    low, high = (np.asarray(b, dtype=float) for b in local.bounds())
    return local, low, high, getattr(obj, "kind", "shape")


def _nearest(obj, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Inscribed radius ``(P,)``, nearest surface point ``(P, 3)`` and gradient norm ``(P,)``.

    The gradient is by central differences of 1 um (as :func:`graspviz.contact.surface_normals`
    but keeping its norm, which drops below 1 where the differences straddle a medial
    surface). Objects with ``nearest_surface_points`` (meshes) give the points directly.
    """
    if hasattr(obj, "nearest_surface_points"):  # a mesh knows its nearest points exactly
        d, q = obj.nearest_surface_points(points)
        return -d, q, np.ones(len(points))
    r = -obj.signed_distance(points)
    step = 1e-6
    offsets = np.vstack([np.eye(3), -np.eye(3)]) * step
    d = obj.signed_distance((points[:, None, :] + offsets[None]).reshape(-1, 3)).reshape(-1, 6)
    grad = (d[:, :3] - d[:, 3:]) / (2.0 * step)
    norm = np.linalg.norm(grad, axis=1)
    n = grad / np.where(norm > 0.0, norm, 1.0)[:, None]
    return r, points + r[:, None] * n, norm


def object_angles(obj, centres: np.ndarray, radii: np.ndarray, probe: float) -> np.ndarray:
    """Object angles ``(N,)`` rad of spheres at ``centres (N, 3)`` with ``radii (N,)`` in the
    object ``obj`` (object frame), from the nearest points of probes at distance ``probe``
    (m; see the module docstring)."""
    N = len(centres)
    if N == 0:
        return np.zeros(0)
    dirs = probe_directions()
    probes = (centres[:, None, :] + probe * dirs[None]).reshape(-1, 3)
    _r, q, norm = _nearest(obj, probes)
    vec = q.reshape(N, len(dirs), 3) - centres[:, None, :]
    dist = np.linalg.norm(vec, axis=-1)
    # a probe on a medial surface itself has no unique nearest point (its gradient's norm
    # drops below 1): it says nothing
    ok = (dist <= radii[:, None] + 2.0 * probe + 1e-12) & (norm.reshape(N, -1) > 0.9)
    unit = vec / np.where(dist > 0.0, dist, 1.0)[..., None]
    cos = np.einsum("nad,nbd->nab", unit, unit)
    pair = ok[:, :, None] & ok[:, None, :]
    cos = np.where(pair, cos, 1.0)
    return np.arccos(np.clip(cos.min(axis=(1, 2)), -1.0, 1.0))


def medial_spheres(obj, resolution: float = 0.004) -> MedialSpheres:
    """The grid of medial spheres of ``obj`` (see the module docstring).

    Parameters
    ----------
    obj : graspviz.objects.Shape or graspviz.medial.TriangleMesh
        Anything with ``signed_distance``, ``bounds`` and ``with_pose``; its pose is ignored
        (the spheres are in the object frame).
    resolution : float
        Grid cell size, m, in ``[0.0005, 0.05]``.

    Returns
    -------
    MedialSpheres
    """
    h = check_real("resolution", resolution, 0.0005, 0.05, unit="m")
    local, low, high, kind = _local(obj)
    axes = [h * np.arange(np.floor(lo / h), np.ceil(hi / h) + 1) for lo, hi in zip(low, high,
                                                                                  strict=True)]
    n_points = int(np.prod([len(a) for a in axes]))
    if n_points > MAX_GRID_POINTS:
        raise InputError(f"resolution = {h} m gives {n_points} grid points for this object; "
                         f"at most {MAX_GRID_POINTS}: use a coarser resolution (>= "
                         f"{h * (n_points / MAX_GRID_POINTS) ** (1 / 3):.4f} m)",
                         "resolution", resolution)
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    inside = grid[local.signed_distance(grid) < -1e-12]  # a sphere of radius > 0
    r, q, norm = _nearest(local, inside)
    s = h / 2.0
    n = (q - inside) / np.where(r > 0.0, r, 1.0)[:, None]
    r_back = -local.signed_distance(inside - s * n)
    medial = (norm < 0.5) | (r_back < r + s * (1.0 - 1e-3))
    centres, radii = inside[medial], r[medial]
    angles = object_angles(local, centres, radii, s)
    return MedialSpheres(centres, radii, angles, h, kind)

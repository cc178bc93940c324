"""Objects to grasp: cylinder, box, sphere and a parametric mug.

Every object is a solid centred at its local origin, which is the solid's centre of
mass; local ``z`` points up and is the axis of cylinders and mugs (for a mug, the axis
parallel to the body's axis through the centre of mass, which the handle shifts
towards ``+x``). ``T_object_to_world`` (4, 4) places it; it defaults to the identity.

Each object offers

* ``sample_surface(n, seed) -> (points (n, 3), normals (n, 3))``: surflets (surface
  points with outward unit normals), in the world frame, area-uniform and seeded;
* ``signed_distance(points (n, 3)) -> (n,)``: metres, negative inside, world frame;
* ``centre_of_mass``: ``(3,)`` in the world frame;
* ``mesh() -> (vertices (V, 3), faces (F, 3))``: a display mesh in the *object* frame
  (the view applies ``T_object_to_world``).

Sizes are metres and must be positive and finite; anything else raises ``ValueError``
naming the parameter and the value.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

OBJECT_TYPES: tuple[str, ...] = ("cylinder", "box", "sphere", "mug")


def _positive(name: str, value: float) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a positive finite number of metres, got {value!r}") \
            from None
    if not math.isfinite(v) or v <= 0.0:
        raise ValueError(f"{name} must be a positive finite number of metres (> 0), got {value!r}")
    return v


def _check_pose(T: np.ndarray | None) -> np.ndarray:
    if T is None:
        return np.eye(4)
    T = np.array(T, dtype=float)
    if T.shape != (4, 4) or not np.all(np.isfinite(T)):
        raise ValueError(
            f"T_object_to_world must be a finite (4, 4) transform, got shape {T.shape}")
    R = T[:3, :3]
    if not np.allclose(R.T @ R, np.eye(3), atol=1e-6) or np.linalg.det(R) < 0:
        raise ValueError("T_object_to_world must have a proper rotation (orthonormal, det +1)")
    return T


def _check_points(points: np.ndarray) -> np.ndarray:
    p = np.asarray(points, dtype=float)
    if p.ndim == 1 and p.size == 3:
        p = p.reshape(1, 3)
    if p.ndim != 2 or p.shape[1] != 3:
        raise ValueError(f"points must have shape (n, 3), got {p.shape}")
    return p


def _check_n(n: int) -> int:
    if not isinstance(n, int | np.integer) or n < 1:
        raise ValueError(f"n (number of samples) must be a positive integer, got {n!r}")
    return int(n)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


@dataclass
class Shape:
    """Base class: pose handling and world/local conversions. Subclasses work locally."""

    T_object_to_world: np.ndarray = field(default_factory=lambda: np.eye(4), kw_only=True)

    kind = "shape"

    def __post_init__(self) -> None:
        self.T_object_to_world = _check_pose(self.T_object_to_world)

    # -- frames -----------------------------------------------------------------------
    def to_local(self, points: np.ndarray) -> np.ndarray:
        """World points ``(n, 3)`` in the object frame."""
        T = self.T_object_to_world
        return (_check_points(points) - T[:3, 3]) @ T[:3, :3]

    def to_world(self, points: np.ndarray) -> np.ndarray:
        """Object-frame points ``(n, 3)`` in the world frame."""
        T = self.T_object_to_world
        return _check_points(points) @ T[:3, :3].T + T[:3, 3]

    def with_pose(self, T_object_to_world: np.ndarray):
        """A copy of this object at another pose."""
        import copy

        other = copy.copy(self)
        other.T_object_to_world = _check_pose(T_object_to_world)
        return other

    # -- public API (world frame) -----------------------------------------------------
    @property
    def centre_of_mass(self) -> np.ndarray:
        """Centre of mass ``(3,)`` in the world frame (the local origin)."""
        return self.T_object_to_world[:3, 3].copy()

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        """Signed distance ``(n,)`` metres from world points ``(n, 3)``; negative inside."""
        return self._sdf(self.to_local(points))

    def sample_surface(self, n: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """``n`` area-uniform surface points ``(n, 3)`` and outward unit normals ``(n, 3)``,
        world frame, reproducible for a given ``seed``."""
        rng = np.random.default_rng(seed)
        points, normals = self._sample(_check_n(n), rng)
        R = self.T_object_to_world[:3, :3]
        return self.to_world(points), normals @ R.T

    def mesh(self, resolution: int = 48) -> tuple[np.ndarray, np.ndarray]:
        """Display mesh ``(vertices (V, 3), faces (F, 3))`` in the object frame."""
        return self._mesh(int(resolution))

    @property
    def size(self) -> float:
        """A characteristic size in metres (the bounding-box diagonal)."""
        lo, hi = self.bounds()
        return float(np.linalg.norm(hi - lo))

    # -- to implement -----------------------------------------------------------------
    def bounds(self) -> tuple[np.ndarray, np.ndarray]:  # pragma: no cover - abstract
        raise NotImplementedError

    def _sdf(self, p: np.ndarray) -> np.ndarray:  # pragma: no cover - abstract
        raise NotImplementedError

    def _sample(self, n: int, rng: np.random.Generator):  # pragma: no cover - abstract
        raise NotImplementedError

    def _mesh(self, resolution: int):  # pragma: no cover - abstract
        raise NotImplementedError


# ---------------------------------------------------------------------------------------
# Primitive helpers (local frame)
# ---------------------------------------------------------------------------------------
def _cylinder_sdf(p: np.ndarray, radius: float, z0: float, z1: float) -> np.ndarray:
    """Exact SDF of a solid cylinder about the z axis between heights z0 < z1."""
    d_r = np.hypot(p[:, 0], p[:, 1]) - radius
    half = (z1 - z0) / 2
    d_z = np.abs(p[:, 2] - (z0 + z1) / 2) - half
    outside = np.hypot(np.maximum(d_r, 0.0), np.maximum(d_z, 0.0))
    return outside + np.minimum(np.maximum(d_r, d_z), 0.0)


def _sample_cylinder_parts(
    n: int, rng: np.random.Generator, radius: float, z0: float, z1: float,
    caps: tuple[bool, bool] = (True, True), inward: bool = False,
) -> tuple[np.ndarray, np.ndarray]:
    """Area-uniform samples on a cylinder's side and chosen caps (normals out, or in)."""
    h = z1 - z0
    areas = np.array([2 * math.pi * radius * h,
                      math.pi * radius**2 * caps[0], math.pi * radius**2 * caps[1]])
    part = rng.choice(3, size=n, p=areas / areas.sum())
    theta = rng.uniform(0, 2 * math.pi, n)
    points = np.empty((n, 3))
    normals = np.zeros((n, 3))
    side = part == 0
    points[side] = np.column_stack([radius * np.cos(theta[side]), radius * np.sin(theta[side]),
                                    rng.uniform(z0, z1, side.sum())])
    normals[side] = np.column_stack([np.cos(theta[side]), np.sin(theta[side]),
                                     np.zeros(side.sum())])
    for k, z, nz in ((1, z0, -1.0), (2, z1, 1.0)):
        sel = part == k
        r = radius * np.sqrt(rng.uniform(0, 1, sel.sum()))
        points[sel] = np.column_stack([r * np.cos(theta[sel]), r * np.sin(theta[sel]),
                                       np.full(sel.sum(), z)])
        normals[sel, 2] = nz
    if inward:
        normals = -normals
    return points, normals


def _revolve(profile: np.ndarray, resolution: int) -> tuple[np.ndarray, np.ndarray]:
    """Mesh of a profile ``(k, 2)`` of ``(r, z)`` revolved about z; r=0 ends are poles."""
    angles = np.linspace(0, 2 * math.pi, resolution, endpoint=False)
    rings = [np.column_stack([r * np.cos(angles), r * np.sin(angles), np.full(resolution, z)])
             for r, z in profile]
    vertices = np.vstack(rings)
    faces = []
    for i in range(len(profile) - 1):
        a, b = i * resolution, (i + 1) * resolution
        for j in range(resolution):
            k = (j + 1) % resolution
            faces.append((a + j, a + k, b + k))
            faces.append((a + j, b + k, b + j))
    return vertices, np.array(faces, dtype=np.int64)


# ---------------------------------------------------------------------------------------
# Shapes
# ---------------------------------------------------------------------------------------
@dataclass
class Cylinder(Shape):
    """Solid cylinder of ``radius`` and ``height`` (metres), axis along local z."""

    radius: float = 0.0255
    height: float = 0.12
    kind = "cylinder"

    def __post_init__(self) -> None:
        self.radius = _positive("radius", self.radius)
        self.height = _positive("height", self.height)
        super().__post_init__()

    @property
    def axis(self) -> np.ndarray:
        """The axis direction ``(3,)`` in the world frame."""
        return self.T_object_to_world[:3, 2].copy()

    def bounds(self):
        r, h = self.radius, self.height / 2
        return np.array([-r, -r, -h]), np.array([r, r, h])

    def _sdf(self, p):
        return _cylinder_sdf(p, self.radius, -self.height / 2, self.height / 2)

    def _sample(self, n, rng):
        return _sample_cylinder_parts(n, rng, self.radius, -self.height / 2, self.height / 2)

    def _mesh(self, resolution):
        r, h = self.radius, self.height / 2
        return _revolve(np.array([[0, -h], [r, -h], [r, h], [0, h]]), resolution)


@dataclass
class Sphere(Shape):
    """Solid sphere of ``radius`` (metres)."""

    radius: float = 0.03
    kind = "sphere"

    def __post_init__(self) -> None:
        self.radius = _positive("radius", self.radius)
        super().__post_init__()

    def bounds(self):
        r = self.radius
        return np.full(3, -r), np.full(3, r)

    def _sdf(self, p):
        return np.linalg.norm(p, axis=1) - self.radius

    def _sample(self, n, rng):
        normals = _unit(rng.normal(size=(n, 3)))
        return self.radius * normals, normals

    def _mesh(self, resolution):
        phi = np.linspace(0, math.pi, max(resolution // 2, 4))
        profile = np.column_stack([self.radius * np.sin(phi), -self.radius * np.cos(phi)])
        profile[0, 0] = profile[-1, 0] = 0.0
        return _revolve(profile, resolution)


@dataclass
class Box(Shape):
    """Solid box with edge lengths ``size_x, size_y, size_z`` (metres)."""

    size_x: float = 0.084
    size_y: float = 0.052
    size_z: float = 0.154
    kind = "box"

    def __post_init__(self) -> None:
        self.size_x = _positive("size_x", self.size_x)
        self.size_y = _positive("size_y", self.size_y)
        self.size_z = _positive("size_z", self.size_z)
        super().__post_init__()

    @property
    def half_extents(self) -> np.ndarray:
        """Half edge lengths ``(3,)`` metres."""
        return np.array([self.size_x, self.size_y, self.size_z]) / 2

    def bounds(self):
        return -self.half_extents, self.half_extents

    def _sdf(self, p):
        q = np.abs(p) - self.half_extents
        return np.linalg.norm(np.maximum(q, 0.0), axis=1) + np.minimum(q.max(axis=1), 0.0)

    def _sample(self, n, rng):
        h = self.half_extents
        # faces: +-x (area 4 hy hz), +-y, +-z
        areas = np.array([h[1] * h[2], h[1] * h[2], h[0] * h[2], h[0] * h[2],
                          h[0] * h[1], h[0] * h[1]])
        face = rng.choice(6, size=n, p=areas / areas.sum())
        points = rng.uniform(-h, h, size=(n, 3))
        normals = np.zeros((n, 3))
        axis = face // 2
        sign = np.where(face % 2 == 0, 1.0, -1.0)
        points[np.arange(n), axis] = sign * h[axis]
        normals[np.arange(n), axis] = sign
        return points, normals

    def _mesh(self, resolution):
        h = self.half_extents
        corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * h
        faces = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                          [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
        return corners, faces


@dataclass
class Mug(Shape):
    """A parametric mug: an open cup (body) and a half-torus handle on its ``+x`` side.

    Parameters (metres)
    -------------------
    radius, height : outer radius and height of the body.
    handle_radius : radius of the handle's centre line (the torus' major radius).
    handle_thickness : diameter of the handle's tube.
    wall : wall and bottom thickness of the cup.

    The handle is the half of a torus in the ``xz`` plane beyond the body's outer wall,
    its ends cut by the plane ``x = radius - wall / 2`` inside the wall (so the cut
    faces are hidden in the solid). The local origin is the centre of mass of the solid
    (uniform density); ``body_centre`` is the body axis' mid-height point in that frame.
    """

    radius: float = 0.04
    height: float = 0.095
    handle_radius: float = 0.03
    handle_thickness: float = 0.012
    wall: float = 0.005
    kind = "mug"

    def __post_init__(self) -> None:
        for name in ("radius", "height", "handle_radius", "handle_thickness", "wall"):
            setattr(self, name, _positive(name, getattr(self, name)))
        R, w, a = self.radius, self.wall, self.handle_thickness / 2
        if w >= R or w >= self.height:
            raise ValueError(f"wall must be thinner than radius ({R}) and height "
                             f"({self.height}), got {w}")
        x_cut = R - w / 2
        if x_cut**2 + a**2 > R**2:
            raise ValueError(f"handle_thickness {self.handle_thickness} is too thick for the "
                             f"wall ({w}) to hold it: at most {2 * math.sqrt(R**2 - x_cut**2):.4g}")
        if self.handle_radius + a > self.height / 2:
            raise ValueError(f"handle_radius {self.handle_radius} (+ half thickness {a}) must "
                             f"fit the body height {self.height}: at most "
                             f"{self.height / 2 - a:.4g}")
        if self.handle_radius <= a:
            raise ValueError(f"handle_radius {self.handle_radius} must exceed half the "
                             f"handle_thickness ({a})")
        super().__post_init__()
        self.body_centre = -self._raw_com()

    # raw frame: body axis is the z axis, body mid-height at z = 0, handle at +x
    def _raw_com(self) -> np.ndarray:
        R, H, w = self.radius, self.height, self.wall
        ri = R - w
        v_outer = math.pi * R**2 * H
        v_cavity = math.pi * ri**2 * (H - w)
        z_cavity = (-H / 2 + w + H / 2) / 2
        Rh, a = self.handle_radius, self.handle_thickness / 2
        x_cut = R - w / 2
        v_handle = math.pi * a**2 * math.pi * Rh  # half torus
        # centroid of a half torus about its centre (Pappus-like): (2/pi)(Rh^2 + a^2/4)/Rh
        x_handle = x_cut + 2 / math.pi * (Rh**2 + a**2 / 4) / Rh
        # the two tube ends between x_cut and R already belong to the wall: subtract them
        # (approximated as straight cylinders; their volume is ~0.1 % of the handle's)
        v_overlap = 2 * math.pi * a**2 * (R - x_cut)
        x_overlap = (x_cut + R) / 2
        volume = v_outer - v_cavity + v_handle - v_overlap
        x = (v_handle * x_handle - v_overlap * x_overlap) / volume
        z = (-v_cavity * z_cavity) / volume
        return np.array([x, 0.0, z])

    def bounds(self):
        c = self.body_centre
        R, H = self.radius, self.height
        x_max = R - self.wall / 2 + self.handle_radius + self.handle_thickness / 2
        return c + np.array([-R, -R, -H / 2]), c + np.array([x_max, R, H / 2])

    def _parts_sdf(self, p_raw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        R, H, w = self.radius, self.height, self.wall
        outer = _cylinder_sdf(p_raw, R, -H / 2, H / 2)
        cavity = _cylinder_sdf(p_raw, R - w, -H / 2 + w, H / 2 + w)  # open at the top
        body = np.maximum(outer, -cavity)
        x_cut = R - w / 2
        q = p_raw - np.array([x_cut, 0.0, 0.0])
        ring = np.hypot(q[:, 0], q[:, 2]) - self.handle_radius
        torus = np.hypot(ring, q[:, 1]) - self.handle_thickness / 2
        handle = np.maximum(torus, -q[:, 0])  # keep the half beyond the cut plane
        return body, handle

    def _sdf(self, p):
        body, handle = self._parts_sdf(p - self.body_centre)
        return np.minimum(body, handle)

    def _sample(self, n, rng):
        R, H, w = self.radius, self.height, self.wall
        ri = R - w
        Rh, a = self.handle_radius, self.handle_thickness / 2
        x_cut = R - w / 2
        areas = np.array([
            2 * math.pi * R * H + math.pi * R**2,                  # outer side + bottom
            2 * math.pi * ri * (H - w) + math.pi * ri**2,          # cavity side + floor
            math.pi * (R**2 - ri**2),                              # rim
            2 * math.pi * a * math.pi * Rh,                        # half torus surface
        ])
        points, normals = [], []
        total = 0
        oversample = 1.3  # some handle points fall inside the wall and are rejected
        while total < n:
            m = int((n - total) * oversample) + 16
            counts = rng.multinomial(m, areas / areas.sum())
            p0, n0 = _sample_cylinder_parts(counts[0], rng, R, -H / 2, H / 2, caps=(True, False))
            p1, n1 = _sample_cylinder_parts(counts[1], rng, ri, -H / 2 + w, H / 2,
                                            caps=(True, False), inward=True)
            t = rng.uniform(0, 2 * math.pi, counts[2])
            r = np.sqrt(rng.uniform(ri**2, R**2, counts[2]))
            p2 = np.column_stack([r * np.cos(t), r * np.sin(t), np.full(counts[2], H / 2)])
            n2 = np.tile([0.0, 0.0, 1.0], (counts[2], 1))
            # torus: area-uniform by rejection on the tube angle (weight Rh + a cos(v))
            k = counts[3]
            u = rng.uniform(-math.pi / 2, math.pi / 2, 3 * k + 8)
            v = rng.uniform(0, 2 * math.pi, 3 * k + 8)
            ok = rng.uniform(0, Rh + a, len(v)) < Rh + a * np.cos(v)
            u, v = u[ok][:k], v[ok][:k]
            radial = np.column_stack([np.cos(u), np.zeros_like(u), np.sin(u)])
            tube = np.cos(v)[:, None] * radial + np.sin(v)[:, None] * np.array([0.0, 1.0, 0.0])
            p3 = np.array([x_cut, 0.0, 0.0]) + Rh * radial + a * tube
            n3 = tube
            pts = np.vstack([p0, p1, p2, p3])
            nrm = np.vstack([n0, n1, n2, n3])
            body, handle = self._parts_sdf(pts)
            is_handle = np.arange(len(pts)) >= len(pts) - len(p3)
            # keep a body point only outside the handle and vice versa
            keep = np.where(is_handle, (body > 1e-12) & (pts[:, 0] > x_cut), handle > 1e-12)
            points.append(pts[keep])
            normals.append(nrm[keep])
            total += int(keep.sum())
        pts = np.vstack(points)
        nrm = np.vstack(normals)
        order = rng.permutation(len(pts))[:n]
        return pts[order] + self.body_centre, _unit(nrm[order])

    def _mesh(self, resolution):
        R, H, w = self.radius, self.height, self.wall
        ri = R - w
        profile = np.array([[0, -H / 2], [R, -H / 2], [R, H / 2], [ri, H / 2],
                            [ri, -H / 2 + w], [0, -H / 2 + w]])
        v_body, f_body = _revolve(profile, resolution)
        # handle: a half torus swept over u in [-pi/2, pi/2]
        Rh, a, x_cut = self.handle_radius, self.handle_thickness / 2, R - w / 2
        nu, nv = max(resolution // 2, 8), max(resolution // 4, 6)
        u = np.linspace(-math.pi / 2, math.pi / 2, nu)
        v = np.linspace(0, 2 * math.pi, nv, endpoint=False)
        U, V = np.meshgrid(u, v, indexing="ij")
        x = x_cut + (Rh + a * np.cos(V)) * np.cos(U)
        z = (Rh + a * np.cos(V)) * np.sin(U)
        y = a * np.sin(V)
        v_handle = np.column_stack([x.ravel(), y.ravel(), z.ravel()])
        faces = []
        for i in range(nu - 1):
            for j in range(nv):
                k = (j + 1) % nv
                a0, a1, b0, b1 = i * nv + j, i * nv + k, (i + 1) * nv + j, (i + 1) * nv + k
                faces += [(a0, b0, b1), (a0, b1, a1)]
        f_handle = np.array(faces, dtype=np.int64) + len(v_body)
        vertices = np.vstack([v_body, v_handle]) + self.body_centre
        return vertices, np.vstack([f_body, f_handle])


_CLASSES = {"cylinder": Cylinder, "box": Box, "sphere": Sphere, "mug": Mug}


def make_object(kind: str, **sizes: float) -> Shape:
    """An object by type name (:data:`OBJECT_TYPES`) with its sizes as keywords."""
    if kind not in _CLASSES:
        raise ValueError(f"unknown object type {kind!r}; valid types are {', '.join(OBJECT_TYPES)}")
    return _CLASSES[kind](**sizes)


def pose_xyz_yaw(x: float, y: float, z: float, yaw: float) -> np.ndarray:
    """``T_object_to_world (4, 4)`` from a position (metres) and a yaw about z (radians)."""
    c, s = math.cos(yaw), math.sin(yaw)
    T = np.eye(4)
    T[:3, :3] = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
    T[:3, 3] = [x, y, z]
    return T

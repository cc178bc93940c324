"""The primitive solids: :class:`Cylinder`, :class:`Sphere` and :class:`Box` (metres)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .geometry import cylinder_sdf, revolve, sample_cylinder_parts
from .shape import Shape, positive_size, unit_vectors


@dataclass
class Cylinder(Shape):
    """Solid cylinder of ``radius`` and ``height`` (metres), axis along local z."""

    radius: float = 0.0255
    height: float = 0.12
    kind = "cylinder"

    def __post_init__(self) -> None:
        self.radius = positive_size("radius", self.radius)
        self.height = positive_size("height", self.height)
        super().__post_init__()

    @property
    def axis(self) -> np.ndarray:
        """The axis direction ``(3,)`` in the world frame."""
        return self.T_object_to_world[:3, 2].copy()

    def bounds(self):
        r, h = self.radius, self.height / 2
        return np.array([-r, -r, -h]), np.array([r, r, h])

    def _sdf(self, p):
        return cylinder_sdf(p, self.radius, -self.height / 2, self.height / 2)

    def _sample(self, n, rng):
        return sample_cylinder_parts(n, rng, self.radius, -self.height / 2, self.height / 2)

    def _mesh(self, resolution):
        r, h = self.radius, self.height / 2
        return revolve(np.array([[0, -h], [r, -h], [r, h], [0, h]]), resolution)


@dataclass
class Sphere(Shape):
    """Solid sphere of ``radius`` (metres)."""

    radius: float = 0.03
    kind = "sphere"

    def __post_init__(self) -> None:
        self.radius = positive_size("radius", self.radius)
        super().__post_init__()

    def bounds(self):
        r = self.radius
        return np.full(3, -r), np.full(3, r)

    def _sdf(self, p):
        x, y, z = p.T  # see Box._sdf
        return np.sqrt(x * x + y * y + z * z) - self.radius

    def _sample(self, n, rng):
        normals = unit_vectors(rng.normal(size=(n, 3)))
        return self.radius * normals, normals

    def _mesh(self, resolution):
        phi = np.linspace(0, math.pi, max(resolution // 2, 4))
        profile = np.column_stack([self.radius * np.sin(phi), -self.radius * np.cos(phi)])
        profile[0, 0] = profile[-1, 0] = 0.0
        return revolve(profile, resolution)


@dataclass
class Box(Shape):
    """Solid box with edge lengths ``size_x, size_y, size_z`` (metres)."""

    size_x: float = 0.084
    size_y: float = 0.052
    size_z: float = 0.154
    kind = "box"

    def __post_init__(self) -> None:
        self.size_x = positive_size("size_x", self.size_x)
        self.size_y = positive_size("size_y", self.size_y)
        self.size_z = positive_size("size_z", self.size_z)
        super().__post_init__()

    @property
    def half_extents(self) -> np.ndarray:
        """Half edge lengths ``(3,)`` metres."""
        return np.array([self.size_x, self.size_y, self.size_z]) / 2

    def bounds(self):
        return -self.half_extents, self.half_extents

    def _sdf(self, p):
        q = np.abs(p) - self.half_extents
        # per column: numpy's reductions over a row of three are slow on many points (the
        # values are those of ``norm(axis=1)`` and ``max(axis=1)``, bit for bit)
        x, y, z = q.T
        m = np.maximum(q, 0.0).T
        return (np.sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2])
                + np.minimum(np.maximum(np.maximum(x, y), z), 0.0))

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

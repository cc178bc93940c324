"""Local-frame geometry shared by the shapes: the exact signed distance of a solid cylinder,
area-uniform samples on a cylinder's side and caps, and meshes of revolved profiles."""

from __future__ import annotations

import math

import numpy as np


def cylinder_sdf(p: np.ndarray, radius: float, z0: float, z1: float) -> np.ndarray:
    """Exact SDF of a solid cylinder about the z axis between heights z0 < z1."""
    d_r = np.hypot(p[:, 0], p[:, 1]) - radius
    half = (z1 - z0) / 2
    d_z = np.abs(p[:, 2] - (z0 + z1) / 2) - half
    outside = np.hypot(np.maximum(d_r, 0.0), np.maximum(d_z, 0.0))
    return outside + np.minimum(np.maximum(d_r, d_z), 0.0)


def sample_cylinder_parts(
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


def revolve(profile: np.ndarray, resolution: int) -> tuple[np.ndarray, np.ndarray]:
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

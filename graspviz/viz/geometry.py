"""Meshcat geometry building blocks for the viewer: colours and Phong materials, matrix
lowering, mesh files, z-axis cylinders, capsules and sphere clouds as single meshes, and
text sprites for labels. Pure functions of scene data; no state."""

from __future__ import annotations

import zlib
from pathlib import Path
from typing import Any

import meshcat.geometry as mg
import numpy as np
import umsgpack
from meshcat import transformations as mtf


# -- small helpers ------------------------------------------------------------------------
def rgb_int(rgb: Any) -> int:
    """``(r, g, b)`` in [0, 1] -> ``0xRRGGBB``."""
    r, g, b = (int(round(float(np.clip(c, 0.0, 1.0)) * 255)) for c in list(rgb)[:3])
    return (r << 16) + (g << 8) + b


def phong(rgb: Any, opacity: float = 1.0, vertex_colors: bool = False,
          on_top: bool = False) -> mg.MeshPhongMaterial:
    """A Phong material; ``on_top``: drawn over everything else (three.js draws transparent
    objects after the opaque ones, and without a depth test nothing hides it)."""
    opacity = float(opacity)
    extra = {"depthTest": False, "depthWrite": False} if on_top else {}
    return mg.MeshPhongMaterial(
        color=rgb_int(rgb) if not vertex_colors else 0xFFFFFF,
        opacity=opacity,
        transparent=opacity < 1.0 or on_top,
        vertexColors=vertex_colors,
        **extra,
    )


def crc(array: np.ndarray) -> int:
    """Cheap content hash of an array (about 1 GB/s)."""
    a = np.ascontiguousarray(array)
    return zlib.crc32(a.view(np.uint8).reshape(-1).data) if a.size else 0


def lower_matrix(T: np.ndarray) -> list[float]:
    """Column-major float64 list, as three.js (and u-msgpack) want it."""
    return [float(x) for x in np.asarray(T, dtype=float).T.reshape(-1)]


def with_scale(T: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """``T @ diag(scale, 1)``: meshcat does not apply Pinocchio's ``meshScale``."""
    S = np.eye(4)
    S[0, 0], S[1, 1], S[2, 2] = (float(s) for s in np.asarray(scale).reshape(3))
    return T @ S


class MeshFile(mg.Geometry):
    """A mesh file (``stl``/``obj``/``dae``) parsed by meshcat's loaders in the browser.

    Lowered as ``_meshfile_geometry`` (not the deprecated ``_meshfile``), so it is drawn
    with *our* material (geometry ``meshColor`` or the item's colour).
    """

    def __init__(self, path: str) -> None:
        super().__init__()
        suffix = Path(path).suffix.lower().lstrip(".")
        self.format = suffix
        if suffix == "stl":
            # Binary STL: ship raw bytes as a msgpack Uint8Array extension.
            self.data: Any = umsgpack.Ext(0x12, Path(path).read_bytes())
        else:
            self.data = Path(path).read_text(errors="replace")

    def lower(self, object_data: Any) -> dict[str, Any]:
        return {"uuid": self.uuid, "type": "_meshfile_geometry", "format": self.format,
                "data": self.data}


class ZCylinder(mg.Cylinder):
    """Cylinder along z (three.js cylinders run along y)."""

    def intrinsic_transform(self) -> np.ndarray:
        # Object.lower flattens row-major; three.js reads column-major: pass R^T.
        return mtf.rotation_matrix(np.pi / 2, [1, 0, 0]).T


def capsule_mesh(
    length: float, radius: float, n_around: int = 24, n_cap: int = 6
) -> tuple[np.ndarray, np.ndarray]:
    """Triangle mesh of a capsule along z, centred at the origin.

    Parameters
    ----------
    length : float
        Length of the cylindrical part (m), i.e. ``2 * halfLength`` of a coal capsule.
    radius : float
        Radius (m).
    n_around, n_cap : int
        Segments around the axis and rings per hemispherical cap.

    Returns
    -------
    vertices : ndarray, shape (V, 3)
    faces : ndarray, shape (F, 3)
    """
    lat_bottom = np.linspace(-np.pi / 2, 0.0, n_cap + 1)
    lat_top = np.linspace(0.0, np.pi / 2, n_cap + 1)
    lats = np.concatenate([lat_bottom, lat_top])
    offsets = np.concatenate([np.full(n_cap + 1, -length / 2), np.full(n_cap + 1, length / 2)])
    phi = np.linspace(0.0, 2 * np.pi, n_around, endpoint=False)
    ring_r = radius * np.cos(lats)[:, None]
    x = ring_r * np.cos(phi)[None, :]
    y = ring_r * np.sin(phi)[None, :]
    z = (radius * np.sin(lats) + offsets)[:, None] * np.ones_like(phi)[None, :]
    vertices = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    rings, cols = len(lats), n_around
    i, j = np.meshgrid(np.arange(rings - 1), np.arange(cols), indexing="ij")
    a = i * cols + j
    b = i * cols + (j + 1) % cols
    c = (i + 1) * cols + j
    d = (i + 1) * cols + (j + 1) % cols
    faces = np.concatenate([np.stack([a, b, d], -1), np.stack([a, d, c], -1)]).reshape(-1, 3)
    return vertices, faces


def icosahedron() -> tuple[np.ndarray, np.ndarray]:
    t = (1.0 + 5**0.5) / 2.0
    v = np.array([[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t],
                  [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]],
                 dtype=float)
    f = np.array([[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9],
                  [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2],
                  [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10],
                  [8, 6, 7], [9, 8, 1]])
    return v / np.linalg.norm(v, axis=1, keepdims=True), f


_ICO_V, _ICO_F = icosahedron()
#: Above this many points a point set is drawn as a PointCloud instead of spheres.
MAX_SPHERE_POINTS = 5000


def spheres_mesh(
    centers: np.ndarray, radius: float, colors: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One merged mesh of small icosahedral spheres, coloured per vertex.

    ``centers (N, 3)`` and ``radius`` in metres, ``colors (N, 3)`` in [0, 1]; returns
    ``vertices (12N, 3)``, ``faces (20N, 3)``, ``vertex_colors (12N, 3)``.
    """
    n = len(centers)
    v = (centers[:, None, :] + radius * _ICO_V[None, :, :]).reshape(-1, 3)
    f = (_ICO_F[None, :, :] + 12 * np.arange(n)[:, None, None]).reshape(-1, 3)
    c = np.repeat(np.asarray(colors, dtype=float), 12, axis=0)
    return v, f, c


class TextSprite(mg.SceneElement):
    """A camera-facing text label (three.js Sprite with meshcat's ``_text`` texture).

    The object carries ``userData.graspviz_label`` (its text): graspviz's viewer front end
    redraws such sprites on a canvas sized to the text and keeps them at a fixed height on
    screen (``viewer_extras.js``); a plain meshcat viewer shows meshcat's own texture. With
    ``corner`` (``userData.graspviz_corner``) the front end shows the text in the view's
    top-left corner instead, as a status line, the lines sorted by ``order``.
    """

    def __init__(self, text: str, height: float = 0.05, font_size: int = 48,
                 corner: bool = False, order: int = 0) -> None:
        super().__init__()
        self.text, self.height, self.font_size = text, height, font_size
        self.corner, self.order = corner, order

    def lower(self) -> dict[str, Any]:
        tex = mg.SceneElement()
        mat = mg.SceneElement()
        s = float(self.height)
        return {
            "metadata": {"version": 4.5, "type": "Object"},
            "geometries": [],
            "textures": [{"uuid": tex.uuid, "type": "_text", "text": self.text,
                          "font_size": self.font_size, "font_face": "sans-serif"}],
            "images": [],
            "materials": [{"uuid": mat.uuid, "type": "SpriteMaterial", "map": tex.uuid,
                           "transparent": True, "depthTest": False}],
            "object": {"uuid": self.uuid, "type": "Sprite", "material": mat.uuid,
                       "matrix": lower_matrix(np.diag([s, s, s, 1.0])),
                       "userData": {"graspviz_label": self.text,
                                    "graspviz_corner": bool(self.corner),
                                    **({"graspviz_order": int(self.order)} if self.corner
                                       else {})}},
        }

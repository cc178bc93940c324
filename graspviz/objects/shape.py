"""The base class of every object: :class:`Shape` (pose, world/local frames, the public
API in the world frame) and the size and sample-count checks the shapes share."""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from numbers import Real

import numpy as np

from .._checks import check_points, check_transform
from ..errors import InputError


def positive_size(name: str, value: float) -> float:
    """A size in metres: a finite real number > 0 (booleans and strings are refused)."""
    if isinstance(value, bool | np.bool_) or not isinstance(value, Real):
        raise InputError(f"{name} must be a positive finite number of metres, got {value!r}",
                         name, value)
    v = float(value)
    if not math.isfinite(v) or v <= 0.0:
        raise InputError(f"{name} must be a positive finite number of metres (> 0), got "
                         f"{value!r}", name, value)
    return v


def check_pose(T: np.ndarray | None) -> np.ndarray:
    """``T_object_to_world (4, 4)`` validated (identity for ``None``)."""
    return np.eye(4) if T is None else check_transform("T_object_to_world", T)


def check_sample_count(n: int) -> int:
    """A number of surface samples: an integer >= 1."""
    if isinstance(n, bool | np.bool_) or not isinstance(n, int | np.integer) or n < 1:
        raise InputError(f"n (number of samples) must be a positive integer, got {n!r}", "n", n)
    return int(n)


def unit_vectors(v: np.ndarray) -> np.ndarray:
    """``v`` scaled to unit length along its last axis."""
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


@dataclass
class Shape:
    """Base class: pose handling and world/local conversions. Subclasses work locally."""

    T_object_to_world: np.ndarray = field(default_factory=lambda: np.eye(4), kw_only=True)

    kind = "shape"

    def __post_init__(self) -> None:
        self.T_object_to_world = check_pose(self.T_object_to_world)

    # -- frames -----------------------------------------------------------------------
    def to_local(self, points: np.ndarray) -> np.ndarray:
        """World points ``(n, 3)`` in the object frame."""
        T = self.T_object_to_world
        return (check_points("points", points) - T[:3, 3]) @ T[:3, :3]

    def to_world(self, points: np.ndarray) -> np.ndarray:
        """Object-frame points ``(n, 3)`` in the world frame."""
        T = self.T_object_to_world
        return check_points("points", points) @ T[:3, :3].T + T[:3, 3]

    def with_pose(self, T_object_to_world: np.ndarray):
        """A copy of this object at another pose."""
        other = copy.copy(self)
        other.T_object_to_world = check_pose(T_object_to_world)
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
        points, normals = self._sample(check_sample_count(n), rng)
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



"""The base class of every object: :class:`Shape` (pose, world/local frames, the public
API in the world frame) and the size, sample-count and seed checks the shapes share.

Sizes are metres in :data:`SIZE_RANGE`, 0.1 mm to 1 m: a table-top object. graspviz's
choice, not the papers': below 0.1 mm a surface sample is numerical noise, above 1 m no
hand grasps it, and outside those bounds sampling and meshing fail deep inside numpy
(1e-300 m gives NaN probabilities, 1e300 m an ``OverflowError``).
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from numbers import Real

import numpy as np

from .._checks import check_int, check_points, check_seed, check_transform, short_repr
from ..errors import InputError

#: Allowed object sizes (radius, height, edge length, wall...), metres: ``[low, high]``.
SIZE_RANGE: tuple[float, float] = (1e-4, 1.0)
#: Most surface samples one call draws (two ``(n, 3)`` float arrays: 48 MB at the limit).
MAX_SAMPLES = 1_000_000
#: Allowed mesh resolutions (vertices per ring).
RESOLUTION_RANGE: tuple[int, int] = (3, 1024)


def positive_size(name: str, value: float) -> float:
    """A size in metres: a real number in :data:`SIZE_RANGE` (booleans, strings refused)."""
    low, high = SIZE_RANGE
    allowed = f"[{low:g}, {high:g}] m (a table-top object)"
    if isinstance(value, bool | np.bool_) or not isinstance(value, Real):
        raise InputError(f"{name} must be a positive size in {allowed}, a real number, got "
                         f"{short_repr(value)}", name, value)
    try:
        v = float(value)
    except OverflowError:
        v = math.inf
    if not (math.isfinite(v) and low <= v <= high):
        raise InputError(f"{name} must be a positive size in {allowed}, got "
                         f"{short_repr(value)}", name, value)
    return v


def check_pose(T: np.ndarray | None) -> np.ndarray:
    """``T_object_to_world (4, 4)`` validated (identity for ``None``)."""
    return np.eye(4) if T is None else check_transform("T_object_to_world", T)


def check_sample_count(n: int) -> int:
    """A number of surface samples: an integer in ``[1, MAX_SAMPLES]``."""
    if (isinstance(n, bool | np.bool_) or not isinstance(n, int | np.integer)
            or not 1 <= n <= MAX_SAMPLES):
        raise InputError(f"n (number of samples) must be a positive integer in [1, "
                         f"{MAX_SAMPLES}], got {short_repr(n)}", "n", n)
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
        world frame, reproducible for a given ``seed`` (an ``int >= 0``; ``None`` is refused:
        sampling is never silently random)."""
        n = check_sample_count(n)
        rng = np.random.default_rng(check_seed("seed", seed))
        points, normals = self._sample(n, rng)
        R = self.T_object_to_world[:3, :3]
        return self.to_world(points), normals @ R.T

    def mesh(self, resolution: int = 48) -> tuple[np.ndarray, np.ndarray]:
        """Display mesh ``(vertices (V, 3), faces (F, 3))`` in the object frame;
        ``resolution`` vertices per ring, an integer in :data:`RESOLUTION_RANGE`."""
        return self._mesh(check_int("resolution", resolution, *RESOLUTION_RANGE))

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



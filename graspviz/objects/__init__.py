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

The package: :mod:`.shape` (the :class:`Shape` base class and size checks),
:mod:`.primitives` (cylinder, sphere, box), :mod:`.mug` (the parametric mug), and
:mod:`.geometry` (local-frame helpers the shapes share).
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import InputError
from .mug import Mug
from .primitives import Box, Cylinder, Sphere
from .shape import Shape

__all__ = ["OBJECT_TYPES", "Box", "Cylinder", "Mug", "Shape", "Sphere", "make_object",
           "pose_xyz_yaw"]

OBJECT_TYPES: tuple[str, ...] = ("cylinder", "box", "sphere", "mug")

_CLASSES = {"cylinder": Cylinder, "box": Box, "sphere": Sphere, "mug": Mug}


def make_object(kind: str, **sizes: float) -> Shape:
    """An object by type name (:data:`OBJECT_TYPES`) with its sizes as keywords."""
    if kind not in _CLASSES:
        raise InputError(f"unknown object type {kind!r}; valid types are "
                         f"{', '.join(OBJECT_TYPES)}", "object", kind)
    return _CLASSES[kind](**sizes)


def pose_xyz_yaw(x: float, y: float, z: float, yaw: float) -> np.ndarray:
    """``T_object_to_world (4, 4)`` from a position (metres) and a yaw about z (radians)."""
    c, s = math.cos(yaw), math.sin(yaw)
    T = np.eye(4)
    T[:3, :3] = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
    T[:3, 3] = [x, y, z]
    return T

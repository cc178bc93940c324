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

Sizes are metres in :data:`SIZE_RANGE` (0.1 mm to 1 m, a table-top object); anything
else (booleans and strings included) raises :class:`~graspviz.errors.InputError` (a
``ValueError``) naming the parameter, the value and the range. :func:`size_names` lists
the sizes an object type takes.

The package: :mod:`.shape` (the :class:`Shape` base class and size checks),
:mod:`.primitives` (cylinder, sphere, box), :mod:`.mug` (the parametric mug), and
:mod:`.geometry` (local-frame helpers the shapes share).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..errors import InputError
from .mug import Mug
from .primitives import Box, Cylinder, Sphere
from .shape import MAX_SAMPLES, SIZE_RANGE, Shape

__all__ = ["MAX_SAMPLES", "OBJECT_TYPES", "SIZE_RANGE", "Box", "Cylinder", "Mug", "Shape",
           "Sphere", "make_object", "pose_xyz_yaw", "shape_options", "size_names"]

OBJECT_TYPES: tuple[str, ...] = ("cylinder", "box", "sphere", "mug")

_CLASSES = {"cylinder": Cylinder, "box": Box, "sphere": Sphere, "mug": Mug}


def _check_kind(kind: str) -> type[Shape]:
    if not isinstance(kind, str) or kind not in _CLASSES:
        raise InputError(f"unknown object type {kind!r}; valid types are "
                         f"{', '.join(OBJECT_TYPES)}", "object", kind)
    return _CLASSES[kind]


def size_names(kind: str) -> tuple[str, ...]:
    """The sizes (metres) an object type takes, e.g. ``("radius", "height")``."""
    cls = _check_kind(kind)
    return tuple(f.name for f in dataclasses.fields(cls)
                 if f.name != "T_object_to_world" and isinstance(f.default, float))


def shape_options(kind: str) -> tuple[str, ...]:
    """The object type's named shape choices that are not sizes (a mug's ``handle_shape``)."""
    cls = _check_kind(kind)
    return tuple(f.name for f in dataclasses.fields(cls) if isinstance(f.default, str))


def make_object(kind: str, **sizes: float) -> Shape:
    """An object by type name (:data:`OBJECT_TYPES`) with its sizes as keywords.

    Only sizes (:func:`size_names`) and shape choices (:func:`shape_options`) are keywords
    here; the pose is set with :meth:`Shape.with_pose`. Raises :class:`InputError` naming
    an unknown size.
    """
    cls = _check_kind(kind)
    names = size_names(kind) + shape_options(kind)
    unknown = [k for k in sizes if k not in names]
    if unknown:
        raise InputError(f"object {kind!r} has no size {unknown[0]!r}; its sizes are "
                         f"{list(names)} (metres)", unknown[0], sizes[unknown[0]])
    return cls(**sizes)


def pose_xyz_yaw(x: float, y: float, z: float, yaw: float) -> np.ndarray:
    """``T_object_to_world (4, 4)`` from a position (metres) and a yaw about z (radians)."""
    c, s = math.cos(yaw), math.sin(yaw)
    T = np.eye(4)
    T[:3, :3] = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
    T[:3, 3] = [x, y, z]
    return T

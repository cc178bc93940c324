"""The objects of the synthetic demonstrations, by name, as :mod:`graspviz.objects` shapes.

Every object a synthetic demonstration grasps (:data:`graspviz.demos.OBJECTS`) is a
cylinder, sphere or box whose gripped dimension follows the demonstration's
``object_size`` (metres: the radius, or half the width between the gripping fingers) and
whose other dimensions are fixed (:data:`PROPS`). :func:`demo_object` builds it centred
at its own frame's origin; that frame is the one the demonstration's wrist poses are given
in, so :meth:`graspviz.demos.Demonstrations.object` returns it as it is. Which local axis
the fingers squeeze across is the prop's ``grip``: ``"x"`` for boxes (``size_x`` is the
gripped width), ``"z"`` for a coin (gripped across its faces), ``"radial"`` for cylinders
gripped or wrapped across their axis (local ``z``) and ``"any"`` for spheres.

Two props are parts of a mug (:class:`graspviz.objects.Mug`, the category of seed 001's
Table I): ``"mug"`` (its body, ``size`` the body's radius) and ``"mug handle"`` (its
handle's tube, ``size`` half the tube's thickness). A part is gripped like a cylinder of
that radius; :attr:`Prop.parts` gives the frames (in the mug's own frame, centre of mass
at the origin) that the placement treats as the cylinder's: origin on the part's axis, the
local ``z`` along it, the local ``x`` the direction gripped across. They are tried in
order, the first whose grasp passes the checks kept (:func:`part_frames`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from numbers import Real

import numpy as np

from ..errors import InputError
from ..objects import Box, Cylinder, Mug, Shape, Sphere

__all__ = ["PROPS", "Prop", "demo_object", "part_frames"]


@dataclass(frozen=True)
class Prop:
    """One named object: its shape from the gripped size, and the axis gripped across.

    ``build(size)`` takes the radius or half-width in metres; ``kind`` is the
    :mod:`graspviz.objects` type; ``grip`` as in the module docstring; ``parts(shape)``
    (mug parts only) the candidate frames ``(C, 4, 4)`` of the gripped part in the
    object's frame (module docstring).
    """

    name: str
    kind: str
    grip: str
    build: Callable[[float], Shape]
    parts: Callable[[Shape], np.ndarray] | None = None


def _cylinder(height: float) -> Callable[[float], Shape]:
    return lambda size: Cylinder(radius=size, height=height)


def _disc(radius: float) -> Callable[[float], Shape]:
    return lambda size: Cylinder(radius=radius, height=2.0 * size)


def _box(size_y: float, size_z: float) -> Callable[[float], Shape]:
    return lambda size: Box(size_x=2.0 * size, size_y=size_y, size_z=size_z)


def _cube(size: float) -> Shape:
    return Box(size_x=2.0 * size, size_y=2.0 * size, size_z=2.0 * size)


def _frame(origin: np.ndarray, x: np.ndarray, z: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, 0], T[:3, 2] = x, z
    T[:3, 1] = np.cross(z, x)
    T[:3, 3] = origin
    return T


def _body_frames(mug: Mug) -> np.ndarray:
    """The body's axis; gripped across it with the handle (``+x``) opposite the gripped
    direction, then at right angles to it either way, then towards it."""
    return np.stack([_frame(mug.body_centre, np.array([np.cos(a), np.sin(a), 0.0]),
                            np.array([0.0, 0.0, 1.0]))
                     for a in np.radians([180.0, 90.0, -90.0, 0.0])])


def _handle_frames(mug: Mug) -> np.ndarray:
    """The handle's outermost point (its tube vertical there), gripped across the
    handle's plane (``+y``, then ``-y``), or across the tube radially (out, then in)."""
    origin = mug.body_centre + np.array([mug.radius - mug.wall / 2 + mug.handle_radius,
                                         0.0, 0.0])
    z = np.array([0.0, 0.0, 1.0])
    return np.stack([_frame(origin, x, z) for x in
                     (np.array([0.0, 1.0, 0.0]), np.array([0.0, -1.0, 0.0]),
                      np.array([1.0, 0.0, 0.0]), np.array([-1.0, 0.0, 0.0]))])


def _top_frames(mug: Mug) -> np.ndarray:
    """Held from above: a ball of the body's radius whose top is the rim's plane, gripped
    downwards (``-z``); its second axis towards the handle, then across it."""
    origin = mug.body_centre + np.array([0.0, 0.0, mug.height / 2 - mug.radius])
    x = np.array([0.0, 0.0, -1.0])
    return np.stack([_frame(origin, x, z) for z in
                     (np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0]),
                      np.array([-1.0, 0.0, 0.0]), np.array([0.0, -1.0, 0.0]))])


def part_frames(name: str, shape: Shape) -> np.ndarray:
    """Candidate frames ``(C, 4, 4)`` of the part of ``shape`` that prop ``name`` grips, in
    the shape's own frame: the identity alone for a prop that is not a part."""
    parts = PROPS[name].parts
    return np.eye(4)[None] if parts is None else parts(shape)


_TABLE: tuple[tuple[str, str, str, Callable[[float], Shape]], ...] = (
    # precision and lateral grips (size: half the gripped width)
    ("AAA battery", "cylinder", "radial", _cylinder(0.0445)),
    ("marker pen", "cylinder", "radial", _cylinder(0.130)),
    ("lipstick", "cylinder", "radial", _cylinder(0.075)),
    ("chess piece", "cylinder", "radial", _cylinder(0.040)),
    ("glue stick", "cylinder", "radial", _cylinder(0.090)),
    ("coin", "cylinder", "z", _disc(0.0115)),
    ("pencil", "cylinder", "radial", _cylinder(0.170)),
    ("key", "box", "x", _box(0.024, 0.055)),
    ("sugar cube", "box", "x", _cube),
    ("eraser", "box", "x", _box(0.012, 0.040)),
    ("card", "box", "x", _box(0.054, 0.085)),
    ("cracker", "box", "x", _box(0.045, 0.045)),
    ("matchbox", "box", "x", _box(0.036, 0.052)),
    ("paperback", "box", "x", _box(0.110, 0.180)),
    # power grasps (size: the radius)
    ("broom handle", "cylinder", "radial", _cylinder(0.30)),
    ("torch", "cylinder", "radial", _cylinder(0.20)),
    ("glass", "cylinder", "radial", _cylinder(0.12)),
    ("bottle", "cylinder", "radial", _cylinder(0.25)),
    ("thermos", "cylinder", "radial", _cylinder(0.25)),
    ("jar", "cylinder", "radial", _cylinder(0.14)),
    ("orange", "sphere", "any", lambda s: Sphere(radius=s)),
    ("apple", "sphere", "any", lambda s: Sphere(radius=s)),
    ("grapefruit", "sphere", "any", lambda s: Sphere(radius=s)),
    ("softball", "sphere", "any", lambda s: Sphere(radius=s)),
    ("pomelo", "sphere", "any", lambda s: Sphere(radius=s)),
    ("bag handle", "cylinder", "radial", _cylinder(0.10)),
    ("drawer handle", "cylinder", "radial", _cylinder(0.10)),
    ("suitcase handle", "cylinder", "radial", _cylinder(0.10)),
    ("kettlebell handle", "cylinder", "radial", _cylinder(0.10)),
)

#: Every named object of the synthetic demonstrations.
PROPS: dict[str, Prop] = {name: Prop(name, kind, grip, build)
                          for name, kind, grip, build in _TABLE}
# the parts of a mug (the rest of the mug is graspviz's default mug's)
PROPS["mug"] = Prop("mug", "mug", "radial", lambda s: Mug(radius=s), _body_frames)
PROPS["mug handle"] = Prop("mug handle", "mug", "radial",
                           lambda s: Mug(handle_thickness=2.0 * s), _handle_frames)
PROPS["mug top"] = Prop("mug top", "mug", "any", lambda s: Mug(radius=s), _top_frames)


def demo_object(name: str, size: float) -> Shape:
    """The object ``name`` with gripped size ``size`` (m), centred in its own frame.

    Raises :class:`~graspviz.errors.InputError` for a name not in :data:`PROPS` or a size
    that is not a positive finite number of metres.
    """
    if name not in PROPS:
        raise InputError(f"no shape is known for object {name!r}; known objects are "
                         f"{sorted(PROPS)}", "object_name", name)
    if isinstance(size, bool) or not isinstance(size, Real) or not math.isfinite(size) \
            or size <= 0:
        raise InputError(f"object_size of {name!r} must be a positive number of metres, got "
                         f"{size!r}", "object_size", size)
    return PROPS[name].build(float(size))

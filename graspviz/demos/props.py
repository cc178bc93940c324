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
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from numbers import Real

from ..errors import InputError
from ..objects import Box, Cylinder, Shape, Sphere

__all__ = ["PROPS", "Prop", "demo_object"]


@dataclass(frozen=True)
class Prop:
    """One named object: its shape from the gripped size, and the axis gripped across.

    ``build(size)`` takes the radius or half-width in metres; ``kind`` is the
    :mod:`graspviz.objects` type; ``grip`` as in the module docstring.
    """

    name: str
    kind: str
    grip: str
    build: Callable[[float], Shape]


def _cylinder(height: float) -> Callable[[float], Shape]:
    return lambda size: Cylinder(radius=size, height=height)


def _disc(radius: float) -> Callable[[float], Shape]:
    return lambda size: Cylinder(radius=radius, height=2.0 * size)


def _box(size_y: float, size_z: float) -> Callable[[float], Shape]:
    return lambda size: Box(size_x=2.0 * size, size_y=size_y, size_z=size_z)


def _cube(size: float) -> Shape:
    return Box(size_x=2.0 * size, size_y=2.0 * size, size_z=2.0 * size)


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

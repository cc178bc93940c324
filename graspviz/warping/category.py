"""A category to warp in: families of mugs, cylinders and boxes of different proportions.

Seed 001 warps contacts "between shapes of one category" (its robot grasped three
mugs). graspviz's families are parametric and named; every object is at the identity
pose (centre of mass at the origin, axis along ``z``, a mug's handle towards ``+x``), and
:data:`SOURCE_MUG` is the mug the reference grasps are made on
(:func:`graspviz.warping.reference_grasps`). All sizes are metres and were chosen by
graspviz (real mugs are 6-10 cm across and 8-12 cm tall).
"""

from __future__ import annotations

from ..errors import InputError
from ..objects import Box, Cylinder, Mug, Shape

__all__ = ["FAMILIES", "SOURCE_MUG", "box_family", "cylinder_family", "family", "mug_family"]

#: The source mug of the reference grasps: graspviz's default mug.
SOURCE_MUG = Mug()


def mug_family() -> dict[str, Mug]:
    """Named mugs: the source and variations of its radius, height, handle size and shape."""
    return {
        "source": Mug(),
        "wide": Mug(radius=0.048, height=0.09),
        "tall": Mug(radius=0.036, height=0.12, handle_radius=0.035),
        "small": Mug(radius=0.032, height=0.075, handle_radius=0.024, handle_thickness=0.010,
                     wall=0.004),
        "big handle": Mug(radius=0.04, height=0.1, handle_radius=0.04, handle_thickness=0.014),
        "square handle": Mug(handle_shape="square"),
    }


def cylinder_family() -> dict[str, Cylinder]:
    """Named cylinders from squat to slender."""
    return {
        "can": Cylinder(radius=0.033, height=0.115),
        "squat": Cylinder(radius=0.045, height=0.06),
        "slender": Cylinder(radius=0.02, height=0.16),
        "bottle": Cylinder(radius=0.0255, height=0.2),
    }


def box_family() -> dict[str, Box]:
    """Named boxes from a cube to a flat carton."""
    return {
        "cube": Box(size_x=0.06, size_y=0.06, size_z=0.06),
        "carton": Box(),
        "flat": Box(size_x=0.12, size_y=0.08, size_z=0.03),
        "tall": Box(size_x=0.05, size_y=0.05, size_z=0.15),
    }


#: Family builders by object kind.
FAMILIES = {"mug": mug_family, "cylinder": cylinder_family, "box": box_family}


def family(kind: str) -> dict[str, Shape]:
    """The named objects of one kind (``"mug"``, ``"cylinder"`` or ``"box"``)."""
    if kind not in FAMILIES:
        raise InputError(f"no family of {kind!r}; families are {list(FAMILIES)}", "kind", kind)
    return FAMILIES[kind]()

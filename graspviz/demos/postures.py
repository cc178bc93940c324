"""Grasp types of the synthetic demonstrations: the taxonomy, their objects, object poses.

Each synthetic grasp type (:data:`SYNTHETIC_TYPES`) follows the GRASP taxonomy of Feix et
al. (2016, IEEE Trans. Human-Machine Systems; names in :data:`TAXONOMY`), which sorts
grasps into **power**, **intermediate** and **precision** ones by the opposition that holds
the object (:data:`GRASP_CLASS`):

=============  ============  ==================================  ===========================
type           Feix class    opposition                          fingertips on the object
=============  ============  ==================================  ===========================
surrounding    power         palm (medium wrap / large diameter)  thumb, index .. little
sphere         power         palm (power sphere)                 thumb, index .. little
hook           power         palm, no thumb (hook)               index .. little
tripod         precision     pad: thumb vs index + middle        thumb, index, middle
pinch          precision     pad: thumb vs index (palmar pinch)  thumb, index
lateral        intermediate  side: thumb vs the index's side     thumb (index: its side)
=============  ============  ==================================  ===========================

Every type grasps real objects (:data:`OBJECTS`: names and sizes, metres: the radius, or
half the gripped width; shapes in :mod:`graspviz.demos.props`). Where each type puts its
object and how the hand gets onto it is in :mod:`graspviz.demos.placements`: power types
close the hand on it until contact (:func:`graspviz.demos.power.close_power`), precision
and lateral types place the pads on it by inverse kinematics
(:func:`graspviz.demos.precision.place_pads`). :func:`object_pose` turns an object so that
its gripped axis lies along a given direction.

The data these grasps lead to are **synthetic** (generator
:func:`graspviz.demos.synthetic_demonstrations`), not human recordings.
"""

from __future__ import annotations

import functools

import numpy as np

from ..humanlike import FINGERS, load_params
from .props import PROPS

__all__ = ["CONTACT_FINGERS", "GRASP_CLASS", "OBJECTS", "OPPOSING", "SYNTHETIC_TYPES",
           "TAXONOMY", "THUMB", "finger_links", "object_pose", "unit"]

#: Grasp types the synthetic generator models (``"multi"`` pools them).
SYNTHETIC_TYPES: tuple[str, ...] = ("tripod", "surrounding", "lateral", "pinch", "sphere",
                                    "hook")

#: Names of the synthetic types in the GRASP taxonomy (Feix et al. 2016) and Cutkosky (1989).
TAXONOMY: dict[str, str] = {
    "tripod": "Feix 'tripod' (precision, pad opposition); Cutkosky 'tripod'",
    "surrounding": "Feix 'medium wrap' / 'large diameter' (power, palm opposition); "
                   "Cutkosky 'power wrap'",
    "lateral": "Feix 'lateral' (intermediate, side opposition); Cutkosky 'lateral pinch'",
    "pinch": "Feix 'prismatic 2 finger' / 'palmar pinch' (precision, pad opposition); "
             "Cutkosky 'thumb-index finger'",
    "sphere": "Feix 'power sphere' (power, palm opposition); Cutkosky 'power sphere'",
    "hook": "Feix 'hook' (power, palm opposition, no thumb); Cutkosky 'hook, platform, push'",
}

#: Feix et al.'s class of each type: ``"power"``, ``"intermediate"`` or ``"precision"``.
GRASP_CLASS: dict[str, str] = {
    "tripod": "precision", "surrounding": "power", "lateral": "intermediate",
    "pinch": "precision", "sphere": "power", "hook": "power",
}

#: The fingers whose tips rest on the object, per type (lateral: the thumb; the index
#: holds the object with the side of its proximal phalanx, near the PIP).
CONTACT_FINGERS: dict[str, tuple[str, ...]] = {
    "tripod": ("thumb", "index", "middle"), "surrounding": ("thumb", *FINGERS),
    "lateral": ("thumb",), "pinch": ("thumb", "index"), "sphere": ("thumb", *FINGERS),
    "hook": FINGERS,
}

#: Where a type grips an object with fewer fingers, (type, object): the fingers whose pads
#: rest on it. A hook through a mug's handle: the index and middle pass through the
#: handle's opening (:func:`graspviz.demos.placements._through_handle`), the ring and
#: little do not fit and rest beside or below it.
CONTACT_FINGERS_ON: dict[tuple[str, str], tuple[str, ...]] = {
    ("hook", "mug handle"): ("index", "middle"),
}


def contact_fingers(grasp_type: str, name: str | None = None) -> tuple[str, ...]:
    """The fingers whose pads rest on object ``name`` in a grasp of ``grasp_type``
    (:data:`CONTACT_FINGERS_ON`, else :data:`CONTACT_FINGERS`)."""
    return CONTACT_FINGERS_ON.get((grasp_type, name), CONTACT_FINGERS[grasp_type])


#: Precision types: the fingers opposing the thumb (Feix's second virtual finger).
OPPOSING: dict[str, tuple[str, ...]] = {"tripod": ("index", "middle"), "pinch": ("index",)}

#: Objects per synthetic type: (name, size in metres: radius or half the gripped width).
#: The mug parts (``"mug"``: the body, ``"mug handle"``; see :mod:`graspviz.demos.props`)
#: cover the mugs of seed 001's Table I (body radius 32-48 mm, handle tube 10-14 mm thick:
#: :data:`graspviz.experiments.TARGET_RANGES`) in the surrounding, tripod, lateral and
#: pinch types; the reference grasps of :func:`graspviz.warping.reference_grasps` are
#: trials on them.
OBJECTS: dict[str, tuple[tuple[str, float], ...]] = {
    "tripod": (("AAA battery", 0.0053), ("marker pen", 0.008),
               ("lipstick", 0.010), ("chess piece", 0.012), ("glue stick", 0.014),
               ("mug handle", 0.006), ("mug handle", 0.007)),
    "surrounding": (("broom handle", 0.014), ("torch", 0.019), ("glass", 0.030),
                    ("bottle", 0.033), ("thermos", 0.040), ("jar", 0.045),
                    ("mug", 0.032), ("mug", 0.040), ("mug", 0.048)),
    "lateral": (("card", 0.0005), ("key", 0.0015), ("cracker", 0.003), ("matchbox", 0.008),
                ("paperback", 0.012), ("mug handle", 0.005), ("mug handle", 0.006),
                ("mug handle", 0.007)),
    "pinch": (("coin", 0.001), ("key", 0.0015), ("pencil", 0.004), ("sugar cube", 0.008),
              ("eraser", 0.011), ("mug handle", 0.006)),
    "sphere": (("orange", 0.036), ("apple", 0.040), ("grapefruit", 0.044),
               ("softball", 0.048), ("pomelo", 0.052)),
    "hook": (("bag handle", 0.009), ("drawer handle", 0.012), ("suitcase handle", 0.015),
             ("kettlebell handle", 0.0175), ("mug handle", 0.005), ("mug handle", 0.006)),
}

#: Thumb joints, proximal to distal.
THUMB: tuple[str, ...] = ("thumb_cmc_abd", "thumb_cmc_flex", "thumb_mcp", "thumb_ip")


@functools.cache
def finger_links() -> tuple[tuple[float, ...], tuple[float, ...]]:
    """Lengths and thicknesses (metres) of a finger's proximal, medial and distal links.

    Seed 000's Table 1 (``45 / 25 / 23 mm`` long, ``10 / 7.5 / 7 mm`` thick), read from
    ``robots/humanlike_hand.json`` by :func:`graspviz.humanlike.load_params`; the four
    fingers share them (the index finger's are returned).
    """
    finger = load_params()["fingers"][FINGERS[0]]
    return (tuple(float(a) for a in finger["lengths"]),
            tuple(float(t) for t in finger["thickness"]))


def unit(v: np.ndarray) -> np.ndarray:
    """``v`` scaled to unit length along its last axis."""
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def object_pose(name: str, centre: np.ndarray, n: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``T_object_in_palm (N, 4, 4)`` of ``name`` centred at ``centre (N, 3)``.

    ``n (N, 3)``: the direction the fingers grip across (the prop's ``grip`` axis, or a
    direction across a cylinder's axis); ``v (N, 3)``: a second direction, made orthogonal
    to ``n``: a cylinder's axis, a box's local ``y``.
    """
    n = unit(np.asarray(n, dtype=float))
    v = unit(v - np.sum(v * n, axis=-1, keepdims=True) * n)
    w = np.cross(n, v)
    grip = PROPS[name].grip
    if grip == "z":                                  # the grip axis is the local z
        cols = (v, np.cross(n, v), n)
    elif grip == "radial":                           # local x across, the axis (z) along v
        cols = (n, np.cross(v, n), v)
    else:                                            # "x" (boxes) and "any" (spheres)
        cols = (n, v, w)
    T = np.zeros(n.shape[:-1] + (4, 4))
    T[..., :3, :3] = np.stack(cols, axis=-1)
    T[..., :3, 3] = centre
    T[..., 3, 3] = 1.0
    return T

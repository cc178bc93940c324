"""Per-grasp-type posture models of the synthetic demonstrations (seed 001, Sec. II-A data).

Each synthetic grasp type (:data:`SYNTHETIC_TYPES`, GRASP taxonomy names in
:data:`TAXONOMY`) has objects to grasp (:data:`OBJECTS`, sizes in metres), an approach of
the wrist (``"side"`` or ``"top"``) and a model that maps the object's size ``r`` (metres:
radius for power grasps, half-width for the others) to a final posture in degrees: per
finger ``(MCP, PIP, abduction)`` and the thumb's ``(cmc_abd, cmc_flex, mcp, ip)``
(:data:`TYPE_MODELS`; DIP follows from PIP in the generator). Power grasps wrap each
finger around the object with the finger links of seed 000's Table 1
(:func:`finger_links`, read from ``robots/humanlike_hand.json``). These models are item 1
of the synthetic model described in :mod:`graspviz.demos.synthetic`; the data they lead to
are **synthetic**, not human recordings.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable

from ..humanlike import FINGERS, load_params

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
    "hook": "Feix 'hook' (power, no thumb); Cutkosky 'hook, platform, push'",
}

#: Objects per synthetic type: (name, size in metres: radius or half-width gripped).
OBJECTS: dict[str, tuple[tuple[str, float], ...]] = {
    "tripod": (("marble", 0.008), ("chess piece", 0.012), ("bottle cap", 0.015),
               ("walnut", 0.016), ("golf ball", 0.021), ("egg", 0.022)),
    "surrounding": (("broom handle", 0.014), ("torch", 0.019), ("glass", 0.030),
                    ("bottle", 0.033), ("mug", 0.040), ("jar", 0.045)),
    "lateral": (("card", 0.0005), ("key", 0.0015), ("book cover", 0.004),
                ("plate rim", 0.008)),
    "pinch": (("coin", 0.001), ("key", 0.0015), ("pencil", 0.004), ("sugar cube", 0.008),
              ("eraser", 0.011)),
    "sphere": (("tennis ball", 0.033), ("orange", 0.037), ("apple", 0.040),
               ("softball", 0.048)),
    "hook": (("bag handle", 0.006), ("bucket handle", 0.008), ("drawer handle", 0.010),
             ("suitcase handle", 0.013)),
}

#: Thumb joints, in the order of a posture model's thumb tuple.
THUMB: tuple[str, ...] = ("thumb_cmc_abd", "thumb_cmc_flex", "thumb_mcp", "thumb_ip")

#: A model's output: per finger ``(MCP, PIP, abduction)`` and the thumb's
#: ``(cmc_abd, cmc_flex, mcp, ip)``, degrees.
Posture = tuple[dict[str, tuple[float, float, float]], tuple[float, float, float, float]]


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


def _wrap(r: float) -> tuple[float, float]:
    """MCP and PIP flexion (degrees) of a finger wrapped on a circle of radius ``r``."""
    links, thick = finger_links()
    theta = [2.0 * math.asin(min(1.0, a / (2.0 * (r + t / 2.0))))
             for a, t in zip(links, thick, strict=True)]
    mcp = theta[0] / 2.0 + math.atan(0.020 / (r + thick[0] / 2.0))
    pip = (theta[0] + theta[1]) / 2.0
    return math.degrees(mcp), math.degrees(pip)


# Each model maps the object size r (metres) to, per finger, (MCP, PIP, abduction) in
# degrees, and the thumb's (cmc_abd, cmc_flex, mcp, ip) in degrees. DIP follows from PIP.
def _surrounding(r: float) -> Posture:
    mcp, pip = _wrap(r)
    ulnar = {"index": -4.0, "middle": 0.0, "ring": 4.0, "little": 8.0}
    abd = {"index": 2.0, "middle": 0.0, "ring": -2.0, "little": -4.0}
    fingers = {f: (mcp + ulnar[f], pip + ulnar[f] / 2, abd[f]) for f in FINGERS}
    return fingers, (35.0 + 250.0 * r, 20.0 + 330.0 * (0.045 - r), 35.0 - 500.0 * r,
                     40.0 - 600.0 * r)


def _sphere(r: float) -> Posture:
    mcp, pip = _wrap(r)
    spread = r / 0.04
    abd = {"index": 10.0, "middle": 0.0, "ring": -8.0, "little": -15.0}
    ulnar = {"index": -2.0, "middle": 0.0, "ring": 2.0, "little": 5.0}
    fingers = {f: (0.85 * mcp + ulnar[f], 0.85 * pip, abd[f] * spread) for f in FINGERS}
    return fingers, (55.0 + 200.0 * (r - 0.04), 25.0, 15.0 + 100.0 * (0.05 - r),
                     15.0 + 150.0 * (0.05 - r))


def _tripod(r: float) -> Posture:
    m, p = 45.0 + 600.0 * (0.025 - r), 40.0 + 800.0 * (0.025 - r)
    fingers = {"index": (m, p, 0.0), "middle": (m + 3.0, p + 3.0, -3.0),
               "ring": (m + 15.0, p + 18.0, -5.0), "little": (m + 20.0, p + 25.0, -8.0)}
    return fingers, (50.0 + 200.0 * r, 35.0, 25.0 + 400.0 * (0.025 - r),
                     20.0 + 500.0 * (0.025 - r))


def _pinch(r: float) -> Posture:
    m, p = 40.0 + 1000.0 * (0.012 - r), 45.0 + 1200.0 * (0.012 - r)
    fingers = {"index": (m, p, 2.0), "middle": (0.7 * m + 10.0, 0.7 * p + 10.0, -2.0),
               "ring": (0.6 * m + 18.0, 0.6 * p + 18.0, -4.0),
               "little": (0.55 * m + 22.0, 0.55 * p + 22.0, -6.0)}
    return fingers, (45.0 + 300.0 * r, 30.0, 25.0 + 300.0 * (0.012 - r), 20.0 - 500.0 * r)


def _lateral(r: float) -> Posture:
    fingers = {"index": (55.0, 70.0, 0.0), "middle": (65.0, 80.0, -2.0),
               "ring": (70.0, 85.0, -4.0), "little": (72.0, 85.0, -6.0)}
    return fingers, (10.0 + 800.0 * r, 15.0, 20.0 - 600.0 * r, 15.0 - 500.0 * r)


def _hook(r: float) -> Posture:
    pip = 85.0 - 1500.0 * (r - 0.006)
    fingers = {f: (20.0 + 2.0 * i, pip, 0.0) for i, f in enumerate(FINGERS)}
    return fingers, (10.0, 8.0, 5.0, 5.0)


#: Per synthetic type: its posture model (object size in metres -> :data:`Posture`) and
#: the wrist's approach (``"side"`` or ``"top"``).
TYPE_MODELS: dict[str, tuple[Callable[[float], Posture], str]] = {
    "tripod": (_tripod, "top"), "surrounding": (_surrounding, "side"),
    "lateral": (_lateral, "side"), "pinch": (_pinch, "top"), "sphere": (_sphere, "top"),
    "hook": (_hook, "side"),
}

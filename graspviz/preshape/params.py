"""The fixed numbers of seed 000's preshaping problem: Table 1's hand, the frames, the scene.

:class:`HandParams` holds Table 1 of seed 000 (link lengths and thicknesses, palm length
and thickness, in metres; flexion limits in radians). Its numbers are not written here:
they are read from ``robots/humanlike_hand.json`` (:func:`graspviz.humanlike.load_params`),
the parameter file of the human-like hand graspviz builds from the same table, so the
planar model and the 3-D hand cannot drift apart. Beside it: the paper's frame and object
position (Section 2), the inclination of its Figure 4, the range the optimiser gives the
axis inclination ``alpha``, and :func:`finger_inclinations` / :func:`check_radius`, the two
input checks every part of the model shares.

Frames and the scene (seed 000, Section 2 and Figure 2)
    Everything is expressed in the *paper's CMC frame*: origin at the initial position of the
    CMC joint, ``+x`` distal along the palm, ``+z`` palmar (towards the object), ``+y = z × x``
    (for a right hand that is the ulnar side: index at ``y < 0``, little at ``y > 0``). This is
    the hand frame of :mod:`graspviz.robots` rotated by 180 degrees about ``x``
    (:data:`T_PAPER_TO_HAND`). The object's centre of rotation is fixed at
    ``object_position = (0.095, 0, 0.10)`` m (Section 2: 9.5 cm along ``x``, 10 cm along
    ``z``; its ``y`` is the object's centre-of-mass height, which the CMC ``y`` matches).

Distal thickness
    Table 1 prints ``t3 = 25 mm`` for the distal phalanx, the same as the palm and more than
    three times the medial 7.5 mm: almost surely a typo. We default to 7 mm (as the project's
    human-like hand, ``robots/humanlike_hand.json``); ``HandParams.table1(printed=True)``
    selects the printed value.

The range of ``alpha``
    Eq. 1 alone is ill-posed in ``alpha``: it keeps decreasing as the fingers turn towards
    the axis (at 90 degrees they lie along the cylinder, every joint near the surface, and
    nothing wraps). The optimiser therefore keeps ``|alpha| <= 45`` degrees
    (:data:`ALPHA_MAX`: a diagonal grasp, the axis running at most half-way from across the
    fingers to along them) with a linear penalty outside (:data:`ALPHA_PENALTY`), so
    Nelder-Mead stays unconstrained as ``fminsearch``. On the paper's case the minimum is
    interior (about -33 degrees: the axis runs from the hypothenar towards the index base,
    the human diagonal volar grasp). The 3-D hands use the same range and penalty.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from graspviz._checks import check_real
from graspviz.humanlike import FINGERS, PARAMS_FILE, load_params

__all__ = [
    "ALPHA_MAX",
    "ALPHA_PENALTY",
    "DEFAULT_ALPHA0",
    "DEFAULT_DISTAL_THICKNESS",
    "FIGURE4_INCLINATION",
    "FINGER_NAMES",
    "HandParams",
    "PAPER_OBJECT_POSITION",
    "TABLE1_PRINTED_DISTAL_THICKNESS",
    "T_PAPER_TO_HAND",
    "check_radius",
    "finger_inclinations",
]

#: Finger order of the paper's index ``i = 1..4`` (the human-like hand's four fingers).
FINGER_NAMES: tuple[str, ...] = FINGERS

#: Object centre of rotation in the paper's CMC frame, metres (seed 000, Section 2).
PAPER_OBJECT_POSITION: tuple[float, float, float] = (0.095, 0.0, 0.10)

#: The index finger's inclination of the paper's Figure 4, radians (20 degrees).
FIGURE4_INCLINATION: float = math.radians(20.0)

#: Homogeneous transform from the paper's CMC frame (x distal, y ulnar, z palmar) to the
#: hand frame of :mod:`graspviz.robots` (x distal, y radial, z dorsal): a half turn about x.
T_PAPER_TO_HAND: np.ndarray = np.diag([1.0, -1.0, -1.0, 1.0])

#: Largest axis inclination the optimiser explores, rad (45 degrees), see the module notes.
ALPHA_MAX: float = math.radians(45.0)

#: Default starting inclination of the optimiser, rad (-22.5 degrees).
DEFAULT_ALPHA0: float = -ALPHA_MAX / 2

#: Slope of the penalty outside ``|alpha| <= alpha_max``, m/rad.
ALPHA_PENALTY: float = 1.0


def _table1_from_hand_file() -> dict[str, Any]:
    """Table 1's numbers as ``robots/humanlike_hand.json`` holds them, keyed by field of
    :class:`HandParams` (metres, radians; MCP ``(x, y)`` in the paper's CMC frame)."""
    hand = load_params()
    fingers = [hand["fingers"][name] for name in FINGERS]

    def same_for_every_finger(key: str) -> tuple[float, ...]:
        values = {tuple(float(v) for v in finger[key]) for finger in fingers}
        if len(values) != 1:
            raise ValueError(f"{PARAMS_FILE}: Table 1 gives the four fingers one set of "
                             f"{key}, the file gives {sorted(values)}")
        return values.pop()

    return {
        "palm_length": max(float(finger["mcp"][0]) for finger in fingers),  # a0
        "link_lengths": same_for_every_finger("lengths"),
        "palm_thickness": float(hand["palm_thickness"]),
        "link_thickness": same_for_every_finger("thickness"),
        # the file's y is radial, the paper's ulnar (0.0 - y: no negative zero)
        "mcp_positions": tuple((float(f["mcp"][0]), 0.0 - float(f["mcp"][1])) for f in fingers),
        "flexion_upper": (math.radians(float(hand["flexion_limit"][1])),) * 3,
    }


_TABLE1 = _table1_from_hand_file()

#: Distal link thickness printed in Table 1 (almost surely a typo), metres.
TABLE1_PRINTED_DISTAL_THICKNESS: float = 0.025
#: Distal link thickness we use by default (``robots/humanlike_hand.json``), metres.
DEFAULT_DISTAL_THICKNESS: float = _TABLE1["link_thickness"][2]


@dataclass(frozen=True)
class HandParams:
    """Geometry of the paper's four-finger hand (seed 000, Table 1), in metres and radians.

    The defaults are Table 1 as ``robots/humanlike_hand.json`` holds it (the numbers quoted
    below; a test checks they agree).

    Parameters
    ----------
    palm_length : float
        ``a0``, CMC-MCP link (palm) length, m. Table 1: 0.075.
    link_lengths : ndarray, shape (3,)
        ``a1, a2, a3``: proximal, medial, distal link lengths, m. Table 1: 0.045, 0.025, 0.023.
    palm_thickness : float
        ``t0``, palm thickness, m. Table 1: 0.025. Joint centres lie on the palm's centre
        plane, so the palmar surface is ``t0/2`` from them.
    link_thickness : ndarray, shape (3,)
        ``t1, t2, t3``: proximal, medial, distal link thickness (diameter of the link's
        capsule), m. Table 1: 0.010, 0.0075 and 0.025 as printed (we default to 0.007).
    mcp_positions : ndarray, shape (4, 2)
        ``(x, y)`` of the index, middle, ring, little MCP joints in the paper's CMC frame
        (x distal, y ulnar), m. Table 1 gives no lateral spacing: we take the project's
        human-like hand (``robots/humanlike_hand.json``): all at ``x = a0``,
        ``y = -0.025, 0, 0.020, 0.038``.
    flexion_upper : ndarray, shape (3,)
        Upper flexion limits of MCP, PIP, DIP, rad (pi/2 for a human-like hand). The lower
        limits are 0: fingers start straight, in the palm's plane.
    """

    palm_length: float = _TABLE1["palm_length"]
    link_lengths: np.ndarray = field(default_factory=lambda: np.array(_TABLE1["link_lengths"]))
    palm_thickness: float = _TABLE1["palm_thickness"]
    link_thickness: np.ndarray = field(
        default_factory=lambda: np.array(_TABLE1["link_thickness"])
    )
    mcp_positions: np.ndarray = field(default_factory=lambda: np.array(_TABLE1["mcp_positions"]))
    flexion_upper: np.ndarray = field(default_factory=lambda: np.array(_TABLE1["flexion_upper"]))

    def __post_init__(self) -> None:
        for name, shape in (
            ("link_lengths", (3,)),
            ("link_thickness", (3,)),
            ("mcp_positions", (4, 2)),
            ("flexion_upper", (3,)),
        ):
            value = np.array(getattr(self, name), dtype=float)
            if value.shape != shape:
                raise ValueError(f"HandParams.{name} must have shape {shape}, got {value.shape}")
            value.setflags(write=False)
            object.__setattr__(self, name, value)
        for name in ("palm_length", "palm_thickness"):
            value = float(getattr(self, name))
            object.__setattr__(self, name, value)
        for name in (
            "palm_length", "palm_thickness", "link_lengths", "link_thickness", "mcp_positions",
            "flexion_upper",
        ):
            value = np.asarray(getattr(self, name))
            if not np.all(np.isfinite(value)):
                raise ValueError(f"HandParams.{name} must be finite, got {value}")
        for name in ("palm_length", "palm_thickness", "link_lengths", "link_thickness"):
            value = np.asarray(getattr(self, name))
            if np.any(value <= 0):
                raise ValueError(
                    f"HandParams.{name} must be > 0 m, got {value}; allowed range (0, inf)"
                )
        if np.any(self.flexion_upper < 0) or np.any(self.flexion_upper > math.pi):
            raise ValueError(
                f"HandParams.flexion_upper must be in [0, pi] rad, got {self.flexion_upper}"
            )

    @classmethod
    def table1(cls, printed: bool = False) -> HandParams:
        """Table 1 of seed 000.

        Parameters
        ----------
        printed : bool
            ``False`` (default): distal thickness ``t3 = 7 mm`` (our correction of the typo).
            ``True``: ``t3 = 25 mm`` exactly as printed.
        """
        t = list(_TABLE1["link_thickness"])
        t[2] = TABLE1_PRINTED_DISTAL_THICKNESS if printed else DEFAULT_DISTAL_THICKNESS
        return cls(link_thickness=np.array(t))

    def with_distal_thickness(self, thickness: float) -> HandParams:
        """A copy with another distal link thickness ``t3``, m."""
        t = np.array(self.link_thickness)
        t[2] = thickness
        return replace(self, link_thickness=t)


def finger_inclinations(inclination: float | Sequence[float] | np.ndarray) -> np.ndarray:
    """Per-finger inclinations, shape (4,), rad.

    A scalar inclines the index finger only (the paper's Figure 4); a sequence of four gives
    index, middle, ring, little. Positive turns a finger in the palm plane towards the thumb.
    """
    value = np.asarray(inclination, dtype=float)
    if value.ndim == 0:
        out = np.zeros(4)
        out[0] = value
    elif value.shape == (4,):
        out = value.copy()
    else:
        raise ValueError(
            f"inclination must be a float (index finger) or have shape (4,), got {value.shape}"
        )
    if not np.all(np.isfinite(out)) or np.any(np.abs(out) >= math.radians(80)):
        raise ValueError(
            f"inclination must be finite with |inclination| < 80 deg (1.396 rad), got {out} rad"
        )
    return out


def check_radius(radius: float) -> float:
    """The cylinder radius as a finite ``float`` > 0, m (else an ``InputError``, a
    ``ValueError``, naming it)."""
    return check_real("radius", radius, low=0.0, unit="m", low_open=True)

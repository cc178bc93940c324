"""The fixed numbers of seed 000's preshaping problem: Table 1's hand, the frames, the scene.

:class:`HandParams` holds Table 1 of seed 000 (link lengths and thicknesses, palm length
and thickness, in metres; flexion limits in radians). Its numbers are not written here:
they are read from ``robots/humanlike_hand.json`` (:func:`graspviz.humanlike.load_params`),
the parameter file of the human-like hand graspviz builds from the same table, so the
planar model and the 3-D hand cannot drift apart. Beside it: the paper's frame and object
position (Section 2), the inclination of its Figure 4, the range the optimiser gives the
axis inclination ``alpha``, and :func:`finger_inclinations` / :func:`check_radius` /
:func:`check_object_position`, the input checks every part of the model shares.

Frames and the scene (seed 000, Section 2 and Figure 2)
    Everything is expressed in the *paper's CMC frame*: origin at the initial position of the
    CMC joint, ``+x`` distal along the palm, ``+z`` palmar (towards the object), ``+y = z × x``
    (for a right hand that is the ulnar side: index at ``y < 0``, little at ``y > 0``). This is
    the hand frame of :mod:`graspviz.robots` rotated by 180 degrees about ``x``
    (:data:`T_PAPER_TO_HAND`). The object's centre of rotation is fixed at
    ``object_position = (0.095, 0, 0.10)`` m (Section 2: 9.5 cm along ``x``, 10 cm along
    ``z``; its ``y`` is the object's centre-of-mass height, which the CMC ``y`` matches).

Distal thickness: an assumption
    Table 1 prints ``t3 = 25 mm`` for the distal phalanx: as thick as the palm and more than
    three times the medial 7.5 mm, which no finger is. We *assume* a typo and default to
    7 mm (the project's human-like hand, ``robots/humanlike_hand.json``): a value that
    continues the printed decrease 10 -> 7.5 mm. No source gives 7 mm; it is our choice, and
    ``HandParams.table1(printed=True)`` selects the printed value, whose effect the lesson
    shows (with it the index does not get round Table 1's cylinder).

Figure 4's 20 degrees
    The paper inclines the index finger by 20 degrees for its Figure 4, without a sign, and
    its fingers wrap there. Read as the finger turned at its MCP (``inclination``, positive
    towards the thumb), graspviz's exact reading at Table 1's cylinder gives, for +20
    degrees, an optimum (x = 14.5 mm, alpha = -34.5 degrees) at which the index sweeps only
    79 degrees round the cylinder and does not wrap; for -20 degrees the optimum (23.7 mm,
    +31.9 degrees) wraps every finger. So :data:`FIGURE4_INCLINATION` is -20 degrees.
    Read as the index's CMC-MCP link turned at the CMC (``mcp_inclination``, which carries
    the MCP and the finger with it), +20 degrees wraps every finger and -20 does not:
    :data:`FIGURE4_MCP_INCLINATION`. The paper reading (``model="paper"``) projects an
    inclined finger by ``cos(inclination)`` alone, so there the sign makes no difference.
    A test checks these figures.

The range of ``alpha``
    ``alpha`` and ``alpha +- 180`` degrees give the same axis line, so the optimiser searches
    ``|alpha| <= 89.5`` degrees (:data:`ALPHA_DOMAIN`), the whole range short of an axis
    along the fingers (at 90 degrees, where the exact reading has no wrap). No other bound
    is applied by default. graspviz used to keep ``|alpha| <= 45`` degrees
    (:data:`ALPHA_MAX`) on the claim that Eq. 1 keeps falling as the fingers turn along the
    axis; that is false (at 25.5 mm the best value over ``x`` rises from 0.4165 m at about
    33 degrees to 0.457 m at 89.5 degrees), and for radii up to about 22.5 mm the bound cut
    off the true minima near 55 degrees. ``alpha_max`` still sets a bound when a caller asks
    for one, by a linear penalty of :data:`ALPHA_PENALTY` outside (Nelder-Mead stays
    unconstrained as ``fminsearch``); a result on it says so (``on_bound``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from graspviz._checks import check_real
from graspviz.errors import InputError
from graspviz.humanlike import FINGERS, PARAMS_FILE, load_params

__all__ = [
    "ALPHA_DOMAIN",
    "ALPHA_MAX",
    "ALPHA_PENALTY",
    "DEFAULT_ALPHA0",
    "DEFAULT_DISTAL_THICKNESS",
    "FIGURE4_INCLINATION",
    "FIGURE4_MCP_INCLINATION",
    "FINGER_NAMES",
    "HandParams",
    "INCLINATION_LIMIT",
    "PAPER_OBJECT_POSITION",
    "RADIUS_MAX",
    "TABLE1_PRINTED_DISTAL_THICKNESS",
    "T_PAPER_TO_HAND",
    "check_object_position",
    "check_radius",
    "finger_inclinations",
]

#: Finger order of the paper's index ``i = 1..4`` (the human-like hand's four fingers).
FINGER_NAMES: tuple[str, ...] = FINGERS

#: Object centre of rotation in the paper's CMC frame, metres (seed 000, Section 2).
PAPER_OBJECT_POSITION: tuple[float, float, float] = (0.095, 0.0, 0.10)

#: The index finger's inclination at its MCP in the paper's Figure 4, rad: -20 degrees
#: (away from the thumb). The paper gives 20 degrees and no sign; Figure 4's fingers wrap,
#: and in graspviz's exact reading only -20 degrees gives an optimum at which every finger
#: wraps (+20: the index sweeps 79 degrees round the cylinder, short of its side); see the
#: module notes.
FIGURE4_INCLINATION: float = math.radians(-20.0)

#: The same 20 degrees read as the index's CMC-MCP link inclined at the CMC (the paper's
#: "MCP joints inclined with respect to the wrist CMC joint"), rad: +20 degrees, the sign at
#: which every finger wraps at the optimum (-20: the index and little finger do not).
FIGURE4_MCP_INCLINATION: float = math.radians(20.0)

#: Largest ``|inclination|`` of a finger or a CMC-MCP link, rad (80 degrees, excluded).
INCLINATION_LIMIT: float = math.radians(80.0)

#: Largest cylinder radius the preshape accepts at all, m (a table-top object; the hand
#: wraps far less, see :func:`graspviz.preshape.largest_wrappable_radius`).
RADIUS_MAX: float = 1.0

#: Homogeneous transform from the paper's CMC frame (x distal, y ulnar, z palmar) to the
#: hand frame of :mod:`graspviz.robots` (x distal, y radial, z dorsal): a half turn about x.
T_PAPER_TO_HAND: np.ndarray = np.diag([1.0, -1.0, -1.0, 1.0])

#: The ``|alpha|`` bound graspviz used to apply by default, rad (45 degrees). Not applied
#: unless passed as ``alpha_max`` (see the module notes).
ALPHA_MAX: float = math.radians(45.0)

#: The whole range of ``alpha`` the optimiser searches by default, rad (89.5 degrees).
ALPHA_DOMAIN: float = math.radians(89.5)

#: Starting inclination of a single Nelder-Mead run in the alpha < 0 half, rad (-22.5
#: degrees; the two-basin search starts from a grid instead).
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
        capsule), m. Table 1: 0.010, 0.0075 and 0.025 as printed (we assume a typo and
        default to 0.007, see the module notes).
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
            ``False`` (default): distal thickness ``t3 = 7 mm`` (our assumption of a typo).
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


def finger_inclinations(inclination: float | Sequence[float] | np.ndarray,
                        name: str = "inclination") -> np.ndarray:
    """Per-finger inclinations, shape (4,), rad.

    A scalar inclines the index finger only (the paper's Figure 4); a sequence of four gives
    index, middle, ring, little. Positive turns a finger in the palm plane towards the thumb.
    Each must be finite with ``|value| < 80`` degrees; ``name`` goes into the message.
    """
    if isinstance(inclination, bool | np.bool_) or isinstance(inclination, str):
        raise InputError(f"{name} must be a float or 4 floats, rad, got {inclination!r}",
                         name, inclination)
    try:
        value = np.asarray(inclination, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a float or 4 floats, rad, got {inclination!r}",
                         name, inclination) from None
    if value.ndim == 0:
        out = np.zeros(4)
        out[0] = value
    elif value.shape == (4,):
        out = value.copy()
    else:
        raise InputError(
            f"{name} must be a float (index finger) or have shape (4,), got {value.shape}",
            name, inclination,
        )
    if not np.all(np.isfinite(out)) or np.any(np.abs(out) >= INCLINATION_LIMIT):
        raise InputError(
            f"{name} must be finite with |{name}| < 80 deg (1.396 rad) for every finger, "
            f"got {np.round(np.degrees(out), 3).tolist()} deg",
            name, inclination,
        )
    return out


def check_object_position(position: Sequence[float]) -> tuple[float, float, float]:
    """The object's centre of rotation as 3 finite floats, m (else an ``InputError``)."""
    try:
        p = np.asarray(position, dtype=float)
    except (TypeError, ValueError):
        p = np.array([np.nan])
    if p.shape != (3,) or not np.all(np.isfinite(p)) or np.any(np.abs(p) > 10.0):
        raise InputError(f"object_position must be 3 finite numbers within 10 m, got "
                         f"{position!r}", "object_position", position)
    return float(p[0]), float(p[1]), float(p[2])


def check_radius(radius: float, name: str = "radius") -> float:
    """The cylinder radius as a finite ``float`` in ``(0, RADIUS_MAX]``, m (else an
    ``InputError``, a ``ValueError``, naming it)."""
    return check_real(name, radius, low=0.0, high=RADIUS_MAX, unit="m", low_open=True)

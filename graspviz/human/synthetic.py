"""Labelled **synthetic** reach-to-grasp recordings of the paper's experiment (seed 002,
Sec. IV-A), since no human recordings can be fetched here.

:func:`synthetic_recordings` generates, for the paper's cylinder (6.3 cm diameter, 12.2 cm
high) or box (8.4 x 5.2 x 15.4 cm, its long side along ``x``), ``n_participants`` x
``n_trials`` recordings at 240 Hz of a right hand reaching 30 cm along ``y`` from a start
knob at the origin and grasping the object "from the side": the palm at the object's
``+x`` side, the thumb on the near side (``-y``), the fingers on the far side, then
lifting it. Every recording's ``source`` names the generator, its arguments and seed, the
participant and the trial.

The model (graspviz's, documented so that a lesson can say what is made up):

* **Participants** differ in where they hold the object. The **height** has no
  preference built in: each participant's index-finger height is drawn uniformly over
  every height at which the whole hand fits on the object's side, from the little finger's
  pad :data:`EDGE_MARGIN` (10 mm) above the bottom edge (the table) to the index finger's
  pad 10 mm below the top edge (:func:`grasp_height_range`). The index finger is the
  highest finger and the hand spans 5-6 cm, so on the cylinder (12.2 cm high) the index
  sits anywhere from 0-12 mm above the centre of mass to 51 mm above it, on the box
  (15.4 cm) from 4-16 mm below it to 67 mm above; the five fingertips' mean height falls
  about 2.5 cm below the index. Nothing else pulls a participant up or down. Finger
  spacing 17-21 mm, the thumb 5-20 mm below the index, how far the fingers and thumb
  reach around. Participants 1 and 3 put the
  little finger on the box's short side (``x = +4.2 cm``), as the paper's lower-row
  participant did; the others keep all fingers on the long side. Trials vary by a few
  millimetres around a participant's choice (the paper: "quite consistent"); a trial that
  would put a pad closer than :data:`PAD_RADIUS` (7 mm) to an edge is shifted up or down
  to stay on the side.
* **Transport**: the wrist follows a minimum-jerk path (Flash and Hogan) from behind the
  knob to its grasp position in 0.85-1.15 s, starting 0.3 s into the recording, and rests
  40 ms. Each fingertip is carried to a via point beside the object, 2.5-3.5 cm off its
  contact round the object's axis on the palm's side (minimum jerk, the hand opening on
  the way: an aperture bump of 1.5-3 cm, largest at half the movement time; humans peak
  at 60-80 %).
* **Contact**: from 0.25 s before the wrist stops, the fingers close round the object to
  their contacts with the time law ``4 u^3 - 3 u^4``, which ends with a constant
  deceleration; all five touch at the same frame, 40 ms after the wrist stops, and the
  hand then lifts the object with 8 m/s^2 upwards. So each finger has a sharp speed
  minimum at its contact frame. (Real fingers rest on the object for some 100 ms while
  the grip force builds; there the minimum is flatter.) Where a finger's closing arc would
  take its pad into the object (round a box's vertical edges), the finger slides round
  the surface at its marker's offset instead, so no pad is inside the object before
  contact. Fingers resting on the table at the start keep their markers 12 mm above it.
  In one trial out of ten the little finger stays 12 mm off the object (not touching).
* **Markers** sit on the nails, 7-10 mm (little to thumb) off the pads along the surface
  normal, with white noise of 0.8 mm RMS of the 3-D position (0.46 mm per coordinate;
  the paper's Polhemus Liberty has a static accuracy of 0.8 mm RMS, here read as the
  3-D error and modelled as noise).

The ground truth (contact frames, contact points, which fingers touch) is in each
recording's ``truth`` (:class:`graspviz.human.ContactTruth`).
"""

from __future__ import annotations

import math

import numpy as np

from .._checks import check_int
from ..contact import project_to_surface
from ..errors import InputError
from ..objects import Box, Cylinder
from .recording import RATE, ContactTruth, Recording

__all__ = ["EDGE_MARGIN", "MARKER_NOISE", "MARKER_OFFSETS", "PAD_RADIUS", "PAPER_OBJECTS",
           "SHORT_SIDE_PARTICIPANTS", "grasp_height_range", "paper_object",
           "synthetic_recordings"]

#: The paper's two objects (Sec. IV-A), metres.
PAPER_OBJECTS = {
    "cylinder": dict(radius=0.0315, height=0.122),
    "box": dict(size_x=0.084, size_y=0.052, size_z=0.154),
}
#: Marker noise, m RMS of the 3-D position error (0.8 mm / sqrt(3) per coordinate).
MARKER_NOISE = 0.0008
#: Nail marker to finger pad, m (thumb, index, middle, ring, little).
MARKER_OFFSETS = np.array([0.010, 0.009, 0.009, 0.008, 0.007])
#: A participant's preferred pads stay this far from the side's top and bottom edges, m.
EDGE_MARGIN = 0.010
#: No trial's pad comes closer than this to an edge (half a fingertip pad's width), m.
PAD_RADIUS = 0.007
#: Participants who put the little finger on the box's short side.
SHORT_SIDE_PARTICIPANTS = (1, 3)
#: Reach distance along y (object centre of mass from the start knob), m.
REACH = 0.30
#: The lift's acceleration, m/s^2.
LIFT_ACCELERATION = 8.0
#: The fingers start closing round the object this long before the wrist stops, s.
CLOSE_LEAD = 0.25
#: Wrist rest between its stop and the contacts, s; lift duration recorded, s.
REST = 0.04
LIFT_TIME = 0.3


def paper_object(kind: str):
    """The paper's cylinder or box as a :class:`graspviz.objects.Shape` (object frame)."""
    if kind == "cylinder":
        return Cylinder(**PAPER_OBJECTS["cylinder"])
    if kind == "box":
        return Box(**PAPER_OBJECTS["box"])
    raise InputError(f"the paper's objects are 'cylinder' and 'box', got {kind!r}", "obj", kind)


def _half_height(obj) -> float:
    return obj.height / 2 if hasattr(obj, "height") else obj.size_z / 2


def grasp_height_range(obj, spacing: float) -> tuple[float, float]:
    """The index-finger heights ``(low, high)`` (m, object frame: 0 at the centre of mass,
    ``z`` up) at which a side grasp with fingers ``spacing`` m apart fits on ``obj``'s side:
    the little finger, ``3 spacing`` below the index, at least :data:`EDGE_MARGIN` above the
    bottom, the index at least that below the top. The synthetic participants' preferred
    heights are drawn uniformly from it (the module docstring)."""
    top = _half_height(obj)
    low, high = -top + EDGE_MARGIN + 3.0 * spacing, top - EDGE_MARGIN
    if low > high:
        raise InputError(f"a hand with {1000 * spacing:.1f} mm finger spacing does not fit on "
                         f"a side {2000 * top:.0f} mm high", "spacing", spacing)
    return low, high


def _minimum_jerk(s: np.ndarray) -> np.ndarray:
    s = np.clip(s, 0.0, 1.0)
    return s ** 3 * (10.0 - 15.0 * s + 6.0 * s ** 2)


def _participant(rng: np.random.Generator, kind: str, index: int) -> dict:
    return {
        "height": rng.uniform(0.0, 1.0),            # index height, fraction of its range
        "spacing": rng.uniform(0.017, 0.021),       # m between neighbouring fingers
        "thumb_drop": rng.uniform(0.005, 0.02),     # m the thumb sits below the index
        "reach": rng.uniform(0.0, 1.0),             # how far the fingers reach round
        "thumb_reach": rng.uniform(0.0, 1.0),
        "short_side": kind == "box" and index in SHORT_SIDE_PARTICIPANTS,
    }


def _contacts(obj, kind: str, pref: dict, rng: np.random.Generator
              ) -> tuple[np.ndarray, np.ndarray]:
    """Contact points and outward normals ``(5, 3)`` in the object frame for one trial."""
    jitter = lambda s: rng.normal(0.0, s)  # noqa: E731 - a short local helper
    top = _half_height(obj)
    low, high = grasp_height_range(obj, pref["spacing"])
    z_index = low + pref["height"] * (high - low) + jitter(0.003)
    spacing = pref["spacing"] + jitter(0.0008)
    z = np.array([z_index - pref["thumb_drop"] + jitter(0.003), z_index,
                  z_index - spacing, z_index - 2 * spacing, z_index - 3 * spacing])
    # keep every pad on the side: shift the whole hand off an edge it would overhang
    z += max(0.0, -top + PAD_RADIUS - z.min()) - max(0.0, z.max() - (top - PAD_RADIUS))
    points, normals = np.zeros((5, 3)), np.zeros((5, 3))
    if kind == "cylinder":
        R = obj.radius
        phi_f = math.radians(100 + 25 * pref["reach"]) + jitter(math.radians(3))
        phi = np.array([-math.radians(95 + 25 * pref["thumb_reach"]) + jitter(math.radians(3)),
                        phi_f + math.radians(6), phi_f, phi_f - math.radians(6),
                        phi_f - math.radians(12)])
        normals[:, 0], normals[:, 1] = np.cos(phi), np.sin(phi)
        points[:, :2] = R * normals[:, :2]
        points[:, 2] = z
        return points, normals
    hx, hy = obj.size_x / 2, obj.size_y / 2
    x_f = -0.02 + 0.035 * pref["reach"] + jitter(0.002)
    x = np.array([-0.005 + 0.02 * pref["thumb_reach"] + jitter(0.002),
                  x_f - 0.004, x_f, x_f + 0.004, x_f + 0.008])
    x = np.clip(x, -hx + 0.006, hx - 0.006)
    points[:, 0], points[:, 2] = x, z
    points[0, 1], normals[0, 1] = -hy, -1.0                 # thumb on the near long side
    points[1:, 1], normals[1:, 1] = hy, 1.0                 # fingers on the far long side
    if pref["short_side"]:
        points[4] = [hx, hy - 0.012 + jitter(0.002), z[4]]  # little finger on the short side
        normals[4] = [1.0, 0.0, 0.0]
    return points, normals


def _close_path(final: np.ndarray, u: np.ndarray, clearance: float) -> np.ndarray:
    """Marker positions ``(T, 3)`` (object frame) along a finger's closing path at path
    fractions ``u (T,)``: round the object's ``z`` axis from a via point on the palm's side
    (``+x``), ``clearance`` metres farther out, to ``final (3,)``."""
    phi_f = math.atan2(final[1], final[0])
    r_f = math.hypot(final[0], final[1])
    phi_v = phi_f if abs(phi_f) < math.radians(30) else math.copysign(math.radians(25), phi_f)
    phi = phi_v + (phi_f - phi_v) * u
    r = r_f + clearance * (1.0 - u)
    return np.column_stack([r * np.cos(phi), r * np.sin(phi), np.full_like(u, final[2])])


def _late_peak(u: np.ndarray) -> np.ndarray:
    """Time law ``4 u^3 - 3 u^4``: starts gently, stops with a constant deceleration."""
    u = np.clip(u, 0.0, 1.0)
    return 4.0 * u ** 3 - 3.0 * u ** 4


def _one(obj, kind: str, pref: dict, rng: np.random.Generator, source: str,
         participant: int, trial: int) -> Recording:
    height = obj.height if kind == "cylinder" else obj.size_z
    T_obj = np.eye(4)
    T_obj[:3, 3] = [0.0, REACH, height / 2]
    p_obj = T_obj[:3, 3]                                   # a pure translation
    contacts, normals = _contacts(obj, kind, pref, rng)
    touching = np.ones(5, dtype=bool)
    hover = np.zeros(5)
    if rng.uniform() < 0.1:
        touching[4] = False
        hover[4] = 0.012
    marker_final = contacts + (MARKER_OFFSETS + hover)[:, None] * normals   # object frame
    half_x = obj.radius if kind == "cylinder" else obj.size_x / 2
    # the wrist behind the palm, which faces the object's +x side
    wrist_final = p_obj + np.array([half_x + 0.055, -0.005, contacts[:, 2].mean() - 0.015])
    wrist_start = np.array([0.03, -0.07, 0.05]) + rng.normal(0.0, 0.005, 3)
    tips_start = wrist_start + np.array([[-0.03, 0.06, -0.03], [-0.02, 0.075, -0.03],
                                         [-0.005, 0.08, -0.035], [0.01, 0.075, -0.04],
                                         [0.022, 0.065, -0.045]])
    tips_start[0] = tips_start[1] = [0.0, 0.0, 0.012]      # thumb and index on the knob
    tips_start[2:, 2] = np.maximum(tips_start[2:, 2], 0.012)  # the others rest on the table
    t0 = 0.3
    T_move = rng.uniform(0.85, 1.15)
    end_frame = int(round((t0 + T_move) * RATE))
    contact_frame = end_frame + int(round(REST * RATE))
    t_end, t_c = end_frame / RATE, contact_frame / RATE
    n = contact_frame + int(round(LIFT_TIME * RATE)) + 1
    t = np.arange(n) / RATE
    s = np.clip((t - t0) / (t_end - t0), 0.0, 1.0)
    wrist = wrist_start + (wrist_final - wrist_start) * _minimum_jerk(s)[:, None]
    # fingers: carried to a via point beside the object (minimum jerk, hand opening on the
    # way), then closing round it from CLOSE_LEAD before the wrist stops until contact
    clearance = rng.uniform(0.025, 0.035)
    u = (t - (t_end - CLOSE_LEAD)) / (t_c - (t_end - CLOSE_LEAD))
    law = _late_peak(u)
    bump = (4.0 * s * (1.0 - s)) ** 2
    aperture = rng.uniform(0.015, 0.03)
    tips = np.empty((n, 5, 3))
    for i in range(5):
        path = _close_path(marker_final[i], law, clearance) + p_obj          # (n, 3)
        via = path[0]
        outward = np.array([via[0] - p_obj[0], via[1] - p_obj[1], 0.0])
        outward /= np.linalg.norm(outward)
        tips[:, i] = (tips_start[i] + (via - tips_start[i]) * _minimum_jerk(s)[:, None]
                      + aperture * bump[:, None] * outward + (path - via))
        # no pad inside the object before contact: where the closing arc would cut into it
        # (a box's edges), the finger slides round it at its marker's offset
        local = tips[:contact_frame + 1, i] - p_obj
        inside = obj.signed_distance(local) < MARKER_OFFSETS[i]
        if inside.any():
            surface, outward_n = project_to_surface(obj, local[inside])
            tips[:contact_frame + 1, i][inside] = surface + MARKER_OFFSETS[i] * outward_n + p_obj
    tau = np.clip(t - t_c, 0.0, None)
    t1 = 0.06
    lift = np.where(tau < t1, 0.5 * LIFT_ACCELERATION * tau ** 2,
                    0.5 * LIFT_ACCELERATION * t1 ** 2 + LIFT_ACCELERATION * t1 * (tau - t1))
    wrist = wrist + lift[:, None] * np.array([0.0, 0.0, 1.0])
    tips = tips + lift[:, None, None] * np.array([0.0, 0.0, 1.0])
    sigma = MARKER_NOISE / math.sqrt(3.0)
    wrist = wrist + rng.normal(0.0, sigma, wrist.shape)
    tips = tips + rng.normal(0.0, sigma, tips.shape)
    truth = ContactTruth(contact_frames=np.full(5, contact_frame), contacts=contacts,
                         touching=touching, transport_end_frame=end_frame)
    return Recording(wrist=wrist, fingertips=tips, obj=obj, T_object_to_world=T_obj,
                     rate=RATE, marker_offsets=MARKER_OFFSETS.copy(), source=source,
                     participant=participant, trial=trial, truth=truth)


def synthetic_recordings(obj: str = "cylinder", n_participants: int = 5, n_trials: int = 10,
                         seed: int = 0) -> list[Recording]:
    """Labelled synthetic recordings of the paper's experiment (see the module docstring).

    Parameters
    ----------
    obj : {"cylinder", "box"}
        The paper's object to grasp.
    n_participants, n_trials : int
        Five participants and ten trials each in the paper.
    seed : int
        Everything is drawn from ``numpy.random.default_rng([seed, object, participant])``.

    Returns
    -------
    list of Recording
        Participant-major order; each ``source`` reads ``"synthetic: graspviz.human.
        synthetic_recordings('box', n_participants=5, n_trials=10, seed=0), participant 1,
        trial 3"``.
    """
    if not isinstance(obj, str) or obj not in PAPER_OBJECTS:
        raise InputError(f"obj must be one of the paper's objects {list(PAPER_OBJECTS)}, got "
                         f"{obj!r}", "obj", obj)
    n_participants = check_int("n_participants", n_participants, 1, 100)
    n_trials = check_int("n_trials", n_trials, 1, 1000)
    seed = check_int("seed", seed, 0, None)
    shape = paper_object(obj)
    kind_id = list(PAPER_OBJECTS).index(obj)
    call = (f"graspviz.human.synthetic_recordings({obj!r}, n_participants={n_participants}, "
            f"n_trials={n_trials}, seed={seed})")
    out = []
    for p in range(n_participants):
        rng = np.random.default_rng([seed, kind_id, p])
        pref = _participant(rng, obj, p)
        for k in range(n_trials):
            out.append(_one(shape, obj, pref, rng, f"synthetic: {call}, participant {p}, "
                            f"trial {k}", p, k))
    return out

"""Lesson 01 (*meet the hands*): the human-like hand's index fingertip by hand.

The checker compares the student's ``(x, y, z)`` with Pinocchio's forward kinematics. A
wrong answer gets a hint that names the mistake it shows: the answer is matched against
what each usual mistake (and each pair of them) would give: millimetres for metres,
degrees fed to ``cos``, angles not summed along the chain, ``a0`` or the MCP's ``y``
left out, the sign of ``z``, ``sin`` and ``cos`` swapped, a phalanx left out. Otherwise
it says which of ``x``, ``y``, ``z`` are right and by how much the others are off.
"""

from __future__ import annotations

import itertools

import numpy as np

from .. import robots
from .result import ExerciseResult, not_answered

#: The index finger's joint angles (radians) for the exercise.
MEET_THE_HANDS_ANGLES = {"index_mcp": np.radians(30.0), "index_pip": np.radians(45.0),
                         "index_dip": np.radians(20.0)}

#: The worked solution, shown only when the student asks (the lesson does not run it).
MEET_THE_HANDS_SOLUTION = """\
import numpy as np
angles = np.cumsum(np.radians([30, 45, 20]))   # each phalanx's angle: 30, 75, 95 degrees
a = np.array([0.045, 0.025, 0.023])            # phalanges (m), Table 1
x = 0.075 + a @ np.cos(angles)                 # the MCP sits at x = a0 = 75 mm
y = 0.025                                      # flexion keeps the finger in its plane
z = -(a @ np.sin(angles))                      # the palm faces -z: flexion curls to -z
solution = np.array([x, y, z])
print(check_meet_the_hands(solution))"""

#: Table 1 (seed 000): the palm length a0 and the index finger's phalanges (m), and the
#: index MCP's offset towards the thumb (m).
_A0, _LINKS, _Y0 = 0.075, (0.045, 0.025, 0.023), 0.025


def _planar(angles_deg=(30.0, 45.0, 20.0), links=_LINKS, a0=_A0, y0=_Y0, cumulative=True,
            radians=True, swap=False, z_sign=-1.0, scale=1.0) -> np.ndarray:
    """The planar chain's fingertip with some of the usual mistakes switched on."""
    ang = np.asarray(angles_deg, dtype=float)[:len(links)]
    ang = np.radians(ang) if radians else ang
    ang = np.cumsum(ang) if cumulative else ang
    a = np.asarray(links, dtype=float)
    along, across = a @ np.cos(ang), a @ np.sin(ang)
    if swap:
        along, across = across, along
    return scale * np.array([a0 + along, y0, z_sign * across])


#: name -> (what the hint says, the keyword arguments of _planar that make the mistake)
_MISTAKES: dict[str, tuple[str, dict]] = {
    "mm": ("your numbers are millimetres, but graspviz works in metres (divide by 1000)",
           {"scale": 1000.0}),
    "degrees": ("cos and sin take radians: convert the angles with np.radians first",
                {"radians": False}),
    "not summed": ("angles add up along the chain: the middle phalanx points at 30 + 45 = "
                   "75 degrees and the distal one at 95, not at their own joint angles",
                   {"cumulative": False}),
    "no a0": ("x starts at the index MCP, which sits a0 = 75 mm in front of the palm's "
              "origin: add a0", {"a0": 0.0}),
    "no y": ("y is not 0: the index MCP sits 25 mm towards the thumb (+y), and flexion "
             "keeps the finger in that plane", {"y0": 0.0}),
    "z sign": ("check the sign of z: the palm faces -z, so flexion curls the finger "
               "towards -z", {"z_sign": 1.0}),
    "swap": ("x takes the cosines and z the sines of the summed angles (they are swapped)",
             {"swap": True}),
    "two links": ("include all three phalanges (45, 25 and 23 mm): the distal one is "
                  "missing", {"links": _LINKS[:2]}),
}


def _diagnose(a: np.ndarray, tol: float) -> list[str]:
    """The mistakes (one or two at once) whose answer ``a`` reproduces, as hint lines."""
    for size in (1, 2):
        for combo in itertools.combinations(_MISTAKES, size):
            kwargs: dict = {}
            for name in combo:
                kwargs.update(_MISTAKES[name][1])
            guess = _planar(**kwargs)
            scale = kwargs.get("scale", 1.0)
            if np.linalg.norm(a - guess) <= tol * scale:
                return [_MISTAKES[name][0] for name in combo]
    return []


def _components(a: np.ndarray, truth: np.ndarray, tol: float) -> str:
    right = [n for n, u, v in zip("xyz", a, truth, strict=True) if abs(u - v) <= tol]
    wrong = [f"{n} is off by {1000 * abs(u - v):.1f} mm"
             for n, u, v in zip("xyz", a, truth, strict=True) if abs(u - v) > tol]
    head = f"{' and '.join(right)} {'is' if len(right) == 1 else 'are'} right; " if right else ""
    return head + "; ".join(wrong) + "."


def check_meet_the_hands(answer, tolerance: float = 0.5e-3) -> ExerciseResult:
    """The human-like hand's index fingertip, in the palm frame (metres).

    The index finger's MCP, PIP and DIP are flexed by 30, 45 and 20 degrees (all other
    joints at 0). ``answer`` is the fingertip position ``(3,)`` in metres; each coordinate
    must be within ``tolerance`` (default 0.5 mm, so an answer rounded to the millimetre
    passes) of Pinocchio's forward kinematics. Never raises: any answer gets a result
    with a hint.
    """
    if answer is None:
        return not_answered("compute the fingertip position (x, y, z) in metres")
    try:
        a = np.asarray(answer, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        a = np.empty(0)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        shown = repr(answer)
        shown = shown if len(shown) <= 60 else shown[:57] + "..."
        return ExerciseResult(False, f"Not yet: the answer must be three finite numbers "
                                     f"(x, y, z) in metres, e.g. np.array([0.1, 0.02, -0.05]); "
                                     f"got {shown}")
    truth = index_fingertip()
    error = float(np.linalg.norm(a - truth))
    if float(np.max(np.abs(a - truth))) <= tolerance:
        return ExerciseResult(True, f"Correct: your fingertip is {1000 * error:.2f} mm from "
                                    f"Pinocchio's.", value=truth)
    found = _diagnose(a, max(tolerance, 1e-3))
    lead = "The likely mistake: " if len(found) == 1 else "The likely mistakes: "
    hint = (lead + "; and ".join(found) + ".") if found else (
        _components(a, truth, tolerance) + " Compare each term with x = a0 + sum a_i cos"
        "(theta_1 + ... + theta_i), z = -sum a_i sin(...).")
    return ExerciseResult(False, f"Not yet: your answer is {1000 * error:.1f} mm away. {hint}",
                          details=tuple(f"fix: {h}" for h in found), value=truth)


def index_fingertip() -> np.ndarray:
    """Pinocchio's index fingertip ``(3,)`` (m, palm frame) at the exercise's angles."""
    hand = robots.load_hand("humanlike")
    q = np.zeros(hand.nq)
    for joint, angle in MEET_THE_HANDS_ANGLES.items():
        q[hand.q_index(joint)] = angle
    return hand.fingertips(q)[hand.finger_names.index("index")]


def mistaken_answers() -> dict[str, np.ndarray]:
    """The answer each single mistake the checker recognises gives, by name (m; mm for
    ``"mm"``)."""
    return {name: _planar(**kwargs) for name, (_hint, kwargs) in _MISTAKES.items()}


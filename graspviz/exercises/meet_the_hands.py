"""Lesson 01 (*meet the hands*): the human-like hand's index fingertip by hand."""

from __future__ import annotations

import numpy as np

from .. import robots
from .result import ExerciseResult, not_answered

#: The index finger's joint angles (radians) for the exercise.
MEET_THE_HANDS_ANGLES = {"index_mcp": np.radians(30.0), "index_pip": np.radians(45.0),
                         "index_dip": np.radians(20.0)}


def check_meet_the_hands(answer, tolerance: float = 0.5e-3) -> ExerciseResult:
    """The human-like hand's index fingertip, in the palm frame (metres).

    The index finger's MCP, PIP and DIP are flexed by 30, 45 and 20 degrees (all other
    joints at 0). ``answer`` is the fingertip position ``(3,)`` in metres; it must be
    within ``tolerance`` (default 0.5 mm) of Pinocchio's forward kinematics.
    """
    if answer is None:
        return not_answered("compute the fingertip position (x, y, z) in metres")
    try:
        a = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        a = np.empty(0)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        return ExerciseResult(False, f"Not yet: the answer must be three finite numbers "
                                     f"(x, y, z) in metres, got {answer!r}")
    hand = robots.load_hand("humanlike")
    q = np.zeros(hand.nq)
    for joint, angle in MEET_THE_HANDS_ANGLES.items():
        q[hand.q_index(joint)] = angle
    truth = hand.fingertips(q)[hand.finger_names.index("index")]
    error = float(np.linalg.norm(a - truth))
    if error <= tolerance:
        return ExerciseResult(True, f"Correct: your fingertip is {1000 * error:.2f} mm from "
                                    f"Pinocchio's.")
    if abs(a[2] - truth[2]) > tolerance and abs(a[2] + truth[2]) < tolerance:
        hint = " Check the sign of z: the palm faces -z, so flexion curls towards -z."
    elif error > 0.05:
        hint = " Did you use metres (not millimetres) and add the palm length a0?"
    elif abs(a[1] - truth[1]) > tolerance:
        hint = " The index finger's MCP sits 25 mm towards the thumb (+y)."
    else:
        hint = " Angles add up along the chain: the distal link points at 30+45+20 degrees."
    return ExerciseResult(False, f"Not yet: your answer is {1000 * error:.1f} mm away.{hint}")

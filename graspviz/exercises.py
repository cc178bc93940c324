"""Checks for the lessons' exercises: a student's answer against the engine's.

Each ``check_*`` function returns a short message. A correct answer gets a message
starting with "Correct"; a wrong one raises :class:`ExerciseError` with a hint; an
answer left as ``None`` gets "not answered yet" (so a lesson runs top to bottom before
the student has written anything).
"""

from __future__ import annotations

import numpy as np

from . import robots


class ExerciseError(AssertionError):
    """The answer is wrong; the message says how and gives a hint."""


#: Lesson 01: the index finger's joint angles (radians) for the exercise.
MEET_THE_HANDS_ANGLES = {"index_mcp": np.radians(30.0), "index_pip": np.radians(45.0),
                         "index_dip": np.radians(20.0)}


def check_meet_the_hands(answer, tolerance: float = 0.5e-3) -> str:
    """Lesson 01: the human-like hand's index fingertip, in the palm frame (metres).

    The index finger's MCP, PIP and DIP are flexed by 30, 45 and 20 degrees (all other
    joints at 0). ``answer`` is the fingertip position ``(3,)`` in metres; it must be
    within ``tolerance`` (default 0.5 mm) of Pinocchio's forward kinematics.
    """
    if answer is None:
        return "not answered yet: compute the fingertip position (x, y, z) in metres"
    a = np.asarray(answer, dtype=float)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise ExerciseError(f"the answer must be three finite numbers (x, y, z) in metres, "
                            f"got {answer!r}")
    hand = robots.load_hand("humanlike")
    q = np.zeros(hand.nq)
    for joint, angle in MEET_THE_HANDS_ANGLES.items():
        q[hand.q_index(joint)] = angle
    truth = hand.fingertips(q)[hand.finger_names.index("index")]
    error = float(np.linalg.norm(a - truth))
    if error <= tolerance:
        return f"Correct: your fingertip is {1000 * error:.2f} mm from Pinocchio's."
    if abs(a[2] - truth[2]) > tolerance and abs(a[2] + truth[2]) < tolerance:
        hint = " Check the sign of z: the palm faces -z, so flexion curls towards -z."
    elif error > 0.05:
        hint = " Did you use metres (not millimetres) and add the palm length a0?"
    elif abs(a[1] - truth[1]) > tolerance:
        hint = " The index finger's MCP sits 25 mm towards the thumb (+y)."
    else:
        hint = " Angles add up along the chain: the distal link points at 30+45+20 degrees."
    raise ExerciseError(f"not yet: your answer is {1000 * error:.1f} mm away.{hint}")

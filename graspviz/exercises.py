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


#: Lesson 02: radii (metres) over which the trend of the optimal tilt is judged.
PRESHAPE_TREND_RADII = (0.025, 0.035, 0.045)


def preshape_trend(radii: tuple[float, ...] = PRESHAPE_TREND_RADII) -> tuple[str, list[float]]:
    """How the optimal tilt ``|alpha|`` (rad) of seed 000's model changes as the radius grows.

    Returns ``("grows" | "shrinks" | "stays", [|alpha| for each radius])``; "stays" means
    it changes by less than 1 degree over the whole range. ``|alpha|`` rather than ``x``:
    Eq. 1 has two nearly mirror-image minima (alpha < 0, the human diagonal, and alpha > 0)
    whose ``x`` trends differ, while both tilts shrink alike.
    """
    from .preshape import optimize_power_grasp

    tilts = [abs(optimize_power_grasp(r).alpha) for r in radii]
    steps = np.diff(tilts)
    if abs(tilts[-1] - tilts[0]) < np.radians(1.0):
        return "stays", tilts
    if np.all(steps > 0):
        return "grows", tilts
    if np.all(steps < 0):
        return "shrinks", tilts
    return "changes direction", tilts


def check_preshape_trend(answer: str | None) -> str:
    """Lesson 02: as the cylinder gets thicker, does the optimal tilt ``|alpha|`` grow,
    shrink or stay? ``answer`` is ``"grows"``, ``"shrinks"`` or ``"stays"`` (radii 25,
    35 and 45 mm)."""
    choices = ("grows", "shrinks", "stays")
    if answer is None:
        return f"not answered yet: answer one of {choices}"
    if answer not in choices:
        raise ExerciseError(f"answer one of {choices}, got {answer!r}")
    truth, tilts = preshape_trend()
    shown = ", ".join(f"{np.degrees(t):.1f}" for t in tilts)
    if answer == truth:
        return (f"Correct: the optimal tilt {truth} ({shown} degrees for radii "
                f"{', '.join(f'{1000 * r:.0f}' for r in PRESHAPE_TREND_RADII)} mm).")
    raise ExerciseError("not yet: run the explorer at 25, 35 and 45 mm and read alpha. Hint: "
                        "the tilt lets short fingers reach further round a thin cylinder.")

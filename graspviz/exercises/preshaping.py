"""Lesson 02 (*preshaping*, seed 000): how the optimal tilt changes with the radius."""

from __future__ import annotations

import numpy as np

from .result import ExerciseResult, not_answered

#: Radii (metres) over which the trend of the optimal tilt is judged.
PRESHAPE_TREND_RADII = (0.025, 0.035, 0.045)


def preshape_trend(radii: tuple[float, ...] = PRESHAPE_TREND_RADII) -> tuple[str, list[float]]:
    """How the optimal tilt ``|alpha|`` (rad) of seed 000's exact model changes as the radius
    grows.

    Returns ``("grows" | "shrinks" | "stays", [|alpha| for each radius])``; "stays" means
    it changes by less than 1 degree over the whole range. ``|alpha|`` of the lower minimum
    rather than ``x``: Eq. 1 has two nearly mirror-image minima (alpha < 0, the human
    diagonal, and alpha > 0) whose ``x`` trends differ, while both tilts shrink alike.
    """
    from ..preshape import optimize_power_grasp

    tilts = [abs(optimize_power_grasp(r).alpha) for r in radii]
    steps = np.diff(tilts)
    if abs(tilts[-1] - tilts[0]) < np.radians(1.0):
        return "stays", tilts
    if np.all(steps > 0):
        return "grows", tilts
    if np.all(steps < 0):
        return "shrinks", tilts
    return "changes direction", tilts


#: The worked solution, shown only when the student asks (the lesson does not run it).
PRESHAPE_TREND_SOLUTION = """\
import math
from graspviz import preshape
for r in (0.025, 0.035, 0.045):
    best = preshape.optimize_power_grasp(r)          # the lower of the two minima
    print(f"r = {1000 * r:.0f} mm: |alpha| = {abs(math.degrees(best.alpha)):.1f} deg")
# |alpha| falls as r grows: the answer is "shrinks"
print(check_preshape_trend("shrinks"))"""

#: The answers the checker accepts, and the spellings it reads as them.
CHOICES = ("grows", "shrinks", "stays")
_SPELLINGS = {"grow": "grows", "grows": "grows", "growing": "grows", "increases": "grows",
              "shrink": "shrinks", "shrinks": "shrinks", "shrinking": "shrinks",
              "decreases": "shrinks", "stay": "stays", "stays": "stays", "same": "stays",
              "constant": "stays"}


def check_preshape_trend(answer: str | None) -> ExerciseResult:
    """As the cylinder gets thicker, does the optimal tilt ``|alpha|`` grow, shrink or stay?

    ``answer`` is ``"grows"``, ``"shrinks"`` or ``"stays"`` (radii 25, 35 and 45 mm; case,
    spaces and "grow"/"shrink"/"stay" are read too). A wrong answer gets the measured tilts
    and a hint about the one it chose; never an exception.
    """
    if answer is None:
        return not_answered(f"answer one of {CHOICES}")
    word = _SPELLINGS.get(answer.strip().lower()) if isinstance(answer, str) else None
    if word is None:
        return ExerciseResult(False, f"Not yet: answer one of {CHOICES}, a word in quotes, "
                                     f"got {answer!r}")
    truth, tilts = preshape_trend()
    shown = ", ".join(f"{np.degrees(t):.1f}" for t in tilts)
    radii = ", ".join(f"{1000 * r:.0f}" for r in PRESHAPE_TREND_RADII)
    if word == truth:
        why = ("tilting the axis shortens how far the fingers reach round it (with its MCP "
               "over the axis, the middle finger's sweep drops from 155° to 150° at 25.5 mm "
               "and from 103° to 95° at 45 mm as α goes from 0 to 34°), and a thick cylinder "
               "needs all the reach the fingers have")
        return ExerciseResult(True, f"Correct: the optimal tilt {truth} ({shown} degrees for "
                                    f"radii {radii} mm): {why}.", value=tilts)
    change = np.degrees(tilts[-1] - tilts[0])
    if word == "stays":
        hint = (f"it changes by {abs(change):.1f} degrees from {radii.split(', ')[0]} to "
                f"{radii.split(', ')[-1]} mm, more than the 1 degree that counts as staying")
    else:  # the opposite trend: where to look, without the answer
        hint = ("that is not the trend the optimiser finds; think of how far the fingers "
                "reach round an axis that is tilted, and how much reach a thick cylinder "
                "needs")
    return ExerciseResult(False, f"Not yet: {hint}. Run the explorer at 25, 35 and 45 mm and "
                                 "read α.", value=tilts)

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


def check_preshape_trend(answer: str | None) -> ExerciseResult:
    """As the cylinder gets thicker, does the optimal tilt ``|alpha|`` grow, shrink or stay?

    ``answer`` is ``"grows"``, ``"shrinks"`` or ``"stays"`` (radii 25, 35 and 45 mm).
    """
    choices = ("grows", "shrinks", "stays")
    if answer is None:
        return not_answered(f"answer one of {choices}")
    if answer not in choices:
        return ExerciseResult(False, f"Not yet: answer one of {choices}, got {answer!r}")
    truth, tilts = preshape_trend()
    shown = ", ".join(f"{np.degrees(t):.1f}" for t in tilts)
    radii = ", ".join(f"{1000 * r:.0f}" for r in PRESHAPE_TREND_RADII)
    if answer == truth:
        return ExerciseResult(True, f"Correct: the optimal tilt {truth} ({shown} degrees for "
                                    f"radii {radii} mm).", value=tilts)
    return ExerciseResult(False, "Not yet: run the explorer at 25, 35 and 45 mm and read "
                                 "alpha. Hint: tilting the axis shortens how far the fingers "
                                 "reach round it (with its MCP over the axis, the middle "
                                 "finger's sweep drops from 155° to 150° at 25.5 mm and from "
                                 "103° to 95° at 45 mm as α goes from 0 to 34°), and a thick "
                                 "cylinder needs all the reach the fingers have.", value=tilts)

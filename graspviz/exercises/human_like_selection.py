"""Lesson 08 (*human-like selection*, seed 002 Sec. III-C): write Eq. 3 yourself.

The student writes ``my_d_z(grasp_fingertips (5, 3), human_mean (5, 3)) -> float``; the
checker compares it with values computed by hand and with :func:`graspviz.human.d_z` on
random grasps, and checks it ignores ``x`` and ``y`` (the point of the paper's criterion).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..human import d_z
from .result import ExerciseResult, not_answered

__all__ = ["D_Z_CASES", "check_d_z"]

#: ``(grasp (5, 3), human (5, 3), d_z by hand)``: differences in z of 1, 0, 2, 1, 0 cm give
#: sqrt(1 + 0 + 4 + 1 + 0) cm; equal heights give 0.
D_Z_CASES = (
    (np.array([[0, 0, 0.05], [0, 0, 0.04], [0, 0, 0.02], [0, 0, 0.00], [0, 0, -0.02]]),
     np.array([[0.1, 0, 0.06], [0, 0.2, 0.04], [0, 0, 0.00], [0, 0, 0.01], [0, 0, -0.02]]),
     float(np.sqrt(6e-4))),
    (np.array([[0.03, 0.0, 0.01]] * 5), np.array([[-0.03, 0.05, 0.01]] * 5), 0.0),
)


def check_d_z(fn: Callable | None) -> ExerciseResult:
    """Grade ``fn(grasp_fingertips, human_mean) -> float`` against Eq. 3."""
    if fn is None:
        return not_answered("define my_d_z(grasp_fingertips, human_mean)")
    msgs, ok = [], True

    def call(g, h):
        try:
            return float(fn(np.array(g), np.array(h))), None
        except Exception as exc:  # noqa: BLE001 - a student's error becomes a hint
            return None, f"{type(exc).__name__}: {exc}"

    for k, (g, h, expected) in enumerate(D_Z_CASES):
        got, err = call(g, h)
        if err is not None:
            return ExerciseResult(False, f"Not yet: my_d_z raised {err}", tuple(msgs))
        good = abs(got - expected) < 1e-9
        ok &= good
        msgs.append(("ok: " if good else "fix: ") + f"case {k + 1}: got {1000 * got:.3f} mm, "
                    f"by hand {1000 * expected:.3f} mm")
    rng = np.random.default_rng(0)
    worst = 0.0
    for _ in range(20):
        g, h = rng.normal(0, 0.03, (5, 3)), rng.normal(0, 0.03, (5, 3))
        got, err = call(g, h)
        if err is not None:
            return ExerciseResult(False, f"Not yet: my_d_z raised {err}", tuple(msgs))
        worst = max(worst, abs(got - d_z(g, h)))
    good = worst < 1e-9
    ok &= good
    msgs.append(("ok: " if good else "fix: ") + f"20 random grasps: largest difference from "
                f"Eq. 3 {1000 * worst:.3g} mm" + ("" if good else " (only the z components "
                                                   "count, summed over the five fingers, "
                                                   "then the square root)"))
    summary = "Correct: that is Eq. 3" if ok else "Not yet: see the details"
    return ExerciseResult(ok, summary, tuple(msgs))

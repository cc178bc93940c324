"""Lesson 08 (*human-like selection*, seed 002 Sec. III-C): write Eq. 3 yourself.

The student writes ``my_d_z(grasp_fingertips (5, 3), human_mean (5, 3)) -> float``; the
checker compares it with values computed by hand and with :func:`graspviz.human.d_z` on
random grasps, and checks it ignores ``x`` and ``y`` (the point of the paper's criterion).

Where no code can be typed (Voila), :func:`check_d_z_value` grades ``d_z`` of the first
of :data:`D_Z_CASES` worked out by hand, in millimetres, with hints for the usual
mistakes (every coordinate counted, no square root, a sum or a mean of the differences).
"""

from __future__ import annotations

from collections.abc import Callable
from numbers import Real

import numpy as np

from ..human import d_z
from .result import ExerciseResult, not_answered

__all__ = ["D_Z_CASES", "check_d_z", "check_d_z_value"]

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


def check_d_z_value(value_mm) -> ExerciseResult:
    """Grade ``d_z`` (Eq. 3) of the first of :data:`D_Z_CASES`, given in millimetres,
    within 0.05 mm. ``value`` holds the answer in millimetres."""
    if value_mm is None:
        return not_answered("enter d_z of the table's grasp, in millimetres")
    g, h, expected = D_Z_CASES[0]
    ref = 1000 * expected
    if isinstance(value_mm, bool) or not isinstance(value_mm, Real) \
            or not np.isfinite(value_mm):
        return ExerciseResult(False, f"Not yet: the answer must be one finite number of "
                                     f"millimetres, got {value_mm!r}", value=ref)
    got = float(value_mm)
    dz = 1000 * (g[:, 2] - h[:, 2])
    if abs(got - ref) <= 0.05:
        squares = " + ".join(f"{abs(d):.0f}²" for d in dz)
        return ExerciseResult(True, f"Correct: d_z = sqrt({squares}) = {ref:.2f} mm; x and y "
                                    "do not count.", value=ref)
    mistakes = [
        (1000 * float(np.sqrt(np.sum((g - h) ** 2))), "only the heights count: leave x and y "
                                                      "out of the differences"),
        (1000 * float(np.sum(np.linalg.norm(g - h, axis=1))), "only the heights count, and "
                                                              "Eq. 3 is a root of a sum of "
                                                              "squares"),
        (float(np.sum(dz ** 2)), "take the square root of the sum of squares"),
        (float(np.sum(np.abs(dz))), "Eq. 3 squares the differences, sums them, then takes "
                                    "the square root"),
        (float(np.mean(np.abs(dz))), "Eq. 3 squares each finger's height difference, sums "
                                     "the squares (no mean), then takes the root"),
        (float(np.sqrt(np.mean(dz ** 2))), "Eq. 3 sums the squares over the fingers; it does "
                                           "not average them"),
    ]
    for wrong, hint in mistakes:
        if abs(got - wrong) <= 0.05:
            return ExerciseResult(False, f"Not yet: {hint}", value=ref)
    return ExerciseResult(False, f"Not yet: {got:g} mm is not d_z of the table's grasp; "
                                 "subtract the human mean's z from the grasp's z per finger",
                          value=ref)

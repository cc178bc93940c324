"""Lesson 04 (*contact warping*, seed 001 B): what the normal constraint does.

The student warps the source mug onto a target mug without the paper's normal constraint
(``warp(..., normal_constraint=False)``) and counts the correspondences whose normals
differ by more than 90 degrees (the pairs the constraint forbids: an inside wall paired
with an outside wall). :func:`check_normal_constraint_exercise` repeats both warps with
the lesson's settings and grades the count.
"""

from __future__ import annotations

import functools
from numbers import Integral, Real

import numpy as np

from ..warping import SOURCE_MUG, mug_family, warp
from .result import ExerciseResult, not_answered

__all__ = ["NORMAL_EXERCISE", "check_normal_constraint_exercise", "flipped_pairs"]

#: The lesson's settings: target mug (a name of :func:`graspviz.warping.mug_family`),
#: points per shape and seed.
NORMAL_EXERCISE = {"target": "wide", "n_points": 500, "seed": 0}


def flipped_pairs(w) -> int:
    """Pairs of a :class:`graspviz.warping.Warp` whose normals differ by more than 90
    degrees (after the alignment)."""
    return int(np.sum(w.pair_angles > np.pi / 2))


@functools.lru_cache(maxsize=8)
def _counts(target: str, n_points: int, seed: int) -> tuple[int, int, int, int]:
    """``(flipped without the constraint, flipped with it, pairs without it, pairs
    beyond 60 degrees without it)`` for the lesson's warps."""
    tgt = mug_family()[target]
    free = warp(SOURCE_MUG, tgt, n_points=n_points, seed=seed, normal_constraint=False)
    kept = warp(SOURCE_MUG, tgt, n_points=n_points, seed=seed, normal_constraint=True)
    return (flipped_pairs(free), flipped_pairs(kept), len(free.pairs),
            int(np.sum(free.pair_angles > np.pi / 3)))


def check_normal_constraint_exercise(count, target: str = NORMAL_EXERCISE["target"],
                                     n_points: int = NORMAL_EXERCISE["n_points"],
                                     seed: int = NORMAL_EXERCISE["seed"]) -> ExerciseResult:
    """Grade the count of pairs above 90 degrees in the warp *without* the constraint.

    ``count`` is the student's number (an integer). The hints name the usual mistakes:
    counting on the constrained warp (which has none), a fraction instead of a count,
    every pair, or pairs beyond 60 degrees instead of 90. ``value`` holds the reference
    counts ``{"without": ..., "with": ..., "pairs": ...}``.
    """
    if count is None:
        return not_answered("set my_count to the number of pairs whose normals differ by "
                            "more than 90 degrees, in the warp without the constraint")
    try:
        free, kept, pairs, beyond60 = _counts(target, int(n_points), int(seed))
    except Exception as exc:  # noqa: BLE001 - a checker never raises
        return ExerciseResult(False, f"Not yet: the reference warp failed ({exc}); check the "
                                     "settings", answered=True)
    value = {"without": free, "with": kept, "pairs": pairs}
    if isinstance(count, bool) or not isinstance(count, Real):
        return ExerciseResult(False, f"Not yet: the answer must be a number of pairs, got "
                                     f"{count!r}", value=value)
    if not isinstance(count, Integral) and 0.0 < float(count) < 1.0:
        return ExerciseResult(False, "Not yet: that looks like a fraction; count the pairs "
                                     "(np.sum(angles > 90 degrees))", value=value)
    n = int(round(float(count)))
    if n == free:
        return ExerciseResult(True, f"Correct: without the constraint {free} of {pairs} pairs "
                                    f"join points whose normals differ by more than 90 "
                                    f"degrees (with it: {kept}).",
                              (f"ok: {free} flipped pairs, e.g. inside wall to outside wall",),
                              value=value)
    if n == kept:
        hint = ("you counted on the warp *with* the constraint, which never pairs normals "
                "more than 90 degrees apart; use normal_constraint=False")
    elif n == pairs:
        hint = "that is every pair; keep only those whose normals differ by more than 90°"
    elif n == beyond60:
        hint = "that counts pairs beyond 60 degrees; the paper's limit is 90 (cos < 0)"
    elif not 0 <= n <= pairs:
        hint = (f"a count of pairs lies between 0 and {pairs} (the warp has {pairs} pairs), "
                f"got {n}")
    elif abs(n - free) <= max(2, pairs // 100):
        hint = ("close, but not the count: keep the pairs whose angle is strictly above "
                "np.pi / 2 (pair_angles is in radians), on the warp with "
                f"n_points={n_points}, seed={seed} and the {target!r} mug")
    else:
        side = "too few" if n < free else "too many"
        hint = (f"{side} pairs: count np.sum(w.pair_angles > np.pi / 2) on the warp "
                f"*without* the constraint (normal_constraint=False), n_points={n_points}, "
                f"seed={seed}, the {target!r} mug")
    return ExerciseResult(False, f"Not yet: {hint}", value=value)

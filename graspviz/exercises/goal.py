"""Lesson 06 (*goal estimation*, seed 001 D): one step of Eq. 8 by hand.

The student gets the lesson's case (:func:`eq8_case`: the Jacobian ``J``, the precisions
``c``, the damping ``w`` and the error ``e = x_C - phi_W(y)`` at the downward start) and
computes ``dy = (J^T C J + W)^-1 J^T C e``. :func:`check_eq8_step` grades it, with hints
for the usual mistakes: the sign of the error, ``C`` left out or inverted, ``W`` left out.

Where no code can be typed (Voila), :func:`check_eq8_damping` asks what the damping does
to the step: with ``W`` a hundred times larger, is the step shorter, longer or as long?
It grades the choice on the lesson's case (both steps computed by :func:`eq8_step`).
"""

from __future__ import annotations

import functools

import numpy as np

from .result import ExerciseResult, not_answered

__all__ = ["DAMPING_CHOICES", "EQ8_CASE", "check_eq8_damping", "check_eq8_step",
           "eq8_case", "eq8_step"]

#: The lesson's case: grasp type, seed of the synthetic goal, precision (1/m²), damping.
EQ8_CASE = {"grasp_type": "multi", "seed": 0, "precision": 1e4, "damping": 1.0}
#: The answers :func:`check_eq8_damping` offers.
DAMPING_CHOICES = ("shorter", "longer", "as long")
#: How much larger the damping of :func:`check_eq8_damping` is.
DAMPING_FACTOR = 100.0


def eq8_step(J: np.ndarray, c: np.ndarray, w: np.ndarray, e: np.ndarray) -> np.ndarray:
    """The reference ``dy = (J^T C J + W)^-1 J^T C e``."""
    JC = J.T * c
    return np.linalg.solve(JC @ J + np.diag(w), JC @ e)


@functools.lru_cache(maxsize=4)
def _case(grasp_type: str, seed: int, precision: float, damping: float):
    from ..goal import LatentHand, downward_start
    from ..robots import load_hand
    from ..synergies import grasp_space

    hand = load_hand("allegro")
    space = grasp_space(grasp_type, "allegro")
    lh = LatentHand(hand, space, range(4))
    rng = np.random.default_rng(seed)
    g = np.clip(rng.normal(size=space.n_components) * np.sqrt(space.explained_variance),
                space.latent_lower, space.latent_upper)
    y_true = np.concatenate([[0.5, 0.0, 0.1], [np.pi, 0.0, 0.0], g])
    contacts = lh.fingertips(y_true)
    y0 = downward_start(lh, contacts, 0)
    tips, J = lh.fingertips_and_jacobian(y0)
    n = lh.n_unknowns
    return {"J": J, "c": np.full(lh.n_tasks, precision), "w": np.full(n, damping),
            "e": (contacts - tips).reshape(-1), "y0": y0, "contacts": contacts}


def eq8_case(grasp_type: str = EQ8_CASE["grasp_type"], seed: int = EQ8_CASE["seed"],
             precision: float = EQ8_CASE["precision"],
             damping: float = EQ8_CASE["damping"]) -> dict:
    """The lesson's case as arrays (copies): ``J (12, 11)``, ``c (12,)``, ``w (11,)``,
    ``e (12,)`` metres, and ``y0``, ``contacts`` (synthetic: a seeded known goal)."""
    return {k: v.copy() for k, v in _case(grasp_type, int(seed), float(precision),
                                         float(damping)).items()}


def check_eq8_step(step, **case) -> ExerciseResult:
    """Grade the student's ``dy`` ``(11,)`` for :func:`eq8_case` (``case`` its arguments)."""
    if step is None:
        return not_answered("set my_step to (J^T C J + W)^-1 J^T C e for the lesson's case")
    try:
        data = eq8_case(**case)
    except Exception as exc:  # noqa: BLE001 - a checker never raises
        return ExerciseResult(False, f"Not yet: the case could not be built ({exc})")
    J, c, w, e = data["J"], data["c"], data["w"], data["e"]
    ref = eq8_step(J, c, w, e)
    try:
        got = np.asarray(step, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        return ExerciseResult(False, f"Not yet: the step must be an array of {len(ref)} "
                                     f"numbers, got {type(step).__name__}", value=ref)
    if got.shape != ref.shape:
        return ExerciseResult(False, f"Not yet: the step has shape {got.shape}; it needs one "
                                     f"entry per unknown, {ref.shape} (3 translation, 3 "
                                     "rotation, 5 latent)", value=ref)

    def close(a):
        return np.allclose(got, a, rtol=1e-6, atol=1e-9 * max(1.0, np.abs(a).max()))

    if close(ref):
        return ExerciseResult(True, "Correct: that is Eq. 8's step; its translation part "
                                    f"moves the palm by {1000 * np.linalg.norm(ref[:3]):.1f} mm.",
                              ("ok: (J^T C J + W)^-1 J^T C (x_C - phi_W(y))",), value=ref)
    mistakes = [
        (-ref, "the sign: the error is x_C - phi_W(y) (contacts minus fingertips)"),
        (eq8_step(J, np.ones_like(c), w, e), "C is missing: weight J^T J and J^T e by the "
                                             "precisions"),
        (eq8_step(J, 1.0 / c, w, e), "C is inverted: Eq. 8 weights by C (the precisions), "
                                     "not C^-1"),
        (eq8_step(J, c, np.zeros_like(w), e), "W is missing: add the damping to J^T C J"),
    ]
    for wrong, hint in mistakes:
        if close(wrong):
            return ExerciseResult(False, f"Not yet: {hint}", value=ref)
    return ExerciseResult(False, "Not yet: compare with np.linalg.solve(J.T @ (c[:, None] * J) "
                                 "+ np.diag(w), J.T @ (c * e))", value=ref)


def check_eq8_damping(choice: str | None, **case) -> ExerciseResult:
    """Grade the student's answer (one of :data:`DAMPING_CHOICES`) to: with the damping
    ``W`` :data:`DAMPING_FACTOR` times larger, Eq. 8's step on :func:`eq8_case` (``case``
    its arguments) is shorter, longer or as long? ``value`` holds both step lengths."""
    if choice is None:
        return not_answered("choose what a larger damping W does to the step")
    if choice not in DAMPING_CHOICES:
        return ExerciseResult(False, f"Not yet: choose one of {', '.join(DAMPING_CHOICES)}; "
                                     f"got {choice!r}")
    try:
        data = eq8_case(**case)
    except Exception as exc:  # noqa: BLE001 - a checker never raises
        return ExerciseResult(False, f"Not yet: the case could not be built ({exc})")
    J, c, w, e = data["J"], data["c"], data["w"], data["e"]
    lengths = {"W": float(np.linalg.norm(eq8_step(J, c, w, e))),
               "100 W": float(np.linalg.norm(eq8_step(J, c, DAMPING_FACTOR * w, e)))}
    ratio = lengths["100 W"] / lengths["W"]
    truth = "shorter" if ratio < 0.99 else "longer" if ratio > 1.01 else "as long"
    measured = (f"on the lesson's case the step's length goes from {lengths['W']:.3g} to "
                f"{lengths['100 W']:.3g} ({ratio:.2f} times)")
    if choice == truth:
        return ExerciseResult(True, f"Correct: {measured}. W is added to J^T C J, the matrix "
                                    "that is inverted: more damping, smaller steps.",
                              value=lengths)
    hint = ("look at where W enters Eq. 8: it is added to J^T C J, inside the inverse; then "
            "move the panel's W slider and watch the fingertips' paths over the iterations")
    return ExerciseResult(False, f"Not yet: {hint}", value=lengths)

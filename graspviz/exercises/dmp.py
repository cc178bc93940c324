"""Lesson 05 (*DMPs*, seed 001 Sec. II-C): the forcing target of a demonstration yourself.

The student computes, from the lesson's demonstration (:func:`forcing_exercise_demo`: a
minimum-jerk movement of amplitude 0.5 over ``tau = 2`` s, so that neither ``a`` nor
``tau`` is 1), the forcing target of seed 001's printed DMP,

    f_target(t) = (tau^2 ddy - alpha_z (beta_z (g - y) - tau dy)) / a,   a = g - y_0,

and :func:`check_forcing_target` compares it with :meth:`graspviz.dmp.DMP.forcing_target`
away from the ends (where finite differences differ), within 2 % of its largest value.
The hints name the usual mistakes: no division by ``a``, ``tau`` left out, the velocity
term's sign.

Where no code can be typed (Voila), :func:`check_forcing_value` grades one value of it,
at ``t = 1`` s (the middle of the movement), which can be worked out by hand from the
minimum-jerk formula: there ``ddy = 0``, ``y = 0.45`` and ``dy = 0.46875`` m/s, so
``f = -25 (6.25 * 0.25 - 2 * 0.46875) / 0.5 = -31.25``.
"""

from __future__ import annotations

from numbers import Real

import numpy as np

from ..dmp import DMP
from .result import ExerciseResult, not_answered

__all__ = ["FORCING_AT", "FORCING_EXERCISE", "check_forcing_target", "check_forcing_value",
           "forcing_exercise_demo"]

#: The lesson's demonstration: duration (s), start, goal, samples; DMP gains.
FORCING_EXERCISE = {"tau": 2.0, "y0": 0.2, "goal": 0.7, "n": 201, "alpha_z": 25.0,
                    "beta_z": 6.25}
#: Samples left out at each end.
EDGE = 5
#: The time (s) at which :func:`check_forcing_value` asks for the forcing target.
FORCING_AT = 1.0


def forcing_exercise_demo() -> tuple[np.ndarray, np.ndarray]:
    """The demonstration: ``t (n,)`` seconds and ``y (n,)`` (minimum jerk)."""
    e = FORCING_EXERCISE
    t = np.linspace(0.0, e["tau"], e["n"])
    s = t / e["tau"]
    return t, e["y0"] + (e["goal"] - e["y0"]) * (10 * s**3 - 15 * s**4 + 6 * s**5)


def _variants() -> dict[str, np.ndarray]:
    e = FORCING_EXERCISE
    t, y = forcing_exercise_demo()
    yd = np.gradient(y, t, edge_order=2)
    ydd = np.gradient(yd, t, edge_order=2)
    tau, az, bz, g = e["tau"], e["alpha_z"], e["beta_z"], e["goal"]
    a = g - e["y0"]
    return {
        "no_a": tau**2 * ydd - az * (bz * (g - y) - tau * yd),
        "no_tau": (ydd - az * (bz * (g - y) - yd)) / a,
        "sign": (tau**2 * ydd - az * (bz * (g - y) + tau * yd)) / a,
    }


#: What each mistaken variant of :func:`_variants` forgot.
_HINTS = {"no_a": "divide by the amplitude a = g - y0 (the paper's a f(x))",
          "no_tau": "the printed equation has tau^-2 and tau^-1: multiply ddy by tau^2 and dy "
                    "by tau (tau = 2 s here)",
          "sign": "the damping term is - tau dy: alpha_z (beta_z (g - y) - tau dy)"}


def check_forcing_target(f) -> ExerciseResult:
    """Grade the student's forcing target ``f (n,)`` of :func:`forcing_exercise_demo`.

    ``value`` holds the reference array (from :meth:`graspviz.dmp.DMP.forcing_target`).
    """
    if f is None:
        return not_answered("set my_forcing to the forcing target, one value per sample "
                            "of the demonstration")
    e = FORCING_EXERCISE
    t, y = forcing_exercise_demo()
    ref = DMP(1, alpha_z=e["alpha_z"], beta_z=e["beta_z"]).forcing_target(t, y)[1][:, 0]
    try:
        ans = np.asarray(f, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        return ExerciseResult(False, f"Not yet: the answer must be an array of numbers, got "
                                     f"{type(f).__name__}", value=ref)
    if ans.shape != ref.shape:
        return ExerciseResult(False, f"Not yet: the answer needs one value per sample "
                                     f"({ref.size}), got shape {np.shape(f)}", value=ref)
    if not np.all(np.isfinite(ans[EDGE:-EDGE])):
        return ExerciseResult(False, "Not yet: the answer has NaN or infinite values",
                              value=ref)
    inner = slice(EDGE, -EDGE)
    scale = float(np.abs(ref[inner]).max())

    def close(a: np.ndarray, b: np.ndarray) -> bool:
        return float(np.abs(a[inner] - b[inner]).max()) <= 0.02 * float(np.abs(b[inner]).max())

    if close(ans, ref):
        return ExerciseResult(True, "Correct: that is the forcing target the DMP regresses "
                                    "its weights on.",
                              (f"ok: within 2 % of the largest value ({scale:.3g}) away from "
                               f"the ends",), value=ref)
    for name, variant in _variants().items():
        if close(ans, variant):
            return ExerciseResult(False, f"Not yet: {_HINTS[name]}", value=ref)
    worst = float(np.abs(ans[inner] - ref[inner]).max())
    return ExerciseResult(False, f"Not yet: off by up to {worst:.3g} (allowed "
                                 f"{0.02 * scale:.3g}); f = (tau^2 ddy - alpha_z (beta_z "
                                 f"(g - y) - tau dy)) / a", value=ref)


def check_forcing_value(value) -> ExerciseResult:
    """Grade the student's forcing target at ``t =`` :data:`FORCING_AT` s of
    :func:`forcing_exercise_demo` (one number), within 2 % of the reference, with the
    hints of :func:`check_forcing_target`. ``value`` of the
    result holds the reference (from :meth:`graspviz.dmp.DMP.forcing_target`)."""
    if value is None:
        return not_answered(f"enter the forcing target at t = {FORCING_AT:g} s")
    e = FORCING_EXERCISE
    t, y = forcing_exercise_demo()
    full = DMP(1, alpha_z=e["alpha_z"], beta_z=e["beta_z"]).forcing_target(t, y)[1][:, 0]
    k = int(np.argmin(np.abs(t - FORCING_AT)))
    ref = float(full[k])
    if isinstance(value, bool) or not isinstance(value, Real) or not np.isfinite(value):
        return ExerciseResult(False, f"Not yet: the answer must be one finite number, got "
                                     f"{value!r}", value=ref)
    got = float(value)
    allowed = 0.02 * abs(ref)  # by hand it is exact; finite differences are far closer
    if abs(got - ref) <= allowed:
        return ExerciseResult(True, f"Correct: f({FORCING_AT:g} s) = {ref:.2f}; the DMP "
                                    "regresses its weights on this target at every sample.",
                              (f"ok: within {allowed:.2f} of {ref:.2f}",), value=ref)
    for name, variant in _variants().items():
        if abs(got - float(variant[k])) <= allowed:
            return ExerciseResult(False, f"Not yet: {_HINTS[name]}", value=ref)
    if abs(got + ref) <= allowed:
        return ExerciseResult(False, "Not yet: the sign of the whole target: f = (tau^2 ddy - "
                                     "alpha_z (beta_z (g - y) - tau dy)) / a", value=ref)
    return ExerciseResult(False, f"Not yet: {got:.4g} is {abs(got - ref):.3g} away (allowed "
                                 f"{allowed:.2f}); at t = {FORCING_AT:g} s the demonstration "
                                 "is half-way: y = 0.45, dy = 0.46875, ddy = 0", value=ref)

"""The checkers of the exercises a student answers by hand in a box (lessons 05, 06, 08),
against values worked out independently here."""

import numpy as np
import pytest

from graspviz.exercises import (
    D_Z_CASES,
    check_d_z_value,
    check_eq8_damping,
    check_forcing_value,
    eq8_case,
)
from graspviz.exercises.goal import DAMPING_CHOICES


def _forcing_at_half(variant: str = "paper") -> float:
    # the minimum-jerk demonstration at s = t / tau = 0.5, from its polynomial's derivatives
    tau, y0, g, az, bz, s = 2.0, 0.2, 0.7, 25.0, 6.25, 0.5
    a = g - y0
    y = y0 + a * (10 * s**3 - 15 * s**4 + 6 * s**5)
    dy = a / tau * 30 * s**2 * (1 - s) ** 2
    ddy = a / tau**2 * 60 * s * (1 - s) * (1 - 2 * s)
    return {"paper": (tau**2 * ddy - az * (bz * (g - y) - tau * dy)) / a,
            "no_a": tau**2 * ddy - az * (bz * (g - y) - tau * dy),
            "no_tau": (ddy - az * (bz * (g - y) - dy)) / a,
            "sign": (tau**2 * ddy - az * (bz * (g - y) + tau * dy)) / a}[variant]


def test_the_forcing_value_worked_out_by_hand_passes_and_each_mistake_is_named():
    assert _forcing_at_half() == pytest.approx(-31.25)
    assert check_forcing_value(_forcing_at_half())
    assert check_forcing_value(-31.0)  # within 2 %
    assert not check_forcing_value(-30.0)
    for variant, words in (("no_a", "amplitude"), ("no_tau", "tau^2"), ("sign", "- tau dy")):
        result = check_forcing_value(_forcing_at_half(variant))
        assert not result and words in result.summary, (variant, result.summary)
    assert "sign of the whole" in check_forcing_value(31.25).summary
    for bad in ("x", float("nan"), True, [1.0]):
        result = check_forcing_value(bad)
        assert not result and "one finite number" in result.summary
    assert not check_forcing_value(None).answered


def test_the_damping_answer_is_what_the_steps_do_and_no_hint_gives_it_away():
    case = eq8_case()
    J, c, w, e = case["J"], case["c"], case["w"], case["e"]

    def step(damping):  # Eq. 8 by least squares on the stacked system, not by its formula
        A = np.vstack([np.sqrt(c)[:, None] * J, np.diag(np.sqrt(damping))])
        b = np.concatenate([np.sqrt(c) * e, np.zeros(len(damping))])
        return np.linalg.lstsq(A, b, rcond=None)[0]

    shorter = np.linalg.norm(step(100 * w)) < np.linalg.norm(step(w))
    truth = "shorter" if shorter else "longer"
    assert check_eq8_damping(truth)
    for choice in DAMPING_CHOICES:
        if choice != truth:
            result = check_eq8_damping(choice)
            assert not result
            assert not any(word in result.summary for word in ("shorter", "smaller", "longer"))
    assert not check_eq8_damping("much") and not check_eq8_damping(None).answered


def test_d_z_of_the_table_by_hand_passes_and_each_mistake_is_named():
    grasp, human, _ = D_Z_CASES[0]
    dz_mm = 1000 * (grasp[:, 2] - human[:, 2])
    assert list(np.abs(dz_mm).round()) == [10, 0, 20, 10, 0]
    assert check_d_z_value(float(np.sqrt(600.0)))
    assert check_d_z_value(24.5) and not check_d_z_value(24.0)
    for wrong, words in ((1000 * np.sqrt(np.sum((grasp - human) ** 2)), "leave x and y"),
                         (600.0, "square root"), (40.0, "squares the differences"),
                         (np.sqrt(600.0 / 5), "does not average")):
        result = check_d_z_value(float(wrong))
        assert not result and words in result.summary, (wrong, result.summary)
    assert "one finite number" in check_d_z_value("a").summary

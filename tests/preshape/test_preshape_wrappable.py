"""Tests of graspviz.preshape.wrappable: which cylinders the planar hand can wrap."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from graspviz import preshape as ps


def test_too_large_cylinder_reports_largest_wrappable_radius():
    largest = ps.largest_wrappable_radius()
    assert 0.03 < largest < 0.1
    assert ps.can_wrap(largest - 1e-4) and not ps.can_wrap(largest + 1e-4)
    with pytest.raises(ps.CannotWrapError) as info:
        ps.optimize_power_grasp(largest + 0.005)
    assert isinstance(info.value, ValueError)
    assert info.value.largest_radius == largest
    assert f"{largest * 1e3:.2f} mm" in str(info.value)
    # just past the limit the fingertips no longer pass the cylinder's side
    res = ps.optimize_power_grasp(largest + 0.005, fix_alpha=0.0, check_wrap=False)
    assert not res.wrap.wrapped and np.any(res.wrap.sweep <= math.pi / 2)


def test_largest_wrappable_radius_does_not_depend_on_earlier_calls():
    """The cache is keyed by the bracket too: a call with another bracket first (here one
    whose top the hand wraps, so its answer is that top) must not change later answers."""
    params = ps.HandParams.table1().with_distal_thickness(0.0071)  # a key no other test uses
    assert ps.largest_wrappable_radius(params, hi=0.03) == 0.03
    largest = ps.largest_wrappable_radius(params)
    assert 0.03 < largest < 0.1
    assert ps.can_wrap(largest - 1e-4, params) and not ps.can_wrap(largest + 1e-4, params)
    # the smallest radius of the bracket is wrapped, down to a few millimetres
    assert all(ps.can_wrap(r, params) for r in (0.003, 0.005, 0.01, 0.015, 0.02))


@pytest.mark.parametrize("tol", [0.0, -1e-5, float("nan"), float("inf"), 1.0, True])
def test_a_tolerance_that_could_not_end_the_bisection_is_a_clear_error(tol):
    """tol = 0 or < 0 used to loop for ever, tol = nan to return the bracket's bottom."""
    with pytest.raises(ValueError, match="tol must be"):
        ps.largest_wrappable_radius(tol=tol)


def test_bad_brackets_and_readings_are_clear_errors():
    with pytest.raises(ValueError, match="lo < hi"):
        ps.largest_wrappable_radius(lo=0.05, hi=0.02)
    with pytest.raises(ValueError, match="hi must be"):
        ps.largest_wrappable_radius(hi=2.0)
    with pytest.raises(ValueError, match="does not wrap even"):
        ps.largest_wrappable_radius(lo=0.09, hi=0.1)
    with pytest.raises(ValueError, match="model"):
        ps.largest_wrappable_radius(model="printed")


def test_the_smallest_tolerance_ends_in_a_bounded_number_of_steps():
    params = ps.HandParams.table1().with_distal_thickness(0.0072)  # a key no other test uses
    fine = ps.largest_wrappable_radius(params, lo=0.05, hi=0.06, tol=1e-9)
    coarse = ps.largest_wrappable_radius(params, lo=0.05, hi=0.06, tol=1e-4)
    assert coarse <= fine < coarse + 1e-4
    assert ps.can_wrap(fine, params) and not ps.can_wrap(fine + 2e-9, params)


def test_cannot_wrap_message_has_no_runaway_digits():
    message = str(ps.CannotWrapError(1e300, 0.0525))
    assert "1e+300 m" in message and "52.50 mm" in message
    assert max(len(run) for run in re.findall(r"\d+", message)) < 10
    # a radius above the model's range is refused before any wrap is tried
    with pytest.raises(ValueError, match=r"radius must be in \(0, 1\] m, got 1e\+300"):
        ps.optimize_power_grasp(1e300)
    with pytest.raises(ps.CannotWrapError, match="900.00 mm"):
        ps.optimize_power_grasp(0.9)


@pytest.mark.parametrize(("sweep_deg", "text"), [
    (40.0, "40° round, needs > 90°"),
    (0.0, "0° round, needs > 90°"),
    # a tip still behind the palm contact: said so, not "-71° round"
    (-71.0, "its tip stays 71° behind its palm contact, needs > 90° round"),
])
def test_the_shortfall_of_a_finger_that_does_not_wrap_reads_as_a_sentence(sweep_deg, text):
    assert ps.wrap_shortfall(math.radians(sweep_deg)) == text

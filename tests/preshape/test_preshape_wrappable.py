"""Tests of graspviz.preshape.wrappable: which cylinders the planar hand can wrap."""

from __future__ import annotations

import math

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

"""Issue 23, items 6 and 14 (selection's part): bad input to :func:`graspviz.hypotheses.select`.

A NaN support height used to turn the support test off without a word (``z < nan`` is
never true), a string support height and items that are not hypotheses raised raw Python
errors naming no value. Each now gets an :class:`~graspviz.errors.InputError` naming it.
"""

import math

import numpy as np
import pytest

from graspviz.errors import InputError
from graspviz.hypotheses import select
from graspviz.objects import pose_xyz_yaw

BASE = np.eye(4)
BASE[:3, 3] = (-0.3, 0.29, 0.4)   # where the controller stands Alex
T_OBJ = pose_xyz_yaw(0.0, 0.0, 0.2, 0.0)  # the box standing on a table


def _from_below(box_hypotheses, n=2):
    obj, H = box_hypotheses
    below = [h for h in H if h.approach[2] > 0.9][:n]   # approaching from underneath
    assert below
    return obj, below


@pytest.mark.parametrize("height", [math.nan, np.float64("nan"), math.inf, -math.inf])
def test_a_non_finite_support_height_is_refused_not_ignored(alex, box_hypotheses, height):
    obj, below = _from_below(box_hypotheses)
    # the support test is on at the table's height: every grasp from below is skipped for it
    table = float(T_OBJ[2, 3] - obj.with_pose(np.eye(4)).bounds()[1][2])
    s = select(below, alex, T_OBJ, BASE, support_height=table - 1e-3, plan=False)
    assert [why for _, why in s.skipped] == ["below the support"] * len(below)
    with pytest.raises(InputError, match=r"support_height must be in \(-inf, inf\) m, got "
                                         r".*(nan|inf)") as info:
        select(below, alex, T_OBJ, BASE, support_height=height, obj=obj, plan=False)
    assert info.value.name == "support_height"


@pytest.mark.parametrize("height", ["x", "0.1", [0.1], True, 1j])
def test_a_support_height_that_is_not_a_number_is_named(alex, box_hypotheses, height):
    _, below = _from_below(box_hypotheses, 1)
    with pytest.raises(InputError, match=r"support_height must be a real number in "
                                         r"\(-inf, inf\) m, got "):
        select(below, alex, T_OBJ, BASE, support_height=height, plan=False)


def test_a_finite_support_height_below_everything_lets_grasps_from_below_through(
        alex, box_hypotheses):
    # the check refuses only non-numbers: a support 10 m down skips nothing for the support
    _, below = _from_below(box_hypotheses, 1)
    s = select(below, alex, T_OBJ, BASE, support_height=-10.0, plan=False)
    assert all(why != "below the support" for _, why in s.skipped)


@pytest.mark.parametrize("ranked, match", [
    ([1, 2], r"ranked\[0\] must be a GraspHypothesis .* got 1"),
    (["a hypothesis"], r"ranked\[0\] must be a GraspHypothesis .* got 'a hypothesis'"),
    ([None], r"ranked\[0\] must be a GraspHypothesis .* got None"),
    ([{"T_hand_to_object": np.eye(4)}], r"ranked\[0\] must be a GraspHypothesis"),
    (5, r"ranked must be a sequence of GraspHypothesis .* got 5"),
    ("box", r"ranked must be a sequence of GraspHypothesis .* got 'box'"),
    (None, r"ranked must be a sequence of GraspHypothesis .* got None"),
])
def test_items_that_are_not_hypotheses_are_named(alex, ranked, match):
    with pytest.raises(InputError, match=match):
        select(ranked, alex, T_OBJ, BASE, plan=False)


def test_a_bad_item_after_good_ones_is_named_by_its_index(alex, box_hypotheses):
    _, below = _from_below(box_hypotheses, 2)
    with pytest.raises(InputError, match=r"ranked\[2\] must be a GraspHypothesis .* got 0.5"):
        select([*below, 0.5], alex, T_OBJ, BASE, plan=False)

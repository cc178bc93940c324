"""Closing many hands at once, joints together (graspviz.contact.close_coupled), against a
brute-force reference that steps the closing finely and asks the signed distance."""

import numpy as np
import pytest

from graspviz import objects, robots
from graspviz.contact import close_coupled, link_clearance


@pytest.fixture(scope="module")
def hand():
    return robots.load_hand("humanlike")


def _pose(x, z):
    T = np.eye(4)
    T[:3, 3] = [x, 0.0, z]
    return T


def _reference(hand, obj, T, q0, finger, rates, step=2e-4):
    """Step lam by `step` (rad per unit rate); stop joints as the module docstring says."""
    joints = [hand.q_index(j) for j in hand.finger_joints[finger][1:]]
    f = hand.finger_names.index(finger)
    q = q0.copy()
    active = np.array(rates) > 0
    while active.any():
        trial = q.copy()
        trial[joints] = np.minimum(q[joints] + step * np.array(rates) * active,
                                   hand.upper[joints])
        cl = link_clearance(hand, obj, trial[None], T, n_link_samples=6)[0, f]
        first = int(np.argmax(active))
        touching = [k for k in range(3) if k >= first and cl[k] <= 0.0]
        if touching:
            active[: max(touching) + 1] = False
            if max(touching) == 2:
                break
            continue
        hit = trial[joints] >= hand.upper[joints] - 1e-12
        q = trial
        active &= ~hit
    return q


@pytest.mark.parametrize("rates", [(1.0, 1.0, 1.0), (1.0, 1.5, 0.7), (0.0, 1.0, 1.0)])
def test_closing_matches_a_fine_brute_force_reference(hand, rates):
    cyl = objects.Cylinder(radius=0.02, height=0.3).with_pose(
        np.array([[1, 0, 0, 0.0], [0, 0, -1, 0.0], [0, 1, 0, 0.0], [0, 0, 0, 1.0]]))
    T = _pose(-0.09, 0.0325)  # the axis across the palm, 20 mm radius, the palm on it
    closed = close_coupled(hand, cyl, T, hand.q_open, rates=np.array(rates)[None],
                           fingers=["middle"])
    # the reference steps 1 mrad per unit rate: it is within 1.5 mrad (0.086 deg) of the
    # true closing, so 0.4 deg from it bounds the error by 0.49 deg (the former 0.2 mrad
    # steps and 0.5 deg: 0.52 deg)
    ref = _reference(hand, cyl, T, hand.q_open, "middle", rates, step=1e-3)
    idx = [hand.q_index(j) for j in hand.finger_joints["middle"][1:]]
    assert np.degrees(np.abs(closed.q[0, idx] - ref[idx])).max() < 0.4
    assert closed.touching[0, 0] and closed.clearance.min() >= -1e-6


def test_a_batch_is_its_trials_one_by_one(hand):
    rng = np.random.default_rng(0)
    radii = rng.uniform(0.015, 0.04, 5)
    objs = [objects.Sphere(radius=r) for r in radii]
    T = np.array([_pose(-0.07, r + 0.0125) for r in radii])
    T[:, :3, :3] = np.diag([1.0, -1.0, -1.0])
    rates = rng.uniform(0.5, 1.5, (5, 5, 3))
    batch = close_coupled(hand, objs, T, hand.q_open, rates=rates)
    for n in range(5):
        one = close_coupled(hand, objs[n], T[n], hand.q_open, rates=rates[n])
        assert np.allclose(batch.q[n], one.q[0]) and np.allclose(batch.tip_gap[n], one.tip_gap[0])
    # independent check of the reported fingertips and clearances
    for n in range(5):
        assert np.allclose(batch.fingertips[n], hand.fingertips(batch.q[n], T[n]), atol=1e-12)
    assert np.allclose(batch.clearance, link_clearance(hand, objs, batch.q, T))
    assert np.all(batch.clearance >= -1e-6)


def test_with_nothing_to_touch_every_joint_reaches_its_limit(hand):
    far = objects.Sphere(radius=0.01).with_pose(_pose(5.0, 0.0))
    closed = close_coupled(hand, far, np.eye(4), hand.q_open)
    for name in hand.finger_names:
        idx = [hand.q_index(j) for j in hand.finger_joints[name][1:]]
        assert np.allclose(closed.q[0, idx], hand.upper[idx]), name
    assert closed.at_limit.all() and not closed.touching.any()
    first = [hand.q_index(j[0]) for j in hand.finger_joints.values()]
    assert np.array_equal(closed.q[0, first], hand.q_open[first])  # abductions keep q_start


def test_zero_rates_keep_the_start_and_bad_input_is_named(hand):
    cyl = objects.Cylinder()
    closed = close_coupled(hand, cyl, np.eye(4), hand.q_open, rates=np.zeros((5, 3)))
    assert np.array_equal(closed.q[0], hand.q_open)
    with pytest.raises(ValueError, match="rates must be finite and non-negative"):
        close_coupled(hand, cyl, np.eye(4), hand.q_open, rates=-np.ones((5, 3)))
    with pytest.raises(ValueError, match="q_start"):
        close_coupled(hand, cyl, np.eye(4), np.zeros(3))
    with pytest.raises(ValueError, match="q_start must have 1 or 3 rows"):
        close_coupled(hand, [cyl, cyl, cyl], np.eye(4), np.tile(hand.q_open, (2, 1)))
    with pytest.raises(ValueError, match="unknown fingers"):
        close_coupled(hand, cyl, np.eye(4), hand.q_open, fingers=["index", "pinky"])

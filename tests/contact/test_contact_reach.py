"""Fingertip inverse kinematics (graspviz.contact.reach): targets from forward kinematics."""

import numpy as np
import pytest

from graspviz import robots
from graspviz.contact import reach


@pytest.fixture(scope="module")
def hand():
    return robots.load_hand("humanlike")


def test_a_coupled_finger_reaches_points_it_can_reach(hand):
    rng = np.random.default_rng(0)
    ratio = rng.uniform(0.5, 0.9, 40)
    q = rng.uniform(hand.lower, hand.upper, (40, hand.nq))
    pip, dip = hand.q_index("index_pip"), hand.q_index("index_dip")
    q[:, dip] = ratio * q[:, pip]
    targets = np.array([hand.fingertips(qq)[1] for qq in q])
    res = reach(hand, "index", targets, hand.q_open, coupled={"index_dip": ("index_pip", ratio)},
                iterations=40)
    assert res.converged.mean() > 0.9  # a few targets sit where the clipping stalls the step
    ok = res.converged
    tips = np.array([hand.fingertips(qq)[1] for qq in res.q])
    assert np.allclose(tips[ok], targets[ok], atol=1e-5)  # forward kinematics, not res.tips
    assert np.allclose(res.q[:, dip], ratio * res.q[:, pip])
    assert np.all(res.q >= hand.lower - 1e-12) and np.all(res.q <= hand.upper + 1e-12)
    others = [i for i in range(hand.nq) if i not in [hand.q_index(j) for j in
                                                      hand.finger_joints["index"]]]
    assert np.array_equal(res.q[:, others], np.tile(hand.q_open[others], (40, 1)))


def test_the_thumbs_spare_joint_follows_the_preferred_posture(hand):
    q = hand.q_open.copy()
    idx = [hand.q_index(j) for j in hand.finger_joints["thumb"]]
    q[idx] = np.radians([50, 15, 25, 25])
    target = hand.fingertips(q)[0]
    # the thumb's self-motion at q: the direction of its four joints that keeps the tip still
    eps = 1e-6
    J = np.column_stack([(hand.fingertips(q + eps * np.eye(hand.nq)[i])[0] - target) / eps
                         for i in idx])
    null = np.linalg.svd(J)[2][-1]
    far = q.copy()
    far[idx] += 0.15 * null / np.abs(null).max()   # about 9 degrees along it
    a = reach(hand, "thumb", target[None], q[None], q_rest=q[None])
    b = reach(hand, "thumb", target[None], q[None], q_rest=far[None])
    assert a.converged.all() and b.converged.all()
    assert np.degrees(np.abs(a.q[0, idx] - q[idx])).max() < 0.5     # stays at the preference
    moved = np.degrees(np.abs(b.q[0, idx] - q[idx])).max()
    assert moved > 5.0                                                # follows the other one
    assert np.degrees(np.abs(b.q[0, idx] - far[idx])).max() < 0.2 * moved


def test_an_unreachable_target_is_reported_not_hidden(hand):
    res = reach(hand, "index", np.array([[0.5, 0.0, 0.0]]), hand.q_open)
    assert not res.converged[0] and res.error[0] > 0.3
    with pytest.raises(ValueError, match="unknown finger"):
        reach(hand, "pinky", np.zeros((1, 3)), hand.q_open)
    with pytest.raises(ValueError, match="coupled ones following free ones"):
        reach(hand, "index", np.zeros((1, 3)), hand.q_open, free=["index_mcp"],
              coupled={"index_dip": ("index_pip", 0.7)})

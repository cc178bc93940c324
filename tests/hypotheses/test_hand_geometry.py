"""The planner's view of a hand: axes, rotations, the closing view, collision spheres."""

import numpy as np
import pytest

from graspviz import robots
from graspviz.hypotheses import hand_geometry


@pytest.mark.parametrize("name", ["humanlike", "allegro", "psyonic"])
def test_rotation_puts_palm_normal_on_the_approach_and_lateral_on_the_orientation(name, psyonic):
    hand = psyonic if name == "psyonic" else robots.load_hand(name)
    g = hand_geometry(hand)
    rng = np.random.default_rng(0)
    d = rng.normal(size=3)
    d /= np.linalg.norm(d)
    o = np.cross(d, rng.normal(size=3))
    o /= np.linalg.norm(o)
    R = g.rotation(d, o)
    assert np.allclose(R.T @ R, np.eye(3)) and np.linalg.det(R) == pytest.approx(1.0)
    assert np.allclose(R @ g.normal, d) and np.allclose(R @ g.lateral, o)
    assert np.allclose(g.lateral, np.cross(hand.palm_normal, hand.distal))


def test_psyonic_fingers_close_their_mcp_too_but_other_hands_are_unchanged(psyonic):
    g = hand_geometry(psyonic)
    for finger in ("index", "middle", "ring", "little"):
        j = psyonic.finger_joints[finger]
        assert g.closing.finger_joints[finger] == [j[0], j[0], j[1]]
        assert len(g.closing.link_thickness[finger]) == 3
    assert g.closing.finger_joints["thumb"] == psyonic.finger_joints["thumb"]
    assert psyonic.finger_joints["index"] == ["Right_index_q1", "Right_index_q2"]  # untouched
    human = robots.load_hand("humanlike")
    assert hand_geometry(human).closing is human
    # the opposed thumb, then openings towards the palm plane
    q1 = [q[psyonic.q_index("Right_thumb_q1")] for q in g.thumb_options]
    assert q1[0] == -1.5 and q1 == sorted(q1)


def test_collision_spheres_cover_every_link_and_the_palm(psyonic):
    g = hand_geometry(psyonic)
    chains = psyonic.joint_centres(g.q_start)
    for finger, pts in chains.items():
        for p in pts:  # each joint centre and tip lies inside some sphere
            assert np.min(np.linalg.norm(g.spheres - p, axis=1) - g.radii) < 0, finger
    assert g.is_thumb.sum() > 0 and (~g.is_thumb).sum() > g.is_thumb.sum()
    assert hand_geometry(psyonic) is g  # cached

"""The generator's feasibility checks (graspviz.demos.feasible) find what they should."""

import numpy as np
import pytest

from graspviz import objects, robots
from graspviz.demos.feasible import DEPTH_TOLERANCE, PAD_TOLERANCE, grasp_faults


@pytest.fixture(scope="module")
def hand():
    return robots.load_hand("humanlike")


def _placed_sphere(hand, q, finger="index", gap=0.0):
    """A 20 mm sphere whose surface is ``gap`` from ``finger``'s pad at ``q``: its pose in
    the palm frame."""
    f = hand.finger_names.index(finger)
    tip = hand.fingertips(q)[f]
    out = np.array([0.0, 0.0, -1.0])
    T = np.eye(4)
    T[:3, 3] = tip + (0.02 + 0.5 * hand.link_thickness[finger][-1] + gap) * out
    return T


def test_a_pad_off_the_object_a_link_inside_it_and_a_limit_are_faults(hand):
    q = hand.lower + np.radians(10.0)   # every joint 10 degrees off its lower limit
    q[hand.q_index("index_mcp")] = np.radians(30)
    q[hand.q_index("index_pip")] = np.radians(40)
    q[hand.q_index("index_dip")] = np.radians(25)
    sphere = objects.Sphere(radius=0.02)
    # "pinch" asks for the thumb's and the index's pads on the object
    good = _placed_sphere(hand, q)
    kinds = grasp_faults(hand, "pinch", q[None], good[None], [sphere], detail=True)
    assert not kinds["index pad off the object"][0] and kinds["thumb pad off the object"][0]
    off = _placed_sphere(hand, q, gap=2 * PAD_TOLERANCE)
    assert grasp_faults(hand, "pinch", q[None], off[None], [sphere], detail=True)[
        "index pad off the object"][0]
    deep = _placed_sphere(hand, q, gap=-4 * DEPTH_TOLERANCE)
    assert grasp_faults(hand, "pinch", q[None], deep[None], [sphere], detail=True)[
        "a link inside the object"][0]
    at_limit = q.copy()
    at_limit[hand.q_index("ring_pip")] = hand.upper[hand.q_index("ring_pip")]
    kinds = grasp_faults(hand, "pinch", at_limit[None], good[None], [sphere], detail=True)
    assert kinds["a joint at a limit"][0]
    assert not grasp_faults(hand, "pinch", q[None], good[None], [sphere], detail=True)[
        "a joint at a limit"][0]
    counts = grasp_faults(hand, "pinch", np.array([q, at_limit]), np.array([good, good]),
                          [sphere, sphere])
    assert counts[1] == counts[0] + 1


def test_overlapping_fingers_are_a_fault(hand):
    q = hand.q_open.copy()
    q[hand.q_index("index_mcp_abd")] = hand.lower[hand.q_index("index_mcp_abd")] + 0.05
    q[hand.q_index("middle_mcp_abd")] = hand.upper[hand.q_index("middle_mcp_abd")] - 0.05
    far = np.eye(4)
    far[:3, 3] = [1.0, 0.0, 0.0]
    kinds = grasp_faults(hand, "hook", q[None], far[None], [objects.Sphere(radius=0.01)],
                         detail=True)
    assert kinds["index overlaps another finger"][0]

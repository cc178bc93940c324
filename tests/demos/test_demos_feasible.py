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


def test_a_link_across_an_edge_between_two_samples_is_a_fault(hand):
    """A box's edge that pokes 1.2 mm into the index's proximal capsule between two of the
    six samples per link of the closing's own clearance (which both clear the box) is
    found: the link's depth is searched along its centre line, not read at six points."""
    from graspviz.contact.chains import link_clearance
    from graspviz.demos.feasible import link_depth

    q = hand.q_open.copy()
    c = hand.joint_centres(q, np.eye(4))["index"]
    mcp, pip = c[-4], c[-3]
    half = 0.5 * hand.link_thickness["index"][-3]
    # a cube turned 45 degrees about the palm's y, one edge up (along y) under the link at
    # 0.3 of it (samples at 0.2 and 0.4), 1.2 mm inside the capsule
    edge = mcp + 0.3 * (pip - mcp) + np.array([0.0, 0.0, -(half - 1.2e-3)])
    side = 0.02
    box = objects.Box(size_x=side, size_y=side, size_z=side)
    c45 = np.cos(np.pi / 4)
    R = np.array([[c45, 0.0, -c45], [0.0, 1.0, 0.0], [c45, 0.0, c45]])   # corner (1, 0, 1) up
    T_box = np.eye(4)
    T_box[:3, :3] = R
    T_box[:3, 3] = edge - R @ np.array([side / 2, 0.0, side / 2])   # that corner at the edge
    posed = box.with_pose(T_box)
    # brute force: 2000 points along the link
    u = np.linspace(0.0, 1.0, 2000)[:, None]
    dense = float(posed.signed_distance(mcp + (pip - mcp) * u).min() - half)
    assert dense == pytest.approx(-1.2e-3, abs=2e-5)
    coarse = link_clearance(hand, [posed], q[None], np.eye(4)[None], ["index"])[0, 0, 0]
    assert coarse > -DEPTH_TOLERANCE                       # six samples miss it
    found = link_depth(hand, [posed], q[None], np.eye(4)[None])
    assert found[0, list(hand.finger_names).index("index"), 0] == pytest.approx(dense, abs=1e-4)
    kinds = grasp_faults(hand, "hook", q[None], T_box[None], [box], detail=True)
    assert kinds["a link inside the object"][0]


def test_the_palm_inside_the_object_is_a_fault(hand):
    q = hand.q_open.copy()
    ball = objects.Sphere(radius=0.02)
    T = np.eye(4)          # the ball's centre 21.5 mm under the palm's face: 1.5 mm deep
    T[:3, 3] = [0.04, 0.0, -0.5 * hand.palm_thickness - 0.0185]
    kinds = grasp_faults(hand, "hook", q[None], T[None], [ball], detail=True)
    assert kinds["the palm inside the object"][0]
    T[:3, 3] = [0.04, 0.0, -0.5 * hand.palm_thickness - 0.0201]
    assert not grasp_faults(hand, "hook", q[None], T[None], [ball], detail=True)[
        "the palm inside the object"][0]


def _dense_depth(hand, q, T_hand_to_world, obj, n=400):
    """Smallest clearance (m) of any link capsule of the hand at ``q``: ``n`` points per
    link's centre line (0.1 mm apart on the thumb's metacarpal), the mug's signed distance."""
    u = np.linspace(0.0, 1.0, n)[:, None]
    worst = np.inf
    for finger, c in hand.joint_centres(q, T_hand_to_world).items():
        th = hand.link_thickness[finger][-(len(c) - 1):]
        for a, b, t in zip(c[:-1], c[1:], th, strict=True):
            worst = min(worst, float(obj.signed_distance(a + (b - a) * u).min()) - t / 2)
    return worst


def test_no_generated_grasp_of_the_mug_family_has_a_link_inside_it(hand):
    """An independent check of the generator's final postures on the mug's parts, with
    dense link samples and the signed distance: the sphere trials of nine subjects on the
    source mug's body (subject 4's left the thumb's metacarpal 1.2 mm inside the mug under
    the six-sample check) and a trial per subject of every type that grasps a mug part."""
    from graspviz.demos.postures import SYNTHETIC_TYPES
    from graspviz.demos.props import demo_object
    from graspviz.demos.synthetic import draw_subject, final_postures, trial_parameters

    sphere = SYNTHETIC_TYPES.index("sphere")
    trials = []
    for s in range(9):   # the trials of graspviz.warping.reference (its sphere: subject 3)
        rng = np.random.default_rng([0, 1 + sphere, 7919, s])
        q, T, _ = final_postures("sphere", ["mug"], np.array([0.040]),
                                 trial_parameters([draw_subject(0, s)], np.array([0])), rng)
        trials.append(("sphere", "mug", 0.040, q[0], T[0]))
    cases = sorted({(t, n, s) for t in SYNTHETIC_TYPES for n, s in demos_objects(t)
                    if n.startswith("mug")})
    for grasp_type, part, size in cases:
        params = trial_parameters([draw_subject(0, s) for s in range(9)], np.arange(9))
        rng = np.random.default_rng([0, 1 + SYNTHETIC_TYPES.index(grasp_type), 7919])
        q, T, _ = final_postures(grasp_type, [part] * 9, np.full(9, size), params, rng)
        trials += [(grasp_type, part, size, q[k], T[k]) for k in range(9)]
    assert len(trials) >= 9 * 9
    for grasp_type, part, size, q, T in trials:
        depth = _dense_depth(hand, q, np.linalg.inv(T), demo_object(part, size))
        assert depth > -DEPTH_TOLERANCE - 5e-5, (grasp_type, part, size, depth)


def demos_objects(grasp_type):
    from graspviz.demos import OBJECTS

    return OBJECTS[grasp_type]

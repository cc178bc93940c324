"""Closing fingers by signed distance, against seed 000's closed-form wrap and analytic cases."""

import numpy as np
import pytest

from graspviz import objects, robots
from graspviz.contact import close_hand, project_to_surface, surface_normals
from graspviz.preshape import optimize_power_grasp_3d


@pytest.fixture(scope="module")
def hand():
    return robots.load_hand("humanlike")


def test_closing_on_a_cylinder_agrees_with_the_closed_form_wrap(hand):
    cyl = objects.Cylinder(radius=0.0255, height=0.12)
    wrap = optimize_power_grasp_3d(hand, cyl).wrap  # seed 000's closed-form contacts
    # seed 000's model is an infinite cylinder: close on a long one, so no cap is in reach
    long = objects.Cylinder(radius=0.0255, height=0.6)
    fingers = ["index", "middle", "ring", "little"]
    closed = close_hand(hand, long, wrap.T_hand_to_world, fingers=fingers)
    idx = [hand.q_index(j) for f in fingers for j in hand.finger_joints[f]]
    assert np.degrees(np.max(np.abs(closed.q[idx] - wrap.q[idx]))) < 0.1
    assert np.all(closed.touching)
    assert np.all(closed.clearance >= 0.0) and np.all(closed.clearance < 1e-3)
    # independent check: no joint centre of any closed finger is inside its link's capsule
    centres = hand.joint_centres(closed.q, wrap.T_hand_to_world)
    for finger in fingers:
        t = np.array(hand.link_thickness[finger][1:])
        radial = np.linalg.norm(centres[finger][1:, :2] - long.centre_of_mass[:2], axis=1)
        assert np.all(radial >= long.radius + t / 2 - 0.5e-3), finger


def test_fingers_with_nothing_to_touch_close_to_their_limits(hand):
    far = objects.Sphere(radius=0.02).with_pose(np.diag([1.0, 1.0, 1.0, 1.0]) @ np.array(
        [[1, 0, 0, 5.0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]))
    closed = close_hand(hand, far, np.eye(4))
    for name in closed.finger_names:
        joints = hand.finger_joints[name]
        idx = [hand.q_index(j) for j in joints[1:]]
        assert np.allclose(closed.q[idx], hand.upper[idx]), name
        first = hand.q_index(joints[0])
        assert closed.q[first] == hand.q_open[first]  # abduction keeps its value
    assert not np.any(closed.touching)


def test_a_start_posture_inside_the_object_does_not_move(hand):
    big = objects.Sphere(radius=0.3)  # the whole hand is inside it
    closed = close_hand(hand, big, np.eye(4))
    assert np.array_equal(closed.q, hand.q_open)
    assert np.all(closed.clearance < 0.0)


def test_closing_on_a_sphere_leaves_every_link_outside_and_touching(hand):
    sphere = objects.Sphere(radius=0.035)
    T = np.eye(4)
    # the palm (normal -z in the palm frame) turned to face world +z, its palmar surface
    # (t0 / 2 = 12.5 mm below the palm frame) just under the ball, the MCPs (x = 75 mm)
    # beneath the ball's centre
    T[:3, :3] = np.diag([1.0, -1.0, -1.0])
    T[:3, 3] = [-0.075, 0.0, -0.035 - 0.0126]
    closed = close_hand(hand, sphere, T, fingers=["index", "middle", "ring", "little"])
    assert np.all(closed.clearance >= 0.0)
    assert closed.touching.sum() >= 3
    on = closed.contacts
    assert np.allclose(np.linalg.norm(on, axis=1), 0.035, atol=1e-7)
    assert np.allclose(closed.normals, on / 0.035, atol=1e-5)


def test_surface_projection_and_normals_on_a_sphere_are_exact():
    rng = np.random.default_rng(1)
    sphere = objects.Sphere(radius=0.05)
    pts = rng.normal(size=(50, 3))
    pts = 0.05 * pts / np.linalg.norm(pts, axis=1, keepdims=True) * rng.uniform(0.8, 1.2, (50, 1))
    on, normals = project_to_surface(sphere, pts)
    assert np.allclose(np.linalg.norm(on, axis=1), 0.05, atol=1e-9)
    assert np.allclose(normals, on / 0.05, atol=1e-6)
    assert np.allclose(surface_normals(sphere, pts), pts / np.linalg.norm(pts, axis=1)[:, None],
                       atol=1e-6)


def test_bad_arguments_are_named(hand):
    cyl = objects.Cylinder()
    with pytest.raises(ValueError, match="unknown fingers"):
        close_hand(hand, cyl, np.eye(4), fingers=["pinky"])
    with pytest.raises(ValueError, match="T_hand_to_world"):
        close_hand(hand, cyl, np.zeros((3, 3)))
    with pytest.raises(ValueError, match="n_samples"):
        close_hand(hand, cyl, np.eye(4), n_samples=1)


def test_closing_joint_by_joint_stops_just_before_an_analytic_contact():
    # one joint at the origin turning a 5 cm link (along x, 4 mm thick) about z towards a
    # wall y = h: its tip touches at sin(theta) = (h - t/2) / L
    from graspviz.contact.closing import ClosingFinger, close_joint_by_joint

    L, half_t, span = 0.05, 0.002, 1.5
    finger = ClosingFinger(name="probe", q_index=[0], points=np.array([[0, 0, 0], [L, 0, 0]],
                                                                         dtype=float),
                           axes=np.array([[0.0, 0.0, 1.0]]), spans=np.array([span]),
                           half_t=np.array([half_t]))

    def wall(h):
        def clearance(a, b, t):
            return h - np.maximum(a[..., 1], b[..., 1]) - t
        return clearance

    for h in (0.01, 0.03, 0.045):
        (theta, touched), = close_joint_by_joint([finger], wall(h))
        expected = np.arcsin((h - half_t) / L)
        assert touched[0] and expected - span / 15**4 <= theta[0] <= expected
    (theta, touched), = close_joint_by_joint([finger], wall(1.0))     # out of reach
    assert not touched[0] and theta[0] == span


def test_closing_many_poses_in_one_batch_gives_each_pose_its_own_closing(hand):
    # a ball under the palm at poses scattered around the one of the test above: some
    # fingers touch, some close to their limits, some start inside; the batch must give
    # every pose exactly (bit for bit) what closing it alone gives
    from graspviz.contact import close_hands

    sphere = objects.Sphere(radius=0.035)
    rng = np.random.default_rng(7)
    poses = []
    for n in range(6):
        T = np.eye(4)
        T[:3, :3] = np.diag([1.0, -1.0, -1.0])
        T[:3, 3] = [-0.075, 0.0, -0.0476] + rng.uniform(-0.02, 0.02, 3)
        q = None if n % 2 else hand.q_open + rng.uniform(0.0, 0.2, hand.nq) * (
            hand.upper - hand.q_open)
        poses.append((T, q))
    batch = close_hands(hand, sphere, poses)
    alone = [close_hand(hand, sphere, T, q_start=q) for T, q in poses]
    assert len({int(c.touching.sum()) for c in alone}) > 1  # the poses differ in outcome
    for b, a in zip(batch, alone, strict=True):
        for field in ("q", "fingertips", "clearance", "tip_clearance", "touching",
                      "contacts", "normals"):
            assert np.array_equal(getattr(b, field), getattr(a, field)), field
    assert close_hands(hand, sphere, []) == []


def test_fingers_of_different_lengths_close_side_by_side_as_alone():
    # a one-joint and a three-joint finger turning towards the wall y = h: the short one is
    # padded in the batch, which must change neither
    from graspviz.contact.closing import ClosingFinger, close_joint_by_joint

    def finger(n):
        return ClosingFinger(name=f"f{n}", q_index=list(range(n)),
                             points=np.array([[0.02 * i, 0.0, 0.0] for i in range(n + 1)]),
                             axes=np.tile([0.0, 0.0, 1.0], (n, 1)), spans=np.full(n, 1.2),
                             half_t=np.full(n, 0.002))

    def clearance(a, b, t):
        return 0.025 - np.maximum(a[..., 1], b[..., 1]) - t

    short, long = finger(1), finger(3)
    together = close_joint_by_joint([short, long], clearance)
    for f, (theta, touched) in zip((short, long), together, strict=True):
        (alone_theta, alone_touched), = close_joint_by_joint([f], clearance)
        assert theta.shape == (len(f.q_index),)
        assert np.array_equal(theta, alone_theta) and np.array_equal(touched, alone_touched)
    # the short finger's tip reaches y = 0.025 - t/2 at sin(theta) = 0.023 / 0.02: out of
    # reach, so it turns to its limit; the long one's first joint touches
    assert not together[0][1][0] and together[0][0][0] == 1.2
    assert together[1][1][0]

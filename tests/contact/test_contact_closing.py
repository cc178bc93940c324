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
        def clearance(requests):
            return [np.min(h - np.maximum(a[..., 1], b[..., 1]) - t, axis=1)
                    for a, b, t in requests]
        return clearance

    for h in (0.01, 0.03, 0.045):
        (theta, touched), = close_joint_by_joint([finger], wall(h))
        expected = np.arcsin((h - half_t) / L)
        assert touched[0] and expected - span / 15**4 <= theta[0] <= expected
    (theta, touched), = close_joint_by_joint([finger], wall(1.0))     # out of reach
    assert not touched[0] and theta[0] == span

"""Batched finger kinematics (graspviz.contact.chains) against Pinocchio and brute force."""

import numpy as np
import pinocchio as pin
import pytest

from graspviz import objects, robots
from graspviz.contact import (
    chain_points,
    chain_state,
    finger_chains,
    finger_overlap,
    link_clearance,
)


@pytest.fixture(scope="module", params=["humanlike", "allegro"])
def hand(request):
    return robots.load_hand(request.param)


def _random_pose(rng):
    T = np.eye(4)
    T[:3, :3] = pin.exp3(rng.normal(size=3))
    T[:3, 3] = rng.normal(0.0, 0.1, 3)
    return T


def test_product_of_exponentials_is_pinocchios_forward_kinematics(hand):
    rng = np.random.default_rng(0)
    chains = finger_chains(hand)
    model, data = hand.model, hand.model.createData()
    Q = rng.uniform(hand.lower, hand.upper, (6, hand.nq))
    T = np.array([_random_pose(rng) for _ in Q])
    centres, axes = chain_state(chains, Q[:, chains.q_index], T[:, None])
    for n, q in enumerate(Q):
        pin.computeJointJacobians(model, data, q)
        assert np.allclose(chain_points(chains, q[chains.q_index], T[n])[:, -1],
                           hand.fingertips(q, T[n]), atol=1e-12)
        for f, name in enumerate(chains.names):
            for j, joint in enumerate(hand.finger_joints[name]):
                jid = model.getJointId(joint)
                axis = data.J[3:, model.idx_vs[jid]]
                assert np.allclose(axes[n, f, j], T[n, :3, :3] @ axis / np.linalg.norm(axis))
                assert np.allclose(centres[n, f, j],
                                   T[n, :3, :3] @ data.oMi[jid].translation + T[n, :3, 3])


def test_link_clearance_is_the_capsules_distance_to_a_sphere():
    hand = robots.load_hand("humanlike")
    sphere = objects.Sphere(radius=0.02).with_pose(np.array(
        [[1, 0, 0, 0.13], [0, 1, 0, 0.0], [0, 0, 1, -0.03], [0, 0, 0, 1.0]]))
    rng = np.random.default_rng(2)
    Q = rng.uniform(hand.lower, hand.upper, (5, hand.nq))
    got = link_clearance(hand, sphere, Q, np.eye(4), n_link_samples=200)
    for n, q in enumerate(Q):
        for f, finger in enumerate(hand.finger_names):
            pts = hand.joint_centres(q)[finger]
            pts = pts[-4:]  # the closing joints' centres and the tip
            for k in range(3):
                a, b = pts[k], pts[k + 1]
                c = sphere.centre_of_mass
                u = np.clip(np.dot(c - a, b - a) / np.dot(b - a, b - a), 0.0, 1.0)
                exact = np.linalg.norm(a + u * (b - a) - c) - 0.02
                exact -= 0.5 * hand.link_thickness[finger][k + 1]
                assert got[n, f, k] == pytest.approx(exact, abs=2e-5)


def test_finger_overlap_matches_a_dense_pairwise_distance():
    hand = robots.load_hand("humanlike")
    rng = np.random.default_rng(3)
    Q = rng.uniform(hand.lower, hand.upper, (4, hand.nq))
    got = finger_overlap(hand, Q, np.eye(4), "thumb", ["index", "middle"], n_link_samples=30)
    u = np.linspace(0, 1, 30)[:, None]
    for n, q in enumerate(Q):
        best = np.inf
        centres = hand.joint_centres(q)
        thumb = centres["thumb"][-4:]
        for other in ("index", "middle"):
            pts = centres[other][-4:]
            for i in range(3):
                A = thumb[i] + (thumb[i + 1] - thumb[i]) * u
                for k in range(3):
                    B = pts[k] + (pts[k + 1] - pts[k]) * u
                    d = np.linalg.norm(A[:, None] - B[None], axis=-1).min()
                    d -= 0.5 * (hand.link_thickness["thumb"][i + 1]
                                + hand.link_thickness[other][k + 1])
                    best = min(best, d)
        assert got[n] == pytest.approx(best, abs=1e-9)


def test_unknown_or_mixed_fingers_are_refused():
    hand = robots.load_hand("humanlike")
    with pytest.raises(ValueError, match="unknown fingers"):
        finger_chains(hand, ["pinky"])
    assert finger_chains(hand) is finger_chains(hand)  # built once per hand


@pytest.mark.parametrize("name", ["humanlike", "allegro"])
def test_the_closing_chains_are_pinocchios_kinematics_at_q_open(name):
    # the preshape's closing chains (product of exponentials from q = 0) against Pinocchio's
    # own forward kinematics and joint Jacobian at q_open, read directly
    from graspviz.contact.chains import closing_chains
    from graspviz.robots import load_hand

    hand = load_hand(name)
    chains = closing_chains(hand)
    model, data = hand.model, hand.model.createData()
    q = np.asarray(hand.q_open, dtype=float)
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    palm = data.oMf[model.getFrameId(hand.palm_frame)]
    R_inv = palm.rotation.T
    for f, finger in enumerate(chains.names):
        K = chains.q_index.shape[1]
        for k, joint in enumerate(hand.finger_joints[finger][-K:]):
            jid = model.getJointId(joint)
            assert chains.q_index[f, k] == model.idx_qs[jid]
            np.testing.assert_allclose(chains.points[f, k],
                                       R_inv @ (data.oMi[jid].translation - palm.translation),
                                       atol=1e-12)
            axis = R_inv @ data.J[3:, model.idx_vs[jid]]
            np.testing.assert_allclose(chains.axes[f, k], axis / np.linalg.norm(axis),
                                       atol=1e-12)
        tip = data.oMf[model.getFrameId(hand.fingertip_frames[hand.finger_names.index(finger)])]
        np.testing.assert_allclose(chains.points[f, -1],
                                   R_inv @ (tip.translation - palm.translation), atol=1e-12)
    planar = {n: p is not None for n, p in zip(chains.names, chains.planar, strict=True)}
    if name == "humanlike":
        assert all(planar.values())
    else:   # the Allegro thumb is straight along joint 13's axis at q_open: not planar
        assert not planar["thumb"] and sum(planar.values()) == len(planar) - 1

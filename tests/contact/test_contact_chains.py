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

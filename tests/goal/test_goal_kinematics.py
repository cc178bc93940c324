"""The fingertip map and its Jacobian against finite differences and Pinocchio."""

import numpy as np
import pinocchio as pin
import pytest
from scipy.spatial.transform import Rotation

from graspviz.goal import LatentHand, pose_to_vector, vector_to_pose


def _fd(lh, y, eps=1e-6):
    J = np.zeros((lh.n_tasks, lh.n_unknowns))
    for i in range(lh.n_unknowns):
        e = np.zeros(lh.n_unknowns)
        e[i] = eps
        J[:, i] = (lh.fingertips(lh.integrate(y, e))
                   - lh.fingertips(lh.integrate(y, -e))).reshape(-1) / (2 * eps)
    return J


@pytest.mark.parametrize("seed", range(5))
def test_jacobian_matches_central_differences_to_1e6(allegro, spaces, seed):
    rng = np.random.default_rng(seed)
    space = spaces["multi"]
    lh = LatentHand(allegro, space, range(4))
    y = np.concatenate([rng.uniform(-0.5, 0.5, 3), Rotation.random(random_state=seed).as_rotvec(),
                        rng.uniform(space.latent_lower, space.latent_upper)])
    _, J = lh.fingertips_and_jacobian(y)
    assert np.max(np.abs(J - _fd(lh, y))) < 1e-6


def test_clipped_joints_have_no_influence_and_the_jacobian_still_matches(allegro, spaces):
    space = spaces["tripod"]
    lh = LatentHand(allegro, space, range(4))
    y = np.concatenate([[0.1, 0.0, 0.2], [0.3, -0.2, 0.1], space.latent_upper * 0.999])
    q, free = lh.posture(y[6:])
    assert not free.all()  # some joint beyond its limit at the top of the range
    assert np.all(q >= allegro.lower) and np.all(q <= allegro.upper)
    _, J = lh.fingertips_and_jacobian(y)
    assert np.max(np.abs(J - _fd(lh, y, 1e-7))) < 1e-6


def test_fingertips_equal_the_hands_forward_kinematics(allegro, spaces):
    space = spaces["surrounding"]
    lh = LatentHand(allegro, space, (2, 0))  # middle then thumb: the order is the tasks'
    g = np.array([0.5, -0.1, 0.2, 0.0, 0.1])
    T = vector_to_pose(np.array([0.2, -0.1, 0.3, 0.4, 1.0, -2.0]))
    y = np.concatenate([pose_to_vector(T), g])
    q, _ = space.to_joints_clipped(g)
    expected = allegro.fingertips(q, T)[[2, 0]]
    assert np.allclose(lh.fingertips(y), expected, atol=1e-12)


def test_the_step_is_applied_on_se3(allegro, spaces):
    lh = LatentHand(allegro, spaces["multi"], range(4))
    y = np.concatenate([[0.1, 0.2, 0.3], [2.5, 0.5, -1.0], np.zeros(5)])
    dy = np.concatenate([[0.01, -0.02, 0.03], [0.2, -0.1, 0.3], np.ones(5) * 0.1])
    out = lh.integrate(y, dy)
    M = pin.SE3(vector_to_pose(y)) * pin.exp6(dy[:6])
    assert np.allclose(vector_to_pose(out), M.homogeneous, atol=1e-12)
    assert np.allclose(out[6:], y[6:] + dy[6:])

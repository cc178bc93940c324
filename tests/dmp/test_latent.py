"""Latent-space DMPs: one phase, Fig. 5's mean shapes, q = m + K g, the orientation on SO(3)."""

import numpy as np
import pinocchio as pin
import pytest

from graspviz.dmp import (
    LatentDMP,
    OrientationDMP,
    normalised_shapes,
    reach_demonstrations,
)
from graspviz.errors import InputError
from graspviz.synergies import grasp_space


@pytest.fixture(scope="module")
def tripod():
    space = grasp_space("tripod", "allegro")
    demos = reach_demonstrations("tripod")
    return space, demos, LatentDMP(space).fit(demos)


def test_demonstrations_are_labelled_synthetic_and_repeat():
    a = reach_demonstrations("tripod", seed=0)
    b = reach_demonstrations("tripod", seed=0)
    assert a.source.startswith("synthetic") and "seed 0" in a.source
    assert "reach_demonstrations" in a.source
    assert np.array_equal(a.q, b.q) and np.array_equal(a.wrist_position, b.wrist_position)
    R = a.wrist_rotation
    assert np.allclose(np.einsum("ntji,ntjk->ntik", R, R), np.eye(3), atol=1e-9)


def test_every_dmp_runs_on_one_canonical_system(tripod):
    _, _, ldmp = tripod
    systems = {id(d.canonical) for d in ldmp.dmps.values()}
    assert systems == {id(ldmp.canonical)}
    assert ldmp.orientation.canonical is ldmp.canonical


def test_phase_is_shared_by_all_dimensions(tripod):
    _, _, ldmp = tripod
    roll = ldmp.rollout(n_steps=80, tau=1.3)
    expected = np.exp(-ldmp.canonical.alpha_x * roll.t / 1.3)
    assert np.allclose(roll.x, expected)
    # each part rolled out on its own, with the same timing, sees the very same phase
    for dmp in ldmp.dmps.values():
        assert np.array_equal(dmp.rollout(tau=1.3, n_steps=80).x, roll.x)
    # the canonical system changes the phase for all parts at once
    ldmp.canonical.alpha_x = 2.0
    try:
        for dmp in ldmp.dmps.values():
            assert np.allclose(dmp.rollout(tau=1.3, n_steps=80).x, np.exp(-2.0 * roll.t / 1.3))
    finally:
        ldmp.canonical.alpha_x = np.log(100.0)


def test_mean_shapes_are_normalised_and_reproduced(tripod):
    _, _, ldmp = tripod
    for name, dmp in ldmp.dmps.items():
        shape = ldmp.shapes[name]
        assert np.allclose(shape.mean[0], 0.0) and np.allclose(shape.mean[-1], 1.0)
        traj = dmp.rollout()
        rms = np.sqrt(np.mean((traj.y - shape.mean) ** 2, axis=0))
        assert np.all(rms < 0.01), (name, rms)  # amplitude 1: RMS below 1 %


def test_amplitude_weighted_mean_is_the_least_squares_shape():
    # brute force: for each u, the s minimising sum_i (y_i(u) - y_i(0) - a_i s)^2
    rng = np.random.default_rng(3)
    t = np.tile(np.linspace(0.0, 1.0, 20), (6, 1))
    y = np.cumsum(rng.normal(size=(6, 20, 2)), axis=1)
    sh = normalised_shapes(t, y)
    shifted = y - y[:, :1]
    a = shifted[:, -1]
    for d in range(2):
        for k in range(1, 19):
            grid = np.linspace(-5, 5, 20001)
            cost = ((shifted[:, k, d][:, None] - a[:, d][:, None] * grid) ** 2).sum(axis=0)
            assert sh.mean[k, d] == pytest.approx(grid[cost.argmin()], abs=1e-3)
    plain = normalised_shapes(t, y, weighting="plain", min_fraction=0.0)
    assert np.allclose(plain.mean[1:-1], np.mean(shifted / a[:, None], axis=0)[1:-1])


def test_outputs_are_mapped_back_with_q_equals_m_plus_K_g(tripod):
    space, _, ldmp = tripod
    roll = ldmp.rollout()
    q, _ = space.to_joints_clipped(roll.g)
    assert np.allclose(roll.q, q)
    assert np.allclose(roll.q, np.clip(space.mean + roll.g @ space.basis.T, space.lower,
                                       space.upper))


def test_reaches_new_latent_and_wrist_goals(tripod):
    space, _, ldmp = tripod
    g0, g1 = np.zeros(5), np.array([1.0, -0.5, 0.2, 0.1, 0.0])
    T0, T1 = np.eye(4), np.eye(4)
    T0[:3, 3] = [0.3, -0.2, 0.4]
    T1[:3, :3] = pin.exp3(np.array([0.4, -1.2, 2.0]))
    T1[:3, 3] = [0.0, 0.1, 0.1]
    roll = ldmp.rollout(g0, g1, T0, T1)
    assert np.allclose(roll.g[0], g0) and np.allclose(roll.T_wrist[0], T0)
    assert np.abs(roll.g[-1] - g1).max() < 1e-3 * np.abs(g1 - g0).max()
    assert np.linalg.norm(roll.wrist_position[-1] - T1[:3, 3]) < 1e-3 * 0.5
    R = roll.wrist_rotation
    assert np.allclose(np.einsum("tji,tjk->tik", R, R), np.eye(3), atol=1e-12)
    assert np.allclose(np.linalg.det(R), 1.0)
    assert np.linalg.norm(pin.log3(T1[:3, :3].T @ R[-1])) < 1e-3 * np.linalg.norm(
        pin.log3(T1[:3, :3]))


def test_orientation_dmp_output_is_a_rotation_and_reaches_the_goal():
    # a demonstration: slerp with a minimum-jerk profile about a fixed axis
    t = np.linspace(0.0, 1.0, 101)
    s = 10 * t**3 - 15 * t**4 + 6 * t**5
    R0 = pin.exp3(np.array([0.2, 0.1, -0.3]))
    axis = np.array([1.0, 2.0, -0.5]) / np.linalg.norm([1.0, 2.0, -0.5])
    R = np.array([R0 @ pin.exp3(axis * 2.5 * sk) for sk in s])
    dmp = OrientationDMP().fit(t, R)
    rep = dmp.rollout()
    angle = [np.linalg.norm(pin.log3(a.T @ b)) for a, b in zip(rep.R, R, strict=True)]
    assert max(angle) < 0.01 * 2.5  # reproduced within 1 % of the 2.5 rad turn
    # a new goal almost half a turn away (no wrap: the log map, not Euler angles)
    goal = pin.exp3(np.array([0.0, 0.0, 3.0]))
    out = dmp.rollout(R0=np.eye(3), R_goal=goal, tau=2.0)
    Rs = out.R
    assert np.allclose(np.einsum("tji,tjk->tik", Rs, Rs), np.eye(3), atol=1e-12)
    assert np.allclose(np.linalg.det(Rs), 1.0)
    assert np.linalg.norm(pin.log3(goal.T @ Rs[-1])) < 1e-3 * 3.0
    assert np.linalg.norm(out.omega[-1]) < 0.05
    # the goal's own orientation: the DMP stays there (a = 0)
    still = dmp.rollout(R0=goal, R_goal=goal)
    assert np.allclose(still.R, goal)


def test_seeded_results_repeat():
    space = grasp_space("lateral", "allegro")
    a = LatentDMP(space).fit(reach_demonstrations("lateral", seed=1)).rollout()
    b = LatentDMP(space).fit(reach_demonstrations("lateral", seed=1)).rollout()
    assert np.array_equal(a.q, b.q) and np.array_equal(a.T_wrist, b.T_wrist)


def test_bad_input(tripod):
    space, demos, ldmp = tripod
    with pytest.raises(InputError, match=r"g_goal must have shape \(5,\)"):
        ldmp.rollout(g_goal=np.zeros(4))
    with pytest.raises(InputError, match="T_wrist_goal"):
        ldmp.rollout(T_wrist_goal=np.zeros((4, 4)))
    with pytest.raises(InputError, match=r"tau must be in \[0.001"):
        ldmp.rollout(tau=-0.5)
    with pytest.raises(InputError, match="space must be a graspviz.synergies.GraspSpace"):
        LatentDMP("tripod")
    with pytest.raises(InputError, match=r"n_basis must be .*\[1, 1000\]"):
        LatentDMP(space, n_basis=0)
    with pytest.raises(InputError, match="grasp_type must be one of"):
        reach_demonstrations("fist")
    with pytest.raises(InputError, match="weighting must be one of"):
        LatentDMP(space).fit(demos, weighting="median")
    with pytest.raises(InputError, match=r"R must have shape \(T, 3, 3\)"):
        OrientationDMP().fit(np.linspace(0, 1, 5), np.zeros((5, 3)))

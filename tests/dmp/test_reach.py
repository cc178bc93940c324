"""Reach and grasp on Panda + Allegro, and the "rollout" stage through the controller."""

from types import SimpleNamespace

import numpy as np
import pinocchio as pin
import pytest

from graspviz.controller import Controller, hand_pose_facing_down
from graspviz.dmp import LatentDMP, reach_and_grasp, reach_demonstrations
from graspviz.dmp.reach import POSITION_TOL, ROTATION_TOL
from graspviz.errors import InputError
from graspviz.robots import load_robot
from graspviz.synergies import grasp_space


@pytest.fixture(scope="module")
def setup():
    robot = load_robot("panda", "allegro")
    space = grasp_space("tripod", "allegro")
    ldmp = LatentDMP(space).fit(reach_demonstrations("tripod"))
    T_base = np.eye(4)
    T_base[:3, 3] = [-0.45, 0.0, 0.0]
    T_goal = hand_pose_facing_down(robot.hand, 0.15)
    T_goal[:3, 3] = [0.02, 0.05, 0.14]
    g_goal = np.array([0.8, 0.3, -0.1, 0.0, 0.05])
    res = reach_and_grasp(robot, ldmp, T_goal, g_goal, T_base_to_world=T_base, n_steps=50,
                          lift_height=0.1, lift_steps=20)
    return robot, space, ldmp, T_base, T_goal, g_goal, res


def test_ends_the_reach_with_the_wrist_at_the_goal(setup):
    robot, *_, T_base, T_goal, _, res = setup
    assert res.reached
    # independent check: forward kinematics of the returned configuration
    T = T_base @ robot.T_palm_to_root(res.q[res.reach_end])
    assert np.linalg.norm(T[:3, 3] - T_goal[:3, 3]) < POSITION_TOL
    assert np.linalg.norm(pin.log3(T_goal[:3, :3].T @ T[:3, :3])) < ROTATION_TOL


def test_arm_joints_stay_within_their_limits(setup):
    robot, *_, res = setup
    lo, hi = robot.model.lowerPositionLimit, robot.model.upperPositionLimit
    assert np.all(res.q >= lo - 1e-12) and np.all(res.q <= hi + 1e-12)


def test_one_synchronised_trajectory_of_arm_and_hand(setup):
    robot, space, ldmp, _, _, g_goal, res = setup
    assert res.q.shape == (70, robot.nq) and res.t.shape == (70,)
    assert np.all(np.diff(res.t) > 0)
    assert res.segment.count("reach") == 50 and res.segment.count("lift") == 20
    # the hand follows q = m + K g at every sample of the reach
    hand = np.array([robot.hand_q(q) for q in res.q[:50]])
    assert np.allclose(hand, space.to_joints_clipped(res.g[:50])[0])
    assert np.allclose(res.g[res.reach_end], g_goal,
                       atol=1e-3 * np.abs(g_goal - res.g[0]).max())
    # the hand moves while the arm still moves (one phase): a quarter of the latent change
    # has come while the wrist still has more than 30 % of its way to go (measured 70 %; the
    # hand first opens to its preshape, so half of the change comes only near the end)
    path = res.T_wrist[:50, :3, 3]
    left = np.linalg.norm(path - path[-1], axis=1) / np.linalg.norm(path[0] - path[-1])
    change = np.linalg.norm(res.g[:50] - res.g[0], axis=1) / np.linalg.norm(g_goal - res.g[0])
    k = int(np.argmax(change >= 0.25))
    assert left[k] > 0.3
    # the phase: one canonical system, 0.01 at the end of the reach
    assert res.phase[0] == 1.0 and res.phase[res.reach_end] == pytest.approx(0.01)


def test_lifts_at_the_end(setup):
    robot, *_, T_base, T_goal, _, res = setup
    rise = res.T_wrist[-1, :3, 3] - res.T_wrist[res.reach_end, :3, 3]
    assert np.allclose(rise, [0.0, 0.0, 0.1], atol=2e-3)
    assert np.allclose(res.fingertips_lifted - res.fingertips, [0.0, 0.0, 0.1], atol=3e-3)
    fk = robot.fingertips(res.q[res.reach_end]) + T_base[:3, 3]
    assert np.allclose(res.fingertips, fk)


def test_seeded_results_repeat(setup):
    robot, space, ldmp, T_base, T_goal, g_goal, res = setup
    again = reach_and_grasp(robot, ldmp, T_goal, g_goal, T_base_to_world=T_base, n_steps=50,
                            lift_height=0.1, lift_steps=20)
    assert np.array_equal(again.q, res.q)


def test_bad_input(setup):
    robot, space, ldmp, _, T_goal, g_goal, _ = setup
    with pytest.raises(InputError, match=r"g_goal must have shape \(5,\)"):
        reach_and_grasp(robot, ldmp, T_goal, np.zeros(3))
    with pytest.raises(InputError, match="T_wrist_goal must be a finite"):
        reach_and_grasp(robot, ldmp, np.eye(3), g_goal)
    with pytest.raises(InputError, match=r"lift_height must be in \[0, 0.5\] m"):
        reach_and_grasp(robot, ldmp, T_goal, g_goal, lift_height=-0.1)
    with pytest.raises(InputError, match="fitted graspviz.dmp.LatentDMP"):
        reach_and_grasp(robot, LatentDMP(space), T_goal, g_goal)
    human = LatentDMP(grasp_space("tripod", "humanlike")).fit(
        reach_demonstrations("tripod", "humanlike"))
    with pytest.raises(InputError, match="the grasp space is for the joints of"):
        reach_and_grasp(robot, human, T_goal, g_goal)


def test_rollout_stage_applies_to_an_arm_with_a_mapped_hand_only():
    assert "rollout" not in Controller().stages
    assert "rollout" not in Controller(object="box", robot="alex_psyonic").stages
    assert Controller(robot="panda+allegro").stages[-1] == "rollout"
    assert "rollout" not in Controller(robot="panda+allegro", plan_grasps=True).stages


@pytest.fixture(scope="module")
def ran():
    ctrl = Controller(robot="panda+allegro", grasp_type="tripod")
    return ctrl, ctrl.run_stage("rollout")


def test_rollout_stage_default_goal_and_scene(ran):
    ctrl, result = ran
    assert "grasp_space" in ctrl.results  # run first
    assert result.goal_source.startswith("default")
    assert result.reach.reached
    assert ctrl.latent_dmp is result.latent_dmp
    top = ctrl.object.to_world(ctrl.object_mesh()[0])[:, 2].max()
    T = result.reach.T_wrist[result.reach.reach_end]
    assert T[2, 3] == pytest.approx(top + 0.05, abs=1e-3)
    scene = ctrl.scene()
    pieces = [n for n in scene.names() if n.startswith("rollout/wrist/") and n[-1].isdigit()]
    assert len(pieces) == 8
    colors = [scene.get(n).color for n in pieces]
    assert colors[0][2] > colors[0][0] and colors[-1][0] > colors[-1][2]  # blue to red
    frames = scene.animation.frames
    assert len(frames) == len(result.reach.t)
    assert np.allclose(frames[-1].robots["robot"], result.reach.q[-1])
    moved = np.abs(frames[-1].robots["robot"] - frames[0].robots["robot"]).max()
    assert moved > 0.1


def test_rollout_stage_uses_a_goal_stage_result_when_there_is_one(ran):
    ctrl, first = ran
    T = first.reach.T_wrist[first.reach.reach_end].copy()
    T[:3, 3] += [0.03, -0.02, 0.01]
    g = np.array([0.5, 0.0, 0.1, 0.0, 0.0])
    ctrl.results["goal"] = SimpleNamespace(T_hand_to_world=T, g=g)
    try:
        result = ctrl.stage("rollout").run(ctrl.context("rollout"))
    finally:
        del ctrl.results["goal"]
    assert result.goal_source.startswith("goal estimation")
    end = result.reach.T_wrist[result.reach.reach_end]
    assert np.linalg.norm(end[:3, 3] - T[:3, 3]) < POSITION_TOL
    g0 = result.reach.g[0]
    assert np.allclose(result.reach.g[result.reach.reach_end], g,
                       atol=1e-3 * np.abs(g - g0).max())

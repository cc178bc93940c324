"""The arm's joints as a controller input (``arm_q``), ``set_arm_joint``, ``stale()`` and
``input_owner``: checked against the robot's own limits and Pinocchio's kinematics."""

from __future__ import annotations

import numpy as np
import pytest

from graspviz.controller import Controller
from graspviz.errors import InputError
from graspviz.pipeline import Stage


@pytest.fixture(scope="module")
def panda():
    return Controller(robot="panda+allegro", stages=[])


def test_arm_q_starts_at_home_and_moves_the_palm_by_forward_kinematics(panda):
    c = panda
    robot = c.robot_model
    home = robot.q_home[robot.arm_q_indices]
    np.testing.assert_array_equal(c.arm_q, home)
    q = home.copy()
    q[1] += 0.3
    c.set(arm_q=q)
    full = c.robot_q
    np.testing.assert_allclose(full[robot.arm_q_indices], q)
    np.testing.assert_allclose(robot.hand_q(full), c.hand_q)  # the hand keeps its joints
    T = c.T_robot_base_to_world
    np.testing.assert_allclose(c.T_hand_to_world, T @ robot.T_palm_to_root(full))
    np.testing.assert_allclose(c.fingertips(),
                               robot.fingertips(full) @ T[:3, :3].T + T[:3, 3])
    assert c.scene().get("robot").q[robot.arm_q_indices[1]] == pytest.approx(q[1])
    c.set(arm_q=None)
    np.testing.assert_array_equal(c.arm_q, home)


def test_set_arm_joint_sets_one_joint_and_checks_its_limits(panda):
    c = panda
    robot = c.robot_model
    name = robot.arm_joint_names[3]
    i = robot.arm_q_indices[3]
    lo, hi = robot.model.lowerPositionLimit[i], robot.model.upperPositionLimit[i]
    before = c.arm_q.copy()
    c.set_arm_joint(name, (lo + hi) / 2)
    assert c.arm_q[3] == pytest.approx((lo + hi) / 2)
    np.testing.assert_array_equal(np.delete(c.arm_q, 3), np.delete(before, 3))
    with pytest.raises(InputError, match=rf"arm_q\[3\] \({name}\) must be in .*got"):
        c.set_arm_joint(name, hi + 0.1)
    assert c.arm_q[3] == pytest.approx((lo + hi) / 2)  # a bad value changes nothing
    with pytest.raises(InputError, match="no arm joint 'index_mcp'"):
        c.set_arm_joint("index_mcp", 0.0)
    with pytest.raises(InputError, match=r"arm_q must have shape \(7,\)|shape"):
        c.set(arm_q=[0.0, 0.1])
    with pytest.raises(InputError, match="arm_q"):
        c.set(arm_q=[True] * 7)
    c.set(arm_q=None)


def test_arm_q_needs_a_robot_and_a_new_model_puts_the_arm_home():
    c = Controller(stages=[])
    with pytest.raises(InputError, match="needs a robot"):
        c.set(arm_q=[0.0] * 7)
    with pytest.raises(InputError, match="no robot is selected"):
        c.set_arm_joint("panda_joint1", 0.1)
    c.set(robot="panda+allegro")
    c.set_arm_joint("panda_joint1", 0.4)
    with pytest.raises(InputError, match="separate calls"):
        c.set(robot="ur5+allegro", arm_q=[0.0] * 6)
    c.set(robot="ur5+allegro")
    assert c.inputs["arm_q"] is None
    robot = c.robot_model
    np.testing.assert_array_equal(c.arm_q, robot.q_home[robot.arm_q_indices])


class _Reads(Stage):
    name, inputs = "reads_arm", ("arm_q",)

    def run(self, controller, options, progress):
        return controller.arm_q.copy()


class _Places(Stage):
    """Puts the hand at a fixed posture (as the preshape optimum does)."""

    name, inputs = "places", ("hand", "robot")

    def run(self, controller, options, progress):
        return controller.hand.q_open + 0.05

    def hand_state(self, controller, result):
        return result, np.eye(4)

    def draw(self, controller, result, scene):
        scene.add_points("places/marker", np.zeros((1, 3)), "red")


def test_a_stage_reading_arm_q_is_invalidated_by_it():
    c = Controller(robot="panda+allegro", stages=[_Reads()])
    first = c.run_stage("reads_arm")
    assert c.set_arm_joint("panda_joint2", 0.2) == ["reads_arm"]
    assert c.run_stage("reads_arm")[1] == pytest.approx(0.2) and first[1] != 0.2


def test_stale_names_results_the_hand_has_left_and_the_scene_can_leave_them_out():
    c = Controller(stages=[_Places()])
    c.run_stage("places")
    assert c.stale() == []
    assert "places/marker" in c.scene(include_stale=False).names()
    q = c.hand_q.copy()
    q[0] = c.hand.lower[0]
    c.set(q=q)
    assert c.stale() == ["places"] and "places" in c.done  # current, but left
    assert "places/marker" in c.scene().names()
    assert "places/marker" not in c.scene(include_stale=False).names()
    assert "hand" not in c.scene(include_hand=False).names()


def test_input_owner_names_the_stage_that_declares_an_input():
    c = Controller()
    assert c.input_owner("grasp_type") == "grasp_space"
    assert c.input_owner("object_x") is None
    with pytest.raises(InputError, match="unknown input 'nope'"):
        c.input_owner("nope")

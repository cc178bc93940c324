"""The "goal" stage through an unmodified controller: activation, result, scene, animation."""

import numpy as np
import pytest

from graspviz import Controller
from graspviz.errors import InputError
from graspviz.goal import contacts_for_hand
from graspviz.stages.goal import GoalStageResult


@pytest.fixture(scope="module")
def goal_run():
    ctrl = Controller(object="mug", hand="allegro", estimate_goal=True, object_yaw=0.5,
                      options={"warp": {"n_points": 300}}, warp_grasp="multi")
    ctrl.run()
    return ctrl, ctrl.results["goal"]


def test_the_stage_runs_only_when_asked_and_on_a_mug():
    ctrl = Controller(object="mug")
    assert "goal" not in ctrl.stages and ctrl.goal is None
    ctrl.set(estimate_goal=True)
    assert ctrl.stages == ["grasp_space", "warp", "goal"]
    ctrl.set(object="cylinder")
    assert "goal" not in ctrl.stages
    with pytest.raises(InputError, match="estimate_goal"):
        ctrl.set(estimate_goal="yes")


def test_the_result_reaches_the_warped_contacts_of_the_allegro_fingers(goal_run):
    ctrl, result = goal_run
    assert isinstance(result, GoalStageResult) and ctrl.goal is result.goal
    warped = ctrl.results["warp"]
    contacts, fingers = contacts_for_hand(ctrl.hand, warped.contacts.points, warped.fingers)
    assert fingers == ("thumb", "index", "middle", "ring")  # the little finger's is dropped
    assert np.allclose(result.goal.contacts, contacts)
    assert result.T_hand_to_world.shape == (4, 4) and result.g.shape == (5,)
    tips = ctrl.hand.fingertips(result.q, result.T_hand_to_world)
    assert np.allclose(tips, result.goal.fingertips)
    assert result.goal.mean_error < result.goal.history_errors[0]
    # without a robot the hand itself is shown at the goal
    assert np.allclose(ctrl.T_hand_to_world, result.T_hand_to_world)


def test_the_scene_shows_contacts_fingertips_and_the_iterations(goal_run):
    ctrl, result = goal_run
    scene = ctrl.scene()
    names = scene.names()
    for name in ("warp/contacts", "goal/fingertips", "goal/errors", "goal/label"):
        assert name in names
    anim = scene.animation
    assert len(anim.frames) == result.goal.iterations + 1
    first, last = anim.frames[0], anim.frames[-1]
    assert np.allclose(last.points["goal/fingertips"], result.goal.fingertips)
    assert np.allclose(last.transforms["hand"], result.T_hand_to_world, atol=1e-9)
    assert np.allclose(first.transforms["hand"][:3, :3] @ ctrl.hand.distal, [0, 0, -1])


def test_a_changed_warp_drops_the_goal_and_options_are_checked(goal_run):
    ctrl, _ = goal_run
    assert "goal" in ctrl.set(warp_grasp="lateral")
    with pytest.raises(InputError, match=r"goal.precision"):
        ctrl.set(options={"goal": {"precision": -1.0}})
    with pytest.raises(InputError, match=r"goal.restarts"):
        ctrl.set(options={"goal": {"restarts": 5}})


def test_the_human_like_hand_reaches_its_own_warped_contacts_closer(goal_run):
    # lesson 06: the contacts come from the human-like hand, which gets a few millimetres
    # in the Surrounding space where the Allegro hand gets more than a centimetre
    errors = {}
    for hand in ("humanlike", "allegro"):
        ctrl = Controller(object="mug", hand=hand, estimate_goal=True,
                          options={"warp": {"n_points": 300}}, warp_grasp="surrounding")
        ctrl.run()
        errors[hand] = ctrl.goal.mean_error
        assert len(ctrl.goal.fingers) == len(ctrl.hand.finger_names)
    assert errors["humanlike"] < 0.005 < 0.01 < errors["allegro"]

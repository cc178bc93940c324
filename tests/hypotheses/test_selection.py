"""Inverse kinematics, selection of the first reachable grasp, and the execution plan."""

import dataclasses

import numpy as np
import pytest

from graspviz import robots
from graspviz.hypotheses import select, solve_ik
from graspviz.objects import pose_xyz_yaw

BASE = np.eye(4)
BASE[:3, 3] = (-0.3, 0.29, 0.4)   # where the controller stands Alex


def test_ik_reaches_poses_made_by_forward_kinematics_within_limits(alex):
    rng = np.random.default_rng(1)
    idx = alex.arm_q_indices
    lo, hi = alex.model.lowerPositionLimit[idx], alex.model.upperPositionLimit[idx]
    reached = 0
    for _ in range(10):
        q = alex.q_home.copy()
        q[idx] = lo + (hi - lo) * rng.uniform(0.2, 0.8, len(idx))
        target = alex.T_palm_to_root(q)
        res = solve_ik(alex, target)
        assert np.all(res.q[idx] >= lo - 1e-12) and np.all(res.q[idx] <= hi + 1e-12)
        if res.reached:
            reached += 1
            got = alex.T_palm_to_root(res.q)
            assert np.linalg.norm(got[:3, 3] - target[:3, 3]) <= 1e-3
        # joints outside the arm never move
        others = np.setdiff1d(np.arange(alex.nq), idx)
        assert np.array_equal(res.q[others], alex.q_home[others])
    assert reached >= 8


def test_ik_reports_a_target_out_of_reach(alex):
    far = np.eye(4)
    far[:3, 3] = (3.0, 0.0, 0.0)
    res = solve_ik(alex, far)
    assert not res.reached and res.position_error > 1.0 and res.starts == 4


def _on_table(obj):
    return pose_xyz_yaw(0.0, 0.0, 0.2, 0.0)  # standing on a table 0.2 - h/2 high


def test_selection_skips_unreachable_hypotheses_and_takes_the_first_reachable(
        alex, box_hypotheses):
    obj, H = box_hypotheses
    T_obj = _on_table(obj)
    side = [h for h in H if abs(h.approach[2]) < 0.2]   # from the side
    ranked = [h for h in side if select([h], alex, T_obj, BASE, obj=obj, plan=False).found][:6]
    assert len(ranked) == 6
    plain = select(ranked, alex, T_obj, BASE, obj=obj)
    assert plain.found and plain.rank == 0 and plain.skipped == []
    # move the first two (and the plain choice) out of reach: 3 m away
    far = np.eye(4)
    far[:3, 3] = (3.0, 0.0, 0.0)
    moved = [dataclasses.replace(h, T_hand_to_object=far @ h.T_hand_to_object)
             if k in (0, 1, plain.rank) else h for k, h in enumerate(ranked)]
    s = select(moved, alex, T_obj, BASE, obj=obj)
    assert s.found and s.rank == 2
    assert s.skipped == [(0, "unreachable"), (1, "unreachable")]
    assert s.selected is moved[s.rank] and s.tried == s.rank + 1
    # the selected grasp's palm pose is reached
    got = BASE @ alex.T_palm_to_root(s.q)
    assert np.linalg.norm(got[:3, 3] - s.T_hand_to_world[:3, 3]) <= 1e-3
    assert s.seconds_per_try > 0


def test_nothing_reachable_is_a_clear_result_not_an_exception(alex, box_hypotheses):
    obj, H = box_hypotheses
    T_far = pose_xyz_yaw(0.6, -0.6, 0.8, 0.0)
    s = select(H.hypotheses[:5], alex, T_far, BASE, obj=obj)
    assert not s.found and s.selected is None and s.rank == -1 and s.plan is None
    assert s.tried == 5 and len(s.skipped) == 5
    assert "no hypothesis is reachable" in s.summary
    empty = select([], alex, T_far, BASE, obj=obj)
    assert not empty.found and empty.tried == 0


def test_grasps_from_below_the_table_are_skipped(alex, box_hypotheses):
    obj, H = box_hypotheses
    below = [h for h in H if h.approach[2] > 0.9]   # approaching from underneath
    assert below
    s = select(below, alex, _on_table(obj), BASE, obj=obj)
    assert all(why == "below the support" for _, why in s.skipped)
    assert not s.found


def test_execution_goes_pre_pose_grasp_close_lift(alex, box_hypotheses):
    obj, H = box_hypotheses
    s = select(H.hypotheses, alex, _on_table(obj), BASE, obj=obj)
    plan = s.plan
    assert plan.reached == {"pre-pose": True, "lift": True}
    assert list(dict.fromkeys(plan.phases)) == ["to pre-pose", "approach", "close", "lift"]
    assert np.all(np.diff(plan.times) > 0)
    fk = lambda q: BASE @ alex.T_palm_to_root(q)  # noqa: E731
    first = plan.phases.index("approach")
    assert np.linalg.norm(fk(plan.q[first])[:3, 3] - plan.T_pre_to_world[:3, 3]) < 1e-3
    # the pre-pose is back along the approach from the grasp
    back = plan.T_grasp_to_world[:3, 3] - plan.T_pre_to_world[:3, 3]
    approach = _on_table(obj)[:3, :3] @ s.selected.approach
    assert np.allclose(back, 0.08 * approach, atol=1e-9)
    end = plan.q[-1]
    assert np.allclose(alex.hand_q(end), s.selected.q)   # closed at the end
    assert plan.T_object_to_world[-1][2, 3] == pytest.approx(0.2 + 0.10)
    assert np.linalg.norm(fk(end)[:3, 3] - plan.T_lift_to_world[:3, 3]) < 1e-3


def test_a_panda_with_an_allegro_hand_selects_too():
    from graspviz.human import paper_object
    from graspviz.hypotheses import generate

    robot = robots.load_robot("panda", "allegro")
    obj = paper_object("cylinder")
    H = generate(obj, robot.hand)
    base = np.eye(4)
    base[:3, 3] = (-0.45, 0.0, 0.0)
    s = select(H.hypotheses, robot, pose_xyz_yaw(0.1, 0.0, 0.061, 0.0), base, obj=obj)
    assert s.found

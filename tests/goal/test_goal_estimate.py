"""Goal estimation recovers known goals, and says so when contacts are out of reach."""

import numpy as np
import pytest

from graspviz.goal import GoalResult, estimate_goal
from graspviz.goal.estimate import DEFAULT_TOL


@pytest.mark.parametrize("grasp_type", ["multi", "surrounding"])
def test_known_goals_are_recovered_below_half_a_millimetre_in_95_of_100(
        allegro, spaces, synthetic_goal, grasp_type):
    space = spaces[grasp_type]
    errors = []
    for seed in range(100):
        _, contacts = synthetic_goal(allegro, space, seed)
        errors.append(estimate_goal(allegro, space, contacts).mean_error)
    errors = np.array(errors)
    assert np.mean(errors < 5e-4) >= 0.95, np.sort(errors)[-10:]


def test_a_recovered_goal_reproduces_its_contacts_and_stays_in_range(
        allegro, spaces, synthetic_goal):
    space = spaces["multi"]
    y, contacts = synthetic_goal(allegro, space, 3)
    r = estimate_goal(allegro, space, contacts)
    assert isinstance(r, GoalResult) and r.converged
    assert r.mean_error < 5e-4
    q, _ = space.to_joints_clipped(r.g)
    assert np.allclose(r.q, q)
    assert np.allclose(allegro.fingertips(r.q, r.T_hand_to_world), r.fingertips, atol=1e-12)
    assert np.allclose(np.linalg.norm(r.fingertips - contacts, axis=1), r.errors)
    assert np.all(r.g >= space.latent_lower - 1e-12)
    assert np.all(r.g <= space.latent_upper + 1e-12)
    assert r.history.shape == (r.iterations + 1, 11)
    assert r.history_fingertips.shape == (r.iterations + 1, 4, 3)
    assert r.history_errors[-1] == pytest.approx(r.mean_error)
    assert r.history_errors[0] > 10 * r.history_errors[-1]  # it really moved


def test_the_start_points_the_hand_downwards_above_the_contacts(allegro, spaces, synthetic_goal):
    _, contacts = synthetic_goal(allegro, spaces["multi"], 5)
    r = estimate_goal(allegro, spaces["multi"], contacts, max_iter=1, restarts=0)
    from graspviz.goal import vector_to_pose
    T0 = vector_to_pose(r.history[0])
    distal_world = T0[:3, :3] @ allegro.distal
    assert np.allclose(distal_world, [0.0, 0.0, -1.0], atol=1e-12)
    assert T0[2, 3] > contacts[:, 2].mean()  # the palm above the contacts
    assert np.allclose(r.history_fingertips[0].mean(axis=0)[:2], contacts.mean(axis=0)[:2])


def test_unreachable_contacts_report_a_large_error_never_success(allegro, spaces, synthetic_goal):
    # contacts half a metre apart: no hand of 20 cm spans them
    contacts = np.array([[0.0, 0.0, 0.0], [0.5, 0.0, 0.0], [0.0, 0.5, 0.0], [0.5, 0.5, 0.0]])
    r = estimate_goal(allegro, spaces["multi"], contacts)
    assert r.mean_error > 0.1
    assert not (r.converged and r.mean_error < 1e-3)
    assert "mean_error=" in repr(r)


def test_fewer_contacts_with_named_fingers(allegro, spaces, synthetic_goal):
    _, contacts = synthetic_goal(allegro, spaces["multi"], 7)
    r = estimate_goal(allegro, spaces["multi"], contacts[[0, 2, 3]],
                      fingers=("thumb", "middle", "ring"))
    assert r.fingertips.shape == (3, 3) and r.fingers == ("thumb", "middle", "ring")
    assert r.mean_error < 5e-4  # under-constrained now: still reaches them


def test_fixed_paper_damping_is_available_and_steps_are_bounded_by_max_iter(
        allegro, spaces, synthetic_goal):
    _, contacts = synthetic_goal(allegro, spaces["multi"], 1)
    r = estimate_goal(allegro, spaces["multi"], contacts, adaptive=False, max_iter=7,
                      restarts=0)
    assert r.iterations <= 7 and len(r.history) == r.iterations + 1
    assert DEFAULT_TOL > 0


def test_grasp_type_names_give_the_default_space(allegro, spaces, synthetic_goal):
    _, contacts = synthetic_goal(allegro, spaces["lateral"], 2)
    a = estimate_goal(allegro, "lateral", contacts)
    b = estimate_goal(allegro, spaces["lateral"], contacts)
    assert np.allclose(a.g, b.g) and a.grasp_type == "lateral"

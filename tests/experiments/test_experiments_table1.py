"""Seed 001's Table I on our robot, on a small seeded sample: the rows, the two controls
(the source mug's own contacts without a warp; every joint free) and the penetration.

The goals are estimated with the target mug as an obstacle (graspviz.goal.collisions), so
every row reports how deep the hand's link capsules end inside the mug or each other.
The figures at n = 50 are in lesson 06 and come from ``graspviz table1 --n 50``; these
tests check shapes, the ordering, that the all-joints control is a lower bound of its
row (it has every freedom the grasp space has) and that the grasps are valid.
"""

import json

import numpy as np
import pytest

from graspviz.cli import main
from graspviz.errors import InputError
from graspviz.experiments import (
    GOAL_POSTURE,
    LATENT_RANGE_SETTINGS,
    PAPER_TABLE1,
    TABLE1_TYPES,
    fingertip_error_table,
    random_target_mugs,
    shipped_latent_range,
    shipped_table1,
    space_variant,
)
from graspviz.synergies import grasp_space

N = 3


@pytest.fixture(scope="module")
def table():
    # the goal postures (rollout=False): the controls are goal postures too
    return fingertip_error_table(n=N, seed=0, rollout=False)


def test_all_four_grasp_spaces_of_the_paper_and_both_controls_are_there(table):
    assert tuple(table.rows) == TABLE1_TYPES == ("multi", "tripod", "surrounding", "lateral")
    assert set(table.controls) == {"no warp", "all joints"}
    for t, row in table.rows.items():
        assert row.paper == PAPER_TABLE1[t]
        F = len(row.fingers)
        assert row.errors.shape == (N,) and row.finger_errors.shape == (N, F)
        assert row.penetration.shape == (N,)
        assert np.allclose(row.finger_errors.mean(axis=1), row.errors)
        assert set(row.fingers) <= {"thumb", "index", "middle", "ring"}
        joints = table.controls["all joints"][t]
        assert joints.errors.shape == (N,) and joints.fingers == row.fingers
        own = table.controls["no warp"][t]
        assert own.errors.shape == (1,) and own.fingers == row.fingers  # one fit


def test_the_all_joints_control_is_a_lower_bound_of_its_row(table):
    """The all-joints fit starts at the grasp space's goal and only descends the same
    objective (fingertip residuals plus the collision penalty), trial by trial; its
    fingertip error stays at most a millimetre above (the penalty may trade a little)."""
    for t, row in table.rows.items():
        joints = table.controls["all joints"][t]
        assert np.all(joints.objective <= row.objective * (1 + 1e-9) + 1e-12), t
        assert joints.mean <= row.mean + 1e-3, t
        assert np.max(joints.penetration) < 2e-3, (t, joints.penetration)


def test_the_objective_is_the_weighted_sum_of_squares_of_the_fit():
    """GoalResult.objective, recomputed from the fingertips and the penalty's depths."""
    from graspviz.goal import estimate_goal
    from graspviz.goal.collisions import HandCollisions
    from graspviz.goal.estimate import DEFAULT_PRECISION
    from graspviz.goal.kinematics import LatentHand
    from graspviz.robots import load_hand

    hand = load_hand("allegro")
    mug = random_target_mugs(1, seed=3)[0]
    p, _ = mug.sample_surface(400, seed=0)
    contacts = p[[0, 100, 200]]
    space = grasp_space("tripod", "allegro")
    names = ("thumb", "index", "middle")
    free = estimate_goal(hand, space, contacts, fingers=names, max_iter=20)
    assert free.objective == pytest.approx(DEFAULT_PRECISION * np.sum(free.errors ** 2),
                                           rel=1e-9)
    goal = estimate_goal(hand, space, contacts, fingers=names, obstacle=mug, max_iter=20)
    tips = tuple(list(hand.finger_names).index(f) for f in names)
    depths = HandCollisions(LatentHand(hand, space, tips), mug).depths(goal.history[-1])
    from graspviz.goal.collisions import DEFAULT_COLLISION_PRECISION
    expected = DEFAULT_PRECISION * np.sum(goal.errors ** 2) \
        + DEFAULT_COLLISION_PRECISION * np.sum(depths ** 2)
    assert goal.objective == pytest.approx(expected, rel=1e-9)


def test_the_grasps_are_valid_less_than_2_mm_of_penetration(table):
    for t, row in table.rows.items():
        assert np.max(row.penetration) < 2e-3, (t, row.penetration)
    for t, row in table.controls["no warp"].items():
        assert np.max(row.penetration) < 2e-3, (t, row.penetration)


def test_without_the_obstacle_the_pads_sit_half_a_link_inside_the_mug():
    free = fingertip_error_table(n=1, seed=0, rollout=False, collisions=False, controls=False,
                                 grasp_types=("tripod",))
    # Allegro links are 19.6 mm thick: a fingertip frame on a contact is 9.8 mm deep
    assert free.rows["tripod"].penetration[0] > 5e-3


def test_the_table_is_seeded_and_the_estimation_is_far_faster_than_the_paper(table):
    again = fingertip_error_table(n=N, seed=0, grasp_types=("tripod",), rollout=False,
                                  controls=False)
    assert np.array_equal(again.rows["tripod"].errors, table.rows["tripod"].errors)
    other = fingertip_error_table(n=1, seed=1, grasp_types=("tripod",), rollout=False,
                                  controls=False)
    assert other.rows["tripod"].errors[0] != table.rows["tripod"].errors[0]
    for row in table.rows.values():
        assert np.median(row.cpu_seconds) < 5.0  # the paper: one to five seconds


def test_the_targets_are_seeded_mugs_standing_on_the_table():
    a, b = random_target_mugs(3, seed=4), random_target_mugs(3, seed=4)
    for m, n in zip(a, b, strict=True):
        assert m.radius == n.radius and np.array_equal(m.T_object_to_world, n.T_object_to_world)
        lower, _ = m.bounds()
        assert m.T_object_to_world[2, 3] + lower[2] == pytest.approx(0.0)
    assert len({m.radius for m in a}) == 3


def test_text_and_json(table):
    text = table.format()
    for t in TABLE1_TYPES:
        assert t in text
    assert "0.0157" in text and "1-5 s" in text and "pen. mm" in text
    assert "control 'no warp'" in text and "control 'all joints'" in text
    data = json.loads(table.to_json())
    assert data["n_trials"] == N and len(data["rows"]) == 4
    assert [r["grasp_type"] for r in data["controls"]["all joints"]] == list(TABLE1_TYPES)
    assert all(r["max_penetration_m"] is not None for r in data["rows"])


def test_bad_input_is_named():
    with pytest.raises(InputError, match="grasp types are"):
        fingertip_error_table(n=1, grasp_types=("spiral",))
    with pytest.raises(InputError, match="n must be"):
        fingertip_error_table(n=0)
    with pytest.raises(InputError, match="space variant"):
        space_variant(grasp_space("multi", "allegro"), "loose")


def test_the_shipped_table_lesson_06_shows_is_the_commands_output(table):
    """Lesson 06 reads graspviz/data/table1.json (``graspviz table1 --n 50 --no-rollout``):
    its first trial and its no-warp controls must be what the same command gives now (the
    module's table: the same seed and settings, and trial 0's target is the first draw of
    the seed's generator whatever ``n``)."""
    shipped = shipped_table1()
    assert shipped["n_trials"] == 50 and shipped["seed"] == 0
    assert shipped["end_posture"] == GOAL_POSTURE
    fresh = json.loads(table.to_json())
    assert fresh["seed"] == 0 and fresh["end_posture"] == GOAL_POSTURE
    for a, b in zip(shipped["rows"], fresh["rows"], strict=True):
        assert a["grasp_type"] == b["grasp_type"]
        assert len(a["errors_m"]) == 50
        assert a["errors_m"][0] == pytest.approx(b["errors_m"][0], abs=1e-6)
        assert a["penetration_m"][0] == pytest.approx(b["penetration_m"][0], abs=1e-6)
        assert a["mean_m"] == pytest.approx(np.mean(a["errors_m"]))
    for a, b in zip(shipped["controls"]["no warp"], fresh["controls"]["no warp"], strict=True):
        assert a["mean_m"] == pytest.approx(b["mean_m"], abs=1e-6)
    for a, b in zip(shipped["controls"]["all joints"], fresh["controls"]["all joints"],
                    strict=True):
        assert a["errors_m"][0] == pytest.approx(b["errors_m"][0], abs=1e-6)


def test_the_shipped_first_trials_are_the_modules_table(table):
    """Lesson 06 reads the shipped table's first ``LATENT_RANGE_SETTINGS["n"]`` trials as
    the grasp spaces' errors on the targets of its latent-range comparison: they are the
    module's table (the same seed, trial by trial)."""
    n = LATENT_RANGE_SETTINGS["n"]
    assert n <= N
    for a in shipped_table1()["rows"]:
        fresh = table.rows[a["grasp_type"]].errors[:n]
        assert a["errors_m"][:n] == pytest.approx(fresh, abs=1e-6), a["grasp_type"]


def test_the_shipped_latent_range_comparison_is_a_fresh_computation():
    """Lesson 06's precomputed comparison (``shipped_latent_range``, written by
    ``tools/make_latent_range.py`` with ``LATENT_RANGE_SETTINGS``, named by the version of
    graspviz that computed it): its first trial is what the same call gives now; its
    targets are the shipped Table I's."""
    import graspviz
    from graspviz.experiments.table1 import SHIPPED_LATENT_RANGE

    assert SHIPPED_LATENT_RANGE.name == f"table1_unbounded_{graspviz.__version__}.json"
    shipped = shipped_latent_range()
    settings = LATENT_RANGE_SETTINGS
    assert (shipped["n_trials"], shipped["seed"]) == (settings["n"], settings["seed"])
    assert shipped["end_posture"] == GOAL_POSTURE and shipped["controls"] == {}
    assert any("space variant 'unbounded'" in note for note in shipped["notes"])
    assert [r["grasp_type"] for r in shipped["rows"]] == list(TABLE1_TYPES)
    assert shipped["targets"] == shipped_table1()["targets"]
    fresh = fingertip_error_table(**{**settings, "n": 1})
    for a in shipped["rows"]:
        assert len(a["errors_m"]) == settings["n"]
        assert a["errors_m"][0] == pytest.approx(fresh.rows[a["grasp_type"]].errors[0],
                                                 abs=1e-6), a["grasp_type"]
        assert a["mean_m"] == pytest.approx(np.mean(a["errors_m"]))


def test_the_cli_prints_the_table_as_json(capsys):
    assert main(["table1", "--n", "1", "--seed", "2", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["seed"] == 2 and [r["grasp_type"] for r in data["rows"]] == list(TABLE1_TYPES)
    assert main(["table1", "--n", "1", "--no-rollout"]) == 0  # the text form; no Panda
    assert "paper" in capsys.readouterr().out
    with pytest.raises(SystemExit) as info:
        main(["table1", "--n", "-3"])
    assert info.value.code == 2

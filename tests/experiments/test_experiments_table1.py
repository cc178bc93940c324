"""Seed 001's Table I on our robot: what is true of our figures beside the paper's.

Measured with ``graspviz table1`` (n = 50, seed 0, the reach and grasp run on a Panda):
Multi 8.5 mm, Tripod 27.8, Surrounding 13.3, Lateral 25.2 against the paper's 7, 13, 15.7
and 14. Only Surrounding is at or below the paper's value. Tripod and Lateral are about
twice the paper's because the grasp spaces' latent range (the synthetic demonstrations'
range + 10 %) keeps the Allegro hand from the human hand's contact spacing: the same
contacts are reached far better without the range (n = 10: 14.0 and 4.2 mm) and exactly
with every joint free. Multi is 1.2 times the paper's and gains little without the range
(7.4 mm): its pooled space is wide already (lesson 06 explains it). These tests check that
story on a smaller seeded sample (n = 5), not a hoped-for "all at or below".
"""

import json

import numpy as np
import pytest

from graspviz.cli import main
from graspviz.errors import InputError
from graspviz.experiments import (
    PAPER_TABLE1,
    TABLE1_TYPES,
    fingertip_error_table,
    random_target_mugs,
    space_variant,
)
from graspviz.synergies import grasp_space

N = 5


@pytest.fixture(scope="module")
def table():
    return fingertip_error_table(n=N, seed=0)


@pytest.fixture(scope="module")
def unbounded():
    return fingertip_error_table(n=N, seed=0, variant="unbounded")


def test_all_four_grasp_spaces_of_the_paper_are_there(table):
    assert tuple(table.rows) == TABLE1_TYPES == ("multi", "tripod", "surrounding", "lateral")
    for t, row in table.rows.items():
        assert row.paper == PAPER_TABLE1[t]
        assert row.errors.shape == (N,) and row.finger_errors.shape == (N, 4)
        assert row.fingers == ("thumb", "index", "middle", "ring")
        assert np.allclose(row.finger_errors.mean(axis=1), row.errors)


def test_surrounding_is_at_or_below_the_paper(table):
    assert table.rows["surrounding"].mean <= PAPER_TABLE1["surrounding"]


def test_the_other_types_are_above_the_paper_and_why(table, unbounded):
    for t in ("multi", "tripod", "lateral"):
        assert table.rows[t].mean > PAPER_TABLE1[t]  # honest: worse than the paper's
    for t in ("tripod", "lateral"):  # the range is what holds the hand back
        assert unbounded.rows[t].mean < 0.75 * table.rows[t].mean
    assert unbounded.rows["lateral"].mean <= PAPER_TABLE1["lateral"]
    # Multi: close to the paper's, and the pooled space's range is not what limits it
    assert table.rows["multi"].mean < 1.5 * PAPER_TABLE1["multi"]
    assert unbounded.rows["multi"].mean > 0.75 * table.rows["multi"].mean


def test_with_every_joint_free_the_hand_reaches_every_contact():
    free = fingertip_error_table(n=2, seed=0, variant="joints")
    for row in free.rows.values():
        assert row.mean < 5e-4


def test_the_table_is_seeded_and_the_estimation_is_far_faster_than_the_paper(table):
    again = fingertip_error_table(n=N, seed=0, grasp_types=("tripod",))
    assert np.array_equal(again.rows["tripod"].errors, table.rows["tripod"].errors)
    other = fingertip_error_table(n=1, seed=1, grasp_types=("tripod",))
    assert other.rows["tripod"].errors[0] != table.rows["tripod"].errors[0]
    for row in table.rows.values():
        assert np.median(row.cpu_seconds) < 1.0  # the paper: one to five seconds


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
    assert "0.0157" in text and "1-5 s" in text
    data = json.loads(table.to_json())
    assert data["n_trials"] == N and len(data["rows"]) == 4
    assert data["rows"][2]["at_or_below_paper"] is True


def test_bad_input_is_named():
    with pytest.raises(InputError, match="grasp types are"):
        fingertip_error_table(n=1, grasp_types=("spiral",))
    with pytest.raises(InputError, match="n must be"):
        fingertip_error_table(n=0)
    with pytest.raises(InputError, match="space variant"):
        space_variant(grasp_space("multi", "allegro"), "loose")


def test_the_cli_prints_the_table_as_json(capsys):
    assert main(["table1", "--n", "1", "--seed", "2", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["seed"] == 2 and [r["grasp_type"] for r in data["rows"]] == list(TABLE1_TYPES)
    assert main(["table1", "--n", "1"]) == 0
    assert "paper" in capsys.readouterr().out
    with pytest.raises(SystemExit) as info:
        main(["table1", "--n", "-3"])
    assert info.value.code == 2

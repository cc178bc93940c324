"""Exercise checkers: right answers pass, each kind of mistake gets its own hint, none raises."""

import math

import numpy as np

from graspviz import demos, preshape
from graspviz.exercises import (
    ExerciseResult,
    check_meet_the_hands,
    check_preshape_trend,
    check_record_exercise,
)
from graspviz.synergies import GraspLibrary

A0, A1, A2, A3 = 0.075, 0.045, 0.025, 0.023  # seed 000, Table 1


def test_meet_the_hands_accepts_planar_chain_and_names_each_mistake():
    c = np.cumsum(np.radians([30.0, 45.0, 20.0]))
    x = A0 + A1 * math.cos(c[0]) + A2 * math.cos(c[1]) + A3 * math.cos(c[2])
    z = -(A1 * math.sin(c[0]) + A2 * math.sin(c[1]) + A3 * math.sin(c[2]))
    right = check_meet_the_hands([x, 0.025, z])
    assert isinstance(right, ExerciseResult) and right.passed
    assert str(right).startswith("Correct")
    empty = check_meet_the_hands(None)
    assert not empty.passed and not empty.answered and "Not answered" in str(empty)
    sign = check_meet_the_hands([x, 0.025, -z])
    assert not sign and "sign of z" in sign.summary
    mm = check_meet_the_hands([1000 * x, 25.0, 1000 * z])
    assert not mm and "metres" in mm.summary
    junk = check_meet_the_hands("somewhere")
    assert not junk and "three finite numbers" in junk.summary


def _grid_tilts(radius):
    """|alpha| at the grid minimum of each half (alpha < 0 and alpha > 0) of the landscape,
    over the whole range of alpha (1 mm x 1 degree)."""
    xs = np.linspace(-0.02, 0.05, 71)
    alphas = np.radians(np.linspace(1, 89, 89))
    out = []
    for sign in (-1, 1):
        F = preshape.objective_grid(radius, None, xs, sign * alphas)
        out.append(alphas[np.unravel_index(np.argmin(F), F.shape)[0]])
    return np.array(out)


def test_preshape_trend_checker_agrees_with_grid_search_on_both_minima():
    t25, t35, t45 = (_grid_tilts(r) for r in (0.025, 0.035, 0.045))
    assert np.all(t35 < t25 - np.radians(1.0)) and np.all(t45 < t35 - np.radians(1.0))
    right = check_preshape_trend("shrinks")
    assert right.passed
    for tilt, grid in zip(right.value, (t25, t35, t45), strict=True):
        assert np.min(np.abs(grid - tilt)) <= np.radians(1.0)  # one of the two minima
    wrong = check_preshape_trend("grows")
    assert not wrong and wrong.summary.startswith("Not yet")
    odd = check_preshape_trend("sideways")
    assert not odd and "answer one of" in odd.summary
    assert not check_preshape_trend(None).answered


def test_preshape_reason_is_what_the_model_gives():
    """The reason given with the right answer: tilting shortens the fingers' reach round the
    axis. With the middle finger's MCP over the axis (x = 95 - 75 mm), its sweep at
    alpha = 0 and at 34 degrees."""
    hint = check_preshape_trend("shrinks").summary
    assert "155° to 150° at 25.5 mm" in hint and "103° to 95° at 45 mm" in hint
    for radius, flat, tilted in ((0.0255, 155, 150), (0.045, 103, 95)):
        sweeps = [math.degrees(preshape.wrap_hand(0.02, a, radius).sweep[1])
                  for a in (0.0, math.radians(34), -math.radians(34))]
        assert round(sweeps[0]) == flat
        assert round(sweeps[1]) == round(sweeps[2]) == tilted


def test_record_exercise_checker_passes_a_good_type_and_explains_a_bad_one():
    lib = GraspLibrary()
    d = demos.synthetic_demonstrations("sphere", n_subjects=2, n_per_subject=2)
    assert not check_record_exercise(lib, "ball").passed
    lib.record("ball", d.final_postures()[0])
    result = check_record_exercise(lib, "ball")
    assert not result.passed and "record at least 3" in str(result)
    for q in d.final_postures()[1:]:
        lib.record("ball", q)
    result = check_record_exercise(lib, "ball")
    assert result.passed, str(result)
    assert result.value.n_components == 5
    same = GraspLibrary()
    for _ in range(3):
        same.record("copy", d.final_postures()[0])
    assert "almost) identical" in str(check_record_exercise(same, "copy"))

"""Bad input to goal estimation (issue 23, item 3): honest flags, no vanishing step.

The contacts come from a known goal (the fixture's forward kinematics of a seeded wrist pose
and latent vector), so the reachable error is zero by construction.
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from graspviz.errors import GraspvizError, InputError
from graspviz.goal import (
    DEFAULT_REACH_TOL,
    MAX_DAMPING_RATIO,
    MAX_PRECISION,
    MIN_DAMPING_RATIO,
    estimate_goal,
)
from graspviz.synergies import grasp_space

SETTINGS = settings(max_examples=25, derandomize=True, deadline=None, database=None)


@pytest.fixture(scope="module")
def case(allegro, synthetic_goal):
    space = grasp_space("multi", "allegro")
    y, contacts = synthetic_goal(allegro, space, 3)
    return space, y, contacts


def test_reached_is_separate_from_converged(allegro, case):
    space, _, contacts = case
    ok = estimate_goal(allegro, space, contacts)
    assert ok.reached and ok.converged and ok.max_error <= DEFAULT_REACH_TOL
    # an unreachable contact: the thumb 0.5 m off. Before: converged=True at 81 mm, no flag
    far = contacts.copy()
    far[0] += [0.5, 0.0, 0.0]
    res = estimate_goal(allegro, space, far)
    assert not res.reached
    assert res.max_error > DEFAULT_REACH_TOL  # the flag agrees with the measured error
    assert "reached=False" in repr(res)
    tight = estimate_goal(allegro, space, contacts, reach_tol=1e-15)
    assert tight.reached == (tight.max_error <= 1e-15)


@pytest.mark.parametrize("kwargs, words", [
    ({"weights": 0.0}, "adaptive damping scales W"),          # before: 0 iterations, 'converged'
    ({"precisions": 1e20}, "(0, 1e+12]"),                     # before: 0 iterations
    ({"precisions": 1e12, "weights": 1e-3}, "less than 1e-12"),
    ({"weights": 1e12}, "the step of Eq. 8 vanishes"),         # before: 1 iteration, 'converged'
    ({"weights": 1e9}, "more than 10000"),
])
def test_parameters_that_make_the_step_vanish_are_refused(allegro, case, kwargs, words):
    space, _, contacts = case
    with pytest.raises(InputError) as info:
        estimate_goal(allegro, space, contacts, **kwargs)
    assert words in str(info.value)
    assert info.value.name in ("weights", "precisions")


def test_the_bounds_themselves_still_move(allegro, case):
    space, _, contacts = case
    start_error = estimate_goal(allegro, space, contacts, max_iter=1, restarts=0
                                ).history_errors[0]
    # W / C at the largest ratio allowed: slow, but it moves
    slow = estimate_goal(allegro, space, contacts, weights=MAX_DAMPING_RATIO * 1e4,
                         restarts=0)
    assert slow.iterations > 1 and slow.mean_error < 0.5 * start_error
    # the paper's fixed W = 0 (pure Gauss-Newton) stays allowed without adaptation
    gn = estimate_goal(allegro, space, contacts, weights=0.0, adaptive=False)
    assert gn.iterations > 0 and gn.reached
    assert MAX_PRECISION == 1e12 and MIN_DAMPING_RATIO == 1e-12


def test_bad_types_and_starts_are_refused(allegro, case):
    space, y, contacts = case
    with pytest.raises(InputError, match="precisions must be"):
        estimate_goal(allegro, space, contacts, precisions=True)
    with pytest.raises(InputError, match="weights must be"):
        estimate_goal(allegro, space, contacts, weights=True)
    with pytest.raises(InputError, match="adaptive must be True or False, got 'no'"):
        estimate_goal(allegro, space, contacts, adaptive="no")
    with pytest.raises(InputError, match=r"y0 must have its position within \[-10, 10\] m"):
        estimate_goal(allegro, space, contacts, y0=np.full(y.size, 1e300))
    bad = y.copy()
    bad[6] = space.latent_upper[0] + 1.0
    with pytest.raises(InputError, match="latent coordinate 0 .* outside the space's range"):
        estimate_goal(allegro, space, contacts, y0=bad)
    with pytest.raises(InputError, match=r"contacts must lie within \[-10, 10\] m"):
        estimate_goal(allegro, space, contacts + 1e300)
    with pytest.raises(InputError, match=r"reach_tol must be in \(0, 1\] m"):
        estimate_goal(allegro, space, contacts, reach_tol=0.0)


def test_the_goal_stage_label_shows_both_flags():
    from types import SimpleNamespace

    from graspviz.stages.goal import GoalStage, GoalStageResult

    labels = {}

    class Scene:
        def names(self):
            return ["warp/contacts"]

        def add_label(self, name, text, where=None, corner=False):
            labels[name] = text

        def __getattr__(self, name):
            return lambda *a, **k: None

    for converged, reached in ((True, False), (False, True)):
        goal = SimpleNamespace(fingers=("thumb",), contacts=np.zeros((1, 3)),
                               fingertips=np.zeros((1, 3)),
                               history_fingertips=np.zeros((2, 1, 3)), mean_error=0.0812,
                               iterations=0, converged=converged, reached=reached,
                               reach_tol=DEFAULT_REACH_TOL, q=None, T_hand_to_world=None)
        GoalStage().draw(SimpleNamespace(robot=None), GoalStageResult(goal, "multi"), Scene())
        text = labels["goal/label"]
        assert ("not converged" in text) != converged
        assert ("not reached (max error over 5 mm)" in text) != reached


# -- property: any finite input in the documented ranges gives a finite goal or a named error
@SETTINGS
@given(offsets=st.lists(st.floats(-0.3, 0.3), min_size=12, max_size=12),
       log_precision=st.floats(-6.0, 12.0), log_ratio=st.floats(-12.0, 4.0),
       adaptive=st.booleans(), max_iter=st.integers(1, 30))
def test_estimate_goal_is_finite_or_a_named_error(allegro, case, offsets, log_precision,
                                                  log_ratio, adaptive, max_iter):
    space, _, contacts = case
    c = 10.0 ** log_precision
    import tracemalloc

    tracemalloc.start()
    try:
        res = estimate_goal(allegro, space, contacts + np.reshape(offsets, (4, 3)),
                            precisions=c, weights=c * 10.0 ** log_ratio, adaptive=adaptive,
                            max_iter=max_iter, restarts=0)
    except GraspvizError:
        return
    finally:
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        assert peak < 100 * 2**20, f"goal estimation peaked at {peak / 2**20:.0f} MiB"
    for arr in (res.T_hand_to_world, res.g, res.q, res.errors, res.history_errors):
        assert np.all(np.isfinite(arr))
    assert res.reached == (res.max_error <= res.reach_tol)

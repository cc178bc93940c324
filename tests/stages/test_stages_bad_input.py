"""Issue 23, item 13: every stage option is an InputSpec, checked at ``set()``.

Before, ``select.max_tries = -5``, ``hypotheses.spacing = -1``, ``rollout.n_basis = 0`` and
a dozen others passed ``set()`` and failed only when the stage ran, seconds later, without
naming the option. Now a bad value raises :class:`~graspviz.errors.InputError` at
``set()`` (and at ``Controller(options=...)``), naming ``<stage>.<option>`` and its
range or choices, and changes nothing.

File name: not ``test_bad_input.py``, which ``tests/controller`` has already (pytest's
default import mode refuses two test modules of the same name).
"""

import math
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from graspviz.controller import Controller
from graspviz.errors import InputError
from graspviz.pipeline import Stage
from graspviz.stages import default_stages

STAGES = default_stages()
OPTIONS = [(s.name, spec) for s in STAGES for spec in s.option_specs]


def _snapshot(ctrl):
    inputs = ctrl.inputs
    return ({k: v for k, v in inputs.items() if k != "q"}, inputs["q"].copy(),
            dict(ctrl.results))


def _assert_unchanged(ctrl, before):
    inputs, q, results = _snapshot(ctrl)
    assert inputs.keys() == before[0].keys()
    for k, v in before[0].items():
        assert np.array_equal(np.asarray(inputs[k], dtype=object), np.asarray(v, dtype=object)) \
            if not isinstance(v, dict) else inputs[k] == v, k
    assert np.array_equal(q, before[1]) and results.keys() == before[2].keys()


# -- the values the issue found, by hand ------------------------------------------------------
@pytest.mark.parametrize("stage, option, value, message", [
    ("select", "max_tries", -5, r"select.max_tries must be an integer in \[0, 100000\], got -5"),
    ("hypotheses", "spacing", -1, r"hypotheses.spacing must be in \[0.01, 0.1\] m, got -1"),
    ("hypotheses", "spacing", 1e-9, r"hypotheses.spacing must be in \[0.01, 0.1\] m"),
    ("rollout", "n_basis", 0, r"rollout.n_basis must be an integer in \[1, 100\], got 0"),
    ("rollout", "n_steps", 2, r"rollout.n_steps must be an integer in \[20, 1000\], got 2"),
    ("rollout", "n_steps", 10**6, r"rollout.n_steps must be an integer in \[20, 1000\]"),
    ("goal", "damping", 0.0, r"goal.damping must be in \[0.001, 1000\], got 0.0"),
    ("goal", "damping", 1e12, r"goal.damping must be in \[0.001, 1000\]"),
    ("goal", "precision", 1e20, r"goal.precision must be in \[1, 1e\+08\] 1/m², got 1e\+20"),
    ("goal", "precision", {"index": -1.0},
     r"goal.precision\['index'\] must be in \[1, 1e\+08\] 1/m², got -1.0"),
    ("goal", "precision", {3: 1e4}, r"goal.precision's keys must be finger names, got 3"),
    # a finger no warped contact belongs to: refused at set(), no longer at step()
    ("goal", "precision", {"pinky": 1e4}, r"goal.precision names finger 'pinky'; the warped "
                                          r"contacts' fingers are \['thumb', 'index', "),
    ("goal", "adaptive", "no", r"goal.adaptive must be True or False, got 'no'"),
    ("hypotheses", "n_directions", 0, r"hypotheses.n_directions must be an integer in \[1, 16\]"),
    ("hypotheses", "resolution", 1e-6, r"hypotheses.resolution must be in \[0.002, 0.01\] m"),
    ("hypotheses", "mu", 1e160, r"hypotheses.mu must be in \[0, 2\], got 1e\+160"),
    ("hypotheses", "min_angle_deg", 400.0, r"hypotheses.min_angle_deg must be in \[0, 180\] deg"),
    ("execute", "pre_distance", -0.1, r"execute.pre_distance must be in \[0, 0.5\] m"),
    ("execute", "lift_height", math.nan, r"execute.lift_height must be in \[0, 0.5\] m, got nan"),
    ("rollout", "lift_height", 3.0, r"rollout.lift_height must be in \[0, 0.5\] m"),
    ("rate", "seed", -1, r"rate.seed must be an integer in \[0, 4294967295\], got -1"),
    ("rate", "uniform_scaling", 1, r"rate.uniform_scaling must be True or False, got 1"),
    ("warp", "n_points", 10**7, r"warp.n_points must be an integer in \[10, 4000\]"),
    ("warp", "seed", 2**40, r"warp.seed must be an integer in \[0, 4294967295\]"),
    ("grasp_space", "fitted_on", "all", r"grasp_space.fitted_on must be one of \['trajectory', "
                                        r"'final'\], got 'all'"),
    ("preshape", "animate", "yes", r"preshape.animate must be True or False, got 'yes'"),
])
def test_the_issue_s_bad_options_are_refused_at_set_naming_option_and_range(
        stage, option, value, message):
    ctrl = Controller()
    before = _snapshot(ctrl)
    with pytest.raises(InputError, match=message) as info:
        ctrl.set(options={stage: {option: value}})
    assert info.value.name == "options"
    _assert_unchanged(ctrl, before)
    with pytest.raises(InputError, match=message):  # and when the controller is made
        Controller(options={stage: {option: value}})


# -- every option of every stage: wrong type, below, above, not finite ------------------------
def _bad_values(spec):
    """Values outside ``spec``, each with a text its message must contain."""
    if spec.choices is not None:
        if all(isinstance(c, bool) for c in spec.choices):
            return [(1, "True or False"), ("True", "True or False"), (None, "True or False"),
                    (np.array([True]), "True or False")]
        return [("no such choice", "one of"), (0, "one of"), (None, "one of")]
    out = [("1", ""), (None, ""), (True, ""), (np.bool_(False), ""), ([spec.default], "")]
    if spec.integer:
        out += [(spec.default + 0.5, "integer")]
    else:
        out += [(math.nan, ""), (math.inf, ""), (-math.inf, ""), (1j, "")]
    if spec.low is not None:
        below = spec.low - 1 if spec.integer else spec.low - max(abs(spec.low), 1.0) * 0.5
        out.append((below, ""))
    if spec.high is not None:
        out.append((spec.high + 1 if spec.integer else spec.high * 2 + 1.0, ""))
    return out


def _allowed_text(spec):
    if spec.choices is not None:
        return "True or False" if all(isinstance(c, bool) for c in spec.choices) else \
            str(list(spec.choices))
    ends = (f"{v}" if spec.integer else f"{v:g}" for v in (spec.low, spec.high))
    return "[" + ", ".join(ends) + "]"


def test_every_option_of_every_stage_has_a_range_or_choices():
    for stage, spec in OPTIONS:
        assert spec.choices is not None or (spec.low is not None and spec.high is not None), \
            f"{stage}.{spec.name} is unbounded"
    # every option the stages had before is still there, with its default
    assert {s.name: set(s.options) for s in STAGES} == {
        "preshape": {"include_thumb", "animate"}, "grasp_space": {"fitted_on"},
        "warp": {"n_points", "normal_constraint", "assignment", "max_lines", "seed"},
        "goal": {"precision", "damping", "max_iter", "adaptive", "restarts", "animate"},
        "hypotheses": {"resolution", "spacing", "n_directions", "mu", "min_angle_deg"},
        "rate": {"seed", "uniform_scaling"}, "select": {"max_tries"},
        "execute": {"pre_distance", "lift_height"},
        "rollout": {"n_basis", "n_steps", "lift_height", "animate"}}


@pytest.mark.parametrize("stage, spec", OPTIONS, ids=[f"{s}.{o.name}" for s, o in OPTIONS])
def test_every_bad_option_value_is_refused_at_set_and_changes_nothing(stage, spec):
    ctrl = Controller()
    ctrl.set(options={"warp": {"max_lines": 7}})  # some state to keep
    before = _snapshot(ctrl)
    name = f"{stage}.{spec.name}"
    for value, must in _bad_values(spec):
        with pytest.raises(InputError) as info:
            ctrl.set(options={stage: {spec.name: value}}, object_x=0.1)
        text = str(info.value)
        assert name in text and must in text, (value, text)
        assert _allowed_text(spec) in text, (value, text)
        _assert_unchanged(ctrl, before)
        assert ctrl.object_x == 0.0  # nothing of the call was applied


@pytest.mark.parametrize("stage, spec", OPTIONS, ids=[f"{s}.{o.name}" for s, o in OPTIONS])
def test_the_ends_of_every_range_and_every_choice_are_accepted(stage, spec):
    ctrl = Controller()
    values = list(spec.choices) if spec.choices is not None else [spec.low, spec.high]
    for value in values:
        ctrl.set(options={stage: {spec.name: value}})
        got = ctrl.options_for(stage)[spec.name]
        assert got == value and type(got) is type(value)
    # numpy scalars are numbers and flags, stored as Python values
    if spec.choices is not None and all(isinstance(c, bool) for c in spec.choices):
        ctrl.set(options={stage: {spec.name: np.True_}})
        assert ctrl.options_for(stage)[spec.name] is True
    elif spec.choices is None:
        kind = np.int64 if spec.integer else np.float64
        ctrl.set(options={stage: {spec.name: kind(spec.high)}})
        got = ctrl.options_for(stage)[spec.name]
        assert got == pytest.approx(spec.high) and type(got) is (int if spec.integer else float)


def test_options_are_checked_by_their_spec_only():
    # one validation path: no stage checks options its own way, except the goal's per-finger
    # precision dict, whose values go through the same spec
    own = [s.name for s in STAGES if type(s).check_option is not Stage.check_option]
    assert own == ["goal"]
    ctrl = Controller()
    ctrl.set(options={"goal": {"precision": {"index": 1.0, "thumb": np.int64(10**8)}}})
    assert ctrl.options_for("goal")["precision"] == {"index": 1.0, "thumb": 1e8}


def test_an_unknown_option_names_the_stage_s_options():
    ctrl = Controller()
    with pytest.raises(InputError, match=re.escape(
            "stage 'select' has no option 'max_try'; options are ['max_tries']")):
        ctrl.set(options={"select": {"max_try": 3}})


def test_a_stage_whose_default_is_outside_its_own_range_is_a_bug_found_at_import():
    from graspviz.inputs import InputSpec

    with pytest.raises(InputError, match=r"broken.k must be an integer in \[1, 3\], got 0"):
        class Broken(Stage):  # noqa: F841 - the class statement itself raises
            name = "broken"
            option_specs = (InputSpec("k", 0, 1, 3, integer=True),)


# -- the stage ranges keep the stages working at their ends --------------------------------
def test_goal_estimation_takes_steps_at_every_corner_of_its_ranges():
    # outside them (damping 0, or precision/damping 1e14) it ran 0 iterations and stayed
    # 40 mm from the contacts; at the corners it must move the hand towards them
    from graspviz.stages.goal import DAMPING_RANGE, PRECISION_RANGE

    ctrl = Controller(object="mug", estimate_goal=True,
                      options={"warp": {"n_points": 300}, "goal": {"animate": False}})
    ctrl.run_stage("warp")
    start = None
    for precision in PRECISION_RANGE:
        for damping in DAMPING_RANGE:
            ctrl.set(options={"warp": {"n_points": 300}, "goal": {
                "animate": False, "precision": precision, "damping": damping}})
            goal = ctrl.run_stage("goal").goal
            if start is None:
                first = goal.history_fingertips[0]
                start = float(np.mean(np.linalg.norm(first - goal.contacts, axis=1)))
            assert goal.iterations >= 1, (precision, damping)
            assert goal.mean_error < 0.5 * start, (precision, damping, goal.mean_error)


# -- any value: accepted inside the spec, or refused naming the option, nothing changed -------
ANY_VALUE = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True), st.integers(-2**70, 2**70),
    st.booleans(), st.none(), st.text(max_size=5), st.sampled_from(["auto", "final"]),
    st.floats(-1e3, 1e3).map(np.float64), st.integers(-10**6, 10**6).map(np.int64),
    st.booleans().map(np.bool_), st.lists(st.floats(0, 1), max_size=2))


@pytest.fixture(scope="module")
def one_controller():
    return Controller()


@pytest.mark.parametrize("stage, spec", OPTIONS, ids=[f"{s}.{o.name}" for s, o in OPTIONS])
@settings(max_examples=60, derandomize=True, deadline=None, database=None)
@given(value=ANY_VALUE)
def test_any_option_value_is_inside_its_spec_or_refused_naming_it(one_controller, stage, spec,
                                                                  value):
    ctrl = one_controller
    before = _snapshot(ctrl)
    try:
        ctrl.set(options={stage: {spec.name: value}})
    except InputError as exc:
        assert f"{stage}.{spec.name}" in str(exc)
        _assert_unchanged(ctrl, before)
        return
    got = ctrl.options_for(stage)[spec.name]
    if spec.choices is not None:
        assert any(got is c for c in spec.choices)
        assert not isinstance(value, list | type(None)) or value in spec.choices
    else:
        assert type(got) is (int if spec.integer else float)
        assert spec.low <= got <= spec.high and not isinstance(value, bool | np.bool_)
    ctrl.set(options={})

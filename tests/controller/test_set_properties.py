"""Property-based test (issue 11) of ``Controller.set`` over random input names and values.

Hypothesis draws calls of one or two inputs, names known and unknown, values of every
type: numbers, NaN, inf, booleans, strings, complex numbers, lists, numpy arrays of every
dtype, dicts (object sizes, stage options) and ``None``, plus plausible values so that
successful calls are drawn too. Every call either succeeds and leaves a valid state, or
raises a ``ValueError`` whose message names one of the inputs and leaves the state exactly
as it was; any other exception fails the test. Runs are derandomized (the same examples
every run) and bounded, so the test takes a few seconds.
"""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from graspviz import objects, robots
from graspviz.controller import ROBOT_CHOICES, Controller
from graspviz.synergies import GRASP_TYPES

SETTINGS = settings(max_examples=80, derandomize=True, deadline=None, database=None,
                    suppress_health_check=[HealthCheck.too_slow])

KNOWN = ("hand", "robot", "object", "object_size", "object_x", "object_y", "object_z",
         "object_yaw", "q", "options", "grasp_type", "synergy")
UNKNOWN = ("colour", "Q", "object size", "T_object_to_world", "stages", "seed")
WORDS = (*robots.HAND_NAMES, *[r for r in ROBOT_CHOICES if r], *objects.OBJECT_TYPES,
         *GRASP_TYPES, "preshape", "grasp_space", "radius", "height", "size_x", "wall",
         "include_thumb", "animate", "fitted_on", "final", "trajectory", "", "x")
SIZE_NAMES = ("radius", "height", "size_x", "size_y", "size_z", "handle_radius",
              "handle_thickness", "wall", "T_object_to_world", "side")

scalars = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True), st.floats(-1.0, 1.0),
    st.integers(-10**30, 10**30), st.integers(-3, 3), st.booleans(), st.none(),
    st.text(max_size=8), st.sampled_from(WORDS), st.complex_numbers(max_magnitude=10),
)
arrays = hnp.arrays(
    dtype=st.sampled_from([np.float64, np.int64, np.bool_, np.complex128, np.dtype("<U4"),
                           np.float32]),
    shape=st.sampled_from([(), (2,), (5,), (16,), (20,), (4, 4), (5, 1)]))
lists = st.lists(st.one_of(st.floats(-2, 2), st.booleans(), st.text(max_size=2), st.none()),
                 max_size=21)
sizes = st.dictionaries(st.sampled_from(SIZE_NAMES),
                        st.one_of(st.floats(1e-3, 0.2), scalars, arrays), max_size=3)
options = st.dictionaries(
    st.one_of(st.sampled_from(("preshape", "grasp_space")), st.text(max_size=4)),
    st.one_of(st.dictionaries(st.sampled_from(("include_thumb", "animate", "fitted_on", "x")),
                              st.one_of(st.booleans(), st.sampled_from(WORDS), scalars),
                              max_size=2), scalars),
    max_size=2)
values = st.one_of(scalars, arrays, lists, sizes, options)


def _plausible(data, ctrl, name):
    """A value that may well be valid for ``name`` in the controller's current state."""
    hand = ctrl.hand
    if name == "q":
        f = data.draw(st.one_of(
            hnp.arrays(np.float64, hand.nq, elements=st.floats(0.0, 1.0)),
            hnp.arrays(np.float64, hand.nq, elements=st.floats(-0.05, 1.05))))
        return hand.lower + f * (hand.upper - hand.lower)
    if name == "synergy":
        return data.draw(st.lists(st.floats(-1.5, 1.5), min_size=5, max_size=5))
    if name in ("object_x", "object_y", "object_z", "object_yaw"):
        return data.draw(st.floats(-0.7, 0.9))
    if name == "object_size":
        return data.draw(st.dictionaries(st.sampled_from(("radius", "height", "size_x")),
                                         st.floats(0.0, 0.3), max_size=2))
    choices = {"hand": robots.HAND_NAMES, "robot": ROBOT_CHOICES,
               "object": objects.OBJECT_TYPES, "grasp_type": GRASP_TYPES}.get(name)
    if choices is not None:
        return data.draw(st.sampled_from(choices))
    return data.draw(values)


def _snapshot(ctrl):
    return (ctrl.inputs, ctrl.hand_q.copy(), {k: id(v) for k, v in ctrl.results.items()},
            dict(ctrl.stage_cache("grasp_space")))


def _equal(a, b):
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return np.array_equal(a, b)
    return a == b


def _assert_unchanged(ctrl, before):
    inputs, q, results, cache = before
    now = _snapshot(ctrl)
    assert now[0].keys() == inputs.keys()
    for k in inputs:
        assert _equal(now[0][k], inputs[k]), k
    assert np.array_equal(now[1], q)
    assert now[2] == results and now[3].keys() == cache.keys()


def _assert_valid(ctrl):
    i = ctrl.inputs
    for name in ("hand", "robot", "object", "grasp_type"):
        spec = ctrl.input_specs[name]
        if spec.choices is not None and name != "grasp_type":
            assert any(i[name] is c or i[name] == c for c in spec.choices), name
    assert i["grasp_type"] in ctrl.grasp_library.grasp_types
    for name in ("object_x", "object_y", "object_z", "object_yaw"):
        spec = ctrl.input_specs[name]
        assert type(i[name]) is float and spec.low <= i[name] <= spec.high, name
    low, high = objects.SIZE_RANGE
    assert set(i["object_size"]) <= set(objects.size_names(i["object"]))
    assert all(type(v) is float and low <= v <= high for v in i["object_size"].values())
    assert ctrl.object.kind == i["object"]
    hand, q = ctrl.hand, ctrl.hand_q
    assert q.shape == (hand.nq,) and q.dtype == float and np.isfinite(q).all()
    assert np.all(q >= hand.lower - 1e-9) and np.all(q <= hand.upper + 1e-9)
    g = np.asarray(i["synergy"])
    assert g.shape == (5,) and g.dtype == float and np.isfinite(g).all()
    stages = {s: ctrl.stage(s).options for s in ("preshape", "grasp_space")}
    for stage, opts in i["options"].items():
        assert set(opts) <= set(stages[stage])
        for k, v in opts.items():
            assert type(v) is type(stages[stage][k]), (stage, k, v)
    assert np.isfinite(ctrl.fingertips()).all()
    scene = ctrl.scene()
    assert np.isfinite(scene.get("object").vertices).all()


def _names_the_input(exc, names):
    return any(n in str(exc) for n in names) or getattr(exc, "name", None) in names


@pytest.fixture(scope="module")
def spaces_warm():
    """Fit the grasp spaces once, so that examples spend their time on set()."""
    for hand in robots.HAND_NAMES:
        c = Controller(object="box", hand=hand)
        c.run_stage("grasp_space")


@SETTINGS
@given(data=st.data(), start=st.sampled_from(["default", "box+space", "allegro"]),
       n_calls=st.integers(1, 4))
def test_every_set_succeeds_validly_or_names_the_input_and_changes_nothing(
        spaces_warm, data, start, n_calls):
    ctrl = {"default": lambda: Controller(),
            "box+space": lambda: Controller(object="box"),
            "allegro": lambda: Controller(hand="allegro", object="sphere")}[start]()
    if start == "box+space":
        ctrl.run_stage("grasp_space")  # so that synergy and q follow each other
    for _ in range(n_calls):
        names = data.draw(st.lists(st.sampled_from(KNOWN * 4 + UNKNOWN), min_size=1,
                                   max_size=2, unique=True))
        kwargs = {n: _plausible(data, ctrl, n) if data.draw(st.integers(0, 4)) >= 2
                  else data.draw(values) for n in names}
        before = _snapshot(ctrl)
        try:
            ctrl.set(**kwargs)
        except ValueError as exc:
            event(f"refused: {type(exc).__name__}")
            assert _names_the_input(exc, names), (kwargs, exc)
            _assert_unchanged(ctrl, before)
        else:
            event("accepted " + "+".join(sorted(names)))
            _assert_valid(ctrl)
        if data.draw(st.booleans()) and "grasp_space" in ctrl.stages:
            ctrl.run_stage("grasp_space")
            _assert_valid(ctrl)


@SETTINGS
@given(joint=st.one_of(st.sampled_from(("index_mcp", "thumb_ip", "universe", "joint_3.0")),
                       scalars),
       value=st.one_of(scalars, st.floats(-0.5, 2.0), arrays))
def test_every_set_joint_succeeds_validly_or_names_the_joint(joint, value):
    ctrl = Controller(stages=[])
    before = _snapshot(ctrl)
    try:
        ctrl.set_joint(joint, value)
    except ValueError as exc:
        assert "joint" in str(exc) or str(joint) in str(exc)
        _assert_unchanged(ctrl, before)
    else:
        i = ctrl.hand.q_index(joint)
        assert ctrl.hand_q[i] == float(value) and not isinstance(value, bool)
        assert math.isfinite(ctrl.hand_q[i])

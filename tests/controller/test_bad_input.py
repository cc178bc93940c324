"""Issue 11: bad input to the controller, as a careless or hostile user gives it.

Every bad value raises a ``ValueError`` (an :class:`~graspviz.errors.InputError`) whose
message names the input, and changes nothing; see ``test_set_properties.py`` for the same
over random inputs.
"""

import math

import numpy as np
import pytest

from graspviz.controller import Controller
from graspviz.errors import InputError


def _snapshot(ctrl):
    return {k: (np.array(v, dtype=object) if not isinstance(v, dict) else dict(v))
            for k, v in ctrl.inputs.items()}, ctrl.hand_q.copy(), dict(ctrl.results)


def _unchanged(ctrl, before):
    inputs, q, results = before
    now = _snapshot(ctrl)
    assert now[0].keys() == inputs.keys()
    for k in inputs:
        a, b = inputs[k], now[0][k]
        assert (a == b) if isinstance(a, dict) else np.array_equal(a, b), k
    assert np.array_equal(now[1], q) and now[2].keys() == results.keys()


# -- item 2: set(q=...) checks the joint limits, as set_joint does ---------------------------
def test_set_q_checks_joint_limits_and_names_the_joint():
    ctrl = Controller(stages=[])
    before = _snapshot(ctrl)
    with pytest.raises(InputError, match=r"q\[0\] \(index_mcp_abd\) must be in \[-0.2618, "
                       r"0.2618\] rad, got 100 \(20 joint\(s\) outside their limits\)"):
        ctrl.set(q=np.full(20, 100.0))
    _unchanged(ctrl, before)
    assert np.all(ctrl.scene().get("hand").q == ctrl.hand.q_open)  # 100 rad never drawn
    q = ctrl.hand.q_open.copy()
    i = ctrl.hand.q_index("ring_pip")
    q[i] = ctrl.hand.upper[i] + 1e-3
    with pytest.raises(InputError, match=r"q\[\d+\] \(ring_pip\) must be in"):
        ctrl.set(q=q)
    q[i] = ctrl.hand.upper[i]  # the limit itself is allowed
    ctrl.set(q=q)
    assert ctrl.hand_q[i] == ctrl.hand.upper[i]


def test_set_q_checks_the_limits_of_the_current_hand():
    ctrl = Controller(stages=[], hand="allegro")
    lower, upper = ctrl.hand.lower, ctrl.hand.upper
    ctrl.set(q=(lower + upper) / 2)
    with pytest.raises(InputError, match=rf"q\[3\] \({ctrl.hand.joint_names[3]}\) must be in"):
        ctrl.set(q=np.where(np.arange(ctrl.hand.nq) == 3, upper + 0.1, lower))


# -- item 5: numbers are real numbers, not booleans or strings; sizes bounded -----------------
@pytest.mark.parametrize("inputs, match", [
    ({"object_yaw": True}, "object_yaw must be a real number"),
    ({"object_x": np.bool_(False)}, "object_x must be a real number"),
    ({"object_x": "0.1"}, "object_x must be a number"),
    ({"object_z": 0.1j}, "object_z must be a number"),
    ({"object_size": {"radius": True}}, r"object_size: radius must be a positive size in "
                                        r"\[0.0001, 1\] m \(a table-top object\), a real number"),
    ({"object_size": {"radius": "0.03"}}, "object_size: radius must be a positive size"),
    ({"object_size": {"radius": 1e-300}}, r"object_size: radius must be .* got 1e-300"),
    ({"object_size": {"radius": 1e300}}, r"object_size: radius must be .* got 1e\+300"),
    ({"object_size": {"height": 10**400}}, r"object_size: height must be .* got 1000"),
    ({"q": [True] * 20}, "q must be an array of shape .* not booleans"),
    ({"q": ["0.1"] * 20}, "q must be an array of shape .* not booleans, strings"),
    ({"synergy": [True, 0, 0, 0, 0]}, "synergy must be five finite numbers"),
    ({"synergy": ["1", "2", "3", "4", "5"]}, "synergy must be five finite numbers"),
    ({"options": {"preshape": {"include_thumb": 1}}}, "include_thumb must be True or False"),
])
def test_booleans_and_strings_are_never_numbers(inputs, match):
    ctrl = Controller()
    before = _snapshot(ctrl)
    with pytest.raises(InputError, match=match):
        ctrl.set(**inputs)
    _unchanged(ctrl, before)


def test_bounded_sizes_reach_the_scene_and_the_stages():
    ctrl = Controller(object="box")
    ctrl.set(object_size={"size_x": 1.0, "size_y": 1e-4})  # the stated bounds themselves
    vertices, _ = ctrl.object_mesh()
    assert np.ptp(vertices[:, 0]) == pytest.approx(1.0) and np.isfinite(vertices).all()
    assert ctrl.inputs["object_size"] == {"size_x": 1.0, "size_y": 1e-4}
    assert all(type(v) is float for v in ctrl.inputs["object_size"].values())


# -- item 11: errors of the wrong kind become ValueError naming the input ---------------------
@pytest.mark.parametrize("inputs, match", [
    ({"options": {"preshape": "x"}}, r"options\['preshape'\] must be a dict"),
    ({"options": {"preshape": None}}, r"options\['preshape'\] must be a dict"),
    ({"options": {"preshape": 0.0}}, r"options\['preshape'\] must be a dict"),
    ({"options": {"grasp_space": {"fitted_on": np.array(["final", "final"])}}},
     "fitted_on must be one of"),
    ({"hand": np.array(["humanlike", "allegro"])}, "hand must be one of"),
    ({"robot": np.array(["a", "b"])}, "robot must be one of"),
    ({"object": np.array(["cylinder"] * 2)}, "object must be one of"),
    ({"grasp_type": np.array(["tripod"] * 2)}, "grasp_type must be one of"),
    ({"object_size": {"T_object_to_world": np.eye(4)}},
     "object_size: object 'cylinder' has no size 'T_object_to_world'"),
    ({"synergy": {"a": 1}}, "synergy must be five finite numbers"),
    ({"synergy": 1j}, "synergy must be five finite numbers"),
    ({"q": {"a": 1}}, r"q must be an array of shape \(20,\)"),
    ({"q": 1j}, r"q must be an array of shape \(20,\)"),
    ({"q": np.full(20, 0.1 + 0j)}, r"q must be an array of shape \(20,\) .* complex"),
    ({"q": None}, r"q must be an array of shape \(20,\)"),
])
def test_wrong_kinds_of_values_raise_value_errors_naming_the_input(inputs, match):
    ctrl = Controller()
    before = _snapshot(ctrl)
    for _ in range(2):  # the second call used to fail differently (an array compared)
        with pytest.raises(InputError, match=match) as info:
            ctrl.set(**inputs)
        assert info.value.name == next(iter(inputs))
        _unchanged(ctrl, before)


@pytest.mark.parametrize("joint, value, match", [
    (None, 0.1, "hand 'humanlike' has no joint None"),
    (np.array(["index_mcp"]), 0.1, "has no joint"),
    ("universe", 0.1, "has no joint 'universe'"),  # a Pinocchio joint, but not one of q's
    ("index_mcp", None, r"index_mcp must be a real number"),
    ("index_mcp", True, r"index_mcp must be a real number"),
    ("index_mcp", "0.1", r"index_mcp must be a real number"),
    ("index_mcp", math.nan, r"index_mcp must be in"),
])
def test_set_joint_names_joint_and_value(joint, value, match):
    ctrl = Controller(stages=[])
    before = _snapshot(ctrl)
    with pytest.raises(InputError, match=match):
        ctrl.set_joint(joint, value)
    _unchanged(ctrl, before)


# -- item 12: progress, object kind, synergy -------------------------------------------------
@pytest.mark.parametrize("progress", [3, "print", [print]])
def test_a_non_callable_progress_is_refused_at_once(progress):
    with pytest.raises(InputError, match="progress must be a callable"):
        Controller(progress=progress)
    ctrl = Controller(stages=[])
    with pytest.raises(InputError, match="progress must be a callable"):
        ctrl.progress = progress
    assert ctrl.progress is None
    ctrl.progress = print
    assert ctrl.progress is print


def test_setting_the_same_object_type_keeps_its_sizes():
    ctrl = Controller(stages=[])
    ctrl.set(object_size={"radius": 0.04, "height": 0.2})
    assert ctrl.set(object="cylinder") == []  # nothing changed
    assert ctrl.object.radius == 0.04 and ctrl.object.height == 0.2
    ctrl.set(object="box")  # another type starts from its own defaults
    assert ctrl.inputs["object_size"] == {} and ctrl.object.kind == "box"
    ctrl.set(object="cylinder", object_size={"radius": 0.02})  # or from the sizes given
    assert ctrl.object.radius == 0.02


def test_a_synergy_set_before_the_grasp_space_is_applied_when_it_runs():
    ctrl = Controller(object="box")
    g = np.array([0.3, -0.1, 0.05, 0.0, 0.02])
    assert ctrl.set(synergy=g) == []
    space = ctrl.step().space
    assert np.array_equal(ctrl.synergy, g)  # kept, not overwritten
    expected, _ = ctrl.hand.clip(space.mean + space.basis @ g)
    assert np.allclose(ctrl.hand_q, expected)  # and the hand took that posture
    # without a request, the space starts where the hand is
    ctrl.set(grasp_type="tripod")
    space = ctrl.step().space
    assert np.allclose(ctrl.synergy, space.to_latent(ctrl.hand_q))


def test_posing_the_hand_after_a_synergy_cancels_the_request():
    ctrl = Controller(object="box", synergy=[0.5, 0, 0, 0, 0])
    ctrl.set_joint("index_mcp", 0.7)
    q = ctrl.hand_q.copy()
    space = ctrl.step().space
    assert np.array_equal(ctrl.hand_q, q)  # the posed hand stays
    assert np.allclose(ctrl.synergy, space.to_latent(q))


def test_a_synergy_equal_to_the_default_is_still_a_request():
    ctrl = Controller(object="box")
    ctrl.set_joint("index_mcp", 0.9)
    ctrl.set(synergy=np.zeros(5))  # same value as the default: still asked for
    space = ctrl.step().space
    assert np.allclose(ctrl.hand_q, ctrl.hand.clip(space.mean)[0])


# -- issue 23, item 7: numpy scalars are numbers and flags; synergy coordinates bounded -------
@pytest.mark.parametrize("name, value, expected", [
    ("participant", np.int64(3), 3),
    ("participant", np.int8(0), 0),
    ("participant", np.uint16(4), 4),
    ("plan_grasps", np.True_, True),
    ("estimate_goal", np.True_, True),
    ("plan_grasps", np.False_, False),
    ("object_x", np.int64(0), 0.0),
    ("object_yaw", np.float32(0.5), float(np.float32(0.5))),
    ("criterion", np.str_("euclidean"), "euclidean"),
    ("hand", np.str_("allegro"), "allegro"),
])
def test_numpy_scalars_are_taken_as_their_python_values(name, value, expected):
    ctrl = Controller()
    ctrl.set(**{name: value})
    got = ctrl.inputs[name]
    assert got == expected and type(got) is type(expected)
    assert ctrl.set(**{name: expected}) == []  # the same value: nothing to recompute


def test_numpy_sizes_and_shape_choices_are_stored_as_python_values():
    ctrl = Controller(stages=[], object="mug")
    ctrl.set(object_size={"handle_shape": np.str_("square"), "radius": np.float32(0.04),
                          "height": np.float64(0.1)})
    sizes = ctrl.inputs["object_size"]
    assert sizes == {"handle_shape": "square", "radius": float(np.float32(0.04)), "height": 0.1}
    assert [type(v) for v in sizes.values()] == [str, float, float]
    assert ctrl.set(object_size={"handle_shape": "square", "radius": float(np.float32(0.04)),
                                 "height": 0.1}) == []


def test_a_numpy_flag_runs_the_stages_it_switches_on():
    ctrl = Controller(object="mug", estimate_goal=np.True_)
    assert "goal" in ctrl.stages
    ctrl.set(estimate_goal=np.False_)
    assert "goal" not in ctrl.stages


@pytest.mark.parametrize("name, value, match", [
    ("participant", 1.7, r"participant must be one of \[0, 1, 2, 3, 4\], got 1.7"),
    ("participant", 2.0, r"participant must be one of \[0, 1, 2, 3, 4\], got 2.0"),
    ("participant", True, r"participant must be one of \[0, 1, 2, 3, 4\], got True"),
    ("participant", np.int64(5), r"participant must be one of \[0, 1, 2, 3, 4\]"),
    ("participant", np.array([1]), r"participant must be one of"),
    ("plan_grasps", 1, r"plan_grasps must be True or False, got 1"),
    ("plan_grasps", np.int64(1), r"plan_grasps must be True or False"),
    ("plan_grasps", "True", r"plan_grasps must be True or False, got 'True'"),
    ("estimate_goal", np.array([True]), r"estimate_goal must be True or False"),
    ("object_x", np.bool_(True), r"object_x must be a real number"),
])
def test_numbers_are_not_flags_nor_flags_numbers(name, value, match):
    ctrl = Controller()
    before = _snapshot(ctrl)
    with pytest.raises(InputError, match=match):
        ctrl.set(**{name: value})
    _unchanged(ctrl, before)


@pytest.mark.parametrize("g, match", [
    ([1e300] * 5, r"synergy\[0\] must be in \[-10, 10\] \(a latent coordinate, rad.*got 1e\+300"),
    ([0, 0, 0, 0, -10.5], r"synergy\[4\] must be in \[-10, 10\].*got -10.5"),
    ([0, 11, 0, 0, 0], r"synergy\[1\] must be in \[-10, 10\]"),
    ([math.nan] * 5, r"synergy must be five finite numbers in \[-10, 10\]"),
])
def test_synergy_coordinates_have_a_range_named_in_the_message(g, match):
    ctrl = Controller(object="box")
    ctrl.step()  # with a grasp space, a synergy would move the hand (and was clipped)
    before = _snapshot(ctrl)
    with pytest.raises(InputError, match=match):
        ctrl.set(synergy=g)
    _unchanged(ctrl, before)
    ctrl.set(synergy=[10.0, -10.0, 0, 0, 0])  # the ends are allowed
    assert np.array_equal(ctrl.synergy, [10.0, -10.0, 0, 0, 0])


def test_every_posture_inside_the_joint_limits_has_synergy_coordinates_in_range():
    # the bound is not arbitrary: the grasp spaces' bases are orthonormal, so |g_i| <=
    # ||q - m|| <= ||upper - lower||; check it on seeded random postures of every space
    from graspviz.robots import load_hand
    from graspviz.stages.grasp_space import SYNERGY_LIMIT
    from graspviz.synergies import GRASP_TYPES, grasp_space, mapped_hands

    rng = np.random.default_rng(0)
    largest = 0.0
    for hand_name in mapped_hands():
        hand = load_hand(hand_name)
        lower, upper = np.asarray(hand.lower), np.asarray(hand.upper)
        corners = np.where(rng.random((2000, hand.nq)) < 0.5, lower, upper)  # extremes
        inside = lower + rng.random((2000, hand.nq)) * (upper - lower)
        for grasp_type in GRASP_TYPES:
            space = grasp_space(grasp_type, hand_name)
            K = np.asarray(space.basis)
            assert np.allclose(K.T @ K, np.eye(K.shape[1]), atol=1e-9)
            for q in (corners, inside):
                g = np.array([np.ravel(space.to_latent(x)) for x in q])
                largest = max(largest, float(np.abs(g).max()))
    assert largest <= SYNERGY_LIMIT
    assert largest > 0.3 * SYNERGY_LIMIT  # and not far beyond what postures reach

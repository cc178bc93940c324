"""The headless controller: validation, invalidation, stage order, scene contents."""

import math

import numpy as np
import pytest

from graspviz.controller import Controller, StageError
from graspviz.pipeline import Stage


class Recorder(Stage):
    """A test stage that counts its runs and draws a point at the object."""

    def __init__(self, name, inputs=(), after=(), options=None, applies=None):
        self.name = name
        self.title = name.title()
        self.inputs = tuple(inputs)
        self.after = tuple(after)
        self.options = options or {}
        self._applies = applies
        self.runs = 0

    def applies(self, controller):
        return True if self._applies is None else self._applies(controller)

    def run(self, controller, options, progress):
        self.runs += 1
        progress(0.5, "halfway")
        return {**{name: controller.inputs[name] for name in self.inputs},
                "options": dict(options)}

    def draw(self, controller, result, scene):
        scene.add_points(f"{self.name}/marker", controller.object.centre_of_mass, "green")


def make():
    a = Recorder("a", inputs=("object_x",))
    b = Recorder("b", inputs=("object_y",), after=("a",), options={"gain": 1.0})
    c = Recorder("c", inputs=("object_z",), applies=lambda c: c.object == "cylinder"
                 if isinstance(c.object, str) else c.object.kind == "cylinder")
    return Controller(stages=[a, b, c]), (a, b, c)


def test_default_controller_works_headless():
    ctrl = Controller()
    assert ctrl.hand.name == "humanlike" and ctrl.object.kind == "cylinder"
    scene = ctrl.scene()
    assert [m.name for m in scene.meshes] == ["object"]
    assert scene.robots[0].model == "humanlike"
    assert scene.robots[0].q.shape == (ctrl.hand.nq,)


def test_stage_order_step_run_reset():
    ctrl, (a, b, c) = make()
    assert ctrl.stages == ["a", "b", "c"]
    assert ctrl.next_stage == "a"
    ctrl.step()
    assert ctrl.done == ["a"] and ctrl.next_stage == "b"
    ctrl.run()
    assert ctrl.done == ["a", "b", "c"] and ctrl.next_stage is None
    with pytest.raises(StageError, match="all stages have run"):
        ctrl.step()
    ctrl.reset()
    assert ctrl.done == [] and ctrl.next_stage == "a"


def test_set_invalidates_only_dependent_stages_and_downstream():
    ctrl, (a, b, c) = make()
    ctrl.run()
    assert (a.runs, b.runs, c.runs) == (1, 1, 1)
    # object_y feeds b only
    assert ctrl.set(object_y=0.1) == ["b"]
    ctrl.run()
    assert (a.runs, b.runs, c.runs) == (1, 2, 1)
    # object_x feeds a, and b comes after a
    assert sorted(ctrl.set(object_x=0.2)) == ["a", "b"]
    ctrl.run()
    assert (a.runs, b.runs, c.runs) == (2, 3, 1)
    assert ctrl.results["a"]["object_x"] == pytest.approx(0.2)
    # setting the same value again recomputes nothing
    assert ctrl.set(object_x=0.2) == []
    # an option change invalidates its stage only
    assert ctrl.set(options={"b": {"gain": 2.0}}) == ["b"]
    assert ctrl.run_stage("b")["options"] == {"gain": 2.0}


def test_stage_applicability_follows_inputs():
    ctrl, _ = make()
    assert "c" in ctrl.stages
    ctrl.set(object="box")
    assert ctrl.stages == ["a", "b"]
    with pytest.raises(StageError, match="does not apply"):
        ctrl.run_stage("c")


def test_run_stage_runs_prerequisites_first():
    ctrl, (a, b, _) = make()
    ctrl.run_stage("b")
    assert a.runs == 1 and b.runs == 1


def test_progress_is_reported():
    events = []
    ctrl, _ = make()
    ctrl.progress = lambda stage, fraction, message: events.append((stage, fraction))
    ctrl.step()
    assert events[0] == ("a", 0.0) and ("a", 0.5) in events and events[-1] == ("a", 1.0)


@pytest.mark.parametrize(
    "inputs, match",
    [
        ({"object_x": 2.0}, r"object_x must be in \[-0.6, 0.6\] m, got 2.0"),
        ({"object_z": math.nan}, "object_z must be in"),
        ({"object_yaw": "left"}, "object_yaw must be a number"),
        ({"hand": "shadow"}, r"hand must be one of \['humanlike', 'allegro'\]"),
        ({"robot": "kuka"}, "robot must be one of"),
        ({"object": "torus"}, "object must be one of"),
        ({"object_size": {"radius": -1}}, "radius must be a positive"),
        ({"object_size": {"side": 0.1}}, "object_size: object 'cylinder' has no size 'side'"),
        ({"q": np.zeros(3)}, r"shape \(20,\)"),
        ({"options": {"zz": {}}}, "unknown stage 'zz'"),
        ({"options": {"b": {"speed": 1}}}, "has no option 'speed'"),
        ({"colour": 1}, "unknown input 'colour'"),
        ({"hand": "allegro", "q": np.zeros(16)}, "separate calls"),
    ],
)
def test_bad_inputs_name_input_value_and_range(inputs, match):
    ctrl, _ = make()
    before = ctrl.inputs
    with pytest.raises(ValueError, match=match):
        ctrl.set(**inputs)
    after = ctrl.inputs
    for key in before:  # a bad value changes nothing
        assert np.array_equal(np.asarray(before[key], dtype=object), np.asarray(after[key],
                                                                               dtype=object))


@pytest.mark.parametrize(
    "inputs, match",
    [
        ({"synergy": [1, 2]}, "synergy must be five finite numbers"),
        ({"grasp_type": "karate_chop"}, "grasp_type must be one of"),
    ],
)
def test_bad_stage_owned_inputs_are_rejected_by_their_stage(inputs, match):
    ctrl = Controller()  # the grasp-space stage owns grasp_type and synergy
    before = ctrl.inputs
    with pytest.raises(ValueError, match=match):
        ctrl.set(**inputs)
    assert ctrl.inputs["grasp_type"] == before["grasp_type"]
    assert np.array_equal(ctrl.inputs["synergy"], before["synergy"])


def test_stage_owned_inputs_exist_only_with_their_stage():
    with_stage, without = Controller(), Controller(stages=[])
    assert "grasp_type" in with_stage.input_specs and "synergy" in with_stage.input_specs
    assert "grasp_type" not in without.input_specs
    with pytest.raises(ValueError, match="unknown input 'grasp_type'"):
        without.set(grasp_type="tripod")
    with pytest.raises(AttributeError):
        without.grasp_space  # noqa: B018 - published by the grasp-space stage only


def test_bad_value_in_a_batch_applies_nothing():
    ctrl, _ = make()
    with pytest.raises(ValueError):
        ctrl.set(object_x=0.1, object_y=5.0)
    assert ctrl.object_x == 0.0


def test_object_pose_and_size_reach_the_scene():
    ctrl = Controller(stages=[])
    ctrl.set(object="mug", object_size={"radius": 0.035}, object_x=0.1, object_y=-0.2,
             object_z=0.05, object_yaw=0.5)
    mesh = ctrl.scene().get("object")
    T = mesh.T_mesh_to_world
    assert T[:3, 3] == pytest.approx([0.1, -0.2, 0.05])
    assert math.atan2(T[1, 0], T[0, 0]) == pytest.approx(0.5)
    assert ctrl.object.radius == pytest.approx(0.035)
    # vertices drawn at that pose lie on the object's surface
    world = mesh.vertices @ T[:3, :3].T + T[:3, 3]
    assert np.max(ctrl.object.signed_distance(world)) < 1e-6


def test_set_joint_moves_fingertip_and_checks_limits():
    ctrl = Controller(stages=[])
    before = ctrl.fingertips()
    ctrl.set_joint("index_mcp", 1.0)
    after = ctrl.fingertips()
    k = ctrl.hand.finger_names.index("index")
    assert np.linalg.norm(after[k] - before[k]) > 0.05
    others = [i for i in range(5) if i != k]
    assert np.allclose(after[others], before[others])
    with pytest.raises(ValueError, match=r"index_mcp must be in \[0, 1.571\] rad"):
        ctrl.set_joint("index_mcp", 2.0)
    with pytest.raises(ValueError, match="no joint 'index_knuckle'"):
        ctrl.set_joint("index_knuckle", 0.1)


def test_scene_hand_facing_down_and_stage_drawings():
    ctrl, _ = make()
    scene = ctrl.scene()
    T = scene.get("hand").T_base_to_world
    # the palm normal points to world -z
    assert T[:3, :3] @ ctrl.hand.palm_normal == pytest.approx([0, 0, -1])
    ctrl.step()
    assert "a/marker" in ctrl.scene().names()


def test_robot_scene_and_fingertips_follow_base():
    ctrl = Controller(stages=[], robot="panda+allegro")
    scene = ctrl.scene()
    item = scene.get("robot")
    assert item.model == "panda+allegro" and item.q.shape == (23,)
    tips = ctrl.fingertips()
    assert tips.shape == (4, 3)
    palm = ctrl.T_hand_to_world
    assert np.allclose(ctrl.hand.fingertips(ctrl.hand_q, palm), tips, atol=1e-9)


def test_controller_is_public_at_package_level_and_engine_imports_no_viewer():
    import subprocess
    import sys

    import graspviz

    assert graspviz.Controller is Controller
    code = ("import sys, graspviz, graspviz.preshape, graspviz.synergies, graspviz.stages; "
            "c = graspviz.Controller(); c.run(); c.scene(); "
            "print(sorted(m for m in sys.modules if m.split('.')[0] in "
            "('meshcat', 'ipywidgets', 'anywidget')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.strip()
    assert out == "[]"


def test_input_reads_one_input_uncopied_and_names_an_unknown_one():
    ctrl = Controller(stages=[], object_x=0.2, hand="allegro")
    assert ctrl.input("object_x") == pytest.approx(0.2) and ctrl.input("hand") == "allegro"
    assert ctrl.input("q") is ctrl.hand_q  # the hand's configuration, not a copy
    with pytest.raises(ValueError, match="unknown input 'colour'; inputs are"):
        ctrl.input("colour")

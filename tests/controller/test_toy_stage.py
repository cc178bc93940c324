"""A new capability is one stage file: a toy stage defined here, with its own input,
option, result dataclass, published attribute, action and drawing, runs through an
unmodified :class:`graspviz.Controller` (``graspviz.controller`` knows no stage by name)."""

from dataclasses import dataclass

import numpy as np
import pytest

from graspviz import Controller
from graspviz.inputs import InputSpec
from graspviz.pipeline import Stage
from graspviz.stages import default_stages


@dataclass(frozen=True)
class RingResult:
    """Points on a horizontal ring around the object, metres, shape ``(n, 3)``."""

    points: np.ndarray
    radius: float


class RingStage(Stage):
    """Draws ``n_points`` points on a ring of input ``ring_radius`` around the object."""

    name = "ring"
    title = "Ring"
    inputs = ("object_x", "object_y", "object_z", "ring_radius")
    options = {"n_points": 8}
    input_specs = (InputSpec("ring_radius", 0.1, 0.01, 0.5, unit="m", doc="ring radius"),)
    attributes = ("ring_points",)
    actions = ("widen",)

    def run(self, controller, options, progress):
        progress(0.5, "placing points")
        angles = np.linspace(0, 2 * np.pi, options["n_points"], endpoint=False)
        centre = np.array([controller.object_x, controller.object_y, controller.object_z])
        r = controller.ring_radius
        points = centre + r * np.column_stack([np.cos(angles), np.sin(angles),
                                               np.zeros_like(angles)])
        return RingResult(points, r)

    def draw(self, controller, result, scene):
        scene.add_points("ring/points", result.points, "green", size=0.01)

    def attribute(self, controller, name):
        result = controller.results.get(self.name)
        return None if result is None else result.points

    def widen(self, controller, factor: float) -> list[str]:
        return controller.set(ring_radius=controller.ring_radius * factor)


def test_toy_stage_runs_through_step_and_scene_without_controller_changes():
    ctrl = Controller(stages=[*default_stages(), RingStage()], object="box")
    assert ctrl.stages[-1] == "ring" and ctrl.ring_radius == pytest.approx(0.1)
    assert ctrl.ring_points is None
    while ctrl.next_stage != "ring":
        ctrl.step()
    result = ctrl.step()
    assert isinstance(result, RingResult) and result.points.shape == (8, 3)
    # every point lies at the ring radius from the object's centre, in a horizontal plane
    rel = result.points - ctrl.object.centre_of_mass
    assert np.allclose(np.linalg.norm(rel, axis=1), 0.1) and np.allclose(rel[:, 2], 0.0)
    assert np.array_equal(ctrl.scene().get("ring/points").positions, result.points)
    assert ctrl.ring_points is result.points


def test_toy_stage_input_option_and_action_invalidate_only_it():
    ctrl = Controller(stages=[*default_stages(), RingStage()], object="box")
    ctrl.run()
    assert ctrl.set(ring_radius=0.2) == ["ring"]
    assert "ring/points" not in ctrl.scene().names()
    assert ctrl.done == ["grasp_space"]
    ctrl.run()
    assert ctrl.set(options={"ring": {"n_points": 12}}) == ["ring"]
    assert ctrl.run_stage("ring").points.shape == (12, 3)
    assert ctrl.widen(2.0) == ["ring"]
    assert ctrl.ring_radius == pytest.approx(0.4)
    with pytest.raises(ValueError, match=r"ring_radius must be in \[0.01, 0.5\] m"):
        ctrl.set(ring_radius=1.0)
    with pytest.raises(ValueError, match="has no option 'colour'"):
        ctrl.set(options={"ring": {"colour": 1}})


def test_two_stages_cannot_declare_the_same_input():
    class Twin(RingStage):
        name = "twin"

    with pytest.raises(ValueError, match="declares input 'ring_radius', which exists"):
        Controller(stages=[RingStage(), Twin()])

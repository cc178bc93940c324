"""Lesson 07's plots, checker and explorer, driven headless."""

import numpy as np
import pytest
from matplotlib.figure import Figure

from graspviz.controller import Controller
from graspviz.exercises import check_medial_filter
from graspviz.human import paper_object
from graspviz.medial import medial_spheres
from graspviz.plots import medial as plots


def test_plots_return_figures():
    obj = paper_object("box")
    m = medial_spheres(obj, 0.006)
    f = m.filter(0.01, np.radians(120))
    fig = plots.medial_projection(m, obj, kept=f)
    assert isinstance(fig, Figure) and len(fig.axes) == 2   # the plot and its colour bar
    fig = plots.angle_radius_scatter(m, 0.01, np.radians(120))
    kept, removed = fig.axes[0].collections[1], fig.axes[0].collections[0]
    assert len(kept.get_offsets()) == len(f) and len(removed.get_offsets()) == len(m) - len(f)


def test_the_filter_exercise_accepts_good_thresholds_and_explains_bad_ones():
    assert not check_medial_filter(None, None).answered
    good = check_medial_filter(0.012, np.radians(120))
    assert good.passed and len(good.value["cylinder"]) >= 5
    low_angle = check_medial_filter(0.012, np.radians(60))
    assert not low_angle and "raise min_angle" in str(low_angle)
    too_big = check_medial_filter(0.05, np.radians(120))
    assert not too_big and "keep at least" in str(too_big)
    degrees = check_medial_filter(0.012, 120.0)
    assert not degrees and "radians" in degrees.summary


def test_explorer_sliders_recompute_and_redraw():
    from graspviz.viz.lessons import MedialExplorer

    view = MedialExplorer("cylinder")
    assert view.error_area.value == "" and len(view.kept) == 15
    assert view.symmetry.count("axis") == len(view.kept)
    scene = view.scene()
    assert len(scene.get("medial/kept").positions) == 15
    assert len(scene.get("medial/symmetry").starts) == 15
    view.min_angle.value = 60.0        # the cone sheets come back
    assert len(view.kept) > 15 and "keeps <b>" in view.info.value
    view.kind.value = "box"
    assert view.symmetry.count("plane") > 0
    view.resolution.value = 10.0
    assert len(view.spheres) < 1539 and view.error_area.value == ""


@pytest.mark.parametrize("kind", ["cylinder", "box", "sphere"])
def test_the_object_is_drawn_resting_on_the_floor(kind):
    # every drawn point at or above z = 0, the object's lowest point on it, and the
    # spheres inside the object as drawn (the same lift for all)
    from graspviz.stages.medial import MedialStage

    c = Controller(stages=[MedialStage()], medial_object=kind)
    c.run_stage("medial")
    scene = c.scene(include_hand=False)
    obj = scene.get("medial/object")
    z = (obj.vertices @ obj.T_mesh_to_world[:3, :3].T + obj.T_mesh_to_world[:3, 3])[:, 2]
    assert z.min() == pytest.approx(0.0, abs=1e-9)
    lift = obj.T_mesh_to_world[:3, 3]
    kept = c.results["medial"].kept
    np.testing.assert_allclose(scene.get("medial/kept").positions, kept.centres + lift)
    assert scene.get("medial/all").positions[:, 2].min() > 0.0

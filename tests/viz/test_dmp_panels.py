"""Lesson 05's panels, headless: the DMP sliders and the reach-and-grasp button."""

import numpy as np
import pytest


def test_dmp_explorer_follows_its_sliders():
    from graspviz.viz.lessons import DMPExplorer

    ex = DMPExplorer(n_basis=20)
    assert ex.error_area.value == "" and ex.forcing_image.value
    first_png = ex.rollout_image.value
    ex.goal.value = 1.5
    assert ex.trajectory.y[-1, 0] == pytest.approx(1.5, abs=1.5e-3)
    assert ex.rollout_image.value != first_png
    ex.tau.value = 2.0
    assert ex.trajectory.t[-1] == pytest.approx(2.0)
    ex.start.value = 1.5  # goal == start: the DMP stays put
    assert np.allclose(ex.trajectory.y, 1.5)
    assert "a = 0" in ex.summary.value
    ex.n_basis.value = 3
    assert ex.dmp.n_basis == 3 and "N = 3" in ex.summary.value


def test_reach_explorer_runs_the_rollout_stage_and_moves_the_arm():
    from graspviz.viz.lessons import ReachExplorer

    ex = ReachExplorer()
    assert ex.result is None
    assert ex.viewer.frames()  # framed at once on the arm and the object
    ex.run()
    assert ex.error_area.value == "", ex.error_area.value
    assert ex.viewer.frames()  # and again with the wrist's path
    beads = ex.viewer.last_scene.get("rollout/wrist/phase")  # the phase, from blue to red
    assert len(beads.positions) >= 20
    blue_minus_red = beads.colors[:, 2] - beads.colors[:, 0]
    assert blue_minus_red[0] > 0.5 and blue_minus_red[-1] < -0.5
    assert np.all(np.diff(blue_minus_red) <= 1e-12)  # the phase only decays
    r = ex.result.reach
    assert r.reached and "mm" in ex.summary.value
    assert np.abs(r.q[-1] - r.q[0]).max() > 0.1
    ex.grasp_type.value = "lateral"
    assert ex.result is None  # the grasp type drops the rollout
    ex.run()
    assert ex.result.latent_dmp.space.grasp_type == "lateral"


def test_the_reach_animation_is_kept_in_the_standalone_html(tmp_path):
    from graspviz.viz.lessons import ReachExplorer

    ex = ReachExplorer()
    ex.run()
    keys = ex.viewer.cache.keys()
    assert any(k[0] == "set_animation" for k in keys)
    paths = {k[1] for k in keys}
    assert any(p.startswith("/meshcat/rollout/wrist/") for p in paths)
    path = ex.viewer.save_html(tmp_path / "reach.html")
    html = path.read_text()
    assert html.count('"', html.index("graspvizCommands")) >= 2 * len(ex.viewer.cache)

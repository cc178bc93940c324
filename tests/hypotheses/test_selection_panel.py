"""Lesson 08's selection explorer, driven headless: move the object until the choice changes."""

import numpy as np
import pytest

from graspviz.controller import Controller


def test_moving_the_object_changes_the_selected_grasp_and_the_view_follows():
    from graspviz.viz.lessons import SelectionExplorer

    c = Controller(robot="alex_psyonic", object="box", object_z=0.2, plan_grasps=True,
                   options={"hypotheses": {"spacing": 0.04}})
    view = SelectionExplorer(controller=c)
    assert view.error_area.value == "" and view.selection.found
    first = view.selection.rank

    def drawn_wrist():  # what a browser view would get for the selected grasp's marker
        view.viewer.flush()
        return {k: view.viewer.cache.get(k) for k in view.viewer.cache.keys()
                if k[1] == "/meshcat/select/wrist"}

    shown = drawn_wrist()
    assert shown
    ranks = []
    for x in np.round(np.arange(0.0, 0.61, 0.05), 2):
        view.x.value = float(x)
        ranks.append(view.selection.rank)
        assert c.inputs["object_x"] == pytest.approx(float(x))
    assert any(r != first for r in ranks)
    changed = next(k for k, r in enumerate(ranks) if r != first)
    assert view.history[changed + 1][3] == ranks[changed]
    view.x.value = float(np.round(np.arange(0.0, 0.61, 0.05), 2)[changed])
    if view.selection.found:
        assert drawn_wrist() != shown          # the 3-D view follows the new choice
    # the robot in the scene stands at the new selection
    s = view.selection
    if s.found:
        item = c.scene().get("robot")
        assert np.allclose(item.q, c.robot_model.with_hand_q(s.q, s.selected.q))
    view.criterion.value = "euclidean"
    assert c.ranking.criterion == "euclidean" and view.error_area.value == ""
    view.x.value = 0.0
    view.execute()
    assert view.error_area.value == "" and c.scene().animation is not None

"""Seed 002's stages through the controller, as the widgets use them."""

import numpy as np
import pytest

from graspviz.controller import Controller
from graspviz.hypotheses import FIGURE3_COLORS

FAST = {"hypotheses": {"spacing": 0.04}}   # fewer approaches: the same code, quicker


def test_the_earlier_pipelines_are_unchanged_without_plan_grasps():
    assert Controller().stages == ["preshape", "grasp_space"]
    assert Controller(object="box").stages == ["grasp_space"]
    assert Controller(object="box", robot="alex_psyonic").stages == []


def test_plan_grasps_adds_the_stages_where_they_make_sense():
    c = Controller(object="box", plan_grasps=True)
    assert c.stages == ["grasp_space", "hypotheses", "rate"]        # no robot: no selection
    c.set(robot="alex_psyonic")
    assert c.stages == ["hypotheses", "rate", "select", "execute"]
    c.set(object="sphere")
    assert c.stages == ["hypotheses"]                                 # no human data
    c.set(object="mug")
    assert c.stages == ["warp"]  # seed 002 plans nothing on a mug; seed 001 B warps it
    with pytest.raises(ValueError, match="criterion must be one of"):
        c.set(criterion="manhattan")
    with pytest.raises(ValueError, match="plan_grasps must be True or False"):
        c.set(plan_grasps="yes")


@pytest.fixture(scope="module")
def planned():
    c = Controller(robot="alex_psyonic", object="box", object_z=0.2, plan_grasps=True,
                   options=FAST)
    c.run()
    return c


def test_the_pipeline_selects_and_executes_a_reachable_grasp(planned):
    c = planned
    s = c.selection
    assert s.found
    ranking = c.ranking
    assert s.selected is ranking.hypotheses[s.rank]
    scene = c.scene()
    robot_item = scene.get("robot")
    assert np.allclose(robot_item.q, c.robot_model.with_hand_q(s.q, s.selected.q))
    frames = scene.animation.frames
    assert len(frames) > 50 and all(b.time > a.time for a, b in zip(frames, frames[1:],
                                                                     strict=False))
    assert frames[-1].transforms["object"][2, 3] == pytest.approx(0.2 + 0.10)
    assert np.allclose(frames[-1].robots["robot"][c.robot_model.hand_q_indices], s.selected.q)


def test_the_scene_draws_figure_3(planned):
    c = planned
    scene = c.scene()
    names = scene.names()
    human = scene.get("rate/human")
    assert len(human.positions) == 5 and np.allclose(human.colors, FIGURE3_COLORS["human"])
    rays = [scene.get(n) for n in names if n.startswith("hypotheses/rays_")]
    n_rays = sum(len(r.starts) for r in rays)
    assert n_rays == len(c.ranking)
    assert {r.color for r in rays} <= {FIGURE3_COLORS["index_up"], FIGURE3_COLORS["index_down"]}
    assert len(scene.get("hypotheses/orientations").starts) == n_rays
    wrists = [scene.get(n) for n in names if n.startswith("rate/wrists/")]
    assert sum(len(w.positions) for w in wrists) == n_rays
    # the most human-like grasp's wrist is in the biggest class, the least's in the smallest
    T = c.object.T_object_to_world
    best = (T @ np.append(c.ranking.hypotheses[0].tcp, 1.0))[:3]
    worst = (T @ np.append(c.ranking.hypotheses[-1].tcp, 1.0))[:3]
    size_of = {tuple(np.round(p, 9)): w.size for w in wrists for p in w.positions}
    assert size_of[tuple(np.round(best, 9))] == max(w.size for w in wrists)
    assert size_of[tuple(np.round(worst, 9))] == min(w.size for w in wrists)
    assert "synthetic" in scene.get("rate/label").text


def test_the_object_stands_on_a_drawn_table_at_the_support_height(planned):
    c = planned
    scene = c.scene()
    parts = [scene.get(n) for n in scene.names() if n.startswith("select/table/")]
    assert len(parts) == 5  # the top and four legs

    def z_range(item):
        z = (item.vertices @ item.T_mesh_to_world[:3, :3].T + item.T_mesh_to_world[:3, 3])[:, 2]
        return z.min(), z.max()

    obj = c.object
    low = obj.T_object_to_world[2, 3] - obj.size_z / 2  # the box upright: its bottom face
    assert c.selection.support_height == pytest.approx(low)
    top = scene.get("select/table/top")
    assert z_range(top)[1] == pytest.approx(low)  # the box rests on the table top
    for leg in parts[1:]:
        assert z_range(leg)[0] == pytest.approx(0.0, abs=1e-12)  # the legs reach the floor
    centre = top.T_mesh_to_world[:2, 3]
    assert np.allclose(centre, obj.T_object_to_world[:2, 3])


def test_moving_the_object_reruns_only_selection_and_execution(planned):
    c = planned
    before = c.selection
    assert sorted(c.set(object_x=0.6, object_y=-0.5)) == ["execute", "select"]
    c.run()
    far = c.selection
    assert not far.found and c.results["execute"].plan is None
    assert "no hypothesis is reachable" in c.scene().get("select/label").text
    c.set(object_x=0.0, object_y=0.0)
    c.run()
    assert c.selection.rank == before.rank


def test_changing_the_criterion_reranks_without_replanning(planned):
    c = planned
    hyps = c.results["hypotheses"]
    assert sorted(c.set(criterion="euclidean")) == ["execute", "rate", "select"]
    c.run()
    assert c.results["hypotheses"] is hyps and c.ranking.criterion == "euclidean"
    c.set(criterion="d_z")
    c.run()


def test_without_a_robot_the_hand_goes_to_the_most_human_like_grasp():
    c = Controller(hand="allegro", object="cylinder", plan_grasps=True,
                   object_size={"radius": 0.0315, "height": 0.122}, object_z=0.061,
                   options=FAST)
    c.run_stage("rate")
    best = c.ranking.hypotheses[0]
    assert np.allclose(c.hand_q, best.q)
    assert np.allclose(c.T_hand_to_world, best.T_hand_to_world(c.object.T_object_to_world))

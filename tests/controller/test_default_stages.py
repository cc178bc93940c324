"""The default pipeline's stages through the controller, as the widgets use them."""

import numpy as np
import pytest

from graspviz.controller import Controller, hand_pose_facing_down
from graspviz.scene import FINGER_COLORS


@pytest.fixture(scope="module")
def preshaped():
    ctrl = Controller()
    result = ctrl.step()
    return ctrl, result


def test_default_pipeline_order_and_applicability():
    ctrl = Controller()
    assert ctrl.stages == ["preshape", "grasp_space"]
    ctrl.set(object="box")
    assert ctrl.stages == ["grasp_space"]  # the paper's power grasp needs a cylinder
    ctrl.set(robot="alex_psyonic")
    assert ctrl.stages == []  # no human-to-Psyonic mapping table


def test_preshape_puts_hand_at_optimum_without_penetration(preshaped):
    ctrl, result = preshaped
    scene = ctrl.scene()
    hand_item = scene.get("hand")
    assert np.allclose(hand_item.q, result.wrap.q)
    assert np.allclose(hand_item.T_base_to_world, result.wrap.T_hand_to_world)
    # independent check with Pinocchio: every joint centre of every finger is outside
    # the cylinder by at least half its link's thickness
    hand, obj = ctrl.hand, ctrl.object
    centres = hand.joint_centres(hand_item.q, hand_item.T_base_to_world)
    axis, com = obj.axis, obj.centre_of_mass
    for finger in ("index", "middle", "ring", "little"):
        pts = centres[finger][1:]  # PIP, DIP, TIP: the MCP sits on the palm
        rel = pts - com
        radial = np.linalg.norm(rel - np.outer(rel @ axis, axis), axis=1)
        t = np.array(hand.link_thickness[finger][1:])
        assert np.all(radial >= obj.radius + t / 2 - 1e-6), finger


def test_preshape_scene_has_figure4_coloured_joints_and_animation(preshaped):
    ctrl, result = preshaped
    scene = ctrl.scene()
    dots = scene.get("preshape/joints")
    assert np.allclose(dots.colors[0], (0.85, 0.1, 0.1))  # the CMC is red
    assert np.allclose(dots.positions[0], result.wrap.T_hand_to_world[:3, 3])
    n_joints = sum(len(c) - 1 for c in result.wrap.joints)
    assert len(dots.positions) == 1 + n_joints
    greens = np.all(np.isclose(dots.colors, FINGER_COLORS["index"]), axis=1)
    assert greens.sum() == len(result.wrap.joints[result.wrap.finger_names.index("index")]) - 1
    frames = scene.animation.frames
    assert len(frames) == len(result.history.best)
    assert np.allclose(frames[-1].robots["hand"], result.wrap.q, atol=1e-9)
    assert all(b.time > a.time for a, b in zip(frames, frames[1:], strict=False))


def test_moving_object_invalidates_preshape_and_hand_returns():
    ctrl = Controller()
    before = ctrl.step().wrap.T_hand_to_world
    assert ctrl.set(object_y=0.1) == ["preshape"]
    assert np.allclose(ctrl.T_hand_to_world, hand_pose_facing_down(ctrl.hand))
    after = ctrl.step().wrap.T_hand_to_world
    # the optimum follows the object: same grasp, shifted by the object's move
    assert np.allclose(after[:3, :3], before[:3, :3], atol=1e-6)
    assert after[:3, 3] - before[:3, 3] == pytest.approx([0.0, 0.1, 0.0], abs=1e-6)


def test_synergy_moves_hand_along_grasp_space():
    ctrl = Controller(object="box")
    result = ctrl.step()
    assert ctrl.done == ["grasp_space"]
    space = result.space
    g = np.zeros(5)
    g[0] = space.latent_upper[0] * 0.8
    ctrl.set(synergy=g)
    expected, _ = ctrl.hand.clip(space.mean + space.basis @ g)
    assert np.allclose(ctrl.hand_q, expected)
    assert np.allclose(ctrl.scene().get("hand").q, expected)
    closed = ctrl.hand_q.copy()
    g[0] = space.latent_lower[0] * 0.8
    ctrl.set(synergy=g)
    flex = [ctrl.hand.q_index(f"{f}_{j}") for f in ("index", "middle", "ring", "little")
            for j in ("mcp", "pip")]
    # the first synergy opens and closes the hand (seed 001, Fig. 3)
    assert np.all(closed[flex] > ctrl.hand_q[flex])


def test_grasp_type_change_invalidates_space_only():
    ctrl = Controller()
    ctrl.run()
    assert ctrl.set(grasp_type="tripod") == ["grasp_space"]
    assert ctrl.done == ["preshape"]
    with pytest.raises(ValueError, match="grasp_type must be one of"):
        ctrl.set(grasp_type="karate_chop")


def test_record_your_own_grasp_type_refits_on_the_spot():
    ctrl = Controller(object="box")
    hand = ctrl.hand
    rng = np.random.default_rng(0)
    postures = []
    for _ in range(4):
        q = hand.q_open.copy()
        for f in ("index", "middle", "ring", "little"):
            for j, a in (("mcp", 0.3), ("pip", 1.2), ("dip", 0.9)):  # a hook grasp
                q[hand.q_index(f"{f}_{j}")] = a + rng.normal(0, 0.05)
        q, _ = hand.clip(q)
        ctrl.set(q=q)
        ctrl.record("my_hook")
        postures.append(q)
    assert ctrl.grasp_type == "my_hook" and ctrl.done == ["grasp_space"]
    space = ctrl.grasp_space
    for q in postures:  # the refitted space reproduces what was recorded
        back = space.to_joints(space.to_latent(q))
        assert np.degrees(np.sqrt(np.mean((back - q) ** 2))) < 5.0
    with pytest.raises(ValueError, match="human-like hand"):
        Controller(hand="allegro").record("x")

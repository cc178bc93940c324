"""Hands and arms: forward kinematics against hand computations, frames, limits."""

import math

import numpy as np
import pytest

from graspviz import humanlike, robots

A0, A1, A2, A3 = 0.075, 0.045, 0.025, 0.023  # seed 000, Table 1


@pytest.fixture(scope="module")
def human():
    return robots.load_hand("humanlike")


@pytest.fixture(scope="module")
def allegro():
    return robots.load_hand("allegro")


def test_humanlike_straight_finger_tip_is_sum_of_table1_lengths(human):
    q = np.zeros(human.nq)
    tips = human.fingertips(q)
    for finger, tip in zip(human.finger_names, tips, strict=True):
        if finger == "thumb":
            continue
        assert tip[0] == pytest.approx(A0 + A1 + A2 + A3, abs=1e-12)
        assert tip[2] == pytest.approx(0.0, abs=1e-12)


def test_humanlike_flexed_finger_matches_planar_chain(human):
    # MCP 30 deg, PIP 45 deg, DIP 20 deg: a planar chain in the x-z plane, curling to -z.
    angles = np.radians([30.0, 45.0, 20.0])
    q = np.zeros(human.nq)
    for name, a in zip(("index_mcp", "index_pip", "index_dip"), angles, strict=True):
        q[human.q_index(name)] = a
    c = np.cumsum(angles)
    x = A0 + A1 * math.cos(c[0]) + A2 * math.cos(c[1]) + A3 * math.cos(c[2])
    z = -(A1 * math.sin(c[0]) + A2 * math.sin(c[1]) + A3 * math.sin(c[2]))
    tip = human.fingertips(q)[human.finger_names.index("index")]
    assert tip == pytest.approx([x, 0.025, z], abs=1e-12)
    centres = human.joint_centres(q)["index"]
    assert centres.shape == (4, 3)  # MCP (abduction shares it), PIP, DIP, TIP
    assert centres[1] == pytest.approx([A0 + A1 * math.cos(c[0]), 0.025, -A1 * math.sin(c[0])])


def test_humanlike_abduction_rotates_finger_in_palm_plane(human):
    q = np.zeros(human.nq)
    q[human.q_index("middle_mcp_abd")] = math.radians(10)
    tip = human.fingertips(q)[human.finger_names.index("middle")]
    L = A1 + A2 + A3
    assert tip == pytest.approx([A0 + L * math.cos(math.radians(10)),
                                 L * math.sin(math.radians(10)), 0.0], abs=1e-12)


def test_humanlike_structure_and_limits(human):
    assert human.finger_names == ["thumb", "index", "middle", "ring", "little"]
    assert human.nq == 20
    for finger in ("index", "middle", "ring", "little"):
        for joint in ("mcp", "pip", "dip"):
            i = human.q_index(f"{finger}_{joint}")
            assert human.lower[i] == pytest.approx(0.0)
            assert human.upper[i] == pytest.approx(math.pi / 2)
    assert human.q_open.shape == (human.nq,)
    assert np.all(human.q_open >= human.lower) and np.all(human.q_open <= human.upper)
    assert human.visual_model.ngeoms > 20


def test_humanlike_urdf_file_matches_generator():
    assert humanlike.URDF_FILE.read_text() == humanlike.urdf_from_params()


def test_thumb_flexion_moves_thumb_towards_palm_centre(human):
    q = human.q_open.copy()
    before = human.fingertips(q)[0]
    q[human.q_index("thumb_cmc_flex")] = math.radians(40)
    after = human.fingertips(q)[0]
    assert after[1] < before[1]  # towards the little finger (-y)


@pytest.mark.parametrize("name", ["humanlike", "allegro"])
def test_fingertip_frames_present_for_every_finger(name):
    hand = robots.load_hand(name)
    assert len(hand.fingertip_frames) == len(hand.finger_names)
    for frame in hand.fingertip_frames:
        assert hand.model.existFrame(frame)
    assert hand.fingertips(hand.q_open).shape == (len(hand.finger_names), 3)
    for finger in hand.finger_names:
        assert len(hand.link_thickness[finger]) == len(hand.finger_joints[finger])


def test_allegro_structure(allegro):
    assert allegro.nq == 16
    assert allegro.finger_names == ["thumb", "index", "middle", "ring"]
    assert allegro.fingertip_frames[1] == "link_3.0_tip"


def test_allegro_fingertips_stay_inside_workspace_of_its_urdf(allegro):
    # Independent bound from the URDF: by the triangle inequality a fingertip is never
    # further from the palm origin than the sum of the joint offsets along its chain
    # plus the tip frame's offset from its joint; and the fully straight finger (all
    # joints 0 for index/middle/ring) reaches exactly its chain length along +z.
    model = allegro.model
    rng = np.random.default_rng(3)
    q = rng.uniform(allegro.lower, allegro.upper, size=(500, allegro.nq))
    tips = np.array([allegro.fingertips(qi) for qi in q])
    for k, (finger, frame) in enumerate(zip(allegro.finger_names, allegro.fingertip_frames,
                                            strict=True)):
        joint_ids = [model.getJointId(j) for j in allegro.finger_joints[finger]]
        fid = model.getFrameId(frame)
        assert model.frames[fid].parentJoint == joint_ids[-1]
        reach = sum(np.linalg.norm(model.jointPlacements[j].translation) for j in joint_ids)
        reach += np.linalg.norm(model.frames[fid].placement.translation)
        assert np.all(np.linalg.norm(tips[:, k], axis=1) <= reach + 1e-12)
        assert np.linalg.norm(tips[:, k], axis=1).max() > 0.5 * reach  # the bound is not vacuous


def test_unknown_hand_name_lists_valid_names():
    with pytest.raises(ValueError, match="humanlike, allegro"):
        robots.load_hand("shadow")


def test_bad_q_shape_is_a_clear_error(human):
    with pytest.raises(ValueError, match=r"shape \(20,\)"):
        human.fingertips(np.zeros(3))
    with pytest.raises(ValueError, match="non-finite"):
        human.fingertips(np.full(20, np.nan))


def test_clip_reports_clipped_joints(human):
    q = human.q_open.copy()
    q[human.q_index("index_pip")] = 3.0
    clipped, names = human.clip(q)
    assert names == ["index_pip"]
    assert clipped[human.q_index("index_pip")] == pytest.approx(math.pi / 2)


@pytest.mark.parametrize("arm", ["panda", "ur5"])
def test_arm_hand_frame_follows_arm_and_fingers_do_not_move_palm(arm):
    robot = robots.load_robot(arm, "allegro")
    q = robot.q_home.copy()
    palm0, tips0 = robot.T_palm_to_root(q), robot.fingertips(q)
    # moving an arm joint moves the palm and the fingertips
    q_arm = q.copy()
    q_arm[robot.arm_q_indices[0]] += 0.3
    assert not np.allclose(robot.fingertips(q_arm), tips0, atol=1e-3)
    assert not np.allclose(robot.T_palm_to_root(q_arm), palm0, atol=1e-3)
    # moving a finger moves its tip, not the palm
    q_hand = robot.with_hand_q(q, robot.hand.q_open + 0.2 * (robot.hand.upper > 0.5))
    assert np.allclose(robot.T_palm_to_root(q_hand), palm0, atol=1e-12)
    assert not np.allclose(robot.fingertips(q_hand), tips0, atol=1e-3)
    # the hand alone, placed at the palm pose, agrees with the mounted hand
    qh = robot.hand_q(q_hand)
    T = robot.T_palm_to_root(q_hand)
    assert np.allclose(robot.hand.fingertips(qh, T), robot.fingertips(q_hand), atol=1e-9)


def test_arm_has_no_gripper_geometry():
    robot = robots.load_robot("panda", "allegro")
    names = [g.name for g in robot.visual_model.geometryObjects]
    assert not any(n.startswith(("panda_leftfinger", "panda_rightfinger", "panda_hand"))
                   for n in names)
    assert any(n.startswith("palm_link") for n in names)
    assert len(robot.arm_joint_names) == 7 and len(robot.hand_joint_names) == 16


def test_alex_psyonic_humanoid():
    robot = robots.load_robot("alex_psyonic")
    assert robot.hand.finger_names == ["thumb", "index", "middle", "ring", "little"]
    assert "RightElbowPitch" in robot.arm_joint_names
    q = robot.q_home.copy()
    T = robot.T_palm_to_root(q)
    assert np.allclose(robot.hand.fingertips(robot.hand_q(q), T), robot.fingertips(q), atol=1e-9)
    q[robot.arm_q_indices[robot.arm_joint_names.index("RightElbowPitch")]] = -0.5
    assert not np.allclose(robot.fingertips(q), robot.fingertips(robot.q_home), atol=1e-3)


def test_unknown_arm_and_model_names():
    with pytest.raises(ValueError, match="panda, ur5, alex_psyonic"):
        robots.load_robot("kuka")
    with pytest.raises(ValueError, match="valid names"):
        robots.load_robot("panda", "shadow")
    with pytest.raises(ValueError, match="panda\\+allegro"):
        robots.load("robotiq")
    with pytest.raises(ValueError, match="own Psyonic"):
        robots.load_robot("alex_psyonic", "allegro")


def test_the_palm_pose_has_one_name(human):
    # T_palm_to_root is the palm frame's pose; the old alias palm_pose is gone
    robot = robots.load_robot("panda", "allegro")
    assert not hasattr(type(human), "palm_pose") and not hasattr(type(robot), "palm_pose")
    T = human.T_palm_to_root()
    assert T.shape == (4, 4) and np.allclose(T[:3, :3] @ T[:3, :3].T, np.eye(3))

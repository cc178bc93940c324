"""Loading arms with hands: :func:`load_robot` (Panda or UR5 with a hand on the flange,
joined with ``pinocchio.appendModel``; the Alex humanoid with its Psyonic hands)."""

from __future__ import annotations

import functools

import numpy as np
import pinocchio as pin

from ..errors import InputError
from .catalog import ARM_NAMES, ARMS, HAND_NAMES, check_name, erd_robot, hand_tables
from .hand import Hand
from .hands import load_hand, make_hand, q_open_from
from .robot import Robot


def mount_placement(hand: Hand) -> pin.SE3:
    """Place the hand's palm frame on a flange: distal along flange +z, palm normal +x."""
    z = hand.distal / np.linalg.norm(hand.distal)
    x = hand.palm_normal - z * (hand.palm_normal @ z)
    x /= np.linalg.norm(x)
    R_palm_to_flange = np.column_stack([x, np.cross(z, x), z]).T
    palm_in_root = pin.SE3(hand.T_palm_to_root())
    # root in flange = (palm in flange) * (root in palm)
    return pin.SE3(R_palm_to_flange, np.zeros(3)) * palm_in_root.inverse()


def strip_geometry(geom: pin.GeometryModel, link_prefixes: list[str]) -> pin.GeometryModel:
    # collect names first: removing invalidates references into geometryObjects
    names = [obj.name for obj in geom.geometryObjects]
    for name in names:
        if any(name.startswith(p) for p in link_prefixes):
            geom.removeGeometryObject(name)
    return geom


@functools.cache
def arm_with_hand_models(arm: str, hand_name: str):
    spec = ARMS[arm]
    robot = erd_robot(spec["loader"])
    model, visual, collision = robot.model, robot.visual_model.copy(), robot.collision_model.copy()
    if spec["remove_joints"]:
        lock = [model.getJointId(j) for j in spec["remove_joints"]]
        q0 = pin.neutral(model)
        model, (visual, collision) = pin.buildReducedModel(model, [visual, collision], lock, q0)
    visual = strip_geometry(visual, spec["remove_geometry"])
    collision = strip_geometry(collision, spec["remove_geometry"])
    hand = load_hand(hand_name)
    placement = mount_placement(hand)
    flange = model.getFrameId(spec["flange"])
    full, full_visual = pin.appendModel(model, hand.model, visual, hand.visual_model, flange,
                                        placement)
    _, full_collision = pin.appendModel(model, hand.model, collision, hand.collision_model,
                                        flange, placement)
    arm_joints = [model.names[j] for j in range(1, model.njoints)]
    return full, full_visual, full_collision, arm_joints


@functools.cache
def alex_hand_models():
    """The humanoid's right hand alone: all other joints locked, other geometry removed."""
    table = hand_tables()["alex_psyonic"]
    robot = erd_robot(table["loader"])
    hand_joints = [j for f in table["fingers"].values() for j in f["joints"]]
    lock = [j for j in range(1, robot.model.njoints) if robot.model.names[j] not in hand_joints]
    model, (visual, collision) = pin.buildReducedModel(
        robot.model, [robot.visual_model, robot.collision_model], lock, pin.neutral(robot.model))
    prefixes = table["geometry_prefixes"]
    for geom in (visual, collision):
        drop = [obj.name for obj in geom.geometryObjects
                if not model.frames[obj.parentFrame].name.startswith(tuple(prefixes))]
        for name in drop:
            geom.removeGeometryObject(name)
    return model, visual, collision


def alex_robot() -> Robot:
    table = hand_tables()["alex_psyonic"]
    robot = erd_robot(table["loader"])
    hand_model, hand_visual, hand_collision = alex_hand_models()
    hand = make_hand("psyonic", hand_model, hand_visual, hand_collision, table,
                      q_open_from(hand_model, table["q_open"]))
    model = robot.model
    hand_joints = [j for f in table["fingers"].values() for j in f["joints"]]
    arm_joints = [model.names[j] for j in range(1, model.njoints)
                  if model.names[j].startswith(("Right", "Spine"))
                  and model.names[j] not in hand_joints]
    return Robot("alex_psyonic", model, robot.visual_model, robot.collision_model, arm_joints,
                 hand_joints, hand, table["palm_frame"], pin.neutral(model))


def load_robot(arm: str, hand: str | None = None) -> Robot:
    """Load an arm with a hand: ``("panda", "allegro")``, ``("ur5", "allegro")``,
    ``("panda", "humanlike")``, ... or ``("alex_psyonic",)`` (its own Psyonic hands).

    ``hand`` defaults to ``"allegro"`` for the arms; the humanoid takes no ``hand``.
    """
    check_name("arm", arm, ARM_NAMES)
    if arm == "alex_psyonic":
        if hand not in (None, "psyonic"):
            raise InputError(f"alex_psyonic comes with its own Psyonic hands; got hand={hand!r}")
        return alex_robot()
    hand_name = "allegro" if hand is None else check_name("hand", hand, HAND_NAMES)
    model, visual, collision, arm_joints = arm_with_hand_models(arm, hand_name)
    the_hand = load_hand(hand_name)
    q_home = pin.neutral(model)
    q_home[[model.idx_qs[model.getJointId(j)] for j in arm_joints]] = ARMS[arm]["home"]
    hand_joints = the_hand.joint_names
    idx = [model.idx_qs[model.getJointId(j)] for j in hand_joints]
    q_home[idx] = the_hand.q_open
    return Robot(f"{arm}+{hand_name}", model, visual, collision, arm_joints, hand_joints,
                 the_hand, the_hand.palm_frame, q_home)

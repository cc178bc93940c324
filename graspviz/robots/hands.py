"""Loading hands: :func:`load_hand` (the project's human-like hand, generated from
``robots/humanlike_hand.json``, or the Allegro hand of example-robot-data)."""

from __future__ import annotations

import functools

import numpy as np
import pinocchio as pin

from .. import humanlike
from .catalog import HAND_NAMES, check_name, erd_robot, hand_tables
from .hand import Hand


def make_hand(name: str, model, visual, collision, table: dict, q_open: np.ndarray) -> Hand:
    fingers = table["fingers"]
    return Hand(
        name=name,
        model=model,
        visual_model=visual,
        collision_model=collision,
        finger_names=list(fingers),
        fingertip_frames=[f["tip"] for f in fingers.values()],
        finger_joints={k: list(f["joints"]) for k, f in fingers.items()},
        link_thickness={k: [float(t) for t in f["thickness"]] for k, f in fingers.items()},
        palm_frame=table["palm_frame"],
        palm_normal=np.asarray(table["palm_normal"], dtype=float),
        distal=np.asarray(table["distal"], dtype=float),
        palm_thickness=float(table["palm_thickness"]),
        q_open=q_open,
    )


def q_open_from(model: pin.Model, overrides: dict[str, float]) -> np.ndarray:
    q = np.clip(np.zeros(model.nq), model.lowerPositionLimit, model.upperPositionLimit)
    for joint, value in overrides.items():
        q[model.idx_qs[model.getJointId(joint)]] = value
    return q


@functools.cache
def humanlike_models():
    urdf = humanlike.urdf_from_params()
    model = pin.buildModelFromXML(urdf)
    visual = pin.buildGeomFromUrdfString(model, urdf, pin.GeometryType.VISUAL)
    collision = pin.buildGeomFromUrdfString(model, urdf, pin.GeometryType.COLLISION)
    return model, visual, collision


def humanlike_table() -> dict:
    params = humanlike.load_params()
    fingers = {"thumb": {
        "joints": ["thumb_cmc_abd", "thumb_cmc_flex", "thumb_mcp", "thumb_ip"],
        "tip": "thumb_tip",
        "thickness": [params["thumb"]["thickness"][0], *params["thumb"]["thickness"]],
    }}
    for finger in humanlike.FINGERS:
        t = params["fingers"][finger]["thickness"]
        fingers[finger] = {
            "joints": [f"{finger}_mcp_abd", f"{finger}_mcp", f"{finger}_pip", f"{finger}_dip"],
            "tip": f"{finger}_tip",
            "thickness": [t[0], *t],
        }
    return {"palm_frame": "palm", "palm_normal": [0.0, 0.0, -1.0], "distal": [1.0, 0.0, 0.0],
            "palm_thickness": params["palm_thickness"], "fingers": fingers}


def load_hand(name: str = "humanlike") -> Hand:
    """Load a hand by name: ``"humanlike"`` or ``"allegro"``.

    Raises
    ------
    ValueError
        For an unknown name; the message lists the valid names.
    """
    check_name("hand", name, HAND_NAMES)
    if name == "humanlike":
        model, visual, collision = humanlike_models()
        q_open = q_open_from(model, {"thumb_cmc_abd": np.radians(30.0)})
        return make_hand(name, model, visual, collision, humanlike_table(), q_open)
    table = hand_tables()[name]
    robot = erd_robot(table["loader"])
    q_open = q_open_from(robot.model, table["q_open"])
    return make_hand(name, robot.model, robot.visual_model, robot.collision_model, table, q_open)

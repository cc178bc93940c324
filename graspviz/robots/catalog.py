"""What models exist and where they come from: model names, the per-hand tables of
``graspviz/data/hands.json``, the arms' flanges and home poses, and example-robot-data's
loader (imported lazily, cached)."""

from __future__ import annotations

import functools
from pathlib import Path

from .._files import read_json
from ..errors import DataFileError, InputError

HAND_NAMES: tuple[str, ...] = ("humanlike", "allegro")
ARM_NAMES: tuple[str, ...] = ("panda", "ur5", "alex_psyonic")
#: Model names accepted by :func:`load`.
MODEL_NAMES: tuple[str, ...] = ("humanlike", "allegro", "panda+allegro", "ur5+allegro",
                                "panda+humanlike", "ur5+humanlike", "alex_psyonic")

DATA_DIR = Path(__file__).resolve().parent.parent / "data"

# Where each arm's flange is and how a hand's palm frame sits on it: the hand's distal
# axis along the flange's +z, its palm normal along the flange's +x.
# ``home``: arm joint angles (rad) of ``Robot.q_home``, the hand pointing down in front of
# the base (Franka's "ready" pose; UR5's usual home).
ARMS = {
    "panda": {"loader": "panda", "flange": "panda_link8",
              "remove_joints": ["panda_finger_joint1", "panda_finger_joint2"],
              "remove_geometry": ["panda_hand", "panda_leftfinger", "panda_rightfinger"],
              "home": [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]},
    "ur5": {"loader": "ur5", "flange": "tool0", "remove_joints": [], "remove_geometry": [],
            "home": [0.0, -1.571, 1.571, -1.571, -1.571, 0.0]},
}


@functools.cache
def hand_tables() -> dict:
    return read_json(DATA_DIR / "hands.json", DataFileError)


def check_name(kind: str, name: str, valid: tuple[str, ...]) -> str:
    if not isinstance(name, str) or name not in valid:
        raise InputError(f"unknown {kind} {name!r}; valid names are {', '.join(valid)}",
                         kind, name)
    return name


@functools.cache
def erd_robot(loader: str):
    import example_robot_data  # imported lazily: it is slow to import

    return example_robot_data.load(loader)

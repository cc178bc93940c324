"""Where the controller puts the hand alone and a robot's base in the world.

The world frame has ``z`` up and the table at ``z = 0``; objects sit near the origin.
"""

from __future__ import annotations

import numpy as np

from .. import robots

#: Height above the table (metres) of the palm frame's origin of the hand alone: palm
#: facing down (world -z), fingers along world +x, 10 cm behind the origin.
HAND_HEIGHT = 0.2
#: Where a robot's base sits (world x, y, z in metres) so that objects near the origin are
#: in reach: arms stand behind the object; the humanoid's root (its hip) is raised so its
#: right hand hangs beside the object.
ROBOT_BASES: dict[str, tuple[float, float, float]] = {"alex_psyonic": (-0.3, 0.29, 0.4)}
#: The base of every other robot (world x, y, z in metres).
ROBOT_BASE_DEFAULT = (-0.45, 0.0, 0.0)


def hand_pose_facing_down(hand: robots.Hand, height: float = HAND_HEIGHT) -> np.ndarray:
    """``T_hand_to_world (4, 4)``: palm normal to world ``-z``, distal to world ``+x``.

    The palm frame's origin is at world ``(-0.10, 0, height)`` (metres).
    """
    z_palm = -np.asarray(hand.palm_normal, dtype=float)   # world +z in palm coordinates
    x_palm = np.asarray(hand.distal, dtype=float)
    R_world_to_palm = np.column_stack([x_palm, np.cross(z_palm, x_palm), z_palm])
    T = np.eye(4)
    T[:3, :3] = R_world_to_palm.T
    T[:3, 3] = [-0.10, 0.0, height]
    return T


def robot_base_pose(robot: str | None) -> np.ndarray:
    """``T_robot_base_to_world (4, 4)`` of robot ``robot`` (a catalogue name; ``None``
    gets the default base): a pure translation, :data:`ROBOT_BASES` or
    :data:`ROBOT_BASE_DEFAULT` (metres)."""
    T = np.eye(4)
    T[:3, 3] = ROBOT_BASES.get(robot, ROBOT_BASE_DEFAULT)
    return T


__all__ = ["HAND_HEIGHT", "ROBOT_BASES", "ROBOT_BASE_DEFAULT", "hand_pose_facing_down",
           "robot_base_pose"]

"""Reach-and-grasp demonstration *trajectories* for learning DMPs: :func:`reach_demonstrations`.

Seed 001 learns its DMPs from the same tracked human movements it learns the grasp spaces
from. No human recordings can be fetched here, so these are **synthetic**: the trajectories
of :func:`graspviz.demos.synthetic_demonstrations` (seeded; its docstring gives the model:
a minimum-jerk reach from a relaxed hand to a preshape at about 75 % of the movement, then
closing onto a grasp made on a real object, and a minimum-jerk wrist transport from about
25 cm behind and above the grasp), exactly the data behind
:func:`graspviz.synergies.grasp_space`, mapped to the robot hand
(:func:`graspviz.synergies.map_to_robot`) and with the wrist poses as rotation matrices.
Every :class:`ReachDemonstrations` carries a ``source`` saying synthetic, the generator and
the seed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from .._checks import check_seed
from ..errors import InputError
from ..synergies import GRASP_TYPES, default_demonstrations, hand_name, map_to_robot

__all__ = ["ReachDemonstrations", "reach_demonstrations"]


@dataclass(frozen=True)
class ReachDemonstrations:
    """Reach-and-grasp trajectories of one grasp type, for one robot hand.

    Attributes
    ----------
    t : ndarray, shape (N, T)
        Seconds from each movement's start (durations differ).
    q : ndarray, shape (N, T, n_joints)
        Hand joint angles, rad, in the robot hand's joint order.
    wrist_position : ndarray, shape (N, T, 3)
        The wrist (palm frame) in the grasped object's frame, m.
    wrist_rotation : ndarray, shape (N, T, 3, 3)
        Its orientation (object from palm).
    grasp_type, hand : str
    seed : int
    source : str
        ``"synthetic (...)"``: generator and seed.
    """

    t: np.ndarray
    q: np.ndarray
    wrist_position: np.ndarray
    wrist_rotation: np.ndarray
    grasp_type: str
    hand: str
    seed: int
    source: str

    def __len__(self) -> int:
        return int(self.t.shape[0])

    @property
    def durations(self) -> np.ndarray:
        """``(N,)`` s."""
        return self.t[:, -1] - self.t[:, 0]


def reach_demonstrations(grasp_type: str = "tripod", hand: str = "allegro", seed: int = 0
                         ) -> ReachDemonstrations:
    """The **synthetic** reach-and-grasp trajectories of ``grasp_type`` for ``hand``.

    Parameters
    ----------
    grasp_type : str
        One of :data:`graspviz.synergies.GRASP_TYPES` (``"multi"`` pools every type).
    hand : str
        ``"allegro"`` or ``"humanlike"``.
    seed : int
        The generator's seed (the grasp spaces use seed 0).
    """
    if grasp_type not in GRASP_TYPES:
        raise InputError(f"grasp_type must be one of {GRASP_TYPES}, got {grasp_type!r}",
                         "grasp_type", grasp_type)
    seed = check_seed("seed", seed)
    name = hand_name(hand)
    demos = default_demonstrations(grasp_type, seed)
    q = map_to_robot(demos.q, name)
    rot = Rotation.from_quat(demos.wrist[..., 3:].reshape(-1, 4)).as_matrix()
    source = (f"synthetic (graspviz.dmp.reach_demonstrations of "
              f"graspviz.demos.synthetic_demonstrations, seed {seed}; not human recordings)")
    return ReachDemonstrations(t=np.array(demos.t), q=np.asarray(q),
                               wrist_position=np.array(demos.wrist[..., :3]),
                               wrist_rotation=rot.reshape(*demos.wrist.shape[:2], 3, 3),
                               grasp_type=grasp_type, hand=name, seed=seed, source=source)

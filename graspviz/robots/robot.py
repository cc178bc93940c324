"""An arm (or humanoid) with a hand as one Pinocchio model: :class:`Robot`."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from .hand import Hand


@dataclass
class Robot:
    """An arm (or humanoid) with a hand, as one Pinocchio model.

    Attributes
    ----------
    name : str
        e.g. ``"panda+allegro"``.
    model, data, visual_model, collision_model
        The whole robot.
    arm_joint_names, hand_joint_names : list of str
        One-DoF joints of the arm (and torso) and of the hand.
    hand : Hand
        The fingers on their own (a separate model with the hand's joints only), so
        hand-level code (grasp spaces, preshaping) works the same with or without the
        arm. Use :meth:`hand_q` / :meth:`with_hand_q` to move between the two ``q``.
    palm_frame : str
        The hand's palm frame in ``model``.
    q_home : ndarray, shape (nq,)
        A neutral configuration with the hand open.
    """

    name: str
    model: pin.Model
    visual_model: pin.GeometryModel
    collision_model: pin.GeometryModel
    arm_joint_names: list[str]
    hand_joint_names: list[str]
    hand: Hand
    palm_frame: str
    q_home: np.ndarray
    data: pin.Data = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self.data = self.model.createData()
        idx = self.model.idx_qs
        self._hand_idx = np.array([idx[self.model.getJointId(j)] for j in self.hand_joint_names])
        self._arm_idx = np.array([idx[self.model.getJointId(j)] for j in self.arm_joint_names])
        self._palm_id = self.model.getFrameId(self.palm_frame)
        self._tip_ids = [self.model.getFrameId(f) for f in self.hand.fingertip_frames]

    def __repr__(self) -> str:
        return f"Robot({self.name!r}, nq={self.model.nq}, arm={len(self.arm_joint_names)} joints)"

    @property
    def nq(self) -> int:
        """Number of configuration variables of the whole robot."""
        return self.model.nq

    @property
    def arm_q_indices(self) -> np.ndarray:
        """Indices in ``q`` of the arm joints."""
        return self._arm_idx.copy()

    @property
    def hand_q_indices(self) -> np.ndarray:
        """Indices in ``q`` of the hand joints, in ``hand.joint_names`` order."""
        return self._hand_idx.copy()

    def _check_q(self, q: np.ndarray) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        if q.shape != (self.nq,) or not np.all(np.isfinite(q)):
            raise ValueError(f"robot {self.name!r}: q must be finite with shape ({self.nq},), "
                             f"got shape {q.shape}")
        return q

    def hand_q(self, q: np.ndarray) -> np.ndarray:
        """The hand's part of a robot configuration, shape ``(hand.nq,)``."""
        return self._check_q(q)[self._hand_idx].copy()

    def with_hand_q(self, q: np.ndarray, q_hand: np.ndarray) -> np.ndarray:
        """A copy of robot configuration ``q`` with its hand joints set to ``q_hand``."""
        out = self._check_q(q).copy()
        out[self._hand_idx] = self.hand.check_q(q_hand)
        return out

    def T_palm_to_root(self, q: np.ndarray) -> np.ndarray:
        """``(4, 4)``: the hand's palm frame in the robot's root (base) frame at ``q``.

        In the world: ``T_root_to_world @ T_palm_to_root(q)`` (the controller's
        ``T_hand_to_world`` for a robot).
        """
        pin.framesForwardKinematics(self.model, self.data, self._check_q(q))
        return self.data.oMf[self._palm_id].homogeneous.copy()

    def fingertips(self, q: np.ndarray) -> np.ndarray:
        """Fingertip positions ``(F, 3)`` metres in the world, ``hand.finger_names`` order."""
        pin.framesForwardKinematics(self.model, self.data, self._check_q(q))
        return np.array([self.data.oMf[i].translation for i in self._tip_ids])

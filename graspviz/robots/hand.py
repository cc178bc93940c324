"""A hand as a Pinocchio model: :class:`Hand` (fingers, joints, limits, forward
kinematics in the palm frame)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin


@dataclass
class Hand:
    """A multi-fingered hand as a Pinocchio model.

    Attributes
    ----------
    name : str
        ``"humanlike"``, ``"allegro"``, ...
    model, data : pinocchio.Model, pinocchio.Data
    visual_model, collision_model : pinocchio.GeometryModel
    finger_names : list of str
        Thumb first if the hand has one.
    fingertip_frames : list of str
        Pinocchio frame names, one per finger, in ``finger_names`` order.
    finger_joints : dict of str to list of str
        Joint names per finger, proximal to distal.
    link_thickness : dict of str to list of float
        Thickness in metres of the link each finger joint moves.
    palm_frame : str
        Frame of the palm; hand-level positions are expressed in it.
    palm_normal, distal : ndarray, shape (3,)
        Unit vectors in the palm frame: out of the palm (where fingers close), and
        from the wrist towards the fingertips.
    palm_thickness : float
        Metres.
    q_open : ndarray, shape (nq,)
        An open-hand preshape.
    lower, upper : ndarray, shape (nq,)
        Joint limits in radians.
    """

    name: str
    model: pin.Model
    visual_model: pin.GeometryModel
    collision_model: pin.GeometryModel
    finger_names: list[str]
    fingertip_frames: list[str]
    finger_joints: dict[str, list[str]]
    link_thickness: dict[str, list[float]]
    palm_frame: str
    palm_normal: np.ndarray
    distal: np.ndarray
    palm_thickness: float
    q_open: np.ndarray
    data: pin.Data = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self.data = self.model.createData()
        self._tip_ids = [self.model.getFrameId(f) for f in self.fingertip_frames]
        self._palm_id = self.model.getFrameId(self.palm_frame)
        for frame, fid in zip(self.fingertip_frames, self._tip_ids, strict=True):
            if fid >= self.model.nframes:
                raise ValueError(f"hand {self.name!r}: no frame {frame!r} in its model")

    def __repr__(self) -> str:
        return f"Hand({self.name!r}, nq={self.nq}, fingers={self.finger_names})"

    # -- sizes and limits -------------------------------------------------------------
    @property
    def nq(self) -> int:
        """Number of configuration variables."""
        return self.model.nq

    @property
    def lower(self) -> np.ndarray:
        """Lower joint limits, radians, shape ``(nq,)``."""
        return self.model.lowerPositionLimit.copy()

    @property
    def upper(self) -> np.ndarray:
        """Upper joint limits, radians, shape ``(nq,)``."""
        return self.model.upperPositionLimit.copy()

    @property
    def joint_names(self) -> list[str]:
        """Names of the ``nq`` one-DoF joints in configuration order."""
        return [self.model.names[j] for j in range(1, self.model.njoints)]

    def q_index(self, joint_name: str) -> int:
        """Index in ``q`` of a one-DoF joint (``ValueError`` listing the names if unknown)."""
        if not self.model.existJointName(joint_name):
            raise ValueError(f"hand {self.name!r} has no joint {joint_name!r}; "
                             f"joints are {self.joint_names}")
        return int(self.model.idx_qs[self.model.getJointId(joint_name)])

    def check_q(self, q: np.ndarray) -> np.ndarray:
        """``q`` as a float array of shape ``(nq,)``, or ``ValueError`` saying what is wrong."""
        q = np.asarray(q, dtype=float)
        if q.shape != (self.nq,):
            raise ValueError(f"hand {self.name!r}: q must have shape ({self.nq},), got {q.shape}")
        if not np.all(np.isfinite(q)):
            raise ValueError(f"hand {self.name!r}: q contains non-finite values: {q}")
        return q

    def clip(self, q: np.ndarray) -> tuple[np.ndarray, list[str]]:
        """``q`` clipped into the joint limits, and the names of the joints that clipped."""
        q = self.check_q(q)
        clipped = np.clip(q, self.model.lowerPositionLimit, self.model.upperPositionLimit)
        names = [n for n, a, b in zip(self.joint_names, q, clipped, strict=True) if a != b]
        return clipped, names

    # -- kinematics -------------------------------------------------------------------
    def _forward(self, q: np.ndarray) -> pin.SE3:
        pin.framesForwardKinematics(self.model, self.data, self.check_q(q))
        return self.data.oMf[self._palm_id].inverse()

    @staticmethod
    def _to_world(points: np.ndarray, T_hand_to_world: np.ndarray | None) -> np.ndarray:
        if T_hand_to_world is None:
            return points
        T = np.asarray(T_hand_to_world, dtype=float)
        if T.shape != (4, 4):
            raise ValueError(f"T_hand_to_world must have shape (4, 4), got {T.shape}")
        return points @ T[:3, :3].T + T[:3, 3]

    def fingertips(self, q: np.ndarray, T_hand_to_world: np.ndarray | None = None) -> np.ndarray:
        """Fingertip positions, shape ``(F, 3)`` metres, in ``finger_names`` order.

        Expressed in the palm frame, or in the world if ``T_hand_to_world (4, 4)`` is given.
        """
        palm_inv = self._forward(q)
        tips = np.array([(palm_inv * self.data.oMf[i]).translation for i in self._tip_ids])
        return self._to_world(tips, T_hand_to_world)

    def frame_positions(
        self, q: np.ndarray, frames: list[str], T_hand_to_world: np.ndarray | None = None
    ) -> np.ndarray:
        """Positions ``(len(frames), 3)`` metres of named frames (palm frame or world)."""
        palm_inv = self._forward(q)
        ids = []
        for frame in frames:
            fid = self.model.getFrameId(frame)
            if fid >= self.model.nframes:
                raise ValueError(f"hand {self.name!r} has no frame {frame!r}")
            ids.append(fid)
        points = np.array([(palm_inv * self.data.oMf[i]).translation for i in ids])
        return self._to_world(points, T_hand_to_world)

    def joint_centres(
        self, q: np.ndarray, T_hand_to_world: np.ndarray | None = None
    ) -> dict[str, np.ndarray]:
        """Per finger, the centres of its joints then its tip: shape ``(k + 1, 3)`` metres.

        Joints sharing a centre (an abduction joint before the MCP flexion) appear once.
        """
        out = {}
        for finger, tip in zip(self.finger_names, self.fingertip_frames, strict=True):
            frames = self.finger_joints[finger] + [tip]
            points = self.frame_positions(q, frames, T_hand_to_world)
            keep = [0] + [k for k in range(1, len(points))
                          if np.linalg.norm(points[k] - points[k - 1]) > 1e-9]
            out[finger] = points[keep]
        return out

    def T_palm_to_root(self, q: np.ndarray | None = None) -> np.ndarray:
        """``(4, 4)``: the palm frame in the hand model's root frame at ``q`` (default
        ``q_open``). In the world, the palm frame is ``T_hand_to_world`` itself."""
        pin.framesForwardKinematics(self.model, self.data, self.check_q(
            self.q_open if q is None else q))
        return self.data.oMf[self._palm_id].homogeneous.copy()

"""Fingertips of a hand placed by six virtual joints and shaped in a grasp space, and their
Jacobian (seed 001, Sec. II-D).

The unknowns ``y = [v, g]``: the wrist (palm) pose ``T(v)`` in the world and the latent
coordinates ``g`` of a :class:`graspviz.synergies.GraspSpace`. The fingertips in the world,

    phi_W(y) = T(v) phi_H(q),    q = clip(m + K g),

``(3F,)`` metres, from Pinocchio's forward kinematics of the hand (palm frame). graspviz
stores ``y`` as a vector ``(6 + k,)``: the palm origin (m), the rotation vector of the palm
orientation (rad, ``pin.log3``) and ``g``; a step ``dy = [nu, omega, dg]`` is applied on
SE(3), ``T <- T exp6(nu, omega)`` (a twist in the palm frame, ``pin.exp6``), and
``g <- g + dg``. The Jacobian with respect to that step is, per fingertip ``p`` (palm frame),

    d phi / d(nu, omega) = [R, -R [p]x],    d phi / d g = R J_q D K,

with ``J_q`` the fingertip's translational frame Jacobian (``pin.getFrameJacobian`` in
``LOCAL_WORLD_ALIGNED``, the hand's root being its palm) and ``D`` the 0/1 diagonal of the
joints inside their limits: graspviz's choice for joint limits is to **clip** ``q`` into
them (what the hand can do, as :meth:`GraspSpace.to_joints_clipped` does) and give a
clipped joint no influence in the Jacobian, which is the exact derivative of the clipped
map away from the limits themselves.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

__all__ = ["LatentHand", "pose_to_vector", "vector_to_pose"]


def pose_to_vector(T: np.ndarray) -> np.ndarray:
    """``(6,)``: palm origin (m) and rotation vector (rad) of a ``(4, 4)`` pose."""
    T = np.asarray(T, dtype=float)
    return np.concatenate([T[:3, 3], pin.log3(T[:3, :3])])


def vector_to_pose(v: np.ndarray) -> np.ndarray:
    """The ``(4, 4)`` pose of :func:`pose_to_vector`'s ``(6,)`` vector."""
    T = np.eye(4)
    T[:3, :3] = pin.exp3(np.asarray(v[3:6], dtype=float))
    T[:3, 3] = v[:3]
    return T


@dataclass
class LatentHand:
    """A hand whose posture lives in a grasp space, with some of its fingertips as tasks.

    Parameters
    ----------
    hand : graspviz.robots.Hand
    space : graspviz.synergies.GraspSpace
        Fitted for ``hand`` (same joints, same order).
    tips : sequence of int
        Indices into ``hand.finger_names`` of the fingertips that are tasks, in the order
        of the contacts.
    """

    hand: object
    space: object
    tips: tuple[int, ...]
    _frame_ids: list[int] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        model = self.hand.model
        self.tips = tuple(int(i) for i in self.tips)
        self._frame_ids = [model.getFrameId(self.hand.fingertip_frames[i]) for i in self.tips]
        self._palm = model.getFrameId(self.hand.palm_frame)
        self._K = np.asarray(self.space.basis)
        self._m = np.asarray(self.space.mean)
        self._lo = np.asarray(self.hand.lower)
        self._hi = np.asarray(self.hand.upper)

    @property
    def n_unknowns(self) -> int:
        """``6 + k``."""
        return 6 + self._K.shape[1]

    @property
    def n_tasks(self) -> int:
        """``3 F``."""
        return 3 * len(self.tips)

    def posture(self, g: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``q = clip(m + K g)`` ``(nq,)`` rad and the mask ``(nq,)`` of unclipped joints."""
        raw = self._m + self._K @ np.asarray(g, dtype=float)
        q = np.clip(raw, self._lo, self._hi)
        return q, q == raw

    def _kinematics(self, q: np.ndarray, jacobians: bool):
        model, data = self.hand.model, self.hand.data
        if jacobians:
            pin.computeJointJacobians(model, data, q)
        pin.framesForwardKinematics(model, data, q)
        palm_inv = data.oMf[self._palm].inverse()
        p = np.array([(palm_inv * data.oMf[f]).translation for f in self._frame_ids])
        if not jacobians:
            return p, None
        Rp = palm_inv.rotation
        Jq = np.array([Rp @ pin.getFrameJacobian(model, data, f, pin.LOCAL_WORLD_ALIGNED)[:3]
                       for f in self._frame_ids])
        return p, Jq

    def fingertips(self, y: np.ndarray) -> np.ndarray:
        """``phi_W(y)`` as ``(F, 3)`` metres, world frame."""
        T = vector_to_pose(y)
        q, _ = self.posture(y[6:])
        p, _ = self._kinematics(q, False)
        return p @ T[:3, :3].T + T[:3, 3]

    def fingertips_and_jacobian(self, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``phi_W(y)`` ``(F, 3)`` metres and ``J`` ``(3F, 6 + k)`` for the step of
        :meth:`integrate` (see the module docstring)."""
        y = np.asarray(y, dtype=float)
        T = vector_to_pose(y)
        R = T[:3, :3]
        q, free = self.posture(y[6:])
        p, Jq = self._kinematics(q, True)
        F = len(self.tips)
        J = np.empty((F, 3, self.n_unknowns))
        J[:, :, :3] = R
        skew = np.zeros((F, 3, 3))  # [p]x per fingertip
        skew[:, 0, 1], skew[:, 0, 2], skew[:, 1, 2] = -p[:, 2], p[:, 1], -p[:, 0]
        skew -= skew.transpose(0, 2, 1)
        J[:, :, 3:6] = -R @ skew
        J[:, :, 6:] = R @ (Jq @ (self._K * free[:, None]))
        J = J.reshape(3 * F, self.n_unknowns)
        return p @ R.T + T[:3, 3], J

    @staticmethod
    def integrate(y: np.ndarray, dy: np.ndarray) -> np.ndarray:
        """``y`` moved by the step ``dy`` on SE(3) x R^k (see the module docstring)."""
        M = pin.SE3(vector_to_pose(y)) * pin.exp6(np.asarray(dy[:6], dtype=float))
        out = np.empty_like(np.asarray(y, dtype=float))
        out[:3] = M.translation
        out[3:6] = pin.log3(M.rotation)
        out[6:] = y[6:] + dy[6:]
        return out

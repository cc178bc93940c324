"""A DMP for the wrist orientation on the rotation group: :class:`OrientationDMP`.

Euler angles wrap and have singularities, so the orientation is never a DMP on angles.
graspviz's choice: a three-dimensional :class:`~graspviz.dmp.DMP` on the rotation vector
*relative to the goal*, in the tangent space of SO(3) at the goal orientation ``R_g``:

    r(t) = log3(R_g^T R(t))   (axis times angle, radians),   R(t) = R_g exp3(r(t)),

with Pinocchio's ``log3`` and ``exp3``. The DMP moves ``r`` from ``r_0 = log3(R_g^T R_0)``
to ``0`` (so ``a = -r_0``), and every output ``R(t)`` is a rotation by construction
(``exp3`` of any vector is orthonormal with determinant 1); at ``r = 0`` it is exactly the
goal. A new start or goal gives a new ``r_0``: a movement whose shape follows the
demonstration's along the new rotation. ``log3`` is unique for rotations by less than
``pi``, so a start at (or very near) a half-turn from the goal has two equally good
directions and ``log3`` picks one. This differs from the quaternion DMPs of Ude et al.
(2014), which integrate an angular velocity with the quaternion error ``2 log(q_g * q^-1)``
as the spring; both keep the output on SO(3).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from .._checks import check_array
from ..errors import InputError
from .basis import WIDTH_FACTOR
from .canonical import CanonicalSystem
from .dmp import DEFAULT_ALPHA_Z, DEFAULT_BASIS, DMP

__all__ = ["OrientationDMP", "OrientationTrajectory", "check_rotation"]


def check_rotation(name: str, R) -> np.ndarray:
    """``R`` as a ``(3, 3)`` proper rotation (``InputError`` naming it otherwise)."""
    M = check_array(name, R)
    if M.shape != (3, 3):
        raise InputError(f"{name} must be a (3, 3) rotation matrix, got shape {M.shape}",
                         name, R)
    if not np.allclose(M.T @ M, np.eye(3), atol=1e-6) or np.linalg.det(M) < 0:
        raise InputError(f"{name} must be a proper rotation (R^T R = I within 1e-6, det +1)",
                         name, R)
    return M


def _check_rotations(name: str, R) -> np.ndarray:
    M = check_array(name, R)
    if M.ndim != 3 or M.shape[1:] != (3, 3):
        raise InputError(f"{name} must have shape (T, 3, 3), got {M.shape}", name, R)
    err = np.abs(np.einsum("tji,tjk->tik", M, M) - np.eye(3)).max(axis=(1, 2))
    if np.any(err > 1e-6) or np.any(np.linalg.det(M) < 0):
        k = int(np.flatnonzero((err > 1e-6) | (np.linalg.det(M) < 0))[0])
        raise InputError(f"{name}[{k}] is not a proper rotation (R^T R = I within 1e-6, "
                         "det +1)", name, R)
    return M


def relative_rotvecs(R: np.ndarray, R_goal: np.ndarray) -> np.ndarray:
    """``log3(R_goal^T R[k])`` for each ``R (T, 3, 3)``: rotation vectors ``(T, 3)``, rad."""
    Rg_T = np.asarray(R_goal, dtype=float).T
    return np.array([pin.log3(Rg_T @ Rk) for Rk in np.asarray(R, dtype=float)])


@dataclass(frozen=True)
class OrientationTrajectory:
    """An orientation rollout.

    Attributes
    ----------
    t : ndarray, shape (T,)
        s.
    R : ndarray, shape (T, 3, 3)
        Rotations (world from hand).
    r : ndarray, shape (T, 3)
        The DMP state ``log3(R_g^T R)``, rad.
    omega : ndarray, shape (T, 3)
        Angular velocity in the hand's own frame, rad/s (``Jexp3(r) dr/dt``).
    x : ndarray, shape (T,)
        Phase.
    """

    t: np.ndarray
    R: np.ndarray
    r: np.ndarray
    omega: np.ndarray
    x: np.ndarray


class OrientationDMP:
    """A DMP on ``log3(R_g^T R)`` (see the module docstring).

    Parameters are those of :class:`~graspviz.dmp.DMP` (three dimensions).
    """

    def __init__(self, n_basis: int = DEFAULT_BASIS, alpha_z: float = DEFAULT_ALPHA_Z,
                 beta_z: float | None = None, *, canonical: CanonicalSystem | None = None,
                 width_factor: float = WIDTH_FACTOR) -> None:
        self.dmp = DMP(3, n_basis, alpha_z, beta_z, canonical=canonical,
                       width_factor=width_factor)
        self.R0 = np.eye(3)
        self.R_goal = np.eye(3)

    def __repr__(self) -> str:
        return f"OrientationDMP(n_basis={self.dmp.n_basis}, fitted={self.dmp.fitted})"

    @property
    def canonical(self) -> CanonicalSystem:
        return self.dmp.canonical

    def fit(self, t: np.ndarray, R: np.ndarray) -> OrientationDMP:
        """Learn from one demonstration: times ``t (T,)`` s, rotations ``R (T, 3, 3)``."""
        R = _check_rotations("R", R)
        r = relative_rotvecs(R, R[-1])
        self.dmp.fit(t, r)
        self.R0, self.R_goal = R[0].copy(), R[-1].copy()
        return self

    def fit_shape(self, t: np.ndarray, shape: np.ndarray, R0: np.ndarray, R_goal: np.ndarray
                  ) -> OrientationDMP:
        """Learn from a normalised shape ``(T, 3)`` (each column from 0 to 1, the fraction of
        ``r_0`` covered) and remember ``R0``, ``R_goal`` as the defaults."""
        self.dmp.fit(t, shape)
        self.R0 = check_rotation("R0", R0).copy()
        self.R_goal = check_rotation("R_goal", R_goal).copy()
        return self

    def rollout(self, R0: np.ndarray | None = None, R_goal: np.ndarray | None = None,
                tau: float | None = None, dt: float | None = None,
                n_steps: int | None = None) -> OrientationTrajectory:
        """Rotate from ``R0`` to ``R_goal`` (``(3, 3)``, default the demonstration's); the
        timing arguments as in :meth:`graspviz.dmp.DMP.rollout`."""
        R0 = self.R0 if R0 is None else check_rotation("R0", R0)
        Rg = self.R_goal if R_goal is None else check_rotation("R_goal", R_goal)
        r0 = pin.log3(Rg.T @ R0)
        t, tau_ = self.dmp.time_grid(tau, dt, n_steps)
        traj = self.dmp.integrate(r0, np.zeros(3), t, tau_)
        R = np.array([Rg @ pin.exp3(r) for r in traj.y])
        omega = np.array([pin.Jexp3(r) @ rd for r, rd in zip(traj.y, traj.yd, strict=True)])
        return OrientationTrajectory(t=traj.t, R=R, r=traj.y, omega=omega, x=traj.x)

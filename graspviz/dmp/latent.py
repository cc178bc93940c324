"""Latent-space DMPs (seed 001, Sec. II-C): :class:`LatentDMP`.

"We use a DMP for each of the latent space dimensions as well as DMPs for the wrist position
and orientation. The weight parameters for these DMPs can be learned from human
demonstrations by first projecting the tracked motions into the latent space and
subsequently learning the weights from the resulting trajectory. [...] The resulting
latent-space DMPs, as well as the reaching movement's DMPs, are linked to the same canonical
system, thus, ensuring that they remain synchronized. The output of the latent-space DMPs
is afterwards mapped back into the high-dimensional joint space by the PCA projection."

:class:`LatentDMP` holds, all on **one** :class:`~graspviz.dmp.CanonicalSystem`:

* ``latent``: a ``k``-dimensional :class:`~graspviz.dmp.DMP`, one per latent coordinate
  of a :class:`graspviz.synergies.GraspSpace`;
* ``position``: a 3-D DMP of the wrist (palm frame) position, metres;
* ``orientation``: an :class:`~graspviz.dmp.OrientationDMP` of the wrist orientation (on
  ``log3`` relative to the goal, never Euler angles).

:meth:`LatentDMP.fit` projects every demonstration's hand posture onto the space,
``g(t) = K^T (q(t) - m)``, normalises each latent, position and orientation trajectory to
run from 0 to 1 over normalised time and learns each DMP from the mean of the normalised
trajectories (seed 001, Fig. 5; :mod:`graspviz.dmp.shapes` for the averaging). The DMPs
are then shapes of unit amplitude: a rollout scales them by ``a = g - y_0`` to any start
and goal. :meth:`LatentDMP.rollout` maps the latent output back with ``q = m + K g``
(clipped into the joint limits, and the clipped joints reported).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from .._checks import check_array, check_transform
from ..errors import InputError
from .basis import WIDTH_FACTOR
from .canonical import DEFAULT_ALPHA_X, CanonicalSystem
from .demonstrations import ReachDemonstrations
from .dmp import DEFAULT_ALPHA_Z, DEFAULT_BASIS, DMP
from .orientation import OrientationDMP, relative_rotvecs
from .shapes import NormalisedShapes, normalised_shapes

__all__ = ["LatentDMP", "LatentRollout"]


@dataclass(frozen=True)
class LatentRollout:
    """A synchronised rollout of a :class:`LatentDMP`.

    Attributes
    ----------
    t : ndarray, shape (T,)
        s.
    x : ndarray, shape (T,)
        The one phase every DMP of the rollout was driven by.
    g, gd : ndarray, shape (T, k)
        Latent coordinates and their rates (1/s).
    q : ndarray, shape (T, n_joints)
        Hand joint angles ``m + K g``, clipped into the limits, rad.
    wrist_position, wrist_velocity : ndarray, shape (T, 3)
        m, m/s, in the frame the start and goal poses were given in.
    wrist_rotation : ndarray, shape (T, 3, 3)
        Proper rotations.
    clipped : list of str
        Hand joints that had to be clipped at some sample.
    """

    t: np.ndarray
    x: np.ndarray
    g: np.ndarray
    gd: np.ndarray
    q: np.ndarray
    wrist_position: np.ndarray
    wrist_velocity: np.ndarray
    wrist_rotation: np.ndarray
    clipped: list[str] = field(default_factory=list)

    @property
    def T_wrist(self) -> np.ndarray:
        """The wrist poses ``(T, 4, 4)``."""
        T = np.tile(np.eye(4), (len(self.t), 1, 1))
        T[:, :3, :3] = self.wrist_rotation
        T[:, :3, 3] = self.wrist_position
        return T


class LatentDMP:
    """DMPs in a grasp space's latent coordinates plus the wrist, on one phase.

    Parameters
    ----------
    space : graspviz.synergies.GraspSpace
        ``q = m + K g``.
    n_basis, alpha_z, beta_z, alpha_x, width_factor
        As for :class:`~graspviz.dmp.DMP`, shared by all of its DMPs.

    Attributes
    ----------
    canonical : CanonicalSystem
        The one canonical system of ``latent``, ``position`` and ``orientation``.
    latent, position : DMP
    orientation : OrientationDMP
    shapes : dict of str to NormalisedShapes
        After :meth:`fit`: the normalised demonstrations and their means (``"latent"``,
        ``"position"``, ``"orientation"``), what Figure 5 plots.
    g_start, g_goal : ndarray, shape (k,)
        Mean latent start and end of the demonstrations (rollout defaults).
    source : str
        Where the demonstrations came from.
    """

    def __init__(self, space, n_basis: int = DEFAULT_BASIS, alpha_z: float = DEFAULT_ALPHA_Z,
                 beta_z: float | None = None, alpha_x: float = DEFAULT_ALPHA_X, *,
                 width_factor: float = WIDTH_FACTOR) -> None:
        if not hasattr(space, "to_latent") or not hasattr(space, "basis"):
            raise InputError(f"space must be a graspviz.synergies.GraspSpace, got "
                             f"{type(space).__name__}", "space", space)
        self.space = space
        self.canonical = CanonicalSystem(alpha_x)
        opts = dict(alpha_z=alpha_z, beta_z=beta_z, canonical=self.canonical,
                    width_factor=width_factor)
        self.latent = DMP(space.n_components, n_basis, **opts)
        self.position = DMP(3, n_basis, **opts)
        self.orientation = OrientationDMP(n_basis, **opts)
        self.shapes: dict[str, NormalisedShapes] = {}
        self.g_start = np.zeros(space.n_components)
        self.g_goal = np.zeros(space.n_components)
        self.T_wrist_start = np.eye(4)
        self.T_wrist_goal = np.eye(4)
        self.source = ""
        self.fitted = False

    def __repr__(self) -> str:
        return (f"LatentDMP(k={self.space.n_components}, n_basis={self.latent.n_basis}, "
                f"grasp_type={getattr(self.space, 'grasp_type', '?')!r}, fitted={self.fitted})")

    @property
    def k(self) -> int:
        return self.space.n_components

    @property
    def tau(self) -> float:
        """The demonstrations' mean duration, s (the rollout's default)."""
        return self.latent.tau

    @property
    def dmps(self) -> dict[str, DMP]:
        """The three DMPs (the orientation's as its 3-D DMP on ``log3``), by name."""
        return {"latent": self.latent, "position": self.position,
                "orientation": self.orientation.dmp}

    def fit(self, demos: ReachDemonstrations, weighting: str = "amplitude") -> LatentDMP:
        """Learn every DMP from the demonstrations (see the module docstring).

        ``weighting``: ``"amplitude"`` (default) or ``"plain"`` (:mod:`graspviz.dmp.shapes`).
        """
        if not isinstance(demos, ReachDemonstrations):
            raise InputError("demos must be graspviz.dmp.ReachDemonstrations (see "
                             f"reach_demonstrations), got {type(demos).__name__}", "demos",
                             demos)
        if demos.q.shape[-1] != self.space.n_joints:
            raise InputError(f"demos have {demos.q.shape[-1]} hand joints, the space "
                             f"{self.space.n_joints}", "demos", demos)
        G = (demos.q - self.space.mean) @ self.space.basis
        P = demos.wrist_position
        Rv = np.array([relative_rotvecs(R, R[-1]) for R in demos.wrist_rotation])
        self.shapes = {
            "latent": normalised_shapes(demos.t, G, weighting=weighting),
            "position": normalised_shapes(demos.t, P, weighting=weighting),
            "orientation": normalised_shapes(demos.t, Rv, weighting=weighting),
        }
        tau = self.shapes["latent"].duration
        for name, dmp in self.dmps.items():
            sh = self.shapes[name]
            dmp.fit(sh.u * tau, sh.mean)
        self.g_start, self.g_goal = G[:, 0].mean(axis=0), G[:, -1].mean(axis=0)
        self.T_wrist_start = _pose(demos.wrist_rotation[0, 0], P[:, 0].mean(axis=0))
        self.T_wrist_goal = _pose(demos.wrist_rotation[0, -1], P[:, -1].mean(axis=0))
        self.orientation.R0 = self.T_wrist_start[:3, :3].copy()
        self.orientation.R_goal = self.T_wrist_goal[:3, :3].copy()
        self.source = demos.source
        self.fitted = True
        return self

    def _latent(self, name: str, value, default: np.ndarray) -> np.ndarray:
        if value is None:
            return default.copy()
        v = check_array(name, value)
        if v.shape != (self.k,):
            raise InputError(f"{name} must have shape ({self.k},) (latent coordinates), "
                             f"got {v.shape}", name, value)
        return v

    def rollout(self, g_start: np.ndarray | None = None, g_goal: np.ndarray | None = None,
                T_wrist_start: np.ndarray | None = None, T_wrist_goal: np.ndarray | None = None,
                tau: float | None = None, dt: float | None = None,
                n_steps: int | None = None) -> LatentRollout:
        """Roll every DMP out on the shared phase.

        Parameters
        ----------
        g_start, g_goal : ndarray, shape (k,), optional
            Latent start and goal (default: the demonstrations' mean start and end).
        T_wrist_start, T_wrist_goal : ndarray, shape (4, 4), optional
            Wrist poses (any one frame; default the demonstrations', in the object frame).
        tau, dt, n_steps
            As in :meth:`graspviz.dmp.DMP.rollout` (default ``tau``: the mean duration).
        """
        g0 = self._latent("g_start", g_start, self.g_start)
        g1 = self._latent("g_goal", g_goal, self.g_goal)
        T0 = self.T_wrist_start if T_wrist_start is None else check_transform(
            "T_wrist_start", T_wrist_start)
        T1 = self.T_wrist_goal if T_wrist_goal is None else check_transform(
            "T_wrist_goal", T_wrist_goal)
        t, tau_ = self.latent.time_grid(tau, dt, n_steps)
        lat = self.latent.integrate(g0, g1, t, tau_)
        pos = self.position.integrate(T0[:3, 3], T1[:3, 3], t, tau_)
        r0 = pin.log3(T1[:3, :3].T @ T0[:3, :3])
        rot = self.orientation.dmp.integrate(r0, np.zeros(3), t, tau_)
        R = np.array([T1[:3, :3] @ pin.exp3(r) for r in rot.y])
        q, clipped = self.space.to_joints_clipped(lat.y)
        return LatentRollout(t=t, x=lat.x, g=lat.y, gd=lat.yd, q=q, wrist_position=pos.y,
                             wrist_velocity=pos.yd, wrist_rotation=R, clipped=clipped)


def _pose(R: np.ndarray, p: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return T

"""Reach and grasp with an arm (seed 001, Sec. II-C/D): :func:`reach_and_grasp`.

The wrist goal (from goal estimation, ``T_wrist_goal``) becomes the goal of the latent DMP's
wrist position and orientation DMPs, the latent goal ``g_goal`` the goal of its latent DMPs;
one rollout on the shared phase gives the wrist pose and the hand posture ``q = m + K g`` at
every sample, so the fingers close while the arm still moves. The arm joints follow the
wrist by **differential inverse kinematics**: at each sample, from the previous sample's
joints, a few damped least-squares steps ``dq = -J^T (J J^T + lambda^2 I)^-1 e`` (the step
of :func:`graspviz.optim.damped_least_squares`) on the pose error
``e = log6(T_palm^-1 T_target)``, with ``J`` Pinocchio's frame Jacobian of the palm frame in
its ``LOCAL`` frame times ``-Jlog6``, the rotation rows weighted by ``ROTATION_WEIGHT``
metres per radian, and the joint limits as bounds, kept by an active set: a joint at its
limit that a step would push out is dropped from ``J`` for that step, so the other joints
make up for it (clipping the step instead leaves the wrist centimetres off its path). At
the last sample of the reach the steps continue until the pose is reached
(``POSITION_TOL``, ``ROTATION_TOL``) or ``FINAL_ITERATIONS`` are used. Then the hand keeps
its grasp and the wrist lifts ``lift_height`` straight up (world ``+z``) in a minimum-jerk
movement of ``lift_duration``.

The result, :class:`ReachAndGrasp`, is one synchronised joint trajectory of arm and hand.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from .._checks import check_array, check_int, check_real, check_transform
from ..errors import InputError
from .dmp import MIN_TAU
from .latent import LatentDMP

__all__ = ["FINAL_ITERATIONS", "MAX_REACH_STEPS", "POSITION_TOL", "ROTATION_TOL", "ROTATION_WEIGHT",
           "ReachAndGrasp", "reach_and_grasp"]

#: Rotation error weight in the differential IK, m/rad.
ROTATION_WEIGHT = 0.2
#: The wrist counts as at its goal within these (m, rad).
POSITION_TOL = 1e-3
ROTATION_TOL = 1e-2
#: Damped least-squares steps per sample along the way, and at most at the goal.
STEPS_PER_SAMPLE = 8
FINAL_ITERATIONS = 200
#: Largest number of samples of the reach (``n_steps``, at least 2) and of the lift.
MAX_REACH_STEPS = 10000


@dataclass(frozen=True)
class ReachAndGrasp:
    """One synchronised reach, grasp and lift of an arm with a hand.

    Attributes
    ----------
    t : ndarray, shape (T,)
        s from the start.
    q : ndarray, shape (T, nq)
        The whole robot's configuration (arm and hand), rad.
    T_wrist : ndarray, shape (T, 4, 4)
        The palm frame's pose in the world reached at each sample (forward kinematics).
    T_wrist_target : ndarray, shape (T, 4, 4)
        The DMP's wrist pose (and the lift) the arm followed.
    phase : ndarray, shape (T,)
        The canonical phase ``x`` (1 at the start; it keeps decaying during the lift).
    g : ndarray, shape (T, k)
        Latent coordinates of the hand (constant during the lift).
    segment : tuple of str, length T
        ``"reach"`` or ``"lift"``.
    reach_end : int
        Index of the last sample of the reach (the grasp).
    fingertips : ndarray, shape (F, 3)
        Fingertips in the world at the grasp (``reach_end``), m.
    fingertips_lifted : ndarray, shape (F, 3)
        At the end of the lift, m.
    position_error, rotation_error : float
        Wrist pose error at the grasp, m and rad.
    reached : bool
        Within :data:`POSITION_TOL` and :data:`ROTATION_TOL` at the grasp.
    max_tracking_error : float
        Largest wrist position error along the way, m.
    clipped : list of str
        Hand joints ``m + K g`` put outside their limits (clipped).
    """

    t: np.ndarray
    q: np.ndarray
    T_wrist: np.ndarray
    T_wrist_target: np.ndarray
    phase: np.ndarray
    g: np.ndarray
    segment: tuple[str, ...]
    reach_end: int
    fingertips: np.ndarray
    fingertips_lifted: np.ndarray
    position_error: float
    rotation_error: float
    reached: bool
    max_tracking_error: float
    clipped: list[str] = field(default_factory=list)

    @property
    def duration(self) -> float:
        """s."""
        return float(self.t[-1])

    @property
    def wrist_path(self) -> np.ndarray:
        """The palm frame's positions ``(T, 3)`` m."""
        return self.T_wrist[:, :3, 3]


class _ArmFollower:
    """Differential IK of the palm frame over the arm joints (see the module docstring)."""

    def __init__(self, robot, T_base: np.ndarray, damping: float) -> None:
        self.robot = robot
        self.model = robot.model
        self.data = self.model.createData()
        self.frame = self.model.getFrameId(robot.palm_frame)
        ids = [self.model.getJointId(j) for j in robot.arm_joint_names]
        self.iq = np.array([self.model.idx_qs[j] for j in ids])
        self.iv = np.array([self.model.idx_vs[j] for j in ids])
        self.lower = self.model.lowerPositionLimit[self.iq]
        self.upper = self.model.upperPositionLimit[self.iq]
        self.T_base = T_base
        self.base_inv = np.linalg.inv(T_base)
        self.weights = np.array([1.0, 1.0, 1.0, ROTATION_WEIGHT, ROTATION_WEIGHT,
                                 ROTATION_WEIGHT])
        self.damping = damping

    def palm(self, q: np.ndarray) -> np.ndarray:
        pin.framesForwardKinematics(self.model, self.data, q)
        return self.T_base @ self.data.oMf[self.frame].homogeneous

    def errors(self, q: np.ndarray, T_target_world: np.ndarray) -> tuple[float, float]:
        M = pin.SE3(np.linalg.inv(self.palm(q)) @ T_target_world)
        err = pin.log6(M).vector
        return float(np.linalg.norm(M.translation)), float(np.linalg.norm(err[3:]))

    def follow(self, q: np.ndarray, T_target_world: np.ndarray, iterations: int,
               tol: float) -> np.ndarray:
        target = pin.SE3(self.base_inv @ T_target_world)
        model, data, frame, iq, iv, w = (self.model, self.data, self.frame, self.iq, self.iv,
                                         self.weights)
        q_full = q.copy()

        def residual(x: np.ndarray):
            q_full[iq] = x
            pin.forwardKinematics(model, data, q_full)
            pin.updateFramePlacement(model, data, frame)
            M = data.oMf[frame].actInv(target)
            J = pin.computeFrameJacobian(model, data, q_full, frame, pin.LOCAL)[:, iv]
            J = -pin.Jlog6(M.inverse()) @ J
            return w * pin.log6(M).vector, w[:, None] * J

        x = q[iq].copy()
        lam2 = self.damping ** 2
        for _ in range(iterations):
            r, J = residual(x)
            if np.linalg.norm(r) <= tol:
                break
            # damped least squares on the joints that can move: a joint at a limit that the
            # step would push further out is taken out of the Jacobian (an active set), so
            # the others make up for it instead of the step being clipped away
            free = np.ones(x.size, dtype=bool)
            for _ in range(x.size):
                Jf = J * free
                dx = -Jf.T @ np.linalg.solve(Jf @ Jf.T + lam2 * np.eye(6), r)
                out_lo = (x <= self.lower + 1e-12) & (dx < 0)
                out_hi = (x >= self.upper - 1e-12) & (dx > 0)
                blocked = (out_lo | out_hi) & free
                if not blocked.any():
                    break
                free &= ~blocked
            x = np.clip(x + dx, self.lower, self.upper)
        out = q.copy()
        out[iq] = x
        return out


def _minimum_jerk(u: np.ndarray) -> np.ndarray:
    u = np.clip(u, 0.0, 1.0)
    return u ** 3 * (10.0 - 15.0 * u + 6.0 * u ** 2)


def reach_and_grasp(robot, latent_dmp: LatentDMP, T_wrist_goal: np.ndarray,
                    g_goal: np.ndarray, q_start: np.ndarray | None = None,
                    T_base_to_world: np.ndarray | None = None, tau: float | None = None,
                    n_steps: int = 60, lift_height: float = 0.10, lift_duration: float = 1.0,
                    lift_steps: int = 30, damping: float = 1e-3) -> ReachAndGrasp:
    """Reach ``T_wrist_goal`` with the hand closing to ``g_goal``, then lift.

    Parameters
    ----------
    robot : graspviz.robots.Robot
        An arm with a hand (e.g. ``graspviz.robots.load_robot("panda", "allegro")``) whose
        hand the latent DMP's grasp space belongs to.
    latent_dmp : LatentDMP
        Fitted (:meth:`LatentDMP.fit`).
    T_wrist_goal : ndarray, shape (4, 4)
        Goal pose of the hand's palm frame in the world (e.g. goal estimation's
        ``T_hand_to_world``).
    g_goal : ndarray, shape (k,)
        Goal latent coordinates of the grasp space.
    q_start : ndarray, shape (nq,), optional
        Start configuration (default ``robot.q_home``); its hand posture projected onto the
        space is the latent start, its palm pose the wrist start.
    T_base_to_world : ndarray, shape (4, 4), optional
        The robot base's pose (default identity).
    tau : float, optional
        Duration of the reach, s, in ``[MIN_TAU, 60]`` = ``[1e-3, 60]`` (default the
        demonstrations' mean).
    n_steps : int
        Samples of the reach, 2 to 10000.
    lift_height : float
        m, in ``[0, 0.5]``; ``lift_duration`` s in ``(0, 60]``; ``lift_steps`` samples,
        1 to 10000.
    damping : float
        Damped least-squares ``lambda`` (m), in ``[0, 1]``.

    Returns
    -------
    ReachAndGrasp
    """
    if not isinstance(latent_dmp, LatentDMP) or not latent_dmp.fitted:
        raise InputError("latent_dmp must be a fitted graspviz.dmp.LatentDMP", "latent_dmp",
                         latent_dmp)
    space = latent_dmp.space
    if tuple(robot.hand.joint_names) != tuple(space.joint_names):
        raise InputError(f"the grasp space is for the joints of {space.hand!r}, the robot's "
                         f"hand is {robot.hand.name!r}", "latent_dmp", latent_dmp)
    T_goal = check_transform("T_wrist_goal", T_wrist_goal)
    g_goal = check_array("g_goal", g_goal)
    if g_goal.shape != (space.n_components,):
        raise InputError(f"g_goal must have shape ({space.n_components},) (latent "
                         f"coordinates), got {g_goal.shape}", "g_goal", g_goal)
    T_base = np.eye(4) if T_base_to_world is None else check_transform("T_base_to_world",
                                                                       T_base_to_world)
    q0 = robot.q_home.copy() if q_start is None else check_array("q_start", q_start,
                                                                (robot.nq,))
    tau = latent_dmp.tau if tau is None else check_real("tau", tau, MIN_TAU, 60.0, unit="s")
    n_steps = check_int("n_steps", n_steps, 2, MAX_REACH_STEPS)
    lift_height = check_real("lift_height", lift_height, 0.0, 0.5, unit="m")
    lift_duration = check_real("lift_duration", lift_duration, 0.0, 60.0, unit="s",
                               low_open=True)
    lift_steps = check_int("lift_steps", lift_steps, 1, MAX_REACH_STEPS)
    damping = check_real("damping", damping, 0.0, 1.0, unit="m")

    arm = _ArmFollower(robot, T_base, damping)
    T_start = arm.palm(q0)
    g_start = space.to_latent(robot.hand_q(q0))
    roll = latent_dmp.rollout(g_start, g_goal, T_start, T_goal, tau=tau, n_steps=n_steps)
    targets = [*roll.T_wrist]
    qs, q = [], q0.copy()
    for k, (T_k, q_hand) in enumerate(zip(roll.T_wrist, roll.q, strict=True)):
        q = robot.with_hand_q(q, q_hand)
        last = k == n_steps - 1
        q = arm.follow(q, T_k, FINAL_ITERATIONS if last else STEPS_PER_SAMPLE,
                       1e-7 if last else 1e-5)
        qs.append(q)
    reach_end = n_steps - 1
    tracking = [arm.errors(qk, Tk)[0] for qk, Tk in zip(qs, targets, strict=True)]
    pos_err, rot_err = arm.errors(qs[-1], T_goal)
    fingertips = robot.fingertips(qs[-1]) @ T_base[:3, :3].T + T_base[:3, 3]
    # the lift: hand posture kept, the wrist straight up, minimum jerk
    T_grasp = arm.palm(qs[-1])
    times = list(roll.t)
    dt_lift = lift_duration / lift_steps
    for j in range(1, lift_steps + 1):
        T_k = T_grasp.copy()
        T_k[2, 3] += lift_height * float(_minimum_jerk(np.array(j / lift_steps)))
        q = arm.follow(q, T_k, STEPS_PER_SAMPLE if j < lift_steps else FINAL_ITERATIONS, 1e-7)
        qs.append(q)
        targets.append(T_k)
        times.append(float(roll.t[-1]) + j * dt_lift)
    t = np.array(times)
    q_all = np.array(qs)
    phase = latent_dmp.canonical.phase(t, tau)
    g = np.vstack([roll.g, np.tile(roll.g[-1], (lift_steps, 1))])
    T_wrist = np.array([arm.palm(qk) for qk in q_all])
    lifted = robot.fingertips(q_all[-1]) @ T_base[:3, :3].T + T_base[:3, 3]
    return ReachAndGrasp(t=t, q=q_all, T_wrist=T_wrist, T_wrist_target=np.array(targets),
                         phase=phase, g=g,
                         segment=("reach",) * n_steps + ("lift",) * lift_steps,
                         reach_end=reach_end, fingertips=fingertips, fingertips_lifted=lifted,
                         position_error=pos_err, rotation_error=rot_err,
                         reached=pos_err <= POSITION_TOL and rot_err <= ROTATION_TOL,
                         max_tracking_error=float(max(tracking)), clipped=roll.clipped)

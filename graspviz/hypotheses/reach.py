"""Inverse kinematics of a robot's palm frame (seed 002, Sec. III-D): :func:`solve_ik`.

"For each grasp we check reachability using inverse kinematics, where all seven joints of
ARMAR's right arm, as well as the hip joint, are considered." graspviz moves the robot's
``arm_joint_names`` (for the Alex humanoid: the right arm and the three spine joints; for
Panda and UR5: the arm) and keeps every other joint (the hand's, the other arm's) where
``q_start`` has it.

The pose error is Pinocchio's ``log6`` of ``T_current^-1 T_target`` in the palm frame, its
Jacobian ``-Jlog6 J_frame`` (``pin.computeFrameJacobian`` in the ``LOCAL`` frame), the
rotation part weighted by ``rotation_weight`` metres per radian; the step is
:func:`graspviz.optim.damped_least_squares` with the arm's joint limits as bounds (so a
solution always respects them). A pose counts as reached within ``position_tol`` (m) and
``rotation_tol`` (rad). If the first start fails, ``restarts`` more starts are tried from
seeded random configurations within the limits (``numpy.random.default_rng(seed)``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from .._checks import check_int, check_real, check_transform
from ..optim import damped_least_squares

__all__ = ["IKResult", "solve_ik"]


@dataclass(frozen=True)
class IKResult:
    """Outcome of :func:`solve_ik`.

    Attributes
    ----------
    q : ndarray, shape (nq,)
        The whole robot's configuration (the best found), rad.
    reached : bool
        Within the tolerances.
    position_error : float
        m.
    rotation_error : float
        rad.
    iterations : int
        Damped least-squares steps over all starts.
    starts : int
        Starts tried.
    """

    q: np.ndarray
    reached: bool
    position_error: float
    rotation_error: float
    iterations: int
    starts: int


def solve_ik(robot, T_palm_to_base: np.ndarray, q_start: np.ndarray | None = None,
             joints: list[str] | None = None, position_tol: float = 1e-3,
             rotation_tol: float = 1e-2, rotation_weight: float = 0.1, damping: float = 1e-3,
             max_iterations: int = 80, restarts: int = 3, seed: int = 0) -> IKResult:
    """Joint angles putting ``robot``'s palm frame at ``T_palm_to_base`` (see the module
    docstring).

    Parameters
    ----------
    robot : graspviz.robots.Robot
    T_palm_to_base : ndarray, shape (4, 4)
        Target pose of the palm frame in the robot's root frame.
    q_start : ndarray, shape (nq,), optional
        Start and values of the joints not moved (default ``robot.q_home``).
    joints : list of str, optional
        Joints to move (default ``robot.arm_joint_names``).
    """
    target = pin.SE3(check_transform("T_palm_to_base", T_palm_to_base))
    position_tol = check_real("position_tol", position_tol, 0.0, None, unit="m", low_open=True)
    rotation_tol = check_real("rotation_tol", rotation_tol, 0.0, None, unit="rad",
                              low_open=True)
    w = check_real("rotation_weight", rotation_weight, 0.0, None, unit="m/rad", low_open=True)
    restarts = check_int("restarts", restarts, 0, 100)
    model = robot.model
    data = model.createData()
    frame = model.getFrameId(robot.palm_frame)
    q0 = robot.q_home.copy() if q_start is None else np.asarray(q_start, dtype=float).copy()
    names = list(robot.arm_joint_names if joints is None else joints)
    ids = [model.getJointId(j) for j in names]
    iq = np.array([model.idx_qs[j] for j in ids])
    iv = np.array([model.idx_vs[j] for j in ids])
    lower, upper = model.lowerPositionLimit[iq], model.upperPositionLimit[iq]
    weights = np.array([1.0, 1.0, 1.0, w, w, w])

    def errors(x: np.ndarray) -> tuple[np.ndarray, pin.SE3]:
        q = q0.copy()
        q[iq] = x
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacement(model, data, frame)
        current_to_target = data.oMf[frame].actInv(target)
        return pin.log6(current_to_target).vector, current_to_target

    def residual(x: np.ndarray):
        err, M = errors(x)
        q = q0.copy()
        q[iq] = x
        J = pin.computeFrameJacobian(model, data, q, frame, pin.LOCAL)[:, iv]
        J = -pin.Jlog6(M.inverse()) @ J
        return weights * err, weights[:, None] * J

    rng = np.random.default_rng(seed)
    starts = [q0[iq]] + [rng.uniform(lower, upper) for _ in range(restarts)]
    best, best_cost, total = None, np.inf, 0
    tried = 0
    for x0 in starts:
        tried += 1
        res = damped_least_squares(residual, x0, lower=lower, upper=upper, damping=damping,
                                   tol=0.1 * position_tol, max_iterations=max_iterations)
        total += res.iterations
        err, _ = errors(res.x)
        pos, rot = float(np.linalg.norm(err[:3])), float(np.linalg.norm(err[3:]))
        cost = pos / position_tol + rot / rotation_tol
        if cost < best_cost:
            best, best_cost, best_err = res.x, cost, (pos, rot)
        if pos <= position_tol and rot <= rotation_tol:
            break
    q = q0.copy()
    q[iq] = best
    pos, rot = best_err
    return IKResult(q, pos <= position_tol and rot <= rotation_tol, pos, rot, total, tried)

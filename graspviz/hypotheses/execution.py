"""Executing a selected grasp (seed 002, Sec. III-D): pre-pose, grasp pose, closing, lift.

"We first generate a pre-pose of the hand by shifting the final grasp pose for a small
distance along the negative approach direction ... ARMAR moves its hand first to the
pre-pose of the selected grasp, then to the final grasp pose. At the final grasp pose the
hand is closed and ARMAR lifts the object."

:func:`plan_execution` solves the inverse kinematics of the pre-pose (``pre_distance``
back along the approach, default 8 cm) and of the lift (``lift_height`` up, default 10 cm,
the object carried along), starting each from the previous solution, and returns an
:class:`ExecutionPlan`: key configurations joined by minimum-jerk interpolation in joint
space (the paper servoes visually; graspviz only animates), with the object's pose at
every sample. Phases: ``"to pre-pose"`` (from ``robot.q_home``, hand in its preshape),
``"approach"``, ``"close"`` (the hand's joints from the preshape to the grasp), ``"lift"``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .reach import solve_ik

__all__ = ["PHASES", "ExecutionPlan", "plan_execution"]

#: The phases of an execution, in order.
PHASES = ("to pre-pose", "approach", "close", "lift")


@dataclass(frozen=True)
class ExecutionPlan:
    """A timed execution of one grasp.

    Attributes
    ----------
    times : ndarray, shape (K,)
        s from the start.
    q : ndarray, shape (K, nq)
        Robot configurations, rad.
    T_object_to_world : ndarray, shape (K, 4, 4)
        The object's pose at each sample (carried during the lift).
    phases : tuple of str, length K
        The phase of each sample (:data:`PHASES`).
    reached : dict of str to bool
        Whether the inverse kinematics reached the pre-pose and the lift pose.
    T_pre_to_world, T_grasp_to_world, T_lift_to_world : ndarray, shape (4, 4)
        The palm frame's key poses.
    """

    times: np.ndarray
    q: np.ndarray
    T_object_to_world: np.ndarray
    phases: tuple[str, ...]
    reached: dict
    T_pre_to_world: np.ndarray
    T_grasp_to_world: np.ndarray
    T_lift_to_world: np.ndarray

    @property
    def duration(self) -> float:
        """s."""
        return float(self.times[-1])


def _minimum_jerk(n: int) -> np.ndarray:
    s = np.linspace(0.0, 1.0, n)
    return s ** 3 * (10.0 - 15.0 * s + 6.0 * s ** 2)


def plan_execution(robot, hypothesis, q_grasp: np.ndarray, T_object_to_world: np.ndarray,
                   T_base_to_world: np.ndarray, pre_distance: float = 0.08,
                   lift_height: float = 0.10, fps: float = 30.0,
                   durations: tuple[float, float, float, float] = (1.5, 1.0, 0.8, 1.2),
                   **ik_options) -> ExecutionPlan:
    """The execution of ``hypothesis`` from the arm configuration ``q_grasp`` that reaches
    it (see the module docstring). Durations per phase in seconds."""
    T_obj = np.asarray(T_object_to_world, dtype=float)
    T_base = np.asarray(T_base_to_world, dtype=float)
    base_inv = np.linalg.inv(T_base)
    T_grasp = T_obj @ hypothesis.T_hand_to_object
    approach_world = T_obj[:3, :3] @ hypothesis.approach
    T_pre = T_grasp.copy()
    T_pre[:3, 3] -= pre_distance * approach_world
    T_lift = T_grasp.copy()
    T_lift[2, 3] += lift_height
    pre = solve_ik(robot, base_inv @ T_pre, q_start=q_grasp, **ik_options)
    q_closed = robot.with_hand_q(q_grasp, hypothesis.q)
    lift = solve_ik(robot, base_inv @ T_lift, q_start=q_closed, **ik_options)
    q_home = robot.with_hand_q(robot.q_home, hypothesis.q_preshape)
    keys = [(q_home, pre.q, "to pre-pose"), (pre.q, q_grasp, "approach"),
            (q_grasp, q_closed, "close"), (q_closed, lift.q, "lift")]
    times, qs, phases, objects = [], [], [], []
    t0 = 0.0
    for (a, b, phase), duration in zip(keys, durations, strict=True):
        n = max(int(round(duration * fps)), 2)
        s = _minimum_jerk(n)
        first = 0 if not times else 1
        for k in range(first, n):
            times.append(t0 + duration * k / (n - 1))
            qs.append(a + (b - a) * s[k])
            phases.append(phase)
            T = T_obj.copy()
            if phase == "lift":
                T[2, 3] += lift_height * s[k]
            objects.append(T)
        t0 += duration
    return ExecutionPlan(np.array(times), np.array(qs), np.array(objects), tuple(phases),
                         {"pre-pose": pre.reached, "lift": lift.reached}, T_pre, T_grasp,
                         T_lift)

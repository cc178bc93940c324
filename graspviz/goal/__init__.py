"""Seed 001 D: the goal of the reach and grasp, estimated from warped contacts (Eq. 8).

=========================  ===============================================================
module                     holds
=========================  ===============================================================
:mod:`.kinematics`         fingertips ``phi_W(y) = T(v) phi_H(m + K g)`` of a hand in a
                           grasp space, their Jacobian ``[R, -R[p]x, R J_q K]`` from
                           Pinocchio, the SE(3) step (``pin.exp6``)
:mod:`.fingers`            which fingertip goes to which contact (by finger name)
:mod:`.start`              the start: the hand pointing downwards above the contacts
:mod:`.estimate`           :func:`estimate_goal` (Eq. 8 by damped least squares) and
                           :class:`GoalResult`
=========================  ===============================================================

Quick use::

    from graspviz.goal import estimate_goal
    from graspviz.robots import load_hand
    hand = load_hand("allegro")
    result = estimate_goal(hand, "multi", contacts)   # contacts (4, 3) m: thumb..ring
    result.T_hand_to_world, result.g, result.mean_error

Metres and radians.
"""

from .estimate import (
    DEFAULT_MAX_ITER,
    DEFAULT_PRECISION,
    DEFAULT_REACH_TOL,
    DEFAULT_TOL,
    DEFAULT_WEIGHTS,
    MAX_COORDINATE,
    MAX_DAMPING_RATIO,
    MAX_PRECISION,
    MIN_DAMPING_RATIO,
    GoalResult,
    estimate_goal,
)
from .fingers import contacts_for_hand, match_fingers
from .kinematics import LatentHand, pose_to_vector, vector_to_pose
from .start import downward_start

__all__ = ["DEFAULT_MAX_ITER", "DEFAULT_PRECISION", "DEFAULT_REACH_TOL", "DEFAULT_TOL",
           "DEFAULT_WEIGHTS", "MAX_COORDINATE", "MAX_DAMPING_RATIO", "MAX_PRECISION",
           "MIN_DAMPING_RATIO", "GoalResult", "LatentHand", "contacts_for_hand", "downward_start",
           "estimate_goal", "match_fingers", "pose_to_vector", "vector_to_pose"]

"""The start of goal estimation: the hand pointing downwards above the contacts (seed 001,
Sec. II-D: "We always start our optimization from an initial posture where the hand is
pointing downwards").

The paper says no more; graspviz's choices: the posture is the grasp space's mean
(``g = 0``), the palm's distal axis (wrist to fingertips) points along world ``-z``, the
yaw about ``z`` turns the palm normal (the side the fingers close to) horizontally from
the other contacts' centroid towards the thumb's contact (so the thumb starts on its
contact's side; without a thumb contact, or with the thumb above the others' centroid,
towards world ``+x``), and the palm is placed so that the mean posture's task fingertips
have their centroid ``height`` metres straight above the contacts' centroid (default 0:
at it; the palm is then above the contacts by the hand's length).
"""

from __future__ import annotations

import numpy as np

__all__ = ["downward_start"]


def downward_start(latent_hand, contacts: np.ndarray, thumb_row: int | None = None,
                   height: float = 0.0, yaw: float = 0.0) -> np.ndarray:
    """The start ``y0`` ``(6 + k,)`` (see the module docstring).

    Parameters
    ----------
    latent_hand : graspviz.goal.kinematics.LatentHand
    contacts : ndarray, shape (F, 3)
        Metres, world frame.
    thumb_row : int, optional
        The row of the thumb's contact.
    height : float
        Metres above the contacts' centroid for the fingertips' centroid.
    yaw : float
        Radians about world ``z`` added to the heading (the restarts of
        :func:`graspviz.goal.estimate_goal` use 0, pi, pi/2, -pi/2).
    """
    from .kinematics import pose_to_vector

    hand = latent_hand.hand
    c = np.asarray(contacts, dtype=float)
    heading = np.array([1.0, 0.0, 0.0])
    if thumb_row is not None and len(c) > 1:
        others = np.delete(c, thumb_row, axis=0).mean(axis=0)
        d = c[thumb_row] - others
        d[2] = 0.0
        if np.linalg.norm(d) > 1e-6:
            heading = d / np.linalg.norm(d)
    cy, sy = np.cos(yaw), np.sin(yaw)
    heading = np.array([cy * heading[0] - sy * heading[1], sy * heading[0] + cy * heading[1],
                        0.0])
    n_palm = np.asarray(hand.palm_normal, dtype=float)
    a_palm = np.asarray(hand.distal, dtype=float)
    # palm frame basis (n, a, n x a) -> world basis (heading, -z, heading x -z)
    down = np.array([0.0, 0.0, -1.0])
    src = np.column_stack([n_palm, a_palm, np.cross(n_palm, a_palm)])
    dst = np.column_stack([heading, down, np.cross(heading, down)])
    R = dst @ src.T
    T = np.eye(4)
    T[:3, :3] = R
    y = np.concatenate([pose_to_vector(T), np.zeros(latent_hand.n_unknowns - 6)])
    tips = latent_hand.fingertips(y)
    y[:3] += c.mean(axis=0) + np.array([0.0, 0.0, height]) - tips.mean(axis=0)
    return y

"""Trying alternatives in order: the synthetic grasps' candidate search, and joint limits.

A synthetic grasp is made in a few ways, tried in the order a subject would prefer them
(the subject's own rates or posture first): :func:`first_good` evaluates each candidate
only for the trials no earlier candidate suited, and keeps, per trial, the first one
without a fault (else the one with the fewest faults, then the smallest error).
:func:`near_limit` tells which joints sit within :data:`LIMIT_MARGIN` of a limit (a
posture there counts as faulty: a hand closing on an object stops on it, not on its
joint stops). Radians.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

__all__ = ["LIMIT_MARGIN", "first_good", "near_limit"]

#: Joints closer than this to a limit (rad, 1 degree) make a candidate faulty.
LIMIT_MARGIN = float(np.radians(1.0))


def near_limit(hand, q: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """Whether joints ``idx (..., K)`` of ``q (..., nq)`` are within LIMIT_MARGIN of a limit."""
    v = np.take_along_axis(q, idx.reshape(q.shape[:-1] + (-1,)), -1).reshape(idx.shape)
    return (v - hand.lower[idx] < LIMIT_MARGIN) | (hand.upper[idx] - v < LIMIT_MARGIN)


def first_good(n: int, n_candidates: int,
               solve: Callable[[np.ndarray, int], tuple[np.ndarray, np.ndarray, np.ndarray]]
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Try candidates in order, each only for the trials no earlier one suited.

    ``solve(rows, c) -> (q (R, nq), error (R,), faults (R,))`` for candidate ``c`` on
    trials ``rows``; a trial is suited when ``faults`` is 0. Returns, per trial, the first
    suited candidate's (else the one with the fewest faults, then the smallest error)
    ``q``, ``error``, ``faults`` and the candidate's index.
    """
    q = error = None
    faults = np.full(n, np.inf)
    choice = np.zeros(n, dtype=int)
    rows = np.arange(n)
    for c in range(n_candidates):
        q_c, e_c, f_c = solve(rows, c)
        if q is None:
            q, error = np.empty((n, q_c.shape[1])), np.full(n, np.inf)
        better = (f_c < faults[rows]) | ((f_c == faults[rows]) & (e_c < error[rows]))
        upd = rows[better]
        q[upd], error[upd], faults[upd], choice[upd] = q_c[better], e_c[better], f_c[better], c
        rows = rows[faults[rows] > 0]
        if not rows.size:
            break
    return q, error, faults, choice

"""Power grasps of the synthetic demonstrations: the hand closed on the object until contact.

A power grasp (Feix et al. 2016: palm opposition) is made with graspviz's own kinematics.
The object is placed against the palm (:class:`PowerSetup`, built per grasp type in
:mod:`graspviz.demos.postures`), the human-like hand starts from a preshape, and
:func:`graspviz.contact.close_coupled` closes each finger's MCP, PIP and DIP together,
at the subject's rates, until its links touch the object's signed distance (the joints up
to a touching link stop, the distal ones go on until the distal link touches).
:func:`close_power` then

* keeps, per finger, the first of a few DIP closing rates (the subject's, then 1.4, 1.9
  and 2.6 times faster: a finger that rolls its tip onto the object) whose fingertip pad ends
  within :data:`TIP_GAP` of the surface with no joint within :data:`LIMIT_MARGIN` of a
  limit;
* closes the thumb (its CMC, MCP and IP together) from each of the setup's candidate
  CMC abductions and rates, in the order given (the subject's preference first), and
  keeps the first whose pad ends on the object, whose links stay clear of the closed
  fingers' links and whose joints stay clear of their limits.

Every fingertip of a finger that closed therefore rests on the object: its pad (the tip
frame, on the distal link's centre line, less half the link's thickness) lies within a
millimetre of the surface, and no link is inside it. Metres, radians; the object frame
is the world frame of the closing (the hand's pose in it is ``inv(T_object_in_palm)``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..contact.chains import finger_chains, finger_overlap
from ..contact.coupled import close_coupled
from .candidates import first_good, near_limit

__all__ = ["DIP_RATE_STEPS", "FINGERS", "TIP_GAP", "PowerSetup", "close_power"]

#: The four fingers (the thumb is closed separately).
FINGERS: tuple[str, ...] = ("index", "middle", "ring", "little")
#: A fingertip pad farther than this from the surface (m) tries the next closing rate.
TIP_GAP = 1.0e-3
#: DIP closing rates tried, as multiples of the subject's.
DIP_RATE_STEPS: tuple[float, ...] = (1.0, 1.4, 1.9, 2.6)


@dataclass(frozen=True)
class PowerSetup:
    """What :func:`close_power` closes, for ``N`` trials (``C`` thumb candidates).

    Attributes
    ----------
    objects : list of Shape, length N
        Each trial's object in its own frame (trials on the same object share one).
    T_object_in_palm : ndarray, shape (N, 4, 4)
        The object's pose in the palm frame.
    q_start : ndarray, shape (N, nq)
        The preshape: abductions set, flexions small, the thumb's start (rad).
    rates : ndarray, shape (N, 4, 3)
        Closing rates of MCP, PIP and DIP of index, middle, ring and little.
    thumb_abd : ndarray, shape (N, C) or None
        Candidate thumb CMC abductions (rad), preferred first; ``None``: the thumb keeps
        ``q_start`` (a grasp without the thumb, e.g. the hook).
    thumb_rates : ndarray, shape (N, C, 3) or None
        Closing rates of the thumb's CMC flexion, MCP and IP for each candidate.
    thumb_start : ndarray, shape (N, C, 3) or None
        The thumb's CMC flexion, MCP and IP to close from, per candidate (rad).
    whole : ndarray of bool, shape (N,) or None
        Trials whose ``T_object_in_palm`` already poses the whole object, not the frame
        of the part it grips (:func:`graspviz.demos.synthetic.on_parts` leaves them):
        the hook through a mug's handle.
    """

    objects: list
    T_object_in_palm: np.ndarray
    q_start: np.ndarray
    rates: np.ndarray
    thumb_abd: np.ndarray | None = None
    thumb_rates: np.ndarray | None = None
    thumb_start: np.ndarray | None = None
    whole: np.ndarray | None = None


def close_power(hand, setup: PowerSetup) -> np.ndarray:
    """Close the hand on each trial's object (module docstring): ``q (N, nq)`` radians."""
    N = len(setup.objects)
    T = np.linalg.inv(setup.T_object_in_palm)            # palm frame in the object frame
    chains = finger_chains(hand, FINGERS)
    idx = chains.q_index[:, 1:]                                    # (4, 3)
    q = setup.q_start.copy()
    faults = np.full((N, 4), np.inf)
    rows = np.arange(N)
    for step in DIP_RATE_STEPS:  # each finger's first DIP rate that rests its pad
        rates = setup.rates[rows].copy()
        rates[..., 2] *= step
        closed = close_coupled(hand, [setup.objects[i] for i in rows], T[rows],
                               setup.q_start[rows], rates, fingers=FINGERS)
        gap = np.abs(closed.tip_gap)                                   # (R, 4)
        limit = near_limit(hand, closed.q[:, None, :].repeat(4, 1),
                           np.broadcast_to(idx, (len(rows), 4, 3))).any(-1)
        f_c = (gap > TIP_GAP).astype(float) + limit                    # (R, 4)
        for f in range(4):
            better = f_c[:, f] < faults[rows, f]
            upd = rows[better]
            q[np.ix_(upd, idx[f])] = closed.q[np.ix_(np.flatnonzero(better), idx[f])]
            faults[upd, f] = f_c[better, f]
        rows = rows[(faults[rows] > 0).any(-1)]
        if not rows.size:
            break
    if setup.thumb_abd is None:
        return q
    return _close_thumb(hand, setup, q, T)


def _close_thumb(hand, setup: PowerSetup, q: np.ndarray, T: np.ndarray) -> np.ndarray:
    """The first thumb candidate that rests on the object clear of fingers and limits."""
    ti = finger_chains(hand, ["thumb"]).q_index[0]

    def solve(rows: np.ndarray, c: int):
        qs = q[rows].copy()
        qs[:, ti[0]] = setup.thumb_abd[rows, c]
        qs[:, ti[1:]] = setup.thumb_start[rows, c]
        TT = T[rows]
        closed = close_coupled(hand, [setup.objects[i] for i in rows], TT, qs,
                               setup.thumb_rates[rows, c][:, None], fingers=["thumb"])
        overlap = finger_overlap(hand, closed.q, TT, "thumb", FINGERS)
        gap = np.abs(closed.tip_gap[:, 0])
        inside = closed.clearance[:, 0].min(-1) < -3e-4
        limit = near_limit(hand, closed.q, np.broadcast_to(ti, (len(rows), 4))).any(-1)
        return closed.q, gap, (gap > TIP_GAP) + (overlap <= 5e-4) + inside + limit

    q_t, _, _, _ = first_good(len(q), setup.thumb_abd.shape[1], solve)
    q = q.copy()
    q[:, ti] = q_t[:, ti]
    return q

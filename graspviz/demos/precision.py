"""Precision and lateral grasps of the synthetic demonstrations: pads placed on the object.

A precision grasp (Feix et al. 2016: pad opposition) holds the object between the thumb's
pad and the pads of the opposing fingers; a lateral grasp (side opposition) between the
thumb's pad and the radial side of the index finger. The grasp type's setup
(:class:`PrecisionSetup`, built in :mod:`graspviz.demos.postures`) gives, per trial, the
object's pose in the palm frame and a target for the tip of every finger that must touch
it: the tip frame lies on the distal link's centre line, so a pad touches the surface
when its tip is half the link's thickness from it. :func:`place_pads` moves each such
finger there by inverse kinematics (:func:`graspviz.contact.reach`: the DIP coupled to the
PIP with the subject's ratio, the thumb's four joints pulled towards the subject's
preferred posture in their null space). The other fingers keep their curled posture
unless it would enter the object; then they close from the open hand along the same curl
until they touch it (:func:`graspviz.contact.close_coupled`), resting on the object.
Metres, radians.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..contact.chains import chain_points, finger_chains, finger_overlap, link_clearance
from ..contact.coupled import close_coupled
from ..contact.reach import reach
from .candidates import LIMIT_MARGIN, first_good, near_limit

__all__ = ["PrecisionSetup", "place_pads"]


@dataclass(frozen=True)
class PrecisionSetup:
    """What :func:`place_pads` solves, for ``N`` trials.

    Attributes
    ----------
    objects : list of Shape, length N
        Each trial's object in its own frame.
    T_object_in_palm : ndarray, shape (N, 4, 4)
    q_rest : ndarray, shape (N, nq)
        The subject's preferred posture: the start and null-space target of the solved
        fingers, and the posture of the others (rad).
    targets : dict of str to ndarray, shape (N, 3) or (N, A, 3)
        Tip targets per finger, palm frame, m; the opposing fingers may have ``A``
        alternatives, tried in order (the first every opposing finger reaches is kept).
    dip_ratio : ndarray, shape (N,)
        ``q_DIP = dip_ratio * q_PIP`` for the solved fingers.
    holding : tuple of str
        Fingers that hold the object with a link other than the tip (the index of a
        lateral grasp): they keep ``q_rest`` and are not settled.
    """

    objects: list
    T_object_in_palm: np.ndarray
    q_rest: np.ndarray
    targets: dict[str, np.ndarray]
    dip_ratio: np.ndarray
    holding: tuple[str, ...] = ()


def place_pads(hand, setup: PrecisionSetup, rounds: int = 4
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Solve the pads onto their targets (module docstring).

    Where a finger cannot reach its target, the object (with every target) moves by the
    mean miss of the fingers that missed and those trials are solved again, up to ``rounds``
    times, so that the thumb and the opposing fingers meet on a placement all of them
    reach. Returns ``q (N, nq)`` radians, the object's final pose in the palm frame
    ``(N, 4, 4)`` and the largest tip error per trial ``(N,)`` metres.
    """
    N = len(setup.q_rest)
    q = np.empty_like(setup.q_rest)
    error = np.empty(N)
    T = setup.T_object_in_palm.copy()
    rows = np.arange(N)
    current = setup
    for r in range(rounds):
        q_r, err_r, miss = _solve(hand, current)
        q[rows], error[rows] = q_r, err_r
        bad = err_r > REACHED
        if not bad.any() or r == rounds - 1:
            break
        rows, sub = rows[bad], _subset(current, np.flatnonzero(bad))
        shift = miss[bad]
        T[rows, :3, 3] += shift
        targets = {f: t + (shift[:, None] if t.ndim == 3 else shift)
                   for f, t in sub.targets.items()}
        current = PrecisionSetup(sub.objects, T[rows], sub.q_rest, targets, sub.dip_ratio,
                                 sub.holding)
    return q, T, error


#: A tip closer than this (m) to its target has reached it.
REACHED = 2e-4
#: A link deeper than this (m) in the object makes a candidate posture the next choice.
INSIDE = 5e-4
#: DIP/PIP couplings tried for an opposing finger (multiples of the subject's), in order.
DIP_RATIO_STEPS: tuple[float, ...] = (1.0, 0.7, 1.4)
#: Preferred thumb postures tried (offsets of CMC flexion, MCP and IP from the subject's,
#: degrees), in order. The thumb's three flexion axes are parallel, so with its CMC
#: abduction it has one joint more than a point needs; the preference picks the posture.
THUMB_STEPS: tuple[tuple[float, float, float], ...] = (
    (0.0, 0.0, 0.0), (-10.0, 5.0, 5.0), (10.0, -5.0, -5.0), (0.0, -10.0, 10.0),
    (0.0, 10.0, -10.0))


def _subset(setup: PrecisionSetup, rows: np.ndarray) -> PrecisionSetup:
    return PrecisionSetup([setup.objects[i] for i in rows], setup.T_object_in_palm[rows],
                          setup.q_rest[rows], {f: t[rows] for f, t in setup.targets.items()},
                          setup.dip_ratio[rows], setup.holding)


def _solve(hand, setup: PrecisionSetup) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One solution: ``q``, the largest tip error ``(N,)`` and the mean miss (tip minus
    target) of the fingers that missed their targets ``(N, 3)``."""
    N = len(setup.q_rest)
    opposing = [f for f in setup.targets if f != "thumb"]
    alternatives = max([1] + [setup.targets[f].shape[1] for f in opposing
                              if setup.targets[f].ndim == 3])

    def solve_opposing(rows: np.ndarray, a: int):
        q, err, flags = setup.q_rest[rows].copy(), np.zeros(len(rows)), np.zeros(len(rows))
        for finger in opposing:
            q, e, f = _place_finger(hand, setup, rows, q, finger,
                                    _alternative(setup, finger, a)[rows])
            err, flags = np.maximum(err, e), flags + f
        return q, err, flags

    q, error, _, chosen = first_good(N, alternatives, solve_opposing)
    if "thumb" in setup.targets:
        q, err = _place_thumb(hand, setup, q)
        error = np.maximum(error, err)
    tips = hand_tips(hand, q)
    miss, missed = np.zeros((N, 3)), np.zeros(N)
    for finger in setup.targets:
        target = setup.targets[finger]
        target = target[np.arange(N), np.minimum(chosen, target.shape[1] - 1)] \
            if target.ndim == 3 else target
        off = tips[finger] - target
        far = np.linalg.norm(off, axis=1) > REACHED
        miss += off * far[:, None]
        missed += far
    miss /= np.maximum(missed, 1)[:, None]
    others = [f for f in hand.finger_names
              if f not in setup.targets and f not in setup.holding and f != "thumb"]
    return _settle(hand, setup, q, others), error, miss


def _alternative(setup: PrecisionSetup, finger: str, a: int) -> np.ndarray:
    target = setup.targets[finger]
    return target[:, min(a, target.shape[1] - 1)] if target.ndim == 3 else target


def hand_tips(hand, q: np.ndarray) -> dict[str, np.ndarray]:
    """Fingertips ``{finger: (N, 3)}`` of ``q (N, nq)``, palm frame, m."""
    chains = finger_chains(hand)
    tips = chain_points(chains, q[:, chains.q_index])[..., -1, :]
    return {f: tips[:, k] for k, f in enumerate(chains.names)}


def _checks(hand, setup: PrecisionSetup, rows: np.ndarray, q: np.ndarray, finger: str,
            overlap_with: list[str] | None = None) -> np.ndarray:
    """How many of the conditions a solved finger fails, per trial ``(R,)``: a link inside
    the object, a joint near a limit (and, with ``overlap_with``, its links within half a
    millimetre of those fingers'). Not reaching the target is not among them: another
    preferred posture does not help there, moving the object does (:func:`place_pads`)."""
    T = np.linalg.inv(setup.T_object_in_palm[rows])
    objs = [setup.objects[i] for i in rows]
    inside = link_clearance(hand, objs, q, T, [finger])[:, 0].min(-1) < -INSIDE
    idx = np.array([hand.q_index(j) for j in hand.finger_joints[finger]])
    limit = near_limit(hand, q, np.broadcast_to(idx, (len(q), len(idx)))).any(-1)
    flags = inside.astype(int) + limit
    if overlap_with:
        flags = flags + (finger_overlap(hand, q, T, finger, overlap_with) < 5e-4)
    return flags


def _place_finger(hand, setup: PrecisionSetup, rows: np.ndarray, q: np.ndarray, finger: str,
                  target: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """An opposing finger's pad onto ``target (R, 3)`` on trials ``rows``: abduction, MCP
    and PIP solved, the DIP coupled to the PIP with the first ratio (the subject's, then
    :data:`DIP_RATIO_STEPS` times it) that reaches the target, keeps every link of the
    finger outside the object and every joint off its limits. Returns ``q (R, nq)``, the
    tip error ``(R,)`` and the number of those conditions the result still fails."""
    joints = hand.finger_joints[finger]

    def solve(sub: np.ndarray, c: int):
        ratio = setup.dip_ratio[rows[sub]] * DIP_RATIO_STEPS[c]
        res = reach(hand, finger, target[sub], q[sub], free=joints[:3],
                    coupled={joints[3]: (joints[2], ratio)}, q_rest=setup.q_rest[rows[sub]],
                    iterations=12)
        return res.q, res.error, _checks(hand, setup, rows[sub], res.q, finger)

    q_out, error, flags, _ = first_good(len(rows), len(DIP_RATIO_STEPS), solve)
    return q_out, error, flags + (error > REACHED)


def _place_thumb(hand, setup: PrecisionSetup, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The thumb's pad onto its target (all four joints solved), pulled towards the first
    preferred posture (the subject's, then :data:`THUMB_STEPS` away) whose result keeps
    its links outside the object and clear of the other fingers, with no joint near a
    limit."""
    idx = np.array([hand.q_index(j) for j in hand.finger_joints["thumb"]])
    others = [f for f in hand.finger_names if f != "thumb"]

    def solve(rows: np.ndarray, c: int):
        rest = setup.q_rest[rows].copy()
        rest[:, idx[1:]] += np.radians(THUMB_STEPS[c])
        rest = np.clip(rest, hand.lower + LIMIT_MARGIN, hand.upper - LIMIT_MARGIN)
        start = q[rows].copy()
        start[:, idx] = rest[:, idx]
        res = reach(hand, "thumb", setup.targets["thumb"][rows], start, q_rest=rest,
                    iterations=21)
        return res.q, res.error, _checks(hand, setup, rows, res.q, "thumb", others)

    q_out, error, _, _ = first_good(len(q), len(THUMB_STEPS), solve)
    return q_out, error


def _settle(hand, setup: PrecisionSetup, q: np.ndarray, fingers: list[str]) -> np.ndarray:
    """Curled fingers that would enter the object close from open onto it instead."""
    if not fingers:
        return q
    chains = finger_chains(hand, fingers)
    T = np.linalg.inv(setup.T_object_in_palm)
    idx = chains.q_index[:, 1:]                                     # (F, K)
    inside = link_clearance(hand, setup.objects, q, T, fingers).min(-1) < 0.0   # (N, F)
    if not inside.any():
        return q
    start = q.copy()
    start[:, idx] = np.minimum(q[:, idx], np.radians(3.0))
    rates = np.maximum(q[:, idx] - start[:, idx], 0.0)              # (N, F, K): the curl
    span = np.max(rates, axis=-1, keepdims=True)
    rates = rates / np.where(span > 0, span, 1.0)
    rows = np.flatnonzero(inside.any(-1))
    closed = close_coupled(hand, [setup.objects[n] for n in rows], T[rows], start[rows],
                           rates[rows], fingers=fingers)
    out = q.copy()
    for k in range(len(fingers)):
        hit = rows[inside[rows, k]]
        out[np.ix_(hit, idx[k])] = closed.q[np.ix_(inside[rows, k], idx[k])]
    return out

"""Closing a hand's fingers on any object until they touch it, by its signed distance.

This is how graspviz makes grasps with its own kinematics wherever it needs fingers on a
surface (power-grasp demonstrations, reference contacts on a mug, grasp hypotheses):
place the palm (``T_hand_to_world``), start from a preshape ``q_start``, then close each
finger's joints in order, proximal to distal. Each joint turns the rest of its finger
(held at ``q_start``) towards its upper limit until one of the finger's links, a capsule
of diameter ``link_thickness`` around the segment between joint centres, touches the
object (``signed_distance <= t / 2`` at any of ``n_link_samples`` points along a
segment) or the joint reaches its limit. The first joint of each finger (an abduction,
or the thumb's CMC rotation) keeps its value, as in seed 000's wrap.

The contact angle is bracketed by rounds of vectorised sampling
(:func:`close_joint_by_joint`, which :func:`graspviz.preshape.closing.close_sampling` also
runs, with a cylinder's axis as what the fingers close on), and the reported
angle is the last sample free of contact, so a finger stops just outside the surface:
with the defaults (16 samples, 4 rounds) within ``range / 15**4`` (about 3e-5 rad) of the
contact. Joint centres and axes come from Pinocchio (its world-frame joint Jacobian gives
each revolute axis); a rotation is applied to the distal chain with Rodrigues' formula,
which is exact for a serial chain. Metres, radians, world frame.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from .._checks import check_int, check_transform
from ..errors import InputError
from ..geometry import rotate_about
from .surface import project_to_surface

__all__ = ["ClosedHand", "ClosingFinger", "close_hand", "close_hands", "close_joint_by_joint"]

#: What fingers close on (see :func:`close_joint_by_joint`): ``clearance(starts (N, 3),
#: ends (N, 3), half_t (N,)) -> (N,)``, m.
Clearance = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True)
class ClosedHand:
    """A hand closed on an object (see the module docstring).

    Attributes
    ----------
    q : ndarray, shape (nq,)
        The closed configuration, rad.
    T_hand_to_world : ndarray, shape (4, 4)
        The palm frame's pose it was closed at.
    finger_names : tuple of str
        The closed fingers, in the order of the arrays below.
    fingertips : ndarray, shape (F, 3)
        Fingertip positions, world frame, m.
    clearance : ndarray, shape (F,)
        Smallest ``signed_distance - t/2`` over each finger's links, m (about 0 when it
        touches, negative if the start posture already penetrated).
    tip_clearance : ndarray, shape (F,)
        The same for the distal link alone, m.
    touching : ndarray, shape (F,), bool
        ``clearance <= tolerance``: the finger rests on the object.
    contacts, normals : ndarray, shape (F, 3)
        Per finger, the surface point nearest its distal link (the fingertip's contact
        when it touches) and the outward normal there.
    """

    q: np.ndarray
    T_hand_to_world: np.ndarray
    finger_names: tuple[str, ...]
    fingertips: np.ndarray
    clearance: np.ndarray
    tip_clearance: np.ndarray
    touching: np.ndarray
    contacts: np.ndarray
    normals: np.ndarray


@dataclass
class ClosingFinger:
    """One finger's closing chain at its start configuration (any frame: the clearance
    function of :func:`close_joint_by_joint` measures in the same one)."""

    name: str
    q_index: list[int]      # (K,) indices in q of the closing joints
    points: np.ndarray      # (K + 1, 3): closing joint centres then the tip
    axes: np.ndarray        # (K, 3): unit joint axes (a positive rotation closes)
    spans: np.ndarray       # (K,): upper limit - q_start, rad
    half_t: np.ndarray      # (K,): half the thickness of the link each joint moves, m


@dataclass(frozen=True)
class _RootChains:
    """The closing chains at one ``q`` in the hand model's root frame (what
    :func:`_fingers` places in the world for each palm pose)."""

    T_palm_to_root: np.ndarray
    chains: list  # per finger: (name, centres [(3,)], tip (3,), axes [(3,)], q_index, half_t)


def _root_chains(hand, q: np.ndarray, names: Sequence[str]) -> _RootChains:
    model = hand.model
    data = model.createData()
    pin.computeJointJacobians(model, data, q)  # also runs forward kinematics
    pin.updateFramePlacements(model, data)
    chains = []
    for name in names:
        joints = hand.finger_joints[name][1:]  # the first joint (abduction) keeps its value
        ids = [model.getJointId(j) for j in joints]
        tip = data.oMf[model.getFrameId(hand.fingertip_frames[hand.finger_names.index(name)])]
        chains.append((name, [data.oMi[j].translation.copy() for j in ids],
                       tip.translation.copy(),
                       [data.J[3:, model.idx_vs[j]].copy() for j in ids],
                       [int(model.idx_qs[j]) for j in ids],
                       0.5 * np.asarray(hand.link_thickness[name][1:], dtype=float)))
    return _RootChains(data.oMf[model.getFrameId(hand.palm_frame)].homogeneous.copy(), chains)


def _fingers(hand, q: np.ndarray, T_hand_to_world: np.ndarray, names: Sequence[str],
             root: _RootChains | None = None) -> list[ClosingFinger]:
    """The closing chains of ``names`` at ``q`` with the palm at ``T_hand_to_world``
    (``root``: :func:`_root_chains` of the same ``q``, when the caller keeps it)."""
    if root is None:
        root = _root_chains(hand, q, names)
    T_root_to_world = T_hand_to_world @ np.linalg.inv(root.T_palm_to_root)
    R, p = T_root_to_world[:3, :3], T_root_to_world[:3, 3]
    upper = hand.model.upperPositionLimit
    out = []
    for name, centres, tip, axes, q_index, half_t in root.chains:
        axes = np.array([R @ a for a in axes])
        out.append(ClosingFinger(
            name=name, q_index=q_index,
            points=np.array([*(R @ c + p for c in centres), R @ tip + p]),
            axes=axes / np.linalg.norm(axes, axis=1, keepdims=True),
            spans=np.maximum(upper[q_index] - q[q_index], 0.0),
            half_t=half_t,
        ))
    return out


def _segment_clearance(obj, starts: np.ndarray, ends: np.ndarray, half_t: np.ndarray,
                       n_link_samples: int, refine: int = 6) -> np.ndarray:
    """``min(signed_distance - t/2)`` along each segment ``starts -> ends (N, 3)`` with half
    thicknesses ``half_t (N,)``: ``(N,)``, m.

    The distance is sampled at ``n_link_samples`` points per segment. A signed distance is
    1-Lipschitz, so between samples ``h`` apart it cannot drop more than ``h / 2`` below
    them: only segments whose sampled clearance is under ``h / 2`` can touch between
    samples, and for those the smallest sample's neighbourhood is narrowed by ``refine``
    ternary-search steps (the distance along a segment near a smooth convex surface is
    unimodal), which finds the closest point to a small fraction of the spacing. Each
    segment's arithmetic is its own: a batch gives the values of separate calls.
    """
    u = np.linspace(0.0, 1.0, n_link_samples)
    a = starts
    delta = ends - starts
    points = a[:, None, :] + delta[:, None, :] * u[:, None]
    d = obj.signed_distance(points.reshape(-1, 3)).reshape(len(a), n_link_samples)
    best = d.min(axis=1)
    spacing = np.linalg.norm(delta, axis=1) / (n_link_samples - 1)
    near = np.flatnonzero(best - half_t <= spacing / 2.0)
    if near.size:
        k = np.argmin(d[near], axis=1)
        step = 1.0 / (n_link_samples - 1)
        lo, hi = np.clip(u[k] - step, 0.0, 1.0), np.clip(u[k] + step, 0.0, 1.0)
        a_n, delta_n = a[near, None, :], delta[near, None, :]
        for _ in range(refine):  # both probes in one distance call
            m = np.stack([lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0], axis=1)  # (M, 2)
            d12 = obj.signed_distance((a_n + delta_n * m[..., None]).reshape(-1, 3))
            left = d12[0::2] < d12[1::2]
            hi, lo = np.where(left, m[:, 1], hi), np.where(left, lo, m[:, 0])
        mid = obj.signed_distance(a[near] + delta[near] * ((lo + hi) / 2.0)[:, None])
        best[near] = np.minimum(best[near], mid)
    return best - half_t


def _padded(fingers: Sequence[ClosingFinger]) -> tuple[np.ndarray, ...]:
    """The fingers' chains padded to the longest one's ``K`` joints: joint counts ``(F,)``,
    points ``(F, K + 1, 3)`` (a short chain's tip repeated), axes ``(F, K, 3)``, spans and
    half thicknesses ``(F, K)``."""
    counts = np.array([len(f.q_index) for f in fingers], dtype=int)
    k = int(counts.max())
    points = np.zeros((len(fingers), k + 1, 3))
    axes = np.zeros((len(fingers), k, 3))
    spans, half_t = np.zeros((len(fingers), k)), np.zeros((len(fingers), k))
    for i, (f, n) in enumerate(zip(fingers, counts, strict=True)):
        points[i, :n + 1], points[i, n + 1:] = f.points, f.points[-1]
        axes[i, :n], spans[i, :n], half_t[i, :n] = f.axes, f.spans, f.half_t
    return counts, points, axes, spans, half_t


def close_joint_by_joint(fingers: Sequence[ClosingFinger], clearance: Clearance,
                         n_samples: int = 16, n_rounds: int = 4
                         ) -> list[tuple[np.ndarray, np.ndarray]]:
    """Close each finger's joints in order, proximal to distal, each until the rest of the
    finger touches or the joint reaches its span (the module notes): per finger, the
    closing angles ``(K,)`` rad relative to its start (the last sample free of contact)
    and whether each joint touched ``(K,)`` bool.

    ``clearance`` measures what the fingers close on: given link segments ``starts (N, 3)``
    to ``ends (N, 3)`` and their half thicknesses ``half_t (N,)`` (m), it returns the
    smallest clearance along each ``(N,)``, m (``<= 0``: touching). The fingers close
    independently, each at its own joint and round; one ``clearance`` call per step
    measures the links distal to the closing joint of every live finger at each of
    ``n_samples`` angles of its bracket.
    """
    if not fingers:
        return []
    counts, points, axes, spans, half_t = _padded(fingers)
    n_fingers, k_max = spans.shape
    grid = np.linspace(0.0, 1.0, n_samples)
    links, joints = np.arange(k_max), np.arange(k_max + 1)
    thetas, contact = np.zeros((n_fingers, k_max)), np.zeros((n_fingers, k_max), dtype=bool)
    j = np.zeros(n_fingers, dtype=int)        # each finger's closing joint
    lo, hi = np.zeros(n_fingers), spans[:, 0].copy() if k_max else np.zeros(n_fingers)
    found, rounds = np.zeros(n_fingers, dtype=bool), np.zeros(n_fingers, dtype=int)
    while True:
        live = np.flatnonzero(j < counts)
        if not live.size:
            return [(thetas[i, :n].copy(), contact[i, :n].copy())
                    for i, n in enumerate(counts)]
        jl, rows = j[live], np.arange(len(live))
        ts = lo[live, None] + (hi[live] - lo[live])[:, None] * grid                # (L, S)
        # every point turned about the closing joint; links from it on are measured
        moved = rotate_about(points[live], points[live, jl], axes[live, jl], ts)  # (L, S, K+1, 3)
        measured = (links >= jl[:, None]) & (links < counts[live, None])          # (L, K)
        at = np.broadcast_to(measured[:, None, :], (len(live), n_samples, k_max))
        gaps = np.full(at.shape, np.inf)
        gaps[at] = clearance(moved[:, :, :-1][at], moved[:, :, 1:][at],
                             np.broadcast_to(half_t[live, None, :], at.shape)[at])
        touch = gaps.min(axis=2) <= 0.0                                           # (L, S)
        touched = touch.any(axis=1)
        first = touch.argmax(axis=1)
        span = spans[live, jl]
        # touching: bracket the first touching sample; free over the whole range: the joint
        # goes to its limit (unless an earlier round had found the contact)
        untouched_lo = np.where(found[live], lo[live], span)
        lo[live] = np.where(touched, ts[rows, np.maximum(first - 1, 0)], untouched_lo)
        hi[live] = np.where(touched, ts[rows, first], np.where(found[live], hi[live], span))
        found[live] |= touched
        rounds[live] += touched
        # set when its range is free, it touches at the start, or the rounds are used up
        done = live[~touched | (first == 0) | (rounds[live] >= n_rounds)]
        if not done.size:
            continue
        jd, angle = j[done], lo[done]
        thetas[done, jd], contact[done, jd] = angle, found[done]
        pivot, axis = points[done, jd], axes[done, jd]
        turned = rotate_about(points[done], pivot, axis, angle[:, None])[:, 0]
        points[done] = np.where((joints > jd[:, None])[..., None], turned, points[done])
        turned = rotate_about(axes[done], np.zeros_like(pivot), axis, angle[:, None])[:, 0]
        axes[done] = np.where((links > jd[:, None])[..., None], turned, axes[done])
        j[done] += 1
        lo[done], found[done], rounds[done] = 0.0, False, 0
        hi[done] = spans[done, np.minimum(j[done], k_max - 1)]


def _check_options(n_samples: int, n_rounds: int, n_link_samples: int) -> tuple[int, int, int]:
    return (check_int("n_samples", n_samples, 2, 1000), check_int("n_rounds", n_rounds, 1, 20),
            check_int("n_link_samples", n_link_samples, 2, 100))


def close_hands(hand, obj, poses: Sequence[tuple[np.ndarray, np.ndarray | None]],
                fingers: Sequence[str] | None = None, tolerance: float = 1e-3,
                n_samples: int = 16, n_rounds: int = 4, n_link_samples: int = 6
                ) -> list[ClosedHand]:
    """:func:`close_hand` at each of several ``poses``, ``(T_hand_to_world (4, 4), q_start
    (nq,) or None)`` pairs, in one batch: the fingers of every pose close side by side
    (each on its own, so each result equals that of :func:`close_hand`)."""
    names = list(hand.finger_names if fingers is None else fingers)
    unknown = [n for n in names if n not in hand.finger_names]
    if unknown:
        raise InputError(f"unknown fingers {unknown}; the hand's fingers are "
                         f"{hand.finger_names}", "fingers", unknown)
    n_samples, n_rounds, n_link_samples = _check_options(n_samples, n_rounds, n_link_samples)
    poses = [(check_transform("T_hand_to_world", T),
              hand.check_q(hand.q_open if q is None else q).copy()) for T, q in poses]
    if not poses:
        return []
    # the start postures repeat across poses (a planner's few preshapes): their chains in
    # the hand's root frame are computed once per posture
    roots: dict[bytes, _RootChains] = {}
    for _, q in poses:
        if q.tobytes() not in roots:
            roots[q.tobytes()] = _root_chains(hand, q, names)
    chains = [f for T, q in poses for f in _fingers(hand, q, T, names, roots[q.tobytes()])]
    closing = close_joint_by_joint(
        chains, lambda a, b, ht: _segment_clearance(obj, a, b, ht, n_link_samples),
        n_samples, n_rounds)
    for (_, q), at in zip(poses, range(0, len(chains), len(names)), strict=True):
        for f, (theta, _) in zip(chains[at:at + len(names)], closing[at:at + len(names)],
                                 strict=True):
            q[f.q_index] += theta
    closed = [_fingers(hand, q, T, names) for T, q in poses]
    flat = [f for hand_fingers in closed for f in hand_fingers]
    # every link of every closed finger in one distance call; a finger's clearance is its
    # links' smallest, its tip clearance its distal link's
    link_counts = [len(f.points) - 1 for f in flat]
    values = np.split(_segment_clearance(
        obj, np.concatenate([f.points[:-1] for f in flat]),
        np.concatenate([f.points[1:] for f in flat]),
        np.concatenate([f.half_t for f in flat]), n_link_samples),
        np.cumsum(link_counts)[:-1])
    u = np.linspace(0.0, 1.0, n_link_samples)[:, None]
    distal = np.array([f.points[-2] + (f.points[-1] - f.points[-2]) * u for f in flat])
    d = obj.signed_distance(distal.reshape(-1, 3)).reshape(len(flat), -1)
    contacts, normals = project_to_surface(obj, distal[np.arange(len(flat)), np.argmin(d, 1)])
    out = []
    for n, ((T, q), hand_fingers) in enumerate(zip(poses, closed, strict=True)):
        at = slice(n * len(names), (n + 1) * len(names))
        clearance = np.array([v.min() for v in values[at]])
        out.append(ClosedHand(
            q=q, T_hand_to_world=T, finger_names=tuple(names),
            fingertips=np.array([f.points[-1] for f in hand_fingers]), clearance=clearance,
            tip_clearance=np.array([v[-1] for v in values[at]]),
            touching=clearance <= tolerance, contacts=contacts[at], normals=normals[at]))
    return out


def close_hand(hand, obj, T_hand_to_world: np.ndarray, q_start: np.ndarray | None = None,
               fingers: Sequence[str] | None = None, tolerance: float = 1e-3,
               n_samples: int = 16, n_rounds: int = 4, n_link_samples: int = 6
               ) -> ClosedHand:
    """Close ``fingers`` (default: all) of ``hand`` on ``obj`` until contact.

    Parameters
    ----------
    hand : graspviz.robots.Hand
    obj : graspviz.objects.Shape
        Anything with ``signed_distance(points (N, 3)) -> (N,)`` in the world frame.
    T_hand_to_world : ndarray, shape (4, 4)
        The palm frame's pose.
    q_start : ndarray, shape (nq,), optional
        The preshape to close from (default ``hand.q_open``); joints not closed keep it.
    fingers : sequence of str, optional
        Names from ``hand.finger_names``.
    tolerance : float
        Clearance (m) up to which a finger counts as touching.
    n_samples, n_rounds : int
        Sampling of each joint's range (see the module docstring).
    n_link_samples : int
        Points per link segment at which the distance is sampled before the closest point
        is refined (see ``_segment_clearance``); on seed 000's cylinder the closed joints
        then agree with the closed-form contacts to a few hundredths of a degree.
    """
    return close_hands(hand, obj, [(T_hand_to_world, q_start)], fingers, tolerance,
                       n_samples, n_rounds, n_link_samples)[0]

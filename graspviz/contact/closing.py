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

__all__ = ["ClosedHand", "ClosingFinger", "close_hand", "close_joint_by_joint"]

#: What fingers close on (see :func:`close_joint_by_joint`).
Clearance = Callable[[list[tuple[np.ndarray, np.ndarray, np.ndarray]]], list[np.ndarray]]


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


def _fingers(hand, q: np.ndarray, T_hand_to_world: np.ndarray,
             names: Sequence[str]) -> list[ClosingFinger]:
    model = hand.model
    data = model.createData()
    pin.computeJointJacobians(model, data, q)  # also runs forward kinematics
    pin.updateFramePlacements(model, data)
    T_palm_to_root = data.oMf[model.getFrameId(hand.palm_frame)].homogeneous
    T_root_to_world = T_hand_to_world @ np.linalg.inv(T_palm_to_root)
    R, p = T_root_to_world[:3, :3], T_root_to_world[:3, 3]
    upper = model.upperPositionLimit
    out = []
    for name in names:
        joints = hand.finger_joints[name][1:]  # the first joint (abduction) keeps its value
        ids = [model.getJointId(j) for j in joints]
        centres = [R @ data.oMi[j].translation + p for j in ids]
        tip = data.oMf[model.getFrameId(hand.fingertip_frames[hand.finger_names.index(name)])]
        axes = np.array([R @ data.J[3:, model.idx_vs[j]] for j in ids])
        q_index = [int(model.idx_qs[j]) for j in ids]
        out.append(ClosingFinger(
            name=name, q_index=q_index,
            points=np.array([*centres, R @ tip.translation + p]),
            axes=axes / np.linalg.norm(axes, axis=1, keepdims=True),
            spans=np.maximum(upper[q_index] - q[q_index], 0.0),
            half_t=0.5 * np.asarray(hand.link_thickness[name][1:], dtype=float),
        ))
    return out


def _clearance(obj, starts: np.ndarray, ends: np.ndarray, half_t: np.ndarray,
               n_link_samples: int, refine: int = 6) -> np.ndarray:
    """``min(signed_distance - t/2)`` along segments ``(..., L, 3)``: ``(...)``.

    The distance is sampled at ``n_link_samples`` points per segment. A signed distance is
    1-Lipschitz, so between samples ``h`` apart it cannot drop more than ``h / 2`` below
    them: only segments whose sampled clearance is under ``h / 2`` can touch between
    samples, and for those the smallest sample's neighbourhood is narrowed by ``refine``
    ternary-search steps (the distance along a segment near a smooth convex surface is
    unimodal), which finds the closest point to a small fraction of the spacing.
    """
    return _clearances(obj, [(starts, ends, half_t)], n_link_samples, refine)[0]


def _clearances(obj, parts: Sequence[tuple[np.ndarray, np.ndarray, np.ndarray]],
                n_link_samples: int, refine: int = 6) -> list[np.ndarray]:
    """:func:`_clearance` of several ``(starts, ends, half_t)`` at once: one signed-distance
    call per step for all of them (each segment's arithmetic is its own, so the values are
    those of separate calls, bit for bit)."""
    u = np.linspace(0.0, 1.0, n_link_samples)
    shapes = [st.shape[:-1] for st, _, _ in parts]  # (..., L) each
    a = np.concatenate([st.reshape(-1, 3) for st, _, _ in parts])
    delta = np.concatenate([(en - st).reshape(-1, 3) for st, en, _ in parts])
    ht = np.concatenate([np.broadcast_to(h, shape).reshape(-1)
                         for (_, _, h), shape in zip(parts, shapes, strict=True)])
    points = a[:, None, :] + delta[:, None, :] * u[:, None]
    d = obj.signed_distance(points.reshape(-1, 3)).reshape(len(a), n_link_samples)
    best = d.min(axis=1)
    spacing = np.linalg.norm(delta, axis=1) / (n_link_samples - 1)
    near = np.flatnonzero(best - ht <= spacing / 2.0)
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
    out, at = [], 0
    for shape in shapes:
        n = int(np.prod(shape))
        out.append(np.min((best[at:at + n] - ht[at:at + n]).reshape(shape), axis=-1))
        at += n
    return out


class _Closing:
    """One finger's closing, joint by joint (see :func:`_close_fingers`)."""

    def __init__(self, f: ClosingFinger, n_samples: int, n_rounds: int) -> None:
        self.f, self.n_rounds = f, n_rounds
        self.points, self.axes = f.points.copy(), f.axes.copy()
        self.thetas = np.zeros(len(f.q_index))
        self.contact = np.zeros(len(f.q_index), dtype=bool)
        self.grid = np.linspace(0.0, 1.0, n_samples)
        self.j = -1
        self._next_joint()

    @property
    def done(self) -> bool:
        return self.j >= len(self.f.q_index)

    def _next_joint(self) -> None:
        self.j += 1
        if not self.done:
            self.lo, self.hi, self.found, self.round = 0.0, float(self.f.spans[self.j]), False, 0

    def request(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The segments of this round's samples of the joint's range: ``(starts, ends,
        half_t)``, ``(S, P, 3)``."""
        j, p = self.j, self.points
        self.ts = self.lo + (self.hi - self.lo) * self.grid
        moved = rotate_about(p[j + 1:], p[j], self.axes[j], self.ts)  # (S, P, 3)
        starts = np.concatenate([np.broadcast_to(p[j], (len(self.ts), 1, 3)),
                                 moved[:, :-1]], axis=1)
        return starts, moved, self.f.half_t[j:]

    def answer(self, clearance: np.ndarray) -> None:
        """Narrow the range by this round's clearances ``(S,)``; the joint is set when its
        range is free, it touches at the start, or the rounds are used up."""
        touch = clearance <= 0.0
        finished = False
        if not touch.any():
            if not self.found:  # free over the whole range: the joint goes to its limit
                self.lo = self.hi = float(self.f.spans[self.j])
            finished = True
        else:
            first = int(touch.argmax())
            self.lo, self.hi = float(self.ts[max(first - 1, 0)]), float(self.ts[first])
            self.found = True
            self.round += 1
            finished = first == 0 or self.round >= self.n_rounds  # touching at the start
        if finished:
            j, lo = self.j, self.lo
            self.thetas[j] = lo
            self.contact[j] = self.found
            self.points[j + 1:] = rotate_about(self.points[j + 1:], self.points[j],
                                            self.axes[j], np.array([lo]))[0]
            self.axes[j + 1:] = rotate_about(self.axes[j + 1:], np.zeros(3), self.axes[j],
                                          np.array([lo]))[0]
            self._next_joint()


def close_joint_by_joint(fingers: Sequence[ClosingFinger], clearance: Clearance,
                         n_samples: int = 16, n_rounds: int = 4
                         ) -> list[tuple[np.ndarray, np.ndarray]]:
    """Close each finger's joints in order, proximal to distal, each until the rest of the
    finger touches or the joint reaches its span (the module notes): per finger, the
    closing angles ``(K,)`` rad relative to its start (the last sample free of contact)
    and whether each joint touched ``(K,)`` bool.

    ``clearance`` measures what the fingers close on: given one request per live finger,
    ``(starts (S, P, 3), ends (S, P, 3), half_t (P,))`` (the ``P`` link segments distal to
    the joint at each of ``S`` sampled angles, and their half thicknesses, m), it returns
    for each the smallest clearance per sample ``(S,)``, m (``<= 0``: touching). The
    fingers close independently; their rounds run side by side, one ``clearance`` call per
    step for all of them.
    """
    closing = [_Closing(f, n_samples, n_rounds) for f in fingers]
    while True:
        live = [c for c in closing if not c.done]
        if not live:
            return [(c.thetas, c.contact) for c in closing]
        for c, gap in zip(live, clearance([c.request() for c in live]), strict=True):
            c.answer(gap)


def _close_fingers(obj, fingers: Sequence[ClosingFinger], n_samples: int, n_rounds: int,
                   n_link_samples: int) -> list[np.ndarray]:
    """Closing angles ``(K,)`` rad relative to ``q_start`` of each finger on the object's
    signed distance (:func:`close_joint_by_joint`)."""
    closed = close_joint_by_joint(
        fingers, lambda requests: _clearances(obj, requests, n_link_samples), n_samples,
        n_rounds)
    return [thetas for thetas, _ in closed]


def _close_finger(obj, f: ClosingFinger, n_samples: int, n_rounds: int, n_link_samples: int
                  ) -> np.ndarray:
    """Closing angles ``(K,)`` rad relative to ``q_start`` (see the module docstring)."""
    return _close_fingers(obj, [f], n_samples, n_rounds, n_link_samples)[0]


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
        is refined (see ``_clearance``); on seed 000's cylinder the closed joints then
        agree with the closed-form contacts to a few hundredths of a degree.
    """
    T = check_transform("T_hand_to_world", T_hand_to_world)
    q = hand.check_q(hand.q_open if q_start is None else q_start).copy()
    names = list(hand.finger_names if fingers is None else fingers)
    unknown = [n for n in names if n not in hand.finger_names]
    if unknown:
        raise InputError(f"unknown fingers {unknown}; the hand's fingers are "
                         f"{hand.finger_names}", "fingers", unknown)
    n_samples = check_int("n_samples", n_samples, 2, 1000)
    n_rounds = check_int("n_rounds", n_rounds, 1, 20)
    n_link_samples = check_int("n_link_samples", n_link_samples, 2, 100)
    chains = _fingers(hand, q, T, names)
    for f, theta in zip(chains, _close_fingers(obj, chains, n_samples, n_rounds,
                                               n_link_samples), strict=True):
        q[f.q_index] += theta
    closed = _fingers(hand, q, T, names)
    u = np.linspace(0.0, 1.0, n_link_samples)[:, None]
    parts = []
    for f in closed:
        starts, ends = f.points[:-1], f.points[1:]
        parts += [(starts[None], ends[None], f.half_t),
                  (starts[None, -1:], ends[None, -1:], f.half_t[-1:])]
    values = [v[0] for v in _clearances(obj, parts, n_link_samples)]
    clearance, tip_clearance = values[0::2], values[1::2]
    distal = np.array([f.points[-2] + (f.points[-1] - f.points[-2]) * u for f in closed])
    d = obj.signed_distance(distal.reshape(-1, 3)).reshape(len(closed), -1)
    tip_points = distal[np.arange(len(closed)), np.argmin(d, axis=1)]
    contacts, normals = project_to_surface(obj, np.array(tip_points))
    clearance_a = np.array(clearance)
    return ClosedHand(
        q=q, T_hand_to_world=T, finger_names=tuple(names),
        fingertips=np.array([f.points[-1] for f in closed]), clearance=clearance_a,
        tip_clearance=np.array(tip_clearance), touching=clearance_a <= tolerance,
        contacts=contacts, normals=normals,
    )

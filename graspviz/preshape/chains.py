"""The finger chains of a Pinocchio hand, as seed 000's 3-D preshape closes them.

For each finger of a :class:`graspviz.robots.Hand`, the *closing chain* is every joint but
the first (an abduction, or the thumb's CMC rotation, which stays at ``q_open``): the
joint centres, unit axes (a positive rotation closes) and the fingertip, in the palm frame
at ``q_open``, from Pinocchio's forward kinematics (:class:`Chains`, metres). A chain whose
joints share one axis and whose joints and tip lie straight in one plane normal to it is
the paper's planar finger (:class:`PlanarFinger`), which :mod:`graspviz.preshape.closing`
closes in closed form. :func:`hand_chains` builds the chains once per hand object.

Which fingers are planar
    A finger whose closing joints share one axis ``k`` (same sense), whose joint centres and
    tip lie in one plane normal to ``k`` and in a straight row at ``q_open`` (tolerance
    1e-9) is exactly the paper's planar finger. Both hands' four fingers and the human-like
    thumb qualify. The Allegro thumb does not (at ``q_open`` it is straight along joint
    13's axis, which therefore differs from joints 14 and 15), nor does a finger bent at
    ``q_open``: those are sampled (:func:`graspviz.preshape.closing.close_sampling`).
"""

from __future__ import annotations

import weakref
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

if TYPE_CHECKING:
    from graspviz.robots import Hand

__all__ = ["Chains", "PlanarFinger", "hand_chains"]

#: Tolerance of the planarity test of a finger chain (parallel axes, in-plane, straight), m
#: and dimensionless.
_PLANAR_TOL = 1e-9


@dataclass(frozen=True)
class PlanarFinger:
    """A planar finger chain in the palm frame, as plain floats for the closed form."""

    pivot: tuple[float, float, float]  # first closing joint's centre, m
    axis: tuple[float, float, float]  # the shared unit joint axis k
    direction: tuple[float, float, float]  # unit direction of the straight finger at q_open
    closing: tuple[float, float, float]  # k × direction
    lengths: tuple[float, ...]  # link lengths, m
    half_thickness: tuple[float, ...]  # t / 2 per link, m
    spans: tuple[float, ...]  # q_upper - q_open per closing joint, rad


@dataclass
class Chains:
    """Closing chains of all fingers, palm frame, at q_open (F fingers, K closing joints)."""

    names: list[str]
    points: np.ndarray  # (F, K + 1, 3): closing joint centres then the tip
    axes: np.ndarray  # (F, K, 3): unit joint axes (positive rotation closes)
    q_index: np.ndarray  # (F, K) int: index in q of each closing joint
    q_open: np.ndarray  # (F, K)
    q_upper: np.ndarray  # (F, K)
    thickness: np.ndarray  # (F, K): thickness of the link each closing joint moves
    palm_offset: float  # n · p of the palm's centre plane
    lateral_offset: float  # l · p of the middle finger's line
    planar: list[PlanarFinger | None]  # (F,): the closed-form data, None if not planar
    #: results computed once per hand state (e.g. the largest wrappable radius)
    memo: dict = field(default_factory=dict, repr=False, compare=False)


def _planar_finger(points: np.ndarray, axes: np.ndarray, thickness: np.ndarray,
                   spans: np.ndarray) -> PlanarFinger | None:
    """The chain as a planar finger if its axes are parallel (same sense), its points lie in
    the plane normal to them through the first joint, and in a straight row; else None."""
    k = axes[0] / np.linalg.norm(axes[0])
    if np.any(np.linalg.norm(np.cross(axes, k), axis=1) > _PLANAR_TOL) or np.any(axes @ k <= 0):
        return None
    rel = points - points[0]
    if np.any(np.abs(rel @ k) > _PLANAR_TOL):
        return None
    links = np.diff(points, axis=0)
    lengths = np.linalg.norm(links, axis=1)
    if np.any(lengths <= _PLANAR_TOL):
        return None
    d = links[0] / lengths[0]
    if np.any(np.linalg.norm(np.cross(links, d), axis=1) > _PLANAR_TOL) or np.any(links @ d <= 0):
        return None
    return PlanarFinger(
        pivot=tuple(points[0].tolist()), axis=tuple(k.tolist()), direction=tuple(d.tolist()),
        closing=tuple(np.cross(k, d).tolist()), lengths=tuple(lengths.tolist()),
        half_thickness=tuple((0.5 * np.asarray(thickness, dtype=float)).tolist()),
        spans=tuple(np.asarray(spans, dtype=float).tolist()),
    )


def _build_chains(hand: Hand, fingers: Sequence[str]) -> Chains:
    model, data = hand.model, hand.model.createData()
    q = np.asarray(hand.q_open, dtype=float)
    pin.framesForwardKinematics(model, data, q)
    palm_inv = data.oMf[model.getFrameId(hand.palm_frame)].inverse()
    pts, axes, qi, qo, qu, th = [], [], [], [], [], []
    k_min = min(len(hand.finger_joints[f]) - 1 for f in fingers)
    for f in fingers:
        names = hand.finger_joints[f][-k_min:]  # all but the first (abduction/rotation)
        p_f, a_f, i_f = [], [], []
        for name in names:
            jid = model.getJointId(name)
            M = palm_inv * data.oMi[jid]
            axis = _joint_axis(model.joints[jid])
            p_f.append(M.translation.copy())
            a_f.append(M.rotation @ axis)
            i_f.append(int(model.idx_qs[jid]))
        tip = palm_inv * data.oMf[model.getFrameId(hand.fingertip_frames[
            hand.finger_names.index(f)])]
        p_f.append(tip.translation.copy())
        pts.append(p_f)
        axes.append(a_f)
        qi.append(i_f)
        qo.append(q[i_f])
        qu.append(model.upperPositionLimit[i_f])
        th.append(hand.link_thickness[f][-k_min:])
    n = np.asarray(hand.palm_normal, dtype=float)
    d = np.asarray(hand.distal, dtype=float)
    lat = np.cross(n, d)
    non_thumb = [k for k, f in enumerate(fingers) if f != "thumb"] or list(range(len(fingers)))
    pts_a = np.array(pts)
    axes_a, qo_a, qu_a, th_a = np.array(axes), np.array(qo), np.array(qu), np.array(th)
    palm_offset = float(np.mean(pts_a[non_thumb, 0] @ n))
    mid = fingers.index("middle") if "middle" in fingers else non_thumb[len(non_thumb) // 2]
    planar = [_planar_finger(pts_a[k], axes_a[k], th_a[k], qu_a[k] - qo_a[k])
              for k in range(len(fingers))]
    return Chains(
        names=list(fingers), points=pts_a, axes=axes_a, q_index=np.array(qi),
        q_open=qo_a, q_upper=qu_a, thickness=th_a,
        palm_offset=palm_offset, lateral_offset=float(pts_a[mid, 0] @ lat), planar=planar,
    )


def _joint_axis(joint) -> np.ndarray:
    short = joint.shortname()
    if short.startswith("JointModelRevoluteUnaligned"):
        return np.asarray(joint.extract().axis, dtype=float)
    for letter, axis in (("X", [1.0, 0, 0]), ("Y", [0, 1.0, 0]), ("Z", [0, 0, 1.0])):
        if short.endswith("R" + letter) or short == f"JointModelR{letter}":
            return np.array(axis)
    raise ValueError(f"the 3-D preshape supports revolute joints only, got {short}")


# Chains per hand object. Keyed by id(hand), but an entry only counts for the very object
# (a weak reference) in the very state it was built from (a fingerprint of everything
# _build_chains reads): ids are reused once a hand is garbage collected, and a reused id used to
# hand a new hand (e.g. the Allegro) the chains of a dead one (the human-like hand).
_CACHE: dict[int, tuple[weakref.ref, tuple, Chains]] = {}


def _fingerprint(hand) -> tuple:
    return (
        id(hand.model), hand.model.nq, hand.palm_frame, tuple(hand.finger_names),
        tuple(hand.fingertip_frames),
        tuple((f, tuple(j)) for f, j in sorted(hand.finger_joints.items())),
        tuple((f, tuple(t)) for f, t in sorted(hand.link_thickness.items())),
        np.asarray(hand.q_open, dtype=float).tobytes(),
        np.asarray(hand.model.upperPositionLimit, dtype=float).tobytes(),
        np.asarray(hand.palm_normal, dtype=float).tobytes(),
        np.asarray(hand.distal, dtype=float).tobytes(),
    )


def hand_chains(hand: Hand) -> Chains:
    """The closing chains of every finger of ``hand`` (its ``finger_names`` order), built
    once per hand object and rebuilt when anything they are read from changes."""
    key = id(hand)
    fingerprint = _fingerprint(hand)
    entry = _CACHE.get(key)
    if entry is not None and entry[0]() is hand and entry[1] == fingerprint:
        return entry[2]
    chains = _build_chains(hand, list(hand.finger_names))

    def forget(ref: weakref.ref, key: int = key) -> None:
        if _CACHE.get(key, (None,))[0] is ref:
            del _CACHE[key]

    _CACHE[key] = (weakref.ref(hand, forget), fingerprint, chains)
    return chains


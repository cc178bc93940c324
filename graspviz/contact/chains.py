"""Finger chains of a hand, for many configurations at once (product of exponentials).

:func:`finger_chains` reads, once per hand, every finger's joint centres, unit joint axes
and fingertip in the palm frame at ``q = 0`` (Pinocchio's forward kinematics and joint
Jacobian). :func:`chain_state` then gives, for any batch of configurations, every joint
centre, axis and the tip by the product of exponentials (each joint turns everything
distal to it about its axis at ``q = 0``, Rodrigues' formula, composed from the proximal
joint outwards): exact forward kinematics for a serial chain of revolute joints (a test
checks it against Pinocchio). :func:`chain_points` keeps the closing joints' centres and
the tip; :func:`link_clearance` and :func:`finger_overlap` measure the links (capsules of
diameter ``link_thickness`` around the segments between those points, as
:func:`graspviz.contact.close_hand` uses) against objects and against each other.
Metres, radians, palm frame (or the world frame of ``T_hand_to_world``).

The closing chains of seed 000's 3-D preshape (:func:`closing_chains`)
    For each finger, every joint but the first (an abduction, or the thumb's CMC rotation,
    which stays at ``q_open``): the joint centres, unit axes (a positive rotation closes) and
    the fingertip in the palm frame at ``q_open`` (:class:`ClosingChains`), read from
    :func:`finger_chains` by :func:`chain_state`. A finger whose closing joints share one
    axis ``k`` (same sense), whose joint centres and tip lie in one plane normal to ``k``
    and in a straight row at ``q_open`` (tolerance 1e-9) is exactly the paper's planar
    finger (:class:`PlanarFinger`), which :mod:`graspviz.preshape.closing` closes in closed
    form. Both hands' four fingers and the human-like thumb qualify. The Allegro thumb does
    not (at ``q_open`` it is straight along joint 13's axis, which therefore differs from
    joints 14 and 15), nor does a finger bent at ``q_open``: those are sampled
    (:func:`graspviz.preshape.closing.close_sampling`).
"""

from __future__ import annotations

import weakref
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from ..errors import InputError
from ..geometry import rotation_matrix

if TYPE_CHECKING:
    from graspviz.robots import Hand

if TYPE_CHECKING:
    from graspviz.robots import Hand

__all__ = ["ClosingChains", "FingerChains", "PlanarFinger", "chain_points", "chain_state",
           "closing_chains", "finger_chains", "finger_overlap", "link_clearance",
           "segment_clearance", "signed_distances"]


@dataclass(frozen=True)
class FingerChains:
    """The fingers of a hand at ``q = 0``, palm frame (``F`` fingers of ``J`` joints).

    Attributes
    ----------
    names : tuple of str
        Finger names, ``hand.finger_names`` order (or the requested subset).
    q_index : ndarray of int, shape (F, J)
        Index in ``q`` of every joint of each finger, proximal to distal.
    centres : ndarray, shape (F, J + 1, 3)
        Joint centres then the fingertip at ``q = 0``, palm frame, m.
    axes : ndarray, shape (F, J, 3)
        Unit joint axes at ``q = 0`` (a positive rotation closes), palm frame.
    thickness : ndarray, shape (F, J - 1)
        Thickness of the link each closing joint (all but the first) moves, m.
    upper : ndarray, shape (F, J)
        Upper joint limits, rad.
    """

    names: tuple[str, ...]
    q_index: np.ndarray
    centres: np.ndarray
    axes: np.ndarray
    thickness: np.ndarray
    upper: np.ndarray

    @property
    def n_closing(self) -> int:
        """Closing joints per finger (all but the first), ``J - 1``."""
        return self.q_index.shape[1] - 1


_CHAINS: dict[int, tuple[weakref.ref, int, dict]] = {}


def finger_chains(hand, fingers: Sequence[str] | None = None) -> FingerChains:
    """The :class:`FingerChains` of ``hand`` (``fingers`` default: all; equal joint counts).

    Raises :class:`~graspviz.errors.InputError` for unknown fingers or fingers with
    different numbers of joints (the batch arrays need one ``J``).
    """
    names = tuple(hand.finger_names if fingers is None else fingers)
    unknown = [n for n in names if n not in hand.finger_names]
    if unknown or not names:
        raise InputError(f"unknown fingers {unknown or names}; the hand's fingers are "
                         f"{hand.finger_names}", "fingers", unknown or names)
    counts = {len(hand.finger_joints[n]) for n in names}
    if len(counts) != 1:
        raise InputError(f"fingers {names} have different numbers of joints "
                         f"{[len(hand.finger_joints[n]) for n in names]}; close them in "
                         "separate calls", "fingers", names)
    entry = _CHAINS.get(id(hand))
    if entry is None or entry[0]() is not hand or entry[1] != id(hand.model):
        key = id(hand)

        def forget(ref: weakref.ref, key: int = key) -> None:
            if _CHAINS.get(key, (None,))[0] is ref:
                del _CHAINS[key]

        entry = _CHAINS[key] = (weakref.ref(hand, forget), id(hand.model), {})
    per_hand = entry[2]
    if names not in per_hand:
        per_hand[names] = _read_chains(hand, names)
    return per_hand[names]


def _read_chains(hand, names: tuple[str, ...]) -> FingerChains:
    model = hand.model
    data = model.createData()
    q0 = np.zeros(model.nq)
    pin.computeJointJacobians(model, data, q0)  # also runs forward kinematics
    pin.updateFramePlacements(model, data)
    T_palm = data.oMf[model.getFrameId(hand.palm_frame)].homogeneous
    R_inv, p = T_palm[:3, :3].T, T_palm[:3, 3]
    q_index, centres, axes, thickness = [], [], [], []
    for name in names:
        ids = [model.getJointId(j) for j in hand.finger_joints[name]]
        tip = data.oMf[model.getFrameId(hand.fingertip_frames[hand.finger_names.index(name)])]
        pts = [data.oMi[j].translation for j in ids] + [tip.translation]
        centres.append((np.array(pts) - p) @ R_inv.T)
        ax = np.array([R_inv @ data.J[3:, model.idx_vs[j]] for j in ids])
        axes.append(ax / np.linalg.norm(ax, axis=1, keepdims=True))
        q_index.append([int(model.idx_qs[j]) for j in ids])
        thickness.append(np.asarray(hand.link_thickness[name][1:], dtype=float))
    q_index_a = np.array(q_index)
    return FingerChains(names=names, q_index=q_index_a, centres=np.array(centres),
                        axes=np.array(axes), thickness=np.array(thickness),
                        upper=model.upperPositionLimit[q_index_a])


def _to_world(x: np.ndarray, T: np.ndarray | None, translate: bool) -> np.ndarray:
    """Palm-frame vectors ``x (..., P, 3)`` in the world of ``T (..., 4, 4)`` (broadcast on
    the leading axes, aligned to the right of ``x``'s)."""
    if T is None:
        return x
    T = np.asarray(T, dtype=float)
    lead = T.shape[:-2] + (1,) * (x.ndim - 2 - (T.ndim - 2))
    R = T[..., :3, :3].reshape(lead + (3, 3))
    out = np.matmul(x, np.swapaxes(R, -1, -2))
    return out + T[..., :3, 3].reshape(lead + (1, 3)) if translate else out


def chain_state(chains: FingerChains, q: np.ndarray, T: np.ndarray | None = None
                ) -> tuple[np.ndarray, np.ndarray]:
    """Every joint centre then the tip ``(..., F, J + 1, 3)`` (m) and every unit joint axis
    ``(..., F, J, 3)`` at ``q (..., F, J)`` (rad), by the product of exponentials; world
    frame of ``T (..., 4, 4)`` (broadcast like :func:`chain_points`), else palm frame.

    Joint ``j`` turns everything distal to it by ``R_j`` (Rodrigues' formula,
    :func:`graspviz.geometry.rotation_matrix`, about its axis at ``q = 0``) about its centre
    ``c_j``; the rigid motions compose from the proximal joint outwards.
    """
    q = np.asarray(q, dtype=float)
    J = chains.q_index.shape[1]
    R = rotation_matrix(chains.axes, q)                      # (..., F, J, 3, 3)
    centres = chains.centres[..., None]                      # (F, J + 1, 3, 1)
    t = centres[:, :J] - R @ centres[:, :J]                  # (..., F, J, 3, 1)
    lead = q.shape[:-1]
    pts = np.empty(lead + (J + 1, 3))
    axes = np.empty(lead + (J, 3))
    pts[..., 0, :] = chains.centres[:, 0]
    axes[..., 0, :] = chains.axes[:, 0]
    Rc = R[..., 0, :, :]
    tc = t[..., 0, :, :]
    for j in range(J):
        if j:
            tc = tc + Rc @ t[..., j, :, :]
            Rc = Rc @ R[..., j, :, :]
        pts[..., j + 1, :] = (Rc @ centres[:, j + 1] + tc)[..., 0]
        if j + 1 < J:
            axes[..., j + 1, :] = (Rc @ chains.axes[:, j + 1, :, None])[..., 0]
    return _to_world(pts, T, True), _to_world(axes, T, False)


def chain_points(chains: FingerChains, q_finger: np.ndarray,
                 T_hand_to_world: np.ndarray | None = None) -> np.ndarray:
    """Closing joints' centres and the fingertip for a batch of finger configurations.

    Parameters
    ----------
    chains : FingerChains
    q_finger : ndarray, shape (..., F, J)
        Every joint of each finger, rad (e.g. ``q[..., chains.q_index]``).
    T_hand_to_world : ndarray, shape (..., 4, 4), optional
        Palm frame poses, broadcast against ``q_finger``'s leading axes (palm frame if
        omitted).

    Returns
    -------
    ndarray, shape (..., F, J, 3)
        The centres of joints ``1 .. J-1`` (the closing joints) then the tip, m.
    """
    q = np.asarray(q_finger, dtype=float)
    return chain_state(chains, q, T_hand_to_world)[0][..., 1:, :]


def signed_distances(objects, points: np.ndarray) -> np.ndarray:
    """``points (N, ..., 3)``, trial ``n``'s against ``objects[n]``: ``(N, ...)``. Trials
    that share one object (the same instance) are evaluated in one call."""
    flat = points.reshape(points.shape[0], -1, 3)
    out = np.empty(flat.shape[:2])
    groups: dict[int, list[int]] = {}
    for n, obj in enumerate(objects):
        groups.setdefault(id(obj), []).append(n)
    for rows in groups.values():
        d = objects[rows[0]].signed_distance(flat[rows].reshape(-1, 3))
        out[rows] = d.reshape(len(rows), -1)
    return out.reshape(points.shape[:-1])


def segment_clearance(objects, pts: np.ndarray, half_t: np.ndarray, n_link: int) -> np.ndarray:
    """Per link ``min(signed_distance - t/2)`` ``(N, ..., K)`` (m) of the segments between
    points ``pts (N, ..., K + 1, 3)`` (trial ``n``'s against ``objects[n]``), sampled at
    ``n_link`` points each; ``half_t`` the links' half thicknesses ``(..., K)``."""
    u = np.linspace(0.0, 1.0, n_link)[:, None]
    a, b = pts[..., :-1, :], pts[..., 1:, :]
    samples = a[..., None, :] + (b - a)[..., None, :] * u  # (N, ..., K, n, 3)
    d = signed_distances(objects, samples)
    return d.min(axis=-1) - half_t


def _link_samples(points: np.ndarray, n: int) -> np.ndarray:
    """Points along each link of chains ``(..., K + 1, 3)``: ``(..., K, n, 3)``."""
    u = np.linspace(0.0, 1.0, n)[:, None]
    a, b = points[..., :-1, :], points[..., 1:, :]
    return a[..., None, :] + (b - a)[..., None, :] * u


def link_clearance(hand, objects, q: np.ndarray, T_hand_to_world: np.ndarray,
                   fingers: Sequence[str] | None = None, n_link_samples: int = 6
                   ) -> np.ndarray:
    """Per link, ``min(signed_distance - t/2)`` (m) of ``N`` hands against their objects.

    ``objects`` one shape or ``N`` (world frame), ``q (N, nq)``, ``T_hand_to_world
    (N, 4, 4)``; the links are :func:`close_coupled`'s capsules. Returns ``(N, F, K)``
    (negative: the link is inside the object).
    """
    chains = finger_chains(hand, fingers)
    q = np.atleast_2d(np.asarray(q, dtype=float))
    T = np.broadcast_to(np.asarray(T_hand_to_world, dtype=float), (len(q), 4, 4))
    objs = [objects] * len(q) if hasattr(objects, "signed_distance") else list(objects)
    pts = chain_points(chains, q[:, chains.q_index], T[:, None])
    return segment_clearance(objs, pts, 0.5 * chains.thickness, n_link_samples)


def finger_overlap(hand, q: np.ndarray, T_hand_to_world: np.ndarray, finger: str,
                   others: Sequence[str], n_link_samples: int = 6) -> np.ndarray:
    """Smallest clearance (m) between ``finger``'s links and those of ``others``, ``(N,)``.

    Links are :func:`close_coupled`'s capsules, sampled at ``n_link_samples`` points each;
    negative values mean two fingers' capsules overlap.
    """
    a = finger_chains(hand, [finger])
    b = finger_chains(hand, list(others))
    q = np.atleast_2d(np.asarray(q, dtype=float))
    T = np.broadcast_to(np.asarray(T_hand_to_world, dtype=float), (len(q), 4, 4))
    n = n_link_samples
    pa = _link_samples(chain_points(a, q[:, a.q_index], T[:, None]), n)[:, 0]
    pb = _link_samples(chain_points(b, q[:, b.q_index], T[:, None]), n)
    N, F = len(q), len(b.names)
    ra = np.repeat(0.5 * a.thickness[0], n)                        # (Ka * n,)
    rb = np.repeat(0.5 * b.thickness, n, axis=1)                   # (F, Kb * n)
    d = np.linalg.norm(pa.reshape(N, 1, -1, 1, 3) - pb.reshape(N, F, 1, -1, 3), axis=-1)
    return (d - ra[None, None, :, None] - rb[None, :, None, :]).min(axis=(1, 2, 3))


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
class ClosingChains:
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


def _build_closing_chains(hand: Hand, fingers: Sequence[str]) -> ClosingChains:
    """The closing chains at ``q_open`` from :func:`finger_chains` and :func:`chain_state`
    (the product of exponentials), every finger's last ``K`` joints (``K`` the fewest
    closing joints of any finger)."""
    q = np.asarray(hand.q_open, dtype=float)
    pts, axes, qi, qo, qu, th = [], [], [], [], [], []
    k_min = min(len(hand.finger_joints[f]) - 1 for f in fingers)
    for f in fingers:
        fc = finger_chains(hand, [f])
        centres, ax = chain_state(fc, q[fc.q_index])            # palm frame, at q_open
        i_f = fc.q_index[0, -k_min:]
        pts.append(centres[0, -(k_min + 1):])                    # closing joints, then tip
        axes.append(ax[0, -k_min:])
        qi.append(i_f)
        qo.append(q[i_f])
        qu.append(hand.model.upperPositionLimit[i_f])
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
    return ClosingChains(
        names=list(fingers), points=pts_a, axes=axes_a, q_index=np.array(qi),
        q_open=qo_a, q_upper=qu_a, thickness=th_a,
        palm_offset=palm_offset, lateral_offset=float(pts_a[mid, 0] @ lat), planar=planar,
    )


# Closing chains per hand object. Keyed by id(hand), but an entry only counts for the very
# object (a weak reference) in the very state it was built from (a fingerprint of everything
# _build_closing_chains reads): ids are reused once a hand is garbage collected, and a
# reused id used to hand a new hand (e.g. the Allegro) the chains of a dead one.
_CLOSING: dict[int, tuple[weakref.ref, tuple, ClosingChains]] = {}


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


def closing_chains(hand: Hand) -> ClosingChains:
    """The closing chains of every finger of ``hand`` (its ``finger_names`` order) at
    ``q_open``, built once per hand object and rebuilt when anything they are read from
    changes."""
    key = id(hand)
    fingerprint = _fingerprint(hand)
    entry = _CLOSING.get(key)
    if entry is not None and entry[0]() is hand and entry[1] == fingerprint:
        return entry[2]
    chains = _build_closing_chains(hand, list(hand.finger_names))

    def forget(ref: weakref.ref, key: int = key) -> None:
        if _CLOSING.get(key, (None,))[0] is ref:
            del _CLOSING[key]

    _CLOSING[key] = (weakref.ref(hand, forget), fingerprint, chains)
    return chains

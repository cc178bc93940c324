"""Seed 000 beyond the paper: the power-grasp objective for any Pinocchio hand, in 3-D.

The same ingredients as :mod:`graspviz.preshape`, for a :class:`graspviz.robots.Hand`:

Placement
    The palm rests on the cylinder: the palm's centre plane (the mean height, along the
    hand's ``palm_normal`` ``n``, of the fingers' first flexion joints; ``z = 0`` for the
    human-like hand) lies ``h0 = r + palm_thickness / 2`` from the axis. The axis runs
    parallel to the palm in the direction ``e = cos(alpha) l + sin(alpha) d``
    (``d = distal``, ``l = n × d``, which for the human-like hand is the paper's ``y``, ulnar),
    and crosses the middle finger's line (the object's centre of mass at the middle finger,
    as in the paper) at ``s`` along ``d`` from the palm frame's origin. With the object fixed
    in the world (``obj.T_object_to_world``, its axis the local ``z``), this gives
    ``T_hand_to_world``. The optimiser moves the hand along the object (``x``) and tilts it
    about the palm normal (``alpha``); ``x = PAPER_OBJECT_POSITION[0] - s`` so that, for the
    human-like hand, ``(x, alpha)`` mean what they mean in the planar model.

Closing
    Each finger keeps its first joint (an abduction, or the thumb's CMC rotation) at
    ``q_open`` and closes its other joints in order, proximal to distal: each turns the rest
    of the finger, held at ``q_open``, towards its upper limit until a link's capsule
    (diameter ``link_thickness``) touches the cylinder, i.e. its centre segment comes within
    ``r + t/2`` of the axis, or the joint reaches its limit. Joint centres and axes come from
    Pinocchio at ``q_open``; a joint's rotation is applied to the distal chain with
    Rodrigues' formula (exact serial-chain kinematics). The thumb is closed too (the paper's
    future work); ``include_thumb`` adds its joints to the objective.

    Two ways to find the contact angle (``method="auto"``, the default, uses the first
    wherever it applies and the second for the other fingers; ``method="sampling"`` uses
    the second everywhere, as the reference):

    * closed form: a finger whose closing joints share one axis ``k`` (same sense), whose
      joint centres and tip lie in one plane normal to ``k`` and in a straight row at
      ``q_open`` (tolerance 1e-9), is exactly the paper's planar finger. Projected along the
      cylinder axis ``e`` (seed 000, Eqs. 6-7) its plane maps to the plane perpendicular to
      ``e`` with the factor ``c = |k · e|`` (``n_p · n_o``) along the finger-plane direction
      ``A`` and 1 along ``B = ±(k × e)/|k × e|`` (``A = B × k``, so a positive rotation
      about ``k`` turns ``A`` towards ``B``; for ``c = 1`` any ``B`` works and we take the
      finger's closing direction). The closed-form wrap of :mod:`graspviz.preshape`
      (``_wrap_chain``: tangent and law-of-cosines contacts, bracketed Newton for
      ``c < 1``) then gives each flexion to about 1e-12 rad, just outside the contact.
      Both hands' four fingers and the human-like thumb qualify. The Allegro thumb does not
      (at ``q_open`` it is straight along joint 13's axis, which therefore differs from
      joints 14 and 15), nor does a finger bent at ``q_open`` or one whose plane contains
      the axis (``c < 1e-9``, where the projection degenerates): those are sampled.
    * sampling (general): the contact angle is bracketed by four rounds of vectorised
      sampling, 16 angles each (resolution ``range / 15**4``, about 3e-5 rad), the reported
      angle being the last one free of contact; it can miss a graze narrower than
      ``range / 15``. About 2.2-2.6 ms per evaluation of a four-finger hand whatever the
      number of sampled fingers (numpy overhead), against about 0.1 ms in closed form.

    While optimising, only the fingers in the objective are closed (the thumb only with
    ``include_thumb``); :func:`wrap_hand_3d` and the returned ``wrap`` close them all.

Objective (Eq. 1)
    The sum over fingers (thumb optional) of the distances of their closing joints' centres
    (MCP, PIP, DIP for the human-like hand) to the axis, metres; Nelder-Mead as fminsearch
    (:func:`graspviz.preshape.nelder_mead`), ``|alpha| <= alpha_max`` by the same penalty.
"""

from __future__ import annotations

import math
import warnings
import weakref
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from graspviz.preshape import (
    _ALPHA_PENALTY,
    ALPHA_MAX,
    DEFAULT_ALPHA0,
    PAPER_OBJECT_POSITION,
    OptimumFields,
    PreshapeConvergenceWarning,
    _wrap_chain,
    nelder_mead,
)

__all__ = ["Hand3DWrap", "PreshapeResult3D", "optimize_power_grasp_3d", "wrap_hand_3d"]

_N_SAMPLES = 16
_N_ROUNDS = 4
#: Tolerance of the planarity test of a finger chain (parallel axes, in-plane, straight), m
#: and dimensionless.
_PLANAR_TOL = 1e-9
_METHODS = ("auto", "sampling")


@dataclass(frozen=True)
class _PlanarFinger:
    """A planar finger chain in the palm frame, as plain floats for the closed form."""

    pivot: tuple[float, float, float]  # first closing joint's centre, m
    axis: tuple[float, float, float]  # the shared unit joint axis k
    direction: tuple[float, float, float]  # unit direction of the straight finger at q_open
    closing: tuple[float, float, float]  # k × direction
    lengths: tuple[float, ...]  # link lengths, m
    half_thickness: tuple[float, ...]  # t / 2 per link, m
    spans: tuple[float, ...]  # q_upper - q_open per closing joint, rad


@dataclass
class _Chains:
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
    planar: list[_PlanarFinger | None]  # (F,): the closed-form data, None if not planar


def _planar_finger(points: np.ndarray, axes: np.ndarray, thickness: np.ndarray,
                   spans: np.ndarray) -> _PlanarFinger | None:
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
    return _PlanarFinger(
        pivot=tuple(points[0].tolist()), axis=tuple(k.tolist()), direction=tuple(d.tolist()),
        closing=tuple(np.cross(k, d).tolist()), lengths=tuple(lengths.tolist()),
        half_thickness=tuple((0.5 * np.asarray(thickness, dtype=float)).tolist()),
        spans=tuple(np.asarray(spans, dtype=float).tolist()),
    )


def _chains(hand, fingers: Sequence[str]) -> _Chains:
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
    return _Chains(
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
    raise ValueError(f"preshape3d supports revolute joints only, got {short}")


def _rotate(points: np.ndarray, pivot: np.ndarray, axis: np.ndarray,
            theta: np.ndarray) -> np.ndarray:
    """Rodrigues: rotate points (F, P, 3) about (pivot (F, 3), axis (F, 3)) by theta (F, S).

    Returns (F, S, P, 3).
    """
    v = points[:, None, :, :] - pivot[:, None, None, :]
    k = axis[:, None, None, :]
    c = np.cos(theta)[:, :, None, None]
    s = np.sin(theta)[:, :, None, None]
    kxv = np.cross(np.broadcast_to(k, v.shape), v)
    kdv = np.sum(k * v, axis=-1, keepdims=True)
    return pivot[:, None, None, :] + v * c + kxv * s + k * kdv * (1 - c)


def _segment_axis_gap(a: np.ndarray, b: np.ndarray, c0: np.ndarray, e: np.ndarray,
                      rad: np.ndarray) -> np.ndarray:
    """Distance of segments a→b (..., 3) to the axis line (c0, e), minus rad (...)."""
    pa = a - c0
    pb = b - c0
    pa = pa - (pa @ e)[..., None] * e
    pb = pb - (pb @ e)[..., None] * e
    dv = pb - pa
    den = np.sum(dv * dv, axis=-1)
    t = np.clip(-np.sum(pa * dv, axis=-1) / np.where(den > 0, den, 1.0), 0.0, 1.0)
    closest = pa + t[..., None] * dv
    return np.linalg.norm(closest, axis=-1) - rad


def _close_sampling(chains: _Chains, rows: Sequence[int], c0: np.ndarray, e: np.ndarray,
                    radius: float, n_samples: int = _N_SAMPLES, n_rounds: int = _N_ROUNDS
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Close fingers ``rows`` joint by joint by sampling (any chain). Returns the closing
    angles relative to q_open (R, K), rad (the last sample free of contact), and contact
    flags (R, K)."""
    rows = list(rows)
    pts = chains.points[rows].copy()
    axes_now = chains.axes[rows].copy()
    F, K = axes_now.shape[:2]
    rad = radius + 0.5 * chains.thickness[rows]  # (F, K)
    spans = chains.q_upper[rows] - chains.q_open[rows]
    thetas = np.zeros((F, K))
    contact = np.zeros((F, K), dtype=bool)
    grid = np.linspace(0.0, 1.0, n_samples)[None, :]
    rows_f = np.arange(F)
    for j in range(K):
        span = spans[:, j]  # (F,)
        lo = np.zeros(F)
        hi = span.copy()
        found = np.zeros(F, dtype=bool)
        moving = pts[:, j + 1:, :]  # points distal to joint j
        for _ in range(n_rounds):
            ts = lo[:, None] + (hi - lo)[:, None] * grid
            rot = _rotate(moving, pts[:, j, :], axes_now[:, j, :], ts)  # (F, S, P, 3)
            start = np.concatenate(
                [np.broadcast_to(pts[:, None, j:j + 1, :], rot[:, :, :1].shape), rot[:, :, :-1]],
                axis=2,
            )
            gap = _segment_axis_gap(start, rot, c0, e, rad[:, None, j:])  # (F, S, P)
            touch = np.any(gap <= 0.0, axis=2)  # (F, S)
            has = touch.any(axis=1)
            first = touch.argmax(axis=1)
            new_lo = np.where(first > 0, ts[rows_f, np.maximum(first - 1, 0)], ts[:, 0])
            new_hi = ts[rows_f, first]
            # no contact anywhere in the range: the joint goes to its limit
            lo = np.where(has, new_lo, np.where(found, lo, span))
            hi = np.where(has, new_hi, np.where(found, hi, span))
            found |= has
        theta = lo  # the last sample free of contact
        contact[:, j] = found
        thetas[:, j] = theta
        # apply the rotation to the distal points and axes
        pts[:, j + 1:, :] = _rotate(moving, pts[:, j, :], axes_now[:, j, :], theta[:, None])[:, 0]
        axes_now[:, j + 1:, :] = _rotate(axes_now[:, j + 1:, :], np.zeros((F, 3)),
                                         axes_now[:, j, :], theta[:, None])[:, 0]
    return thetas, contact


def _close_planar(pf: _PlanarFinger, c0: Sequence[float], e: Sequence[float], radius: float
                  ) -> tuple[list[float], list[int], list[float]] | None:
    """Close one planar finger in closed form (see the module notes): the flexions relative
    to q_open (K,), rad, the contact codes of :mod:`graspviz.preshape` (K,), and the distances
    of the K closing joints and the tip to the axis (K + 1,), m. None if the finger's plane
    (almost) contains the axis, where the projection degenerates."""
    kx, ky, kz = pf.axis
    ex, ey, ez = e
    c = abs(kx * ex + ky * ey + kz * ez)
    if c <= 1e-9:
        return None
    if 1.0 - c < 1e-12:  # the finger plane is perpendicular to the axis: no foreshortening
        c = 1.0
        ax, ay, az = pf.direction
        bx, by, bz = pf.closing
    else:
        bx, by, bz = ky * ez - kz * ey, kz * ex - kx * ez, kx * ey - ky * ex  # k × e
        nb = math.sqrt(bx * bx + by * by + bz * bz)
        gx, gy, gz = pf.closing
        if bx * gx + by * gy + bz * gz < 0.0:
            nb = -nb
        bx, by, bz = bx / nb, by / nb, bz / nb
        ax, ay, az = by * kz - bz * ky, bz * kx - bx * kz, bx * ky - by * kx  # B × k
    rx, ry, rz = pf.pivot[0] - c0[0], pf.pivot[1] - c0[1], pf.pivot[2] - c0[2]
    ae = ax * ex + ay * ey + az * ez
    w = (rx * ax + ry * ay + rz * az - (rx * ex + ry * ey + rz * ez) * ae) / c
    z = rx * bx + ry * by + rz * bz
    dx, dy, dz = pf.direction
    phi = math.atan2(dx * bx + dy * by + dz * bz, dx * ax + dy * ay + dz * az)
    radii = [radius + t for t in pf.half_thickness]
    _, _, angles, codes, dists = _wrap_chain(w, z, phi, c, pf.lengths, radii, pf.spans)
    return angles, codes, dists


def _close_thetas(chains: _Chains, rows: Sequence[int], c0: np.ndarray, e: np.ndarray,
                  radius: float, method: str = "auto") -> tuple[np.ndarray, np.ndarray]:
    """Closing angles relative to q_open (R, K), rad, and contact flags (R, K) of the
    fingers ``rows``: closed form where the finger is planar (``method="auto"``), sampling
    otherwise or everywhere (``method="sampling"``)."""
    rows = list(rows)
    K = chains.axes.shape[1]
    thetas = np.zeros((len(rows), K))
    contact = np.zeros((len(rows), K), dtype=bool)
    rest = []
    c0_t, e_t = c0.tolist(), e.tolist()
    for r, f in enumerate(rows):
        pf = chains.planar[f] if method == "auto" else None
        out = None if pf is None else _close_planar(pf, c0_t, e_t, radius)
        if out is None:
            rest.append(r)
            continue
        thetas[r] = out[0]
        contact[r] = [code != 0 for code in out[1]]
    if rest:
        thetas[rest], contact[rest] = _close_sampling(chains, [rows[r] for r in rest], c0, e,
                                                      radius)
    return thetas, contact


def _apply(chains: _Chains, thetas: np.ndarray, rows: Sequence[int] | None = None
           ) -> np.ndarray:
    """Joint centres and tips (R, K + 1, 3), palm frame, of the fingers ``rows`` (default
    all) closed by ``thetas`` (R, K) from q_open (Rodrigues, joint by joint)."""
    rows = list(range(len(chains.names))) if rows is None else list(rows)
    pts = chains.points[rows].copy()
    axes_now = chains.axes[rows].copy()
    F, K = axes_now.shape[:2]
    for j in range(K):
        th = thetas[:, j:j + 1]
        pts[:, j + 1:, :] = _rotate(pts[:, j + 1:, :], pts[:, j, :], axes_now[:, j, :], th)[:, 0]
        axes_now[:, j + 1:, :] = _rotate(axes_now[:, j + 1:, :], np.zeros((F, 3)),
                                         axes_now[:, j, :], th)[:, 0]
    return pts


def _objective_3d(chains: _Chains, rows: Sequence[int], c0: np.ndarray, e: np.ndarray,
                  radius: float, method: str = "auto") -> float:
    """Eq. 1: the sum of the distances of the closing joints of fingers ``rows`` to the axis,
    m (closed form where it applies, no 3-D points built)."""
    total = 0.0
    rest = []
    c0_t, e_t = c0.tolist(), e.tolist()
    for f in rows:
        pf = chains.planar[f] if method == "auto" else None
        out = None if pf is None else _close_planar(pf, c0_t, e_t, radius)
        if out is None:
            rest.append(f)
        else:
            total += math.fsum(out[2][:-1])
    if rest:
        thetas, _ = _close_sampling(chains, rest, c0, e, radius)
        rel = _apply(chains, thetas, rest)[:, :-1] - c0
        total += float(np.linalg.norm(rel - (rel @ e)[..., None] * e, axis=-1).sum())
    return total


def _close(chains: _Chains, c0: np.ndarray, e: np.ndarray, radius: float, method: str = "auto"
           ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Close every finger joint by joint. Returns the joint points (F, K + 1, 3), the
    closing angles relative to q_open (F, K), and contact flags (F, K)."""
    thetas, contact = _close_thetas(chains, range(len(chains.names)), c0, e, radius, method)
    return _apply(chains, thetas), thetas, contact


@dataclass
class Hand3DWrap:
    """A hand closed on the cylinder at one ``(x, alpha)``.

    Attributes
    ----------
    q : ndarray, shape (nq,)
        Hand configuration, rad.
    T_hand_to_world : ndarray, shape (4, 4)
        Palm frame pose.
    finger_names : list of str
        Fingers in the order of the arrays below (thumb first if closed).
    joints : ndarray, shape (F, K + 1, 3)
        Closing joint centres then the tip, world frame, m.
    joint_angles : ndarray, shape (F, K)
        Closing joint values, rad (as in ``q``).
    contact : ndarray, shape (F, K), bool
        Whether each joint stopped on contact (else at its upper limit).
    distances : ndarray, shape (F, K + 1)
        Distances of those points to the axis, m.
    link_bounds : ndarray, shape (F, K)
        ``r + t/2`` of each closing joint's link, m.
    """

    q: np.ndarray
    T_hand_to_world: np.ndarray
    finger_names: list[str]
    joints: np.ndarray
    joint_angles: np.ndarray
    contact: np.ndarray
    distances: np.ndarray
    link_bounds: np.ndarray


@dataclass
class PreshapeResult3D(OptimumFields):
    """Optimal power-grasp preshape of a 3-D hand (see :class:`Hand3DWrap`).

    ``x`` (m) and ``alpha`` (rad) as in the planar model; ``objective`` (m); ``joints``
    ``(F, K + 1, 3)`` world frame, m; ``joint_angles`` ``(F, K)`` rad; ``history`` every
    Nelder-Mead simplex over ``(x, alpha)``; ``n_evaluations``; ``converged``.
    """

    wrap: Hand3DWrap
    radius: float


def _axis_in_palm(hand, chains: _Chains, radius: float, x: float, alpha: float
                  ) -> tuple[np.ndarray, np.ndarray]:
    """A point on the axis ``c0`` (3,), m, and its unit direction ``e`` (3,), palm frame."""
    n = np.asarray(hand.palm_normal, dtype=float)
    d = np.asarray(hand.distal, dtype=float)
    lat = np.cross(n, d)
    h0 = radius + 0.5 * hand.palm_thickness
    s = PAPER_OBJECT_POSITION[0] - x
    c0 = s * d + chains.lateral_offset * lat + (chains.palm_offset + h0) * n  # palm frame
    e = math.cos(alpha) * lat + math.sin(alpha) * d
    return c0, e


def _placement(hand, chains: _Chains, obj, x: float, alpha: float):
    n = np.asarray(hand.palm_normal, dtype=float)
    c0, e = _axis_in_palm(hand, chains, obj.radius, x, alpha)
    R = np.column_stack([-n, np.cross(e, -n), e])  # object axes in the palm frame
    T_object_to_hand = np.eye(4)
    T_object_to_hand[:3, :3] = R
    T_object_to_hand[:3, 3] = c0
    T_hand_to_world = np.asarray(obj.T_object_to_world, dtype=float) @ np.linalg.inv(
        T_object_to_hand
    )
    return c0, e, T_hand_to_world


def _check_method(method: str) -> str:
    if method not in _METHODS:
        raise ValueError(f"method must be one of {', '.join(_METHODS)}, got {method!r}")
    return method


def wrap_hand_3d(hand, obj, x: float, alpha: float, method: str = "auto") -> Hand3DWrap:
    """Place ``hand`` with its palm on cylinder ``obj`` at ``(x, alpha)`` and close it.

    ``x`` m, ``alpha`` rad as in :func:`optimize_power_grasp_3d`; ``method`` ``"auto"``
    (closed form for planar fingers, sampling for the others) or ``"sampling"`` (every
    finger sampled; the reference the closed form is tested against).
    """
    _check_method(method)
    chains = _chains_cached(hand)
    c0, e, T = _placement(hand, chains, obj, x, alpha)
    pts, thetas, contact = _close(chains, c0, e, obj.radius, method)
    q = np.array(hand.q_open, dtype=float)
    q[chains.q_index.ravel()] = (chains.q_open + thetas).ravel()
    world = pts @ T[:3, :3].T + T[:3, 3]
    rel = pts - c0
    dist = np.linalg.norm(rel - (rel @ e)[..., None] * e, axis=-1)
    return Hand3DWrap(
        q=q, T_hand_to_world=T, finger_names=chains.names, joints=world,
        joint_angles=chains.q_open + thetas, contact=contact, distances=dist,
        link_bounds=obj.radius + 0.5 * chains.thickness,
    )


# Chains per hand object. Keyed by id(hand), but an entry only counts for the very object
# (a weak reference) in the very state it was built from (a fingerprint of everything
# _chains reads): ids are reused once a hand is garbage collected, and a reused id used to
# hand a new hand (e.g. the Allegro) the chains of a dead one (the human-like hand).
_CACHE: dict[int, tuple[weakref.ref, tuple, _Chains]] = {}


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


def _chains_cached(hand) -> _Chains:
    key = id(hand)
    fingerprint = _fingerprint(hand)
    entry = _CACHE.get(key)
    if entry is not None and entry[0]() is hand and entry[1] == fingerprint:
        return entry[2]
    chains = _chains(hand, list(hand.finger_names))

    def forget(ref: weakref.ref, key: int = key) -> None:
        if _CACHE.get(key, (None,))[0] is ref:
            del _CACHE[key]

    _CACHE[key] = (weakref.ref(hand, forget), fingerprint, chains)
    return chains


def optimize_power_grasp_3d(
    hand,
    obj,
    x0: Sequence[float] | np.ndarray | None = None,
    include_thumb: bool = False,
    alpha_max: float = ALPHA_MAX,
    maxiter: int | None = None,
    method: str = "auto",
) -> PreshapeResult3D:
    """Minimise Eq. 1 for a Pinocchio hand closed on a cylinder (seed 000 in 3-D).

    Parameters
    ----------
    hand : graspviz.robots.Hand
        E.g. ``load_hand("humanlike")`` or ``load_hand("allegro")``.
    obj : graspviz.objects.Cylinder
        The object (``radius`` m, ``T_object_to_world``; axis along its local z).
    x0 : array_like, shape (2,), optional
        Start ``(x [m], alpha [rad])``; default ``(0, -pi/8)`` as the planar model.
    include_thumb : bool
        Add the thumb's closing joints to the objective (it is closed either way).
    alpha_max : float
        ``|alpha|`` bound, rad, by the planar model's penalty.
    maxiter : int, optional
        Nelder-Mead iteration limit (default 400).
    method : str
        Contact search, see the module notes: ``"auto"`` (default; closed form for every
        planar finger, sampling for the others, e.g. the Allegro thumb) or ``"sampling"``
        (every finger sampled, about 15 times slower). Only the fingers in the objective
        are closed during the search (the thumb only with ``include_thumb``); the result's
        ``wrap`` closes them all.

    Returns
    -------
    PreshapeResult3D
    """
    _check_method(method)
    radius = float(getattr(obj, "radius", float("nan")))
    if not math.isfinite(radius) or radius <= 0:
        raise ValueError(f"obj.radius must be a finite value > 0 m, got {radius}")
    chains = _chains_cached(hand)
    rows = [k for k, f in enumerate(chains.names) if include_thumb or f != "thumb"]
    start = np.array([0.0, DEFAULT_ALPHA0]) if x0 is None else np.asarray(x0, dtype=float).ravel()
    if start.shape != (2,) or not np.all(np.isfinite(start)):
        raise ValueError(f"x0 must be 2 finite values (x [m], alpha [rad]), got {x0}")

    def f(v: np.ndarray) -> float:
        x, alpha = float(v[0]), float(v[1])
        excess = abs(alpha) - alpha_max
        if excess > 0:
            alpha = math.copysign(alpha_max, alpha)
        c0, e = _axis_in_palm(hand, chains, radius, x, alpha)
        value = _objective_3d(chains, rows, c0, e, radius, method)
        return value + (_ALPHA_PENALTY * excess if excess > 0 else 0.0)

    res = nelder_mead(f, start, maxiter=maxiter)
    if not res.success:
        warnings.warn(f"optimize_power_grasp_3d did not converge: {res.message}",
                      PreshapeConvergenceWarning, stacklevel=2)
    x, alpha = float(res.x[0]), float(np.clip(res.x[1], -alpha_max, alpha_max))
    wrap = wrap_hand_3d(hand, obj, x, alpha, method)
    return PreshapeResult3D(
        x=x, alpha=alpha, objective=float(wrap.distances[rows, :-1].sum()), joints=wrap.joints,
        joint_angles=wrap.joint_angles, history=res.history, n_evaluations=res.nfev,
        n_iterations=res.nit, converged=res.success, message=res.message, wrap=wrap,
        radius=radius,
    )

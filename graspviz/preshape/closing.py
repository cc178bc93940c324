"""Closing a Pinocchio hand's fingers on a cylinder, joint by joint (seed 000 in 3-D).

Given the finger chains of a hand (:mod:`graspviz.contact.chains`, palm frame, metres)
and the cylinder's axis (a point ``c0`` and a unit direction ``e``, palm frame), each
finger keeps its first joint at ``q_open`` and closes the others in order, proximal to
distal: each turns the rest of the finger, held at ``q_open``, towards its upper limit
until a link's capsule (diameter ``link_thickness``) touches the cylinder, i.e. its centre
segment comes within ``r + t/2`` of the axis, or the joint reaches its limit. A joint's
rotation is applied to the distal chain with Rodrigues' formula (exact serial-chain
kinematics). The sum of the closed joints' distances to the axis is Eq. 1
(:func:`objective_3d`). Angles are radians relative to ``q_open``.

Two ways to find the contact angle
    ``method="auto"`` (the default) uses the first wherever it applies and the second for
    the other fingers; ``method="sampling"`` uses the second everywhere, as the reference.

    * closed form, for a planar finger (:class:`graspviz.contact.chains.PlanarFinger`):
      projected along the cylinder axis ``e`` (seed 000, Eqs. 6-7) its plane maps to the
      plane perpendicular to ``e`` with the factor ``c = |k · e|`` (``n_p · n_o``) along the
      finger-plane direction ``A`` and 1 along ``B = ±(k × e)/|k × e|`` (``A = B × k``, so a
      positive rotation about ``k`` turns ``A`` towards ``B``; for ``c = 1`` any ``B`` works
      and we take the finger's closing direction). The closed-form wrap of the planar model
      (:func:`graspviz.preshape.contact.wrap_chain`: tangent and law-of-cosines contacts,
      bracketed Newton for ``c < 1``) then gives each flexion to about 1e-12 rad, just
      outside the contact. A finger whose plane (almost) contains the axis (``c < 1e-9``,
      where the projection degenerates) is sampled.
    * sampling (general, :func:`close_sampling`, the closing loop of
      :func:`graspviz.contact.closing.close_joint_by_joint`): the contact angle is bracketed
      by four rounds of vectorised sampling, 16 angles each (resolution ``range / 15**4``, about
      3e-5 rad), the reported angle being the last one free of contact; it can miss a graze
      narrower than ``range / 15``. It costs far more than the closed form
      (``benchmarks/bench_preshape.py`` times both).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from ..contact.chains import ClosingChains, PlanarFinger
from ..contact.closing import ClosingFinger, close_joint_by_joint
from ..geometry import rotate_about
from .contact import PENETRATING, wrap_chain

__all__ = ["chain_sweeps", "close_fingers", "close_sampling", "close_thetas", "closed_points",
           "objective_3d", "penetrating_at_rest"]

_N_SAMPLES = 16
_N_ROUNDS = 4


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


def close_sampling(chains: ClosingChains, rows: Sequence[int], c0: np.ndarray, e: np.ndarray,
                   radius: float, n_samples: int = _N_SAMPLES, n_rounds: int = _N_ROUNDS
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Close fingers ``rows`` joint by joint by sampling (any chain): the closing of
    :func:`graspviz.contact.closing.close_joint_by_joint` with the links' distance to the
    axis ``(c0, e)`` less ``radius`` as the clearance. Returns the closing angles relative
    to q_open (R, K), rad (the last sample free of contact), and contact flags (R, K)."""
    rows = list(rows)
    fingers = [ClosingFinger(name=chains.names[r], q_index=chains.q_index[r].tolist(),
                             points=chains.points[r].copy(), axes=chains.axes[r].copy(),
                             spans=chains.q_upper[r] - chains.q_open[r],
                             half_t=0.5 * np.asarray(chains.thickness[r], dtype=float))
               for r in rows]

    def clearance(a: np.ndarray, b: np.ndarray, half_t: np.ndarray) -> np.ndarray:
        return _segment_axis_gap(a, b, c0, e, radius + half_t)

    closed = close_joint_by_joint(fingers, clearance, n_samples, n_rounds)
    K = chains.axes.shape[1]
    if not closed:
        return np.zeros((0, K)), np.zeros((0, K), dtype=bool)
    return np.array([t for t, _ in closed]), np.array([c for _, c in closed])


def _close_planar(pf: PlanarFinger, c0: Sequence[float], e: Sequence[float], radius: float
                  ) -> tuple[list[float], list[int], list[float]] | None:
    """Close one planar finger in closed form (see the module notes): the flexions relative
    to q_open (K,), rad, the contact codes of :mod:`graspviz.preshape.contact` (K,), and the
    distances of the K closing joints and the tip to the axis (K + 1,), m. None if the
    finger's plane (almost) contains the axis, where the projection degenerates."""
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
    _, _, angles, codes, dists = wrap_chain(w, z, phi, c, pf.lengths, radii, pf.spans)
    return angles, codes, dists


def close_thetas(chains: ClosingChains, rows: Sequence[int], c0: np.ndarray, e: np.ndarray,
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
        thetas[rest], contact[rest] = close_sampling(chains, [rows[r] for r in rest], c0, e,
                                                     radius)
    return thetas, contact


def closed_points(chains: ClosingChains, thetas: np.ndarray, rows: Sequence[int] | None = None
                  ) -> np.ndarray:
    """Joint centres and tips (R, K + 1, 3), palm frame, of the fingers ``rows`` (default
    all) closed by ``thetas`` (R, K) from q_open (Rodrigues, joint by joint)."""
    rows = list(range(len(chains.names))) if rows is None else list(rows)
    pts = chains.points[rows].copy()
    axes_now = chains.axes[rows].copy()
    F, K = axes_now.shape[:2]
    for j in range(K):
        th = thetas[:, j:j + 1]
        pts[:, j + 1:, :] = rotate_about(pts[:, j + 1:, :], pts[:, j, :], axes_now[:, j, :],
                                         th)[:, 0]
        axes_now[:, j + 1:, :] = rotate_about(axes_now[:, j + 1:, :], np.zeros((F, 3)),
                                         axes_now[:, j, :], th)[:, 0]
    return pts


def penetrating_at_rest(chains: ClosingChains, rows: Sequence[int], c0: np.ndarray, e: np.ndarray,
                        radius: float) -> np.ndarray:
    """Whether each finger of ``rows`` already cuts into the cylinder at ``q_open`` (a link's
    centre segment more than 1e-9 m inside ``r + t/2``), shape (R,), bool: the placement puts
    the object through the finger, and no closing can undo that."""
    pts = chains.points[list(rows)]
    gap = _segment_axis_gap(pts[:, :-1], pts[:, 1:], c0, e,
                            radius + 0.5 * chains.thickness[list(rows)])
    return np.any(gap < -1e-9, axis=1)


def objective_3d(chains: ClosingChains, rows: Sequence[int], c0: np.ndarray, e: np.ndarray,
                 radius: float, method: str = "auto") -> float:
    """Eq. 1: the sum of the distances of the closing joints of fingers ``rows`` to the axis,
    m (closed form where it applies, no 3-D points built); ``inf`` if the placement puts
    the object through one of these fingers (:func:`penetrating_at_rest`), which no grasp
    can do."""
    total = 0.0
    rest = []
    c0_t, e_t = c0.tolist(), e.tolist()
    for f in rows:
        pf = chains.planar[f] if method == "auto" else None
        out = None if pf is None else _close_planar(pf, c0_t, e_t, radius)
        if out is None:
            rest.append(f)
        elif PENETRATING in out[1]:
            return math.inf
        else:
            total += math.fsum(out[2][:-1])
    if rest:
        if np.any(penetrating_at_rest(chains, rest, c0, e, radius)):
            return math.inf
        thetas, _ = close_sampling(chains, rest, c0, e, radius)
        rel = closed_points(chains, thetas, rest)[:, :-1] - c0
        total += float(np.linalg.norm(rel - (rel @ e)[..., None] * e, axis=-1).sum())
    return total


def close_fingers(chains: ClosingChains, c0: np.ndarray, e: np.ndarray, radius: float,
                  method: str = "auto") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Close every finger joint by joint. Returns the joint points (F, K + 1, 3), the
    closing angles relative to q_open (F, K), and contact flags (F, K)."""
    thetas, contact = close_thetas(chains, range(len(chains.names)), c0, e, radius, method)
    return closed_points(chains, thetas), thetas, contact



def chain_sweeps(points: np.ndarray, c0: np.ndarray, e: np.ndarray, normal: np.ndarray,
                 distal: np.ndarray) -> np.ndarray:
    """Angle swept around the axis by each finger, shape (F,), rad: from the palm's contact
    line (the foot of the axis on the palm, ``-normal`` from it) to the first closing joint,
    then link by link to the tip, seen along the axis ``(c0, e)`` (palm frame), positive
    from the palm towards ``distal``. Above pi/2 the fingertip is past the cylinder's side,
    as :attr:`graspviz.preshape.Wrap.sweep` for the planar model.

    ``points`` (F, K + 1, 3): closing joint centres then the tip, palm frame, m.
    """
    n = np.asarray(normal, dtype=float)
    n = n - (n @ e) * e
    n /= np.linalg.norm(n)
    b = np.asarray(distal, dtype=float)
    b = b - (b @ e) * e - (b @ n) * n
    b /= np.linalg.norm(b)
    rel = points - c0
    w, z = rel @ b, rel @ n  # (F, K + 1)
    total = np.arctan2(w[:, 0], -z[:, 0])
    cross = w[:, :-1] * z[:, 1:] - z[:, :-1] * w[:, 1:]
    dot = w[:, :-1] * w[:, 1:] + z[:, :-1] * z[:, 1:]
    return total + np.arctan2(cross, dot).sum(axis=1)

"""Many hands closed at once, each finger's joints together (a tendon-driven closing).

:func:`close_hand` closes one hand, joint by joint. Generating hundreds of demonstrations
needs many closings, so :func:`close_coupled` does them together, vectorised over trials
(kinematics from :mod:`graspviz.contact.chains`). It closes each finger's joints
*together*, at per-trial rates (``rates``, e.g. ``(1, 1.2, 0.8)`` for MCP, PIP and DIP),
as a tendon-driven finger does: all joints of a finger turn ``q_j = q_start_j + lam *
rate_j`` until one of its links, a capsule of diameter ``link_thickness`` around the
segment between joint centres (as in :func:`close_hand`), touches the object
(``signed_distance <= t / 2`` at any of ``n_link_samples`` points). The touching link and
every joint proximal to it then stop; the distal joints go on, until the distal link
touches (the finger is done) or every joint still moving has reached its upper limit. A
joint that reaches its limit stops there. With a single joint moving, a phase is
:func:`close_hand`'s closing of that joint.

The first joint of each finger (an abduction, or the thumb's CMC rotation) keeps its value,
as in :func:`close_hand`. Each phase scans ``lam`` at ``n_samples`` points for the first
contact, then refines the bracket by ``n_rounds`` steps of false position (Illinois); the
reported value is the last one free of contact, so a finger stops just outside the
surface. Metres, radians, world frame (the frame of ``T_hand_to_world`` and of the
objects' ``signed_distance``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .._checks import check_int
from ..errors import InputError
from ..geometry import rodrigues
from .chains import (
    chain_state,
    finger_chains,
    segment_clearance,
    signed_distances,
)

__all__ = ["BatchClosed", "close_coupled"]


@dataclass(frozen=True)
class BatchClosed:
    """``N`` hands closed on their objects by :func:`close_coupled` (``F`` fingers).

    Attributes
    ----------
    q : ndarray, shape (N, nq)
        Closed configurations, rad.
    finger_names : tuple of str
    fingertips : ndarray, shape (N, F, 3)
        World frame, m.
    clearance : ndarray, shape (N, F, K)
        Per link (``K = J - 1`` closing links), ``min(signed_distance - t/2)``, m.
    tip_gap : ndarray, shape (N, F)
        ``signed_distance(tip) - t_distal / 2``: the fingertip's pad from the surface, m.
    touching : ndarray, shape (N, F), bool
        The finger's smallest link clearance is at most ``tolerance``.
    at_limit : ndarray, shape (N, F, K), bool
        Closing joints that stopped at their upper limit.
    """

    q: np.ndarray
    finger_names: tuple[str, ...]
    fingertips: np.ndarray
    clearance: np.ndarray
    tip_gap: np.ndarray
    touching: np.ndarray
    at_limit: np.ndarray


def _phase_clearance(objs, base: np.ndarray, axes: np.ndarray, rate: np.ndarray,
                     watched: np.ndarray, half_t: np.ndarray, n_link: int, lam: np.ndarray
                     ) -> np.ndarray:
    """Per link clearance ``(N, F, S, K)`` after turning each finger's closing joints by
    ``lam (N, F, S) * rate (N, F, K)`` from the chain ``base (N, F, 1, K + 1, 3)`` with
    joint axes ``axes (N, F, J, 3)``; links no moving joint moves are ``inf``."""
    K = rate.shape[-1]
    ang = lam[..., None] * rate[:, :, None, :]
    c, sn = np.cos(ang), np.sin(ang)
    pts = np.repeat(base, lam.shape[-1], axis=2)
    for k in range(K - 1, -1, -1):  # distal rotation first
        pivot = base[..., k:k + 1, :]
        pts[..., k + 1:, :] = pivot + rodrigues(pts[..., k + 1:, :] - pivot,
                                                axes[:, :, None, k + 1, :], c[..., k],
                                                sn[..., k])
    cl = segment_clearance(objs, pts, half_t[:, None, :], n_link)
    return np.where(watched[:, :, None, :], cl, np.inf)


def close_coupled(hand, objects, T_hand_to_world: np.ndarray, q_start: np.ndarray,
                  rates: np.ndarray | None = None, fingers: Sequence[str] | None = None,
                  tolerance: float = 1e-3, n_samples: int = 10, n_rounds: int = 5,
                  n_link_samples: int = 6) -> BatchClosed:
    """Close the fingers of ``N`` hands on their objects, joints together (module docstring).

    Parameters
    ----------
    hand : graspviz.robots.Hand
    objects : Shape or sequence of N Shapes
        Anything with ``signed_distance(points (P, 3)) -> (P,)``, world frame; trial ``n``
        closes on ``objects[n]`` (one object is used for every trial).
    T_hand_to_world : ndarray, shape (N, 4, 4) or (4, 4)
        Palm frame poses.
    q_start : ndarray, shape (N, nq) or (nq,)
        (``N`` is the largest of the trial counts of ``objects``, ``T_hand_to_world`` and
        ``q_start``; a single one is used for every trial.)
        Preshapes to close from (inside the joint limits); joints not closed keep them.
    rates : ndarray, shape (N, F, K) or (F, K), optional
        Non-negative closing rates of each finger's ``K = J - 1`` closing joints (default
        all 1). A rate of 0 keeps that joint at ``q_start``.
    fingers : sequence of str, optional
        Names from ``hand.finger_names`` with equal numbers of joints (default: all).
    tolerance : float
        Clearance (m) up to which a finger counts as touching.
    n_samples, n_rounds, n_link_samples : int
        Sampling of each closing phase and of each link (see the module docstring).
    """
    chains = finger_chains(hand, fingers)
    n_samples = check_int("n_samples", n_samples, 2, 1000)
    n_rounds = check_int("n_rounds", n_rounds, 1, 20)
    n_link_samples = check_int("n_link_samples", n_link_samples, 2, 100)
    q0 = np.atleast_2d(np.asarray(q_start, dtype=float))
    if q0.ndim != 2 or q0.shape[1] != hand.nq or not np.all(np.isfinite(q0)):
        raise InputError(f"q_start must be finite with shape (N, {hand.nq}), got "
                         f"{np.shape(q_start)}", "q_start", np.shape(q_start))
    T = np.asarray(T_hand_to_world, dtype=float)
    single = hasattr(objects, "signed_distance")
    N = max(len(q0), len(T) if T.ndim == 3 else 1, 1 if single else len(objects))
    if len(q0) == 1:
        q0 = np.repeat(q0, N, axis=0)
    T = np.broadcast_to(T, (N, 4, 4)) if T.shape == (4, 4) else T
    if T.shape != (N, 4, 4) or not np.all(np.isfinite(T)):
        raise InputError(f"T_hand_to_world must have shape ({N}, 4, 4) or (4, 4), got "
                         f"{np.shape(T_hand_to_world)}", "T_hand_to_world",
                         np.shape(T_hand_to_world))
    if len(q0) != N:
        raise InputError(f"q_start must have 1 or {N} rows, got {len(q0)}", "q_start",
                         np.shape(q_start))
    objs = [objects] * N if single else list(objects)
    if len(objs) != N:
        raise InputError(f"objects must be one shape or {N} shapes (one per trial), got "
                         f"{len(objs)}", "objects", len(objs))
    F, K = len(chains.names), chains.n_closing
    r = np.ones((N, F, K)) if rates is None else np.broadcast_to(
        np.asarray(rates, dtype=float), (N, F, K)).copy()
    if np.any(r < 0) or not np.all(np.isfinite(r)):
        raise InputError("rates must be finite and non-negative", "rates", rates)
    qf = q0[:, chains.q_index].copy()                    # (N, F, J)
    upper = np.broadcast_to(chains.upper, (N, F, K + 1))[..., 1:]
    half_t = 0.5 * chains.thickness                      # (F, K)
    active = (r > 0) & (qf[..., 1:] < upper)
    done = np.zeros((N, F), dtype=bool)
    grid = np.linspace(0.0, 1.0, n_samples)
    link = np.arange(K)
    for _ in range(K + 1):
        moving = active & ~done[..., None]
        if not moving.any():
            break
        rate = r * moving
        with np.errstate(divide="ignore", invalid="ignore"):
            room = np.where(moving, (upper - qf[..., 1:]) / rate, np.inf)
        lam_max = np.where(moving.any(-1), room.min(-1), 0.0)  # (N, F)
        first_moving = np.where(moving.any(-1), moving.argmax(-1), K)
        watched = link >= first_moving[..., None]          # links the moving joints move
        centres, axes = chain_state(chains, qf, T[:, None])  # world, at the current q
        base = centres[:, :, None, 1:, :]                 # (N, F, 1, K + 1, 3)

        def clearance(lam: np.ndarray, rate=rate, base=base, axes=axes, watched=watched
                      ) -> np.ndarray:
            return _phase_clearance(objs, base, axes, rate, watched, half_t, n_link_samples, lam)

        # scan the range for the first contact
        ts = lam_max[..., None] * grid                             # (N, F, S)
        cl = clearance(ts)
        touch = (cl <= 0.0).any(-1)
        found = touch.any(-1) & moving.any(-1)
        first = touch.argmax(-1)
        lo = np.where(found, np.take_along_axis(ts, np.clip(first - 1, 0, None)[..., None],
                                                -1)[..., 0], lam_max)
        hi = np.where(found, np.take_along_axis(ts, first[..., None], -1)[..., 0], lam_max)
        g_lo = np.take_along_axis(cl.min(-1), np.clip(first - 1, 0, None)[..., None], -1)[..., 0]
        cl_hi = np.take_along_axis(cl, first[..., None, None], 2)[:, :, 0]     # (N, F, K)
        g_hi = cl_hi.min(-1)
        refine = found & (first > 0)
        side = np.zeros((N, F), dtype=int)
        for _ in range(n_rounds):  # false position (Illinois) on the bracket
            if not refine.any():
                break
            with np.errstate(invalid="ignore", divide="ignore"):
                w = np.where(refine, g_lo / np.where(refine, g_lo - g_hi, 1.0), 0.5)
            lam = lo + (hi - lo) * np.clip(w, 0.02, 0.98)
            c_new = clearance(lam[..., None])[:, :, 0]                          # (N, F, K)
            g = c_new.min(-1)
            inside = refine & (g <= 0.0)
            outside = refine & (g > 0.0)
            hi, g_hi = np.where(inside, lam, hi), np.where(inside, g, g_hi)
            cl_hi = np.where(inside[..., None], c_new, cl_hi)
            lo, g_lo = np.where(outside, lam, lo), np.where(outside, g, g_lo)
            g_lo = np.where(inside & (side == 1), 0.5 * g_lo, g_lo)
            g_hi = np.where(outside & (side == -1), 0.5 * g_hi, g_hi)
            side = np.where(inside, 1, np.where(outside, -1, side))
        hit_link = np.where(found, np.where(cl_hi <= 0.0, link, -1).max(-1), -1)
        qf[..., 1:] += lo[..., None] * rate
        qf[..., 1:] = np.minimum(qf[..., 1:], upper)
        stop = np.where(found[..., None], link <= hit_link[..., None],
                        qf[..., 1:] >= upper - 1e-12)
        active &= ~stop
        done |= found & (hit_link == K - 1)
    q = q0.copy()
    q[:, chains.q_index[:, 1:]] = qf[..., 1:]
    pts = chain_state(chains, qf, T[:, None])[0][..., 1:, :]            # (N, F, K+1, 3)
    cl = segment_clearance(objs, pts, half_t, n_link_samples)
    tips = pts[..., -1, :]
    tip_gap = signed_distances(objs, tips) - half_t[:, -1]
    return BatchClosed(q=q, finger_names=chains.names, fingertips=tips, clearance=cl,
                       tip_gap=tip_gap, touching=cl.min(-1) <= tolerance,
                       at_limit=qf[..., 1:] >= upper - 1e-12)



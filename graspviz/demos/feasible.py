"""Is a synthetic grasp one the human-like hand could really perform? (the generator's checks)

:func:`grasp_faults` counts, per trial, what is wrong with a final posture on its object,
from the hand's forward kinematics and the object's signed distance alone:

* a fingertip that should rest on the object (:data:`graspviz.demos.CONTACT_FINGERS`)
  whose pad (the tip frame, on the distal link's centre line, less half the link's
  thickness) is more than :data:`PAD_TOLERANCE` from the surface; for a lateral grasp,
  also the index finger, which holds the object with the side of its phalanges;
* a link (the capsules of :func:`graspviz.contact.close_hand`) deeper than
  :data:`DEPTH_TOLERANCE` inside the object: its depth is the smallest clearance along
  the link's centre line (:func:`link_depth`: :data:`LINK_SAMPLES` samples, then two
  finer searches round the deepest, so a link that lies across an edge, the rim of a
  mug, is caught between two samples that both clear it);
* the palm's face (:func:`palm_points`) deeper than :data:`DEPTH_TOLERANCE` inside the
  object;
* two fingers' links overlapping by more than :data:`DEPTH_TOLERANCE`;
* a joint within :data:`graspviz.demos.candidates.LIMIT_MARGIN` (1 degree) of a limit.

:func:`graspviz.demos.synthetic_demonstrations` draws a trial again when its grasp has a
fault. Metres, radians.
"""

from __future__ import annotations

import numpy as np

from ..contact.chains import (
    chain_points,
    finger_chains,
    finger_overlap,
    link_clearance,
    signed_distances,
)
from .candidates import near_limit
from .postures import CONTACT_FINGERS, contact_fingers

__all__ = ["DEPTH_TOLERANCE", "LINK_SAMPLES", "PAD_TOLERANCE", "grasp_faults", "link_depth",
           "palm_points"]

#: How far (m) a resting pad may be from the surface.
PAD_TOLERANCE = 1.0e-3
#: How deep (m) a link may press into the object or into another finger (soft tissue).
DEPTH_TOLERANCE = 0.5e-3
#: Samples along each link's centre line of the coarse search of :func:`link_depth`.
LINK_SAMPLES = 25
#: Samples of each of the two finer searches round the coarse minimum.
_REFINE = 9


def link_depth(hand, objects: list, q: np.ndarray, T_hand_to_world: np.ndarray
               ) -> np.ndarray:
    """Per link, ``min(signed_distance - t/2)`` along its centre line (m), ``(N, F, K)``.

    ``q (N, nq)`` rad, ``T_hand_to_world (N, 4, 4)``, ``objects`` the ``N`` shapes in the
    world frame; the links are :func:`graspviz.contact.chains.link_clearance`'s capsules.
    The centre line is sampled at :data:`LINK_SAMPLES` points, then twice at
    :data:`_REFINE` points over the two sample spacings round the deepest sample so far
    (a spacing of 1/384 of the link at the end: 0.1 mm on the thumb's 39 mm
    metacarpal). Negative: the link is inside the object.
    """
    chains = finger_chains(hand)
    q = np.atleast_2d(np.asarray(q, dtype=float))
    pts = chain_points(chains, q[:, chains.q_index], np.asarray(T_hand_to_world)[:, None])
    a, b = pts[..., :-1, :], pts[..., 1:, :]                      # (N, F, K, 3)

    def clearance(u: np.ndarray) -> np.ndarray:                  # u (N, F, K, S)
        return signed_distances(objects, a[..., None, :] + (b - a)[..., None, :]
                                * u[..., None])

    u = np.broadcast_to(np.linspace(0.0, 1.0, LINK_SAMPLES), a.shape[:-1] + (LINK_SAMPLES,))
    d = clearance(u)
    best_u = np.take_along_axis(u, d.argmin(-1)[..., None], -1)
    best = d.min(-1)
    step = 1.0 / (LINK_SAMPLES - 1)
    for _ in range(2):
        u = np.clip(best_u + np.linspace(-step, step, _REFINE), 0.0, 1.0)
        d = clearance(u)
        k = d.argmin(-1)[..., None]
        better = np.take_along_axis(d, k, -1)[..., 0] < best
        best = np.where(better, np.take_along_axis(d, k, -1)[..., 0], best)
        best_u = np.where(better[..., None], np.take_along_axis(u, k, -1), best_u)
        step = 2.0 * step / (_REFINE - 1)
    return best - 0.5 * chains.thickness


def palm_points(hand, T_hand_to_world: np.ndarray, n: int = 16) -> np.ndarray:
    """Points ``(..., n * n, 3)`` (world, m) on the palm's face (``z = -palm_thickness / 2``
    of the palm frame, ``x`` 0 to 75 mm, ``y`` -49 to 35.5 mm) of palm poses
    ``T_hand_to_world (..., 4, 4)``."""
    gx, gy = np.meshgrid(np.linspace(0.0, 0.075, n), np.linspace(-0.049, 0.0355, n))
    p = np.column_stack([gx.ravel(), gy.ravel(),
                         np.full(gx.size, -0.5 * hand.palm_thickness)])
    T = np.asarray(T_hand_to_world, dtype=float)
    return np.einsum("...ij,kj->...ki", T[..., :3, :3], p) + T[..., None, :3, 3]


def grasp_faults(hand, grasp_type: str, q: np.ndarray, T_object_in_palm: np.ndarray,
                 objects: list, detail: bool = False, object_names: list[str] | None = None):
    """Number of faults (module docstring) of each of ``N`` grasps, ``(N,)`` int.

    ``q (N, nq)`` radians, ``T_object_in_palm (N, 4, 4)``, ``objects`` the ``N`` shapes in
    their own frames, ``object_names`` their prop names (the pads that must rest on an object
    are :func:`graspviz.demos.postures.contact_fingers` of it; default: the type's).
    With ``detail``, a dict of the faults by kind ``{kind: (N,) bool}``.
    """
    T = np.linalg.inv(T_object_in_palm)                     # the palm in the object frame
    chains = finger_chains(hand)
    names = list(chains.names)
    clearance = link_clearance(hand, objects, q, T)         # (N, F, K)
    tips = chain_points(chains, q[:, chains.q_index], T[:, None])[:, :, -1]   # (N, F, 3)
    pad = np.array([objects[n].signed_distance(tips[n]) for n in range(len(q))]) \
        - 0.5 * chains.thickness[:, -1]
    kinds: dict[str, np.ndarray] = {}
    resting = np.array([[f in (contact_fingers(grasp_type, nm) if nm else ())
                         for f in names] for nm in (object_names or [None] * len(q))])
    for f in CONTACT_FINGERS[grasp_type]:
        kinds[f"{f} pad off the object"] = (np.abs(pad[:, names.index(f)]) > PAD_TOLERANCE) \
            & (resting[:, names.index(f)] if object_names else True)
    if grasp_type == "lateral":
        kinds["index side off the object"] = np.abs(
            clearance[:, names.index("index")].min(-1)) > PAD_TOLERANCE
    kinds["a link inside the object"] = link_depth(hand, objects, q, T).min(axis=(1, 2)) \
        < -DEPTH_TOLERANCE
    kinds["the palm inside the object"] = signed_distances(
        objects, palm_points(hand, T)).min(-1) < -DEPTH_TOLERANCE
    for k, f in enumerate(names[:-1]):
        kinds[f"{f} overlaps another finger"] = finger_overlap(
            hand, q, T, f, names[k + 1:]) < -DEPTH_TOLERANCE
    idx = chains.q_index.reshape(-1)
    kinds["a joint at a limit"] = near_limit(
        hand, q, np.broadcast_to(idx, (len(q), len(idx)))).any(-1)
    if detail:
        return kinds
    return np.sum(list(kinds.values()), axis=0).astype(int)

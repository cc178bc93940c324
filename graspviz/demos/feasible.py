"""Is a synthetic grasp one the human-like hand could really perform? (the generator's checks)

:func:`grasp_faults` counts, per trial, what is wrong with a final posture on its object,
from the hand's forward kinematics and the object's signed distance alone:

* a fingertip that should rest on the object (:data:`graspviz.demos.CONTACT_FINGERS`)
  whose pad (the tip frame, on the distal link's centre line, less half the link's
  thickness) is more than :data:`PAD_TOLERANCE` from the surface; for a lateral grasp,
  also the index finger, which holds the object with the side of its phalanges;
* a link (the capsules of :func:`graspviz.contact.close_hand`) deeper than
  :data:`DEPTH_TOLERANCE` inside the object;
* two fingers' links overlapping by more than :data:`DEPTH_TOLERANCE`;
* a joint within :data:`graspviz.demos.candidates.LIMIT_MARGIN` (1 degree) of a limit.

:func:`graspviz.demos.synthetic_demonstrations` draws a trial again when its grasp has a
fault. Metres, radians.
"""

from __future__ import annotations

import numpy as np

from ..contact.chains import chain_points, finger_chains, finger_overlap, link_clearance
from .candidates import near_limit
from .postures import CONTACT_FINGERS

__all__ = ["DEPTH_TOLERANCE", "PAD_TOLERANCE", "grasp_faults"]

#: How far (m) a resting pad may be from the surface.
PAD_TOLERANCE = 1.0e-3
#: How deep (m) a link may press into the object or into another finger (soft tissue).
DEPTH_TOLERANCE = 0.5e-3


def grasp_faults(hand, grasp_type: str, q: np.ndarray, T_object_in_palm: np.ndarray,
                 objects: list, detail: bool = False):
    """Number of faults (module docstring) of each of ``N`` grasps, ``(N,)`` int.

    ``q (N, nq)`` radians, ``T_object_in_palm (N, 4, 4)``, ``objects`` the ``N`` shapes in
    their own frames. With ``detail``, a dict of the faults by kind ``{kind: (N,) bool}``.
    """
    T = np.linalg.inv(T_object_in_palm)                     # the palm in the object frame
    chains = finger_chains(hand)
    names = list(chains.names)
    clearance = link_clearance(hand, objects, q, T)         # (N, F, K)
    tips = chain_points(chains, q[:, chains.q_index], T[:, None])[:, :, -1]   # (N, F, 3)
    pad = np.array([objects[n].signed_distance(tips[n]) for n in range(len(q))]) \
        - 0.5 * chains.thickness[:, -1]
    kinds: dict[str, np.ndarray] = {}
    for f in CONTACT_FINGERS[grasp_type]:
        kinds[f"{f} pad off the object"] = np.abs(pad[:, names.index(f)]) > PAD_TOLERANCE
    if grasp_type == "lateral":
        kinds["index side off the object"] = np.abs(
            clearance[:, names.index("index")].min(-1)) > PAD_TOLERANCE
    kinds["a link inside the object"] = clearance.min(axis=(1, 2)) < -DEPTH_TOLERANCE
    for k, f in enumerate(names[:-1]):
        kinds[f"{f} overlaps another finger"] = finger_overlap(
            hand, q, T, f, names[k + 1:]) < -DEPTH_TOLERANCE
    idx = chains.q_index.reshape(-1)
    kinds["a joint at a limit"] = near_limit(
        hand, q, np.broadcast_to(idx, (len(q), len(idx)))).any(-1)
    if detail:
        return kinds
    return np.sum(list(kinds.values()), axis=0).astype(int)

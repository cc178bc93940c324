"""What the grasp planner needs to know about a hand: its axes, preshape, grasp centre and a
sphere model for collision tests (seed 002, Sec. III-A).

* **Axes** in the palm frame: ``palm_normal`` ``n`` (out of the palm, where fingers close),
  ``distal`` (wrist to fingertips) and ``lateral = n x distal`` (across the fingers, index to
  little on a right hand): the axis the fingers wrap around when they close, the paper's
  "hand orientation" (the magenta segments of its Figure 3).
* **Preshape** ``q_start``: the paper's "parallel preshape", fingers extended and the thumb
  opposed (the hand's ``q_open``; the Psyonic thumb is turned to ``-1.5 rad`` at its base
  to oppose the fingers).
* **Grasp centre**: the mean of the proximal phalanges' midpoints of the fingers other than
  the thumb, at the preshape (palm frame, m); the planner puts it on the approach ray.
* **Collision spheres** at the preshape (palm frame): the links as capsules of the hands'
  ``link_thickness`` sampled every few millimetres, and the palm as a grid of spheres of
  half its thickness over ``PALM_LENGTH`` behind the finger bases.
* **Closing**: :func:`graspviz.contact.close_hand` keeps each finger's first joint (an
  abduction on the human-like and Allegro hands). The Psyonic fingers' first joint is
  their MCP flexion (its axis is the lateral axis), so for them the planner hands
  ``close_hand`` a view of the hand whose non-thumb fingers list that joint twice: it then
  closes the MCP and the PIP, in that order. Nothing else of the hand changes.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..geometry import cross

__all__ = ["PALM_LENGTH", "PRESHAPES", "THUMB_OPENINGS", "HandGeometry", "hand_geometry",
           "thumb_clearance"]

#: Length of the palm behind the finger bases that collision spheres cover, m.
PALM_LENGTH = 0.07
#: Preshape joint values that differ from ``q_open``, per hand name (rad).
PRESHAPES: dict[str, dict[str, float]] = {"psyonic": {"Right_thumb_q1": -1.5}}
#: Thumb base rotations the planner may open the thumb to when the opposed preshape would
#: collide, most opposed first (rad), per hand name: ``(joint, values)``.
THUMB_OPENINGS: dict[str, tuple[str, tuple[float, ...]]] = {
    "psyonic": ("Right_thumb_q1", (-1.5, -1.2, -0.9, -0.6)),
}
#: Spacing of collision spheres along links, m.
SPHERE_SPACING = 0.006


#: Thumb chains a :class:`HandGeometry` keeps (the planner uses a handful of openings).
MAX_THUMB_CHAINS = 64


@dataclass(frozen=True)
class HandGeometry:
    """A hand as the grasp planner sees it (see the module docstring).

    Attributes
    ----------
    hand : graspviz.robots.Hand
    closing : graspviz.robots.Hand
        What :func:`graspviz.contact.close_hand` is given (``hand`` or its closing view).
    q_start : ndarray, shape (nq,)
        The preshape, rad.
    normal, distal, lateral : ndarray, shape (3,)
        Unit axes in the palm frame.
    grasp_centre : ndarray, shape (3,)
        Palm frame, m.
    spheres : ndarray, shape (P, 3)
        Collision sphere centres at the preshape, palm frame, m.
    radii : ndarray, shape (P,)
        Their radii, m.
    is_thumb : ndarray of bool, shape (P,)
        The spheres of the thumb.
    thumb_options : tuple of ndarray
        Preshapes to try, most opposed thumb first (``q_start`` first; see
        :data:`THUMB_OPENINGS`).
    """

    hand: object
    closing: object
    q_start: np.ndarray
    normal: np.ndarray
    distal: np.ndarray
    lateral: np.ndarray
    grasp_centre: np.ndarray
    spheres: np.ndarray
    radii: np.ndarray
    is_thumb: np.ndarray
    thumb_options: tuple = ()
    #: The thumb's joint centres then tip ``(k + 1, 3)`` in the palm frame, per preshape
    #: (``q.tobytes()``): the planner asks for the same few thumb openings at every pose.
    _thumb_chains: dict = dataclasses.field(default_factory=dict, repr=False, compare=False)

    def thumb_chain(self, q: np.ndarray) -> np.ndarray:
        """The thumb's joint centres then its tip at ``q``, ``(k + 1, 3)``, palm frame, m."""
        key = np.asarray(q, dtype=float).tobytes()
        if key not in self._thumb_chains:
            if len(self._thumb_chains) >= MAX_THUMB_CHAINS:  # bounded for any caller
                self._thumb_chains.clear()
            self._thumb_chains[key] = self.hand.joint_centres(q)["thumb"]
        return self._thumb_chains[key]

    @property
    def finger_names(self) -> tuple[str, ...]:
        """The hand's fingers, thumb first."""
        return tuple(self.hand.finger_names)

    def rotation(self, approach: np.ndarray, orientation: np.ndarray) -> np.ndarray:
        """``R_palm_to_object (3, 3)`` putting ``normal`` along ``approach`` and ``lateral``
        along ``orientation`` (both unit, orthogonal, object frame)."""
        d = np.asarray(approach, dtype=float)
        o = np.asarray(orientation, dtype=float)
        palm = np.column_stack([self.normal, self.distal, self.lateral])
        target = np.column_stack([d, cross(o, d), o])
        return target @ palm.T


def _first_joint_flexes(hand, q: np.ndarray, finger: str, lateral: np.ndarray) -> bool:
    model = hand.model
    data = model.createData()
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    R_palm = data.oMf[model.getFrameId(hand.palm_frame)].rotation
    jid = model.getJointId(hand.finger_joints[finger][0])
    axis = R_palm.T @ data.J[3:, model.idx_vs[jid]]
    return abs(float(axis @ lateral)) > 0.7 * float(np.linalg.norm(axis))


def _capsule_spheres(points: np.ndarray, thickness: list[float]) -> tuple[list, list]:
    centres, radii = [], []
    for k in range(len(points) - 1):
        a, b = points[k], points[k + 1]
        n = max(int(np.ceil(np.linalg.norm(b - a) / SPHERE_SPACING)), 1)
        for u in np.linspace(0.0, 1.0, n + 1):
            centres.append(a + (b - a) * u)
            radii.append(thickness[min(k, len(thickness) - 1)] / 2)
    return centres, radii


def _geometry(hand) -> HandGeometry:
    n = np.asarray(hand.palm_normal, dtype=float)
    distal = np.asarray(hand.distal, dtype=float)
    lateral = np.cross(n, distal)
    q = hand.q_open.copy()
    for joint, value in PRESHAPES.get(hand.name, {}).items():
        q[hand.q_index(joint)] = value
    joints, thickness = dict(hand.finger_joints), dict(hand.link_thickness)
    changed = False
    for finger in hand.finger_names:
        if finger == "thumb" or not _first_joint_flexes(hand, q, finger, lateral):
            continue
        joints[finger] = [joints[finger][0], *joints[finger]]
        thickness[finger] = [thickness[finger][0], *thickness[finger]]
        changed = True
    closing = dataclasses.replace(hand, finger_joints=joints, link_thickness=thickness) \
        if changed else hand
    chains = hand.joint_centres(q)
    mids = [0.5 * (chains[f][0] + chains[f][1]) for f in hand.finger_names if f != "thumb"]
    centre = np.mean(mids, axis=0)
    spheres, radii, thumb = [], [], []
    for finger in hand.finger_names:
        t = list(hand.link_thickness[finger])
        c, r = _capsule_spheres(chains[finger], t[-(len(chains[finger]) - 1):] or t)
        spheres += c
        radii += r
        thumb += [finger == "thumb"] * len(c)
    bases = np.array([chains[f][0] for f in hand.finger_names if f != "thumb"])
    lat = bases @ lateral
    front = float(np.mean(bases @ distal))
    for a in np.arange(lat.min(), lat.max() + 1e-9, SPHERE_SPACING):
        for b in np.arange(front - PALM_LENGTH, front + 1e-9, SPHERE_SPACING):
            spheres.append(a * lateral + b * distal)
            radii.append(hand.palm_thickness / 2)
            thumb.append(False)
    options = [q]
    if hand.name in THUMB_OPENINGS:
        joint, values = THUMB_OPENINGS[hand.name]
        for v in values:
            qv = q.copy()
            qv[hand.q_index(joint)] = v
            if not np.allclose(qv, q):
                options.append(qv)
    return HandGeometry(hand, closing, q, n, distal, lateral, centre, np.array(spheres),
                        np.array(radii), np.array(thumb), tuple(options))


def thumb_clearance(geom: HandGeometry, obj, q: np.ndarray, T_hand_to_object: np.ndarray
                    ) -> float:
    """Smallest ``signed_distance - t / 2`` (m) over the thumb's links at ``q``, the hand at
    ``T_hand_to_object`` (``obj`` in its own frame)."""
    hand = geom.hand
    T = np.asarray(T_hand_to_object, dtype=float)
    chain = geom.thumb_chain(q) @ T[:3, :3].T + T[:3, 3]
    thickness = np.asarray(list(hand.link_thickness["thumb"])[-(len(chain) - 1):])
    u = np.linspace(0.0, 1.0, 8)[:, None]
    # every link's 8 points in one distance call: (links, 8)
    pts = chain[:-1, None, :] + (chain[1:] - chain[:-1])[:, None, :] * u
    d = obj.signed_distance(pts.reshape(-1, 3)).reshape(len(chain) - 1, len(u))
    return float(np.min(d.min(axis=1) - thickness / 2))


_CACHE: dict[int, tuple[object, HandGeometry]] = {}


def hand_geometry(hand) -> HandGeometry:
    """The planner's view of ``hand`` (cached per hand object)."""
    hit = _CACHE.get(id(hand))
    if hit is None or hit[0] is not hand:
        hit = (hand, _geometry(hand))
        _CACHE[id(hand)] = hit
    return hit[1]

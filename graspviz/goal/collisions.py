"""Collisions of the robot hand in goal estimation: a penalty and its Jacobian (seed 001 D).

Seed 001's Eq. 8 puts fingertips on contacts and knows nothing of the hand's volume.
graspviz's choice, used when :func:`graspviz.goal.estimate_goal` is given the object
(``obstacle=``): a **penalty** (not a constraint) added to Eq. 8's residual, one row per
sample point of the hand's links, so that the same damped least squares minimises

    sum_i c_i |phi_i(y) - x_i|^2  +  c_pen * sum_j depth_j(y)^2

Each link is a **capsule**: the segment between consecutive joint centres
(:meth:`graspviz.robots.Hand.joint_centres`) with the hand's ``link_thickness`` as its
diameter (19.6 mm for every Allegro link), sampled at :data:`LINK_SAMPLES` points.
``depth_j`` is

* against the object: ``max(0, t/2 - sdf(p_j))`` (the object's signed distance, metres),
  for every link, the fingertips' included;
* between fingers: ``max(0, t_a/2 + t_b/2 - |p_a - p_b|)`` for sample points of two
  different fingers.

Since a capsule's end lies half its thickness beyond the fingertip frame, a fingertip
frame *on* a contact is a pad half a link deep in the object. With an obstacle the
fingertips are therefore aimed at ``x_C + (t/2) n``, half a link out along the object's
outward normal ``n`` at the contact, where the pad touches the contact
(:func:`pad_targets`), and :func:`penetration` measures the deepest point afterwards.
The penalty rows' Jacobian is analytic (:class:`HandCollisions`). Metres, radians.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["DEFAULT_COLLISION_PRECISION", "DEFAULT_PENETRATION_LIMIT", "ESCALATION",
           "FINE_SAMPLES", "LINK_SAMPLES", "MAX_ESCALATIONS", "HandCollisions", "pad_targets",
           "penetration"]

#: Points per link capsule.
LINK_SAMPLES = 5
#: Precision of a penetration depth, 1/m^2: (1 mm)^-2, 100 times a fingertip's default.
DEFAULT_COLLISION_PRECISION = 1e6
#: A goal estimation whose every start ends with a link deeper than this (m) inside the
#: object or another finger (:func:`penetration`) is run again from all its starts with
#: the penalty's precision :data:`ESCALATION` times higher, at most
#: :data:`MAX_ESCALATIONS` times (graspviz's choice: a penalty is not a constraint, and
#: some fits settle in a minimum with a link several millimetres deep).
DEFAULT_PENETRATION_LIMIT = 1e-3
ESCALATION = 10.0
MAX_ESCALATIONS = 2
#: Points per link of :func:`penetration`.
FINE_SAMPLES = 25


def _normals(obj: Any, p: np.ndarray, h: float = 1e-6) -> np.ndarray:
    """Outward unit normals ``(P, 3)``: central differences of the signed distance."""
    steps = np.concatenate([h * np.eye(3), -h * np.eye(3)])         # (6, 3)
    d = obj.signed_distance((p[None] + steps[:, None]).reshape(-1, 3)).reshape(6, len(p))
    g = ((d[:3] - d[3:]) / (2 * h)).T
    return g / np.maximum(np.linalg.norm(g, axis=1, keepdims=True), 1e-12)


def pad_targets(hand: Any, obstacle: Any, contacts: np.ndarray, fingers) -> np.ndarray:
    """Fingertip-frame targets ``(F, 3)`` (m): each contact moved half its finger's distal
    link thickness out along the obstacle's outward normal there."""
    half = np.array([0.5 * hand.link_thickness[f][-1] for f in fingers])
    return contacts + half[:, None] * _normals(obstacle, contacts)


def _capsules(hand: Any, q: np.ndarray, T: np.ndarray, n: int
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Sample points ``(P, 3)`` of every link (world), their radii ``(P,)`` and finger
    index ``(P,)``."""
    centres = hand.joint_centres(q, T)
    u = np.linspace(0.0, 1.0, n)[:, None]
    pts, rad, who = [], [], []
    for k, f in enumerate(hand.finger_names):
        c = centres[f]
        th = hand.link_thickness[f][-(len(c) - 1):]
        for a, b, t in zip(c[:-1], c[1:], th, strict=True):
            pts.append(a + (b - a) * u)
            rad.append(np.full(n, 0.5 * t))
            who.append(np.full(n, k))
    return np.vstack(pts), np.concatenate(rad), np.concatenate(who)


def penetration(hand: Any, q: np.ndarray, T_hand_to_world: np.ndarray, obstacle: Any = None,
                n: int = FINE_SAMPLES) -> dict[str, float]:
    """The deepest penetration (m, 0 if none) of the hand's link capsules into
    ``obstacle`` (``"object"``) and into each other (``"fingers"``), capsules sampled at
    ``n`` points per link."""
    p, r, who = _capsules(hand, np.asarray(q, dtype=float), np.asarray(T_hand_to_world), n)
    out = {"object": 0.0, "fingers": 0.0}
    if obstacle is not None:
        out["object"] = float(max(0.0, np.max(r - obstacle.signed_distance(p))))
    d = np.linalg.norm(p[:, None] - p[None], axis=-1) - r[:, None] - r[None]
    other = who[:, None] != who[None]
    out["fingers"] = float(max(0.0, -np.min(np.where(other, d, np.inf))))
    return out


@dataclass
class HandCollisions:
    """The penalty rows of the module docstring for a :class:`LatentHand` ``lh``.

    ``obstacle``: the object (world frame) or ``None`` (fingers only); ``n`` points per
    link; ``fingers``: also penalise fingers inside each other. The sample points are
    fixed mixtures of the joint centres, so their Jacobian is the same mixture of the
    joint centres' frame Jacobians (as for the fingertips, :mod:`graspviz.goal.kinematics`).
    """

    lh: Any
    obstacle: Any = None
    n: int = LINK_SAMPLES
    fingers: bool = True

    def __post_init__(self) -> None:
        from .kinematics import LatentHand

        hand = self.lh.hand
        model = hand.model
        ids, rows, rad, who = [], [], [], []
        u = np.linspace(0.0, 1.0, self.n)
        for k, (f, tip) in enumerate(zip(hand.finger_names, hand.fingertip_frames,
                                         strict=True)):
            frames = list(hand.finger_joints[f]) + [tip]
            pts = hand.frame_positions(hand.q_open, frames)
            keep = [0] + [j for j in range(1, len(pts))
                          if np.linalg.norm(pts[j] - pts[j - 1]) > 1e-9]
            first = len(ids)
            ids += [model.getFrameId(frames[j]) for j in keep]
            th = hand.link_thickness[f][-(len(keep) - 1):]
            for s_, t in enumerate(th):
                for x in u:
                    rows.append((first + s_, first + s_ + 1, x))
                    rad.append(0.5 * t)
                    who.append(k)
        self._centres = LatentHand(hand, self.lh.space, self.lh.tips)
        self._centres._frame_ids = ids
        self._centres.tips = tuple(range(len(ids)))   # its "tips" are the joint centres
        M = np.zeros((len(rows), len(ids)))
        for r, (a, b, x) in enumerate(rows):
            M[r, a] += 1.0 - x
            M[r, b] += x
        self._M = M
        self._r = np.array(rad)
        who = np.array(who)
        self._pairs = np.nonzero(who[:, None] < who[None])

    def _points(self, y: np.ndarray, jacobian: bool):
        if not jacobian:
            return self._M @ self._centres.fingertips(y), None
        c, J = self._centres.fingertips_and_jacobian(y)
        Jc = J.reshape(len(c), 3, -1)
        return self._M @ c, np.einsum("pc,cin->pin", self._M, Jc)

    def depths(self, y: np.ndarray) -> np.ndarray:
        """Penetration depths ``(m,)`` metres at ``y`` (0 where clear)."""
        return self.residual_and_jacobian(y, jacobian=False)[0]

    def residual_and_jacobian(self, y: np.ndarray, jacobian: bool = True
                              ) -> tuple[np.ndarray, np.ndarray | None]:
        """Depths ``(m,)`` and their Jacobian ``(m, 6 + k)`` for the step of
        :meth:`LatentHand.integrate` (the depth's gradient, the object's outward normal or
        the unit vector between two points, times the points' Jacobian)."""
        y = np.asarray(y, dtype=float)
        p, Jp = self._points(y, jacobian)
        r = self._r
        rows, jac = [], []
        if self.obstacle is not None:
            d = r - self.obstacle.signed_distance(p)
            rows.append(np.maximum(0.0, d))
            if jacobian:
                Jo = np.zeros((len(p), Jp.shape[-1]))
                hit = d > 0
                if hit.any():
                    nrm = _normals(self.obstacle, p[hit])
                    Jo[hit] = -np.einsum("pi,pin->pn", nrm, Jp[hit])
                jac.append(Jo)
        if self.fingers:
            i, j = self._pairs
            v = p[i] - p[j]
            dist = np.linalg.norm(v, axis=1)
            d = r[i] + r[j] - dist
            rows.append(np.maximum(0.0, d))
            if jacobian:
                Jf = np.zeros((len(i), Jp.shape[-1]))
                hit = d > 0
                if hit.any():
                    e = v[hit] / np.maximum(dist[hit], 1e-12)[:, None]
                    Jf[hit] = -np.einsum("pi,pin->pn", e, Jp[i[hit]] - Jp[j[hit]])
                jac.append(Jf)
        out = np.concatenate(rows)
        return out, (np.vstack(jac) if jacobian else None)

"""Known grasps on the source mug, one per grasp type: the contacts warping transfers.

Seed 001 warps the contact points of *human* grasps on a known mug. graspviz has no
recordings, so it makes them with its own kinematics: the human-like hand
(``graspviz.robots.load_hand("humanlike")``) is placed at a palm pose with a preshape
and :func:`graspviz.contact.close_hand` closes the chosen fingers joint by joint until
their links touch the mug's signed distance. The contact of each finger is the surface
point nearest its distal link, so the contacts are fingertip contacts, and the
fingertips really touch (``tip_clearance`` below 0.5 mm; the tests check it, together
with no link and no part of the palm inside the mug).

The palm poses and preshapes in :data:`REFERENCE_POSES` are graspviz's own: found by a
seeded random search around a hand-picked approach per grasp type (score: fingertips
touching; rejected: any link or the palm inside the mug), then rounded (0.1 mm, 1e-4 rad
rotation vectors). :func:`reference_grasps` closes the hand anew on every first call, so
the contacts are always what graspviz's kinematics give. The grasps, on
:data:`graspviz.warping.category.SOURCE_MUG` (handle towards ``+x``):

===============  ====================================================================
grasp type       the grasp
===============  ====================================================================
``multi``        the body from its ``+y`` side, five fingers around it
``tripod``       thumb, index, middle and ring fingertips on the body (no palm contact)
``surrounding``  a power grasp of the body from the side opposite the handle
``lateral``      thumb, index and middle on the handle, ring and little on the body
``pinch``        four fingertips on the body from above, the palm well clear
``sphere``       from above, five spread fingers on the body's top
``hook``         index to little curled on the handle, the thumb free
===============  ====================================================================
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from ..contact import close_hand, rodrigues
from ..errors import InputError
from ..objects import Mug
from ..robots import load_hand
from .category import SOURCE_MUG

__all__ = ["REFERENCE_POSES", "ReferenceGrasp", "reference_grasps"]

#: Per grasp type: palm origin (m, source-mug frame), palm rotation vector (rad), preshape
#: ``{joint: rad}`` on top of the open hand, and the fingers closed (``None``: all five).
REFERENCE_POSES: dict[str, tuple] = {
    "multi": ((0.0559, 0.0500, 0.0333), (-0.0400, -2.6486, -2.1826),
              {"thumb_cmc_abd": 1.0}, None),
    "tripod": ((-0.0651, 0.0513, 0.0254), (1.2125, -1.2854, -1.0536),
               {"thumb_cmc_abd": 1.1}, ("thumb", "index", "middle", "ring")),
    "surrounding": ((-0.0533, 0.0560, 0.0233), (1.0118, -1.3029, -1.1868),
                    {"thumb_cmc_abd": 1.0}, None),
    "lateral": ((0.0472, 0.0744, 0.0598), (-0.1769, -0.0666, -1.5216),
                {"thumb_cmc_abd": 1.131, "index_mcp": 0.547, "middle_mcp": 0.423,
                 "ring_mcp": 0.695, "little_mcp": 0.39, "index_mcp_abd": -0.167,
                 "little_mcp_abd": -0.114}, None),
    "pinch": ((0.0783, 0.0128, 0.0881), (-0.0622, 0.1237, 3.0572),
              {"thumb_cmc_abd": 1.1, "index_mcp": 0.5, "middle_mcp": 0.5, "ring_mcp": 0.5},
              ("thumb", "index", "middle", "ring")),
    "sphere": ((0.0648, 0.0086, 0.0846), (0.2426, 0.2358, -2.9348),
               {"index_mcp_abd": -0.2, "ring_mcp_abd": 0.2, "little_mcp_abd": 0.3,
                "thumb_cmc_abd": 1.1}, None),
    "hook": ((0.0976, 0.0460, 0.0106), (-1.2106, 0.8655, -0.9264),
             {"thumb_cmc_abd": 0.016, "thumb_cmc_flex": -0.119, "index_mcp": 0.567,
              "middle_mcp": 0.289, "ring_mcp": 0.287, "little_mcp": 0.769},
             ("index", "middle", "ring", "little")),
}

#: Points per link segment at which closing tests the distance (finer than the default).
LINK_SAMPLES = 12


@dataclass(frozen=True)
class ReferenceGrasp:
    """One known grasp on the source mug (see the module docstring).

    Attributes
    ----------
    grasp_type : str
    object : graspviz.objects.Mug
        The source mug, at the identity pose.
    hand : str
        ``"humanlike"``.
    q : ndarray, shape (nq,)
        The closed hand's configuration, rad.
    T_hand_to_world : ndarray, shape (4, 4)
        The palm pose, mug frame.
    fingers : tuple of str
        The fingers with a contact, in the order of the arrays.
    contacts, normals : ndarray, shape (F, 3)
        Fingertip contacts on the mug's surface (m) and the mug's outward normals there.
    fingertips : ndarray, shape (F, 3)
        Fingertip frame positions, m.
    tip_clearance : ndarray, shape (F,)
        Gap between each distal link's surface and the mug, m (0 to 0.5 mm: touching).
    on_handle : ndarray of bool, shape (F,)
        Contacts on the handle.
    """

    grasp_type: str
    object: Mug
    hand: str
    q: np.ndarray
    T_hand_to_world: np.ndarray
    fingers: tuple[str, ...]
    contacts: np.ndarray
    normals: np.ndarray
    fingertips: np.ndarray
    tip_clearance: np.ndarray
    on_handle: np.ndarray


def _pose(origin, rotvec) -> np.ndarray:
    w = np.asarray(rotvec, dtype=float)
    angle = float(np.linalg.norm(w))
    T = np.eye(4)
    if angle > 0:  # rotating the basis vectors as points gives the rows of R^T
        T[:3, :3] = rodrigues(np.eye(3), np.zeros(3), w / angle, np.array([angle]))[0].T
    T[:3, 3] = origin
    return T


@functools.lru_cache(maxsize=1)
def _all() -> dict[str, ReferenceGrasp]:
    hand = load_hand("humanlike")
    mug = SOURCE_MUG
    out = {}
    for grasp_type, (origin, rotvec, preshape, fingers) in REFERENCE_POSES.items():
        T = _pose(origin, rotvec)
        q = hand.q_open.copy()
        for joint, value in preshape.items():
            q[hand.q_index(joint)] = value
        closed = close_hand(hand, mug, T, q_start=q, fingers=fingers,
                            n_link_samples=LINK_SAMPLES)
        for array in (closed.q, closed.contacts, closed.normals, closed.fingertips):
            array.flags.writeable = False
        out[grasp_type] = ReferenceGrasp(
            grasp_type=grasp_type, object=mug, hand="humanlike", q=closed.q,
            T_hand_to_world=closed.T_hand_to_world, fingers=closed.finger_names,
            contacts=closed.contacts, normals=closed.normals, fingertips=closed.fingertips,
            tip_clearance=closed.tip_clearance, on_handle=mug.on_handle(closed.contacts))
    return out


def reference_grasps(grasp_type: str | None = None):
    """The reference grasps on the source mug: a dict ``{grasp type: ReferenceGrasp}`` in
    the order of :data:`graspviz.synergies.GRASP_TYPES`, or one grasp for ``grasp_type``.

    Computed once per session (about 0.2 s: seven closings of the human-like hand).
    """
    grasps = _all()
    if grasp_type is None:
        return dict(grasps)
    if grasp_type not in grasps:
        raise InputError(f"no reference grasp of type {grasp_type!r}; types are "
                         f"{list(grasps)}", "grasp_type", grasp_type)
    return grasps[grasp_type]

"""Which fingertip goes to which contact (seed 001, Sec. II-D: one contact per finger).

Seed 001 uses "one contact-point per finger, where the contact point is always located at
the finger tip"; its hand and its human demonstrators both had the fingers the contacts
came from. graspviz warps the contacts of the *human-like* hand's reference grasps
(:func:`graspviz.warping.reference_grasps`: five fingers for multi, surrounding and
sphere, three for the tripod, two for the hook, the pinch and the lateral) and
estimates the goal of a *robot* hand (the Allegro hand: thumb, index, middle, ring).

graspviz's choice, by finger name: the contact of the human finger called ``"thumb"``
goes to the robot finger called ``"thumb"``, ``"index"`` to ``"index"``, and so on; a
contact of a finger the robot does not have (the little finger, for the Allegro hand) is
dropped, and a robot finger without a contact is left free (it takes part in nothing but
the posture). :func:`match_fingers` returns the pairs; :func:`contacts_for_hand` applies
them to a :class:`graspviz.warping.WarpedContacts` or anything with ``names``/``fingers``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from .._checks import check_points
from ..errors import InputError

__all__ = ["contacts_for_hand", "match_fingers"]


def match_fingers(hand_fingers: Sequence[str], contact_fingers: Sequence[str]
                  ) -> tuple[list[int], list[int]]:
    """Pairs ``(contact rows, hand finger indices)`` of the fingers both have, in the order
    of the contacts; fingers only one side has are left out. ``InputError`` if a name
    repeats or no finger is shared."""
    contact_fingers = list(contact_fingers)
    for name, names in (("fingers", contact_fingers), ("hand fingers", list(hand_fingers))):
        if len(set(names)) != len(names):
            raise InputError(f"{name} must not repeat a finger, got {names}", name, names)
    rows = [i for i, f in enumerate(contact_fingers) if f in hand_fingers]
    if not rows:
        raise InputError(f"no contact belongs to a finger of the hand: contacts are on "
                         f"{contact_fingers}, the hand's fingers are {list(hand_fingers)}",
                         "fingers", contact_fingers)
    return rows, [list(hand_fingers).index(contact_fingers[i]) for i in rows]


def contacts_for_hand(hand: Any, contacts: Any, fingers: Sequence[str] | None = None
                      ) -> tuple[np.ndarray, tuple[str, ...]]:
    """The contacts a hand's fingertips go to, and their fingers (see the module docstring).

    Parameters
    ----------
    hand : graspviz.robots.Hand
        Its ``finger_names`` are matched.
    contacts : ndarray (F, 3), or an object with ``points`` (or ``contacts``) and ``names``
        (or ``fingers``)
        Contact points, metres, world frame.
    fingers : sequence of str, optional
        The finger of each contact row (taken from ``contacts`` when it names them).

    Returns
    -------
    points : ndarray, shape (F', 3)
        The contacts of the fingers the hand has, in the order of the input.
    names : tuple of str
        Their fingers.
    """
    if fingers is None:
        fingers = getattr(contacts, "names", None) or getattr(contacts, "fingers", None)
    if hasattr(contacts, "points"):
        contacts = contacts.points
    elif hasattr(contacts, "contacts"):
        contacts = contacts.contacts
    points = check_points("contacts", contacts)
    if not fingers:
        raise InputError("the contacts do not say which finger each belongs to: pass "
                         f"fingers (names among {list(hand.finger_names)})", "fingers", fingers)
    if len(fingers) != len(points):
        raise InputError(f"fingers names {len(fingers)} fingers for {len(points)} contacts",
                         "fingers", fingers)
    rows, _ = match_fingers(hand.finger_names, fingers)
    return points[rows], tuple(fingers[i] for i in rows)

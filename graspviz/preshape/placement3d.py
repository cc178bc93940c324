"""A Pinocchio hand placed with its palm on a cylinder at ``(x, alpha)`` and closed on it.

Seed 000 beyond the paper, the pieces :func:`graspviz.preshape.optimize_power_grasp_3d` is
built from (see :mod:`graspviz.preshape.hand3d` for the placement and the objective): the
axis in the palm frame (:func:`axis_in_palm`), the hand closed there (:func:`close_hand`,
:func:`wrap_hand_3d`, :class:`Hand3DWrap`), Eq. 1 as a function of ``(x [m], alpha [rad])``
(:func:`objective_function`) and the search over both basins (:func:`search_3d`), and the
checks of the hand, the cylinder and the contact method. Metres and radians throughout.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from graspviz._checks import check_real, check_transform
from graspviz.errors import InputError

from ..contact.chains import ClosingChains, closing_chains
from .closing import chain_sweeps, close_fingers, objective_3d, penetrating_at_rest
from .minimize import alpha_range
from .params import PAPER_OBJECT_POSITION, check_radius
from .search import FoundMinimum, search_minima, single_run

if TYPE_CHECKING:
    from graspviz.objects import Cylinder
    from graspviz.robots import Hand

__all__ = [
    "METHODS",
    "SAMPLING_NOISE",
    "Hand3DWrap",
    "axis_in_palm",
    "check_cylinder",
    "check_hand",
    "check_method",
    "close_hand",
    "objective_function",
    "placement_3d",
    "reference_point",
    "search_3d",
    "wrap_hand_3d",
]

#: Contact searches: closed form where a finger is planar, or sampling everywhere.
METHODS = ("auto", "sampling")

#: How much Eq. 1 scatters from point to point when a finger's contact is sampled, m (the
#: sampled angle is within about 3e-5 rad of the contact: about 1e-6 m, measured on the
#: human-like hand against the closed form; with a margin).
SAMPLING_NOISE = 5e-6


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
    sweep : ndarray, shape (F,)
        Angle around the axis from the palm's contact line to each fingertip, rad.
    penetrating : ndarray, shape (F,), bool
        Whether the placement puts the object through the finger at ``q_open``
        (:func:`graspviz.preshape.closing.penetrating_at_rest`): no closing undoes it.
    """

    q: np.ndarray
    T_hand_to_world: np.ndarray
    finger_names: list[str]
    joints: np.ndarray
    joint_angles: np.ndarray
    contact: np.ndarray
    distances: np.ndarray
    link_bounds: np.ndarray
    sweep: np.ndarray | None = None
    penetrating: np.ndarray | None = None

    @property
    def finger_wrapped(self) -> np.ndarray:
        """Per finger, shape (F,), bool: its fingertip is past the cylinder's side (sweep >
        90 degrees) and the object does not cut through it."""
        out = np.asarray(self.sweep) > math.pi / 2
        if self.penetrating is not None:
            out &= ~np.asarray(self.penetrating)
        return out

    @property
    def wrapped(self) -> bool:
        """Every finger but the thumb wraps (:attr:`finger_wrapped`)."""
        return bool(all(w for f, w in zip(self.finger_names, self.finger_wrapped, strict=True)
                        if f != "thumb"))


def axis_in_palm(hand: Hand, chains: ClosingChains, radius: float, x: float, alpha: float
                 ) -> tuple[np.ndarray, np.ndarray]:
    """The cylinder's axis at ``(x [m], alpha [rad])`` for radius ``radius`` (m), palm
    frame: a point ``c0`` (3,), m, and the unit direction ``e`` (3,) (see Placement)."""
    n = np.asarray(hand.palm_normal, dtype=float)
    d = np.asarray(hand.distal, dtype=float)
    lat = np.cross(n, d)
    h0 = radius + 0.5 * hand.palm_thickness
    s = PAPER_OBJECT_POSITION[0] - x
    c0 = s * d + chains.lateral_offset * lat + (chains.palm_offset + h0) * n  # palm frame
    e = math.cos(alpha) * lat + math.sin(alpha) * d
    return c0, e


def placement_3d(hand: Hand, chains: ClosingChains, radius: float, T_object_to_world: np.ndarray,
               x: float, alpha: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The axis ``c0`` (3,), m, ``e`` (3,) in the palm frame and ``T_hand_to_world`` (4, 4)."""
    n = np.asarray(hand.palm_normal, dtype=float)
    c0, e = axis_in_palm(hand, chains, radius, x, alpha)
    R = np.column_stack([-n, np.cross(e, -n), e])  # object axes in the palm frame
    T_object_to_hand = np.eye(4)
    T_object_to_hand[:3, :3] = R
    T_object_to_hand[:3, 3] = c0
    T_hand_to_world = np.asarray(T_object_to_world, dtype=float) @ np.linalg.inv(
        T_object_to_hand
    )
    return c0, e, T_hand_to_world


def check_method(method: str) -> str:
    if not isinstance(method, str) or method not in METHODS:
        raise InputError(f"method must be one of {', '.join(METHODS)}, got {method!r}",
                         "method", method)
    return method


def check_hand(hand: Hand) -> Hand:
    from graspviz.robots import Hand

    if not isinstance(hand, Hand):
        raise InputError(f"hand must be a graspviz.robots.Hand (load_hand(...)), got "
                         f"{type(hand).__name__}", "hand", hand)
    return hand


def check_cylinder(obj: Cylinder) -> tuple[float, np.ndarray]:
    """The cylinder's radius (m) and pose, checked: any object with ``radius`` and
    ``T_object_to_world`` (a :class:`graspviz.objects.Cylinder`), no other kind of shape."""
    kind = getattr(obj, "kind", "cylinder")
    if kind != "cylinder":
        raise InputError(f"the power-grasp preshape needs a cylinder, got a {kind}", "obj", obj)
    radius = check_radius(getattr(obj, "radius", None), "obj.radius")
    T = check_transform("obj.T_object_to_world", getattr(obj, "T_object_to_world", None))
    return radius, T


def close_hand(hand: Hand, chains: ClosingChains, radius: float, T: np.ndarray, x: float,
               alpha: float, method: str) -> Hand3DWrap:
    c0, e, T_hand = placement_3d(hand, chains, radius, T, x, alpha)
    pts, thetas, contact = close_fingers(chains, c0, e, radius, method)
    q = np.array(hand.q_open, dtype=float)
    q[chains.q_index.ravel()] = (chains.q_open + thetas).ravel()
    world = pts @ T_hand[:3, :3].T + T_hand[:3, 3]
    rel = pts - c0
    dist = np.linalg.norm(rel - (rel @ e)[..., None] * e, axis=-1)
    return Hand3DWrap(
        q=q, T_hand_to_world=T_hand, finger_names=chains.names, joints=world,
        joint_angles=chains.q_open + thetas, contact=contact, distances=dist,
        link_bounds=radius + 0.5 * chains.thickness,
        sweep=chain_sweeps(pts, c0, e, hand.palm_normal, hand.distal),
        penetrating=penetrating_at_rest(chains, range(len(chains.names)), c0, e, radius),
    )


def wrap_hand_3d(hand: Hand, obj: Cylinder, x: float, alpha: float, method: str = "auto"
                 ) -> Hand3DWrap:
    """Place ``hand`` with its palm on cylinder ``obj`` at ``(x, alpha)`` and close it.

    ``x`` m, ``alpha`` rad as in :func:`optimize_power_grasp_3d`; ``method`` ``"auto"``
    (closed form for planar fingers, sampling for the others) or ``"sampling"`` (every
    finger sampled; the reference the closed form is tested against).
    """
    check_method(method)
    radius, T = check_cylinder(obj)
    x = check_real("x", x, unit="m")
    alpha = check_real("alpha", alpha, low=-math.pi / 2, high=math.pi / 2, unit="rad")
    return close_hand(check_hand(hand), closing_chains(hand), radius, T, x, alpha, method)


def objective_function(hand: Hand, chains: ClosingChains, rows: list[int], radius: float,
                       method: str):
    """Eq. 1 over the fingers ``rows`` as a function ``f(x [m], alpha [rad]) -> m`` (``inf``
    where the object cuts through one of them), with contact search ``method``."""

    def f(x: float, alpha: float) -> float:
        c0, e = axis_in_palm(hand, chains, radius, x, alpha)
        return objective_3d(chains, rows, c0, e, radius, method)

    return f


def reference_point(hand: Hand, chains: ClosingChains) -> tuple[float, float]:
    """``x`` (m) at which the middle finger's first closing joint is over the axis, and the
    mean lateral offset of the fingers' first closing joints from it (m, along ``n × d``)."""
    n = np.asarray(hand.palm_normal, dtype=float)
    d = np.asarray(hand.distal, dtype=float)
    lat = np.cross(n, d)
    rows = [k for k, f in enumerate(chains.names) if f != "thumb"] or [0]
    mid = chains.names.index("middle") if "middle" in chains.names else rows[len(rows) // 2]
    x_ref = PAPER_OBJECT_POSITION[0] - float(chains.points[mid, 0] @ d)
    y_mean = float(np.mean(chains.points[rows, 0] @ lat)) - chains.lateral_offset
    return x_ref, y_mean


def search_3d(hand: Hand, chains: ClosingChains, rows: list[int], radius: float, method: str,
            start: np.ndarray | None, alpha_max: float | None, fix_alpha: float | None,
            maxiter: int | None) -> tuple[list[FoundMinimum], int]:
    """The minima of Eq. 1 over the fingers ``rows`` (:mod:`graspviz.preshape.search`), or
    one fminsearch run from ``start``; with the sampling contact's scatter
    (:data:`SAMPLING_NOISE`) for the kink test when a finger in ``rows`` is sampled."""
    f = objective_function(hand, chains, rows, radius, method)
    sampled = method == "sampling" or any(chains.planar[k] is None for k in rows)
    noise = SAMPLING_NOISE if sampled else 0.0
    rng = alpha_range((-math.pi / 2, math.pi / 2), alpha_max)
    if start is not None:
        found = single_run(f, rng, start, fix_alpha, maxiter, noise)
        return [found], found.n_evaluations
    x_ref, y_mean = reference_point(hand, chains)
    return search_minima(f, rng, x_ref, y_mean, fix_alpha, maxiter, noise)

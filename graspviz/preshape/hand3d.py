"""Seed 000 beyond the paper: the power-grasp preshape of any Pinocchio hand, in 3-D.

The paper's planar model (:mod:`graspviz.preshape.planar`) for a
:class:`graspviz.robots.Hand` on a :class:`graspviz.objects.Cylinder`: the hand is placed
with its palm on the cylinder at ``(x [m], alpha [rad])``, its fingers closed on it
(:mod:`graspviz.preshape.closing`), and Eq. 1 minimised over ``(x, alpha)`` with
Nelder-Mead as ``fminsearch`` (:func:`optimize_power_grasp_3d`). For the human-like hand,
whose four fingers are Table 1's, it finds the planar model's optimum.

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

Objective (Eq. 1)
    The sum over fingers (thumb optional) of the distances of their closing joints' centres
    (MCP, PIP, DIP for the human-like hand) to the axis, metres; Nelder-Mead as fminsearch
    (:func:`graspviz.optim.nelder_mead`), ``|alpha| <= alpha_max`` by the same penalty as
    the planar model. The thumb is closed too (the paper's future work); ``include_thumb``
    adds its joints to the objective. While optimising, only the fingers in the objective
    are closed (the thumb only with ``include_thumb``); :func:`wrap_hand_3d` and the
    returned ``wrap`` close them all.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from graspviz._checks import check_real
from graspviz.optim import nelder_mead

from .chains import Chains, hand_chains
from .closing import close_fingers, objective_3d
from .params import ALPHA_MAX, ALPHA_PENALTY, DEFAULT_ALPHA0, PAPER_OBJECT_POSITION
from .result import OptimumFields, PreshapeConvergenceWarning

if TYPE_CHECKING:
    from graspviz.objects import Cylinder
    from graspviz.robots import Hand

__all__ = [
    "Hand3DWrap",
    "PreshapeResult3D",
    "axis_in_palm",
    "optimize_power_grasp_3d",
    "wrap_hand_3d",
]

_METHODS = ("auto", "sampling")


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


def axis_in_palm(hand: Hand, chains: Chains, radius: float, x: float, alpha: float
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


def _placement(hand: Hand, chains: Chains, obj: Cylinder, x: float, alpha: float
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The axis ``c0`` (3,), m, ``e`` (3,) in the palm frame and ``T_hand_to_world`` (4, 4)."""
    n = np.asarray(hand.palm_normal, dtype=float)
    c0, e = axis_in_palm(hand, chains, obj.radius, x, alpha)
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


def wrap_hand_3d(hand: Hand, obj: Cylinder, x: float, alpha: float, method: str = "auto"
                 ) -> Hand3DWrap:
    """Place ``hand`` with its palm on cylinder ``obj`` at ``(x, alpha)`` and close it.

    ``x`` m, ``alpha`` rad as in :func:`optimize_power_grasp_3d`; ``method`` ``"auto"``
    (closed form for planar fingers, sampling for the others) or ``"sampling"`` (every
    finger sampled; the reference the closed form is tested against).
    """
    _check_method(method)
    chains = hand_chains(hand)
    c0, e, T = _placement(hand, chains, obj, x, alpha)
    pts, thetas, contact = close_fingers(chains, c0, e, obj.radius, method)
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


def optimize_power_grasp_3d(
    hand: Hand,
    obj: Cylinder,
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
    radius = check_real("obj.radius", getattr(obj, "radius", float("nan")), low=0.0, unit="m",
                        low_open=True)
    chains = hand_chains(hand)
    rows = [k for k, f in enumerate(chains.names) if include_thumb or f != "thumb"]
    start = np.array([0.0, DEFAULT_ALPHA0]) if x0 is None else np.asarray(x0, dtype=float).ravel()
    if start.shape != (2,) or not np.all(np.isfinite(start)):
        raise ValueError(f"x0 must be 2 finite values (x [m], alpha [rad]), got {x0}")

    def f(v: np.ndarray) -> float:
        x, alpha = float(v[0]), float(v[1])
        excess = abs(alpha) - alpha_max
        if excess > 0:
            alpha = math.copysign(alpha_max, alpha)
        c0, e = axis_in_palm(hand, chains, radius, x, alpha)
        value = objective_3d(chains, rows, c0, e, radius, method)
        return value + (ALPHA_PENALTY * excess if excess > 0 else 0.0)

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

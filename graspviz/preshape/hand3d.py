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

Objective (Eq. 1) and the search
    The sum over fingers (thumb optional) of the distances of their closing joints' centres
    (MCP, PIP, DIP for the human-like hand) to the axis, metres. It is minimised as the
    planar model's: both basins of ``alpha`` searched (:mod:`graspviz.preshape.search`),
    ``|alpha| <= 89.5`` degrees unless the caller sets ``alpha_max``, every minimum in
    ``result.minima``, a bound or a kink reported (``on_bound``), or one ``fminsearch`` run
    from a given ``x0``. The thumb's joints are closed by the same rule as the fingers';
    ``include_thumb`` adds them to the objective. While optimising, only the fingers in the
    objective are closed; :func:`wrap_hand_3d` and the returned ``wrap`` close them all.

Which fingers wrap, and which cylinders the hand can wrap
    A finger wraps when its fingertip is past the cylinder's side: its sweep around the axis
    from the palm's contact line exceeds 90 degrees (:func:`graspviz.preshape.closing.
    chain_sweeps`, as the planar model's). ``Hand3DWrap.finger_wrapped`` and
    ``result.wrapped`` give it per finger (the thumb's sweep is measured the same way).
    :func:`can_wrap_3d` judges a radius as the planar :func:`graspviz.preshape.can_wrap`
    does (``alpha = 0``, best ``x``, every finger but the thumb wraps), and
    :func:`largest_wrappable_radius_3d` finds the largest by bisection (once per hand
    state); :func:`optimize_power_grasp_3d` refuses a larger cylinder with a
    :class:`~graspviz.errors.CannotWrapError`.

The pieces live beside it: :mod:`graspviz.preshape.placement3d` (the hand placed and closed
at one ``(x, alpha)``, the search) and :mod:`graspviz.preshape.wrappable3d` (the wrap check).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from dataclasses import KW_ONLY, dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from graspviz._checks import check_real
from graspviz.errors import CannotWrapError, InputError

from ..contact.chains import closing_chains
from .optimize import check_alpha_max, check_bool, check_maxiter, check_start
from .placement3d import (
    Hand3DWrap,
    axis_in_palm,
    check_cylinder,
    check_hand,
    check_method,
    close_hand,
    search_3d,
    wrap_hand_3d,
)
from .result import OptimumFields, PreshapeConvergenceWarning
from .wrappable3d import can_wrap_3d, largest_wrappable_radius_3d

if TYPE_CHECKING:
    from graspviz.objects import Cylinder
    from graspviz.robots import Hand

__all__ = [
    "Hand3DWrap",
    "PreshapeResult3D",
    "axis_in_palm",
    "can_wrap_3d",
    "largest_wrappable_radius_3d",
    "optimize_power_grasp_3d",
    "wrap_hand_3d",
]


@dataclass
class PreshapeResult3D(OptimumFields):
    """Optimal power-grasp preshape of a 3-D hand (see :class:`Hand3DWrap`).

    ``x`` (m) and ``alpha`` (rad) as in the planar model; ``objective`` (m); ``joints``
    ``(F, K + 1, 3)`` world frame, m; ``joint_angles`` ``(F, K)`` rad; ``history`` every
    Nelder-Mead simplex over ``(x, alpha)``; ``n_evaluations``; ``converged``;
    ``on_bound`` / ``bound_reason`` (a bound or a kink), ``wrapped`` ``(F,)`` per finger of
    ``wrap.finger_names``, ``minima`` (every minimum found, lowest first) as
    :class:`graspviz.preshape.PreshapeResult`; ``include_thumb`` and ``method`` as passed.
    """

    wrap: Hand3DWrap
    radius: float
    _: KW_ONLY
    include_thumb: bool = False
    method: str = "auto"


def optimize_power_grasp_3d(
    hand: Hand,
    obj: Cylinder,
    x0: Sequence[float] | np.ndarray | None = None,
    include_thumb: bool = False,
    alpha_max: float | None = None,
    maxiter: int | None = None,
    method: str = "auto",
    *,
    fix_alpha: float | None = None,
    check_wrap: bool = True,
) -> PreshapeResult3D:
    """Minimise Eq. 1 for a Pinocchio hand closed on a cylinder (seed 000 in 3-D).

    Every argument is checked (an :class:`~graspviz.errors.InputError`, a ``ValueError``,
    naming it) and used.

    Parameters
    ----------
    hand : graspviz.robots.Hand
        E.g. ``load_hand("humanlike")`` or ``load_hand("allegro")``.
    obj : graspviz.objects.Cylinder
        The object (``radius`` m, in ``(0, 1]``; ``T_object_to_world``; axis along its
        local z).
    x0 : array_like, shape (2,), optional
        A start ``(x [m], alpha [rad])`` (``(x,)`` with ``fix_alpha``): one Nelder-Mead run
        as fminsearch from there. Default: both basins searched from a grid of seeds.
    include_thumb : bool
        Add the thumb's closing joints to the objective (it is closed either way).
    alpha_max : float, optional
        A bound ``|alpha| <= alpha_max``, rad in ``(0, pi/2)``, by a linear penalty (default:
        none but ``|alpha| <= 89.5°``); a result on it says so (``on_bound``).
    maxiter : int, optional
        Iteration limit of every Nelder-Mead run (default ``200 n``).
    method : str
        Contact search, see the module notes: ``"auto"`` (default; closed form for every
        planar finger, sampling for the others, e.g. the Allegro thumb) or ``"sampling"``
        (every finger sampled, about 15 times slower). Only the fingers in the objective
        are closed during the search (the thumb only with ``include_thumb``); the result's
        ``wrap`` closes them all.
    fix_alpha : float, optional
        Keep ``alpha`` at this value (rad, ``|alpha| < pi/2``) and optimise ``x`` only.
    check_wrap : bool
        Raise :class:`~graspviz.errors.CannotWrapError` if the cylinder is larger than
        :func:`largest_wrappable_radius_3d` (computed once per hand).

    Returns
    -------
    PreshapeResult3D
    """
    check_hand(hand)
    method = check_method(method)
    radius, T = check_cylinder(obj)
    include_thumb = check_bool("include_thumb", include_thumb)
    if fix_alpha is not None:
        fix_alpha = check_real("fix_alpha", fix_alpha, low=-math.pi / 2, high=math.pi / 2,
                               unit="rad")
        if abs(fix_alpha) >= math.pi / 2:
            raise InputError(f"fix_alpha must be in (-pi/2, pi/2) rad, got {fix_alpha!r}",
                             "fix_alpha", fix_alpha)
    start = check_start(x0, 2 if fix_alpha is None else 1)
    alpha_max = check_alpha_max(alpha_max)
    maxiter = check_maxiter(maxiter)
    if check_bool("check_wrap", check_wrap):
        largest = largest_wrappable_radius_3d(hand)
        if radius > largest:
            raise CannotWrapError(radius, largest)
    chains = closing_chains(hand)
    rows = [k for k, f in enumerate(chains.names) if include_thumb or f != "thumb"]
    found, total = search_3d(hand, chains, rows, radius, method, start, alpha_max, fix_alpha,
                           maxiter)
    minima = []
    for m in found:
        wrap = close_hand(hand, chains, radius, T, m.x, m.alpha, method)
        value = float(wrap.distances[rows, :-1].sum())
        if not math.isfinite(value):  # never an infinite optimum reported as converged
            raise InputError(f"the objective is not finite at radius {radius:.4g} m", "obj",
                             obj)
        minima.append(PreshapeResult3D(
            x=m.x, alpha=m.alpha, objective=value, joints=wrap.joints,
            joint_angles=wrap.joint_angles, history=m.history, n_evaluations=m.n_evaluations,
            n_iterations=m.n_iterations, converged=m.converged, message=m.message, wrap=wrap,
            radius=radius, on_bound=m.on_bound, bound_reason=m.bound_reason,
            wrapped=wrap.finger_wrapped, include_thumb=include_thumb, method=method,
        ))
    if not all(m.converged for m in minima):
        bad = next(m for m in minima if not m.converged)
        warnings.warn(f"optimize_power_grasp_3d did not converge: {bad.message}",
                      PreshapeConvergenceWarning, stacklevel=2)
    return replace(minima[0], n_evaluations=total, minima=tuple(minima))

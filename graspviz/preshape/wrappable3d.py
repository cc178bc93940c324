"""Which cylinders a Pinocchio hand can wrap (seed 000 in 3-D, beyond the paper).

As :mod:`graspviz.preshape.wrappable` for the planar model: :func:`can_wrap_3d` judges a
radius (m) at ``alpha = 0`` and the ``x`` minimising Eq. 1 over the fingers but the thumb,
which must all have their tips past the cylinder's side; :func:`largest_wrappable_radius_3d`
finds the largest such radius by bisection, once per hand state (cached on the hand's
:class:`~graspviz.contact.chains.ClosingChains`). :func:`graspviz.preshape.optimize_power_grasp_3d`
refuses larger cylinders with a :class:`~graspviz.errors.CannotWrapError`.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from graspviz._checks import check_real
from graspviz.errors import InputError

from ..contact.chains import closing_chains
from .params import RADIUS_MAX, check_radius
from .placement3d import check_hand, close_hand, search_3d

if TYPE_CHECKING:
    from graspviz.robots import Hand

__all__ = ["can_wrap_3d", "largest_wrappable_radius_3d"]


def can_wrap_3d(hand: Hand, radius: float) -> bool:
    """Whether ``hand`` wraps a cylinder of ``radius`` (m): every finger but the thumb past
    the cylinder's side at ``alpha = 0`` and the ``x`` minimising Eq. 1 over those fingers
    (as :func:`graspviz.preshape.can_wrap` for the planar model)."""
    check_hand(hand)
    radius = check_radius(radius)
    chains = closing_chains(hand)
    rows = [k for k, f in enumerate(chains.names) if f != "thumb"]
    found, _ = search_3d(hand, chains, rows, radius, "auto", None, None, 0.0, None)
    wrap = close_hand(hand, chains, radius, np.eye(4), found[0].x, 0.0, "auto")
    return bool(np.all(wrap.finger_wrapped[rows]))


def largest_wrappable_radius_3d(hand: Hand, lo: float = 0.01, hi: float = 0.2,
                                tol: float = 1e-4) -> float:
    """Largest cylinder radius ``hand`` wraps (:func:`can_wrap_3d`), m, by bisection in
    ``[lo, hi]`` (m, ``0 < lo < hi <= 1``) to ``tol`` (m, in ``[1e-9, hi - lo]``);
    computed once per hand state and bracket."""
    check_hand(hand)
    lo = check_real("lo", lo, low=0.0, high=RADIUS_MAX, unit="m", low_open=True)
    hi = check_real("hi", hi, low=0.0, high=RADIUS_MAX, unit="m", low_open=True)
    if not lo < hi:
        raise InputError(f"the bracket must have lo < hi, got lo = {lo} m, hi = {hi} m",
                         "hi", hi)
    tol = check_real("tol", tol, low=1e-9, high=hi - lo, unit="m")
    memo = closing_chains(hand).memo
    key = ("largest_wrappable_radius", lo, hi, tol)
    if key not in memo:
        if not can_wrap_3d(hand, lo):
            raise InputError(f"the {hand.name} hand does not wrap even radius lo = {lo} m",
                             "lo", lo)
        if can_wrap_3d(hand, hi):
            memo[key] = hi
        else:
            for _ in range(math.ceil(math.log2((hi - lo) / tol)) + 1):
                if hi - lo <= tol:
                    break
                mid = 0.5 * (lo + hi)
                lo, hi = (mid, hi) if can_wrap_3d(hand, mid) else (lo, mid)
            memo[key] = lo
    return memo[key]

"""Seed 000: bio-inspired preshaping of a cylindrical power grasp, and the same for 3-D hands.

The paper minimises the sum of the distances from the finger joints (MCP, PIP, DIP of the
four fingers) to the axis of a cylinder the palm rests on (Eq. 1), over the longitudinal
position ``x`` of the hand and the inclination ``alpha`` of the object's axis, with MATLAB's
``fminsearch``. Its Eqs. 2-7 came out of the PDF garbled, so this package offers two
readings of them side by side: ``model="exact"``, a clean geometric model with the same
ingredients, and ``model="paper"``, the printed terms as far as they can be read. What we
chose, and why, is written beside the code it concerns; read the modules in this order:

=========================  ===============================================================
module                     holds (and our reading of the paper it documents)
=========================  ===============================================================
:mod:`.params`             Table 1's hand (:class:`HandParams`, numbers read from
                           ``robots/humanlike_hand.json``), the paper's CMC frame and object
                           position, the distal-thickness assumption, Figure 4's sign, the
                           range of ``alpha``
:mod:`.contact`            the 2-D geometry seen along the axis: Eqs. 6-7 (inclined fingers),
                           the closed-form contact of each link, the wrap of one finger
:mod:`.models`             the two readings of Eqs. 2-5, equation by equation: ``"exact"``
                           and ``"paper"`` (:func:`~.models.placement`)
:mod:`.planar`             the planar model at one ``(x, alpha)``: Eq. 1 (:func:`objective`),
                           the hand (:func:`wrap_hand`, :class:`Wrap`)
:mod:`.search`             both basins of Eq. 1, bounds and kinks reported
:mod:`.result`             what an optimum reports (:class:`PreshapeResult`), which minimum
                           is the human diagonal volar grasp
:mod:`.minimize`           the search over ``(x, alpha)`` for checked inputs
:mod:`.wrappable`          "can the hand wrap it?" (:func:`can_wrap`,
                           :func:`largest_wrappable_radius`, :func:`wrap_shortfall`)
:mod:`.optimize`           the paper's optimisation, checked: :func:`optimize_power_grasp`
:mod:`.hand3d`             beyond the paper, any Pinocchio hand in 3-D:
                           :func:`optimize_power_grasp_3d`, built on :mod:`.chains` (a hand's
                           finger chains), :mod:`.closing` (closing them on the cylinder),
                           :mod:`.placement3d` (the hand at one ``(x, alpha)``) and
                           :mod:`.wrappable3d` (which cylinders it wraps)
=========================  ===============================================================

The optimiser itself, Nelder-Mead exactly as ``fminsearch`` and keeping every simplex, is
:func:`graspviz.optim.nelder_mead`. Lengths are metres, angles radians, throughout.

Every public name is re-exported here: ``from graspviz import preshape as ps``, then
``ps.optimize_power_grasp(0.0255)`` (the planar model) or
``ps.optimize_power_grasp_3d(hand, cylinder)`` (a 3-D hand).
"""

from graspviz.errors import CannotWrapError
from graspviz.optim import NelderMeadHistory, NelderMeadResult, nelder_mead

from .contact import CONTACT, LIMIT, PENETRATING, project_link, unproject_angle
from .hand3d import (
    Hand3DWrap,
    PreshapeResult3D,
    can_wrap_3d,
    largest_wrappable_radius_3d,
    optimize_power_grasp_3d,
    wrap_hand_3d,
)
from .models import MODELS
from .optimize import optimize_power_grasp
from .params import (
    ALPHA_DOMAIN,
    ALPHA_MAX,
    ALPHA_PENALTY,
    DEFAULT_ALPHA0,
    DEFAULT_DISTAL_THICKNESS,
    FIGURE4_INCLINATION,
    FIGURE4_MCP_INCLINATION,
    FINGER_NAMES,
    INCLINATION_LIMIT,
    PAPER_OBJECT_POSITION,
    RADIUS_MAX,
    T_PAPER_TO_HAND,
    TABLE1_PRINTED_DISTAL_THICKNESS,
    HandParams,
    finger_inclinations,
)
from .planar import PlanarProblem, Wrap, objective, objective_grid, wrap_hand
from .result import OptimumFields, PreshapeConvergenceWarning, PreshapeResult
from .wrappable import can_wrap, largest_wrappable_radius, wrap_shortfall

__all__ = [
    "ALPHA_DOMAIN",
    "ALPHA_MAX",
    "ALPHA_PENALTY",
    "CONTACT",
    "CannotWrapError",
    "DEFAULT_ALPHA0",
    "DEFAULT_DISTAL_THICKNESS",
    "FIGURE4_INCLINATION",
    "FIGURE4_MCP_INCLINATION",
    "FINGER_NAMES",
    "Hand3DWrap",
    "HandParams",
    "INCLINATION_LIMIT",
    "LIMIT",
    "MODELS",
    "NelderMeadHistory",
    "NelderMeadResult",
    "OptimumFields",
    "PAPER_OBJECT_POSITION",
    "PENETRATING",
    "PlanarProblem",
    "PreshapeConvergenceWarning",
    "PreshapeResult",
    "PreshapeResult3D",
    "RADIUS_MAX",
    "TABLE1_PRINTED_DISTAL_THICKNESS",
    "T_PAPER_TO_HAND",
    "Wrap",
    "can_wrap",
    "can_wrap_3d",
    "finger_inclinations",
    "largest_wrappable_radius",
    "largest_wrappable_radius_3d",
    "wrap_shortfall",
    "nelder_mead",
    "objective",
    "objective_grid",
    "optimize_power_grasp",
    "optimize_power_grasp_3d",
    "project_link",
    "unproject_angle",
    "wrap_hand",
    "wrap_hand_3d",
]

"""What a preshape optimum reports (seed 000, Figures 3 and 4), and its convergence warning.

:class:`OptimumFields` is what every preshape optimum carries, planar or 3-D: the optimum
``(x [m], alpha [rad])``, Eq. 1 there (m), the joints and the whole Nelder-Mead history
(:class:`graspviz.optim.NelderMeadHistory`). :class:`PreshapeResult` adds what the paper's
planar model knows (the radius, the finger inclinations, the :class:`Wrap` at the optimum,
the :class:`HandParams`); the 3-D result is :class:`graspviz.preshape.hand3d.PreshapeResult3D`.
Both optimisers issue :class:`PreshapeConvergenceWarning` when Nelder-Mead stops at a limit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from graspviz.optim import NelderMeadHistory

from .params import HandParams
from .planar import Wrap, wrap_hand

__all__ = ["OptimumFields", "PreshapeConvergenceWarning", "PreshapeResult"]


class PreshapeConvergenceWarning(RuntimeWarning):
    """Nelder-Mead stopped at its iteration or evaluation limit before converging."""


@dataclass
class OptimumFields:
    """What every preshape optimum reports (planar :class:`PreshapeResult` and the 3-D
    :class:`graspviz.preshape.hand3d.PreshapeResult3D`): the optimum ``x`` (m) and ``alpha``
    (rad), Eq. 1 there (m), the joints, the Nelder-Mead history and its counts."""

    x: float
    alpha: float
    objective: float
    joints: np.ndarray
    joint_angles: np.ndarray
    history: NelderMeadHistory
    n_evaluations: int
    n_iterations: int
    converged: bool
    message: str


@dataclass
class PreshapeResult(OptimumFields):
    """Optimal power-grasp preshape (seed 000, Figures 3 and 4), paper's CMC frame.

    Attributes
    ----------
    x : float
        Optimal CMC x-coordinate, m.
    alpha : float
        Optimal inclination of the object's axis from the hand's y axis, rad.
    objective : float
        Eq. 1 at the optimum, m.
    joints : ndarray, shape (4, 4, 3)
        Finger (index, middle, ring, little) × [MCP, PIP, DIP, TIP] × xyz, m.
    joint_angles : ndarray, shape (4, 3)
        MCP, PIP, DIP flexion of each finger in its own plane, rad.
    history : NelderMeadHistory
        Every iteration's simplex (vertices ``(x, alpha)``) and values.
    n_evaluations : int
        Objective evaluations.
    n_iterations : int
        Nelder-Mead iterations (scipy's ``nit``).
    converged : bool
        Whether the tolerances were met before the iteration/evaluation limits.
    message : str
        The optimiser's message.
    radius : float
        Cylinder radius, m.
    inclination : ndarray, shape (4,)
        Finger inclinations, rad.
    wrap : Wrap
        The full hand configuration at the optimum (CMC, contacts, projections, sweep).
    params : HandParams
        The hand used.
    """

    radius: float
    inclination: np.ndarray
    wrap: Wrap
    params: HandParams

    @property
    def cmc(self) -> np.ndarray:
        """CMC position at the optimum, shape (3,), m."""
        return self.wrap.cmc

    def wraps_at(self, k: int) -> Wrap:
        """The hand at the best vertex of iteration ``k`` (for animations)."""
        x, alpha = self.history.simplices[k, 0]
        return wrap_hand(x, alpha, self.radius, self.params, self.inclination)


"""What a preshape optimum reports (seed 000, Figures 3 and 4), and its convergence warning.

:class:`OptimumFields` is what every preshape optimum carries, planar or 3-D: the optimum
``(x [m], alpha [rad])``, Eq. 1 there (m), the joints, the whole Nelder-Mead history
(:class:`graspviz.optim.NelderMeadHistory`), whether it lies on a bound or a kink
(``on_bound``, ``bound_reason``), which fingers wrap (``wrapped``), every minimum the search
found (``minima``, lowest first) and which of them is the human diagonal volar grasp
(:attr:`OptimumFields.human_diagonal`). :class:`PreshapeResult` adds what the paper's planar
model knows (the radius, the inclinations, the reading, the :class:`Wrap` at the optimum,
the :class:`HandParams`); the 3-D result is
:class:`graspviz.preshape.hand3d.PreshapeResult3D`. Both optimisers issue
:class:`PreshapeConvergenceWarning` when Nelder-Mead stops at a limit.

Which minimum is the human diagonal volar grasp
    In the human diagonal volar grasp of a right hand the object runs across the palm from
    the hypothenar (the heel of the palm on the little finger's side) to the base of the
    index finger. In the paper's CMC frame (``x`` distal, ``y`` ulnar) the axis direction is
    ``(sin alpha, cos alpha, 0)``: with ``alpha < 0`` its ulnar end (``y > 0``) lies towards
    the heel (smaller ``x``) and its radial end (``y < 0``) towards the MCPs, so ``alpha < 0``
    is the human grasp and ``alpha > 0`` its mirror image (from the thenar to the little
    finger's base), which Eq. 1 alone does not rule out (it has no thumb in it; the paper
    does not optimise the thumb).
"""

from __future__ import annotations

import math
from dataclasses import KW_ONLY, dataclass, field

import numpy as np

from graspviz.optim import NelderMeadHistory

from .params import PAPER_OBJECT_POSITION, HandParams
from .planar import PlanarProblem, Wrap

__all__ = ["OptimumFields", "PreshapeConvergenceWarning", "PreshapeResult", "TRANSVERSE"]

#: Below this ``|alpha|`` (rad, 10 degrees) :attr:`OptimumFields.grasp` calls a grasp nearly
#: transverse rather than diagonal (a label only; nothing is computed with it).
TRANSVERSE = math.radians(10.0)


class PreshapeConvergenceWarning(RuntimeWarning):
    """Nelder-Mead stopped at its iteration or evaluation limit before converging."""


@dataclass
class OptimumFields:
    """What every preshape optimum reports (planar :class:`PreshapeResult` and the 3-D
    :class:`graspviz.preshape.hand3d.PreshapeResult3D`): the optimum ``x`` (m) and ``alpha``
    (rad), Eq. 1 there (m), the joints, the Nelder-Mead history and its counts, and (keyword
    fields) ``on_bound``, ``bound_reason``, ``wrapped`` and ``minima``."""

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
    _: KW_ONLY
    on_bound: bool = False
    bound_reason: str = ""
    wrapped: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))
    minima: tuple = field(default=(), repr=False, compare=False)

    @property
    def human_diagonal(self) -> bool:
        """Whether this is the human diagonal volar grasp of a right hand (``alpha < 0``: the
        axis from the hypothenar to the index base; see the module notes)."""
        return bool(self.alpha < 0.0)

    @property
    def grasp(self) -> str:
        """Which grasp this is, in words: nearly transverse when ``|alpha| < 10`` degrees
        (the axis almost across the fingers), else the human or the mirror diagonal."""
        if abs(self.alpha) < TRANSVERSE:
            side = "human" if self.alpha < 0 else "mirror"
            return (f"nearly transverse (|alpha| < 10 deg: the axis almost across the "
                    f"fingers), tilted to the {side} diagonal's side")
        if self.alpha < 0.0:
            return "human diagonal volar grasp (axis from the hypothenar to the index base)"
        return "mirror diagonal (axis from the thenar to the little finger's base)"

    @property
    def human_diagonal_minimum(self) -> OptimumFields | None:
        """The minimum in :attr:`minima` that is the human diagonal grasp (``alpha < 0``),
        or ``None`` if the search found none."""
        for m in self.minima or (self,):
            if m.human_diagonal:
                return m
        return None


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
        Every iteration's simplex (vertices ``(x, alpha)``) and values, of the runs that found
        this minimum (a restart's first simplex is marked ``"restart"`` in ``steps``).
    n_evaluations : int
        Objective evaluations: of the whole search for the returned result, of this
        minimum's runs for an entry of ``minima``.
    n_iterations : int
        Nelder-Mead iterations of this minimum's runs.
    converged : bool
        Whether Nelder-Mead met its tolerances before the iteration/evaluation limits.
    message : str
        The optimiser's message.
    radius : float
        Cylinder radius, m.
    inclination : ndarray, shape (4,)
        Finger inclinations at the MCP, rad.
    wrap : Wrap
        The full hand configuration at the optimum (CMC, contacts, projections, sweep).
    params : HandParams
        The hand used.
    on_bound : bool
        The point lies on a bound of the search or at a kink of Eq. 1, so it is no plain
        smooth minimum (:mod:`graspviz.preshape.search`).
    bound_reason : str
        Why, in words (``""`` when ``on_bound`` is False).
    wrapped : ndarray, shape (4,), bool
        Per finger: whether it wraps the object (:attr:`Wrap.finger_wrapped`).
    minima : tuple of PreshapeResult
        Every minimum the search found, lowest first (the returned result is the first);
        each entry's own ``minima`` is empty.
    model : str
        ``"exact"`` or ``"paper"`` (:mod:`graspviz.preshape.models`).
    mcp_inclination : ndarray, shape (4,)
        Inclinations of the CMC-MCP links at the CMC, rad.
    object_position : tuple of 3 floats
        Object centre of rotation, m.
    """

    radius: float
    inclination: np.ndarray
    wrap: Wrap
    params: HandParams
    _: KW_ONLY
    model: str = "exact"
    mcp_inclination: np.ndarray = field(default_factory=lambda: np.zeros(4))
    object_position: tuple[float, float, float] = PAPER_OBJECT_POSITION

    @property
    def cmc(self) -> np.ndarray:
        """CMC position at the optimum, shape (3,), m."""
        return self.wrap.cmc

    def problem(self) -> PlanarProblem:
        """The planar problem this result solved (same radius, hand, inclinations, reading)."""
        return PlanarProblem(self.radius, self.params, np.asarray(self.inclination),
                             np.asarray(self.mcp_inclination), tuple(self.object_position),
                             self.model)

    def wraps_at(self, k: int) -> Wrap:
        """The hand at the best vertex of iteration ``k`` (for animations)."""
        x, alpha = self.history.simplices[k, 0]
        problem = self.problem()
        lo, hi = problem.alpha_domain()  # a vertex may lie in the penalty region
        return problem.wrap(x, min(max(float(alpha), lo + 1e-3), hi - 1e-3))

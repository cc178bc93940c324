"""Dynamic movement primitives and seed 001's latent-space DMPs (Sec. II-C).

==================  =====================================================================
module              holds
==================  =====================================================================
``canonical``       the phase ``tau dx/dt = -alpha_x x`` shared by all DMPs
``basis``           the Gaussian basis of the forcing term (and its width rule)
``trajectory``      :class:`Trajectory` (``t``, ``y``, ``yd``, ``ydd``, phase ``x``)
``dmp``             :class:`DMP`: seed 001's printed transformation system, fit, rollout
``orientation``     :class:`OrientationDMP`: a DMP on ``log3`` of the wrist orientation
``shapes``          normalised demonstrations and their mean (Fig. 5)
``demonstrations``  the labelled **synthetic** reach-and-grasp trajectories
``latent``          :class:`LatentDMP`: one DMP per latent dimension + the wrist
``reach``           :func:`reach_and_grasp`: an arm follows the wrist by differential IK
==================  =====================================================================
"""

from .basis import MAX_BASIS, WIDTH_FACTOR, GaussianBasis
from .canonical import DEFAULT_ALPHA_X, CanonicalSystem
from .demonstrations import ReachDemonstrations, reach_demonstrations
from .dmp import (
                  DEFAULT_ALPHA_Z,
                  DEFAULT_BASIS,
                  DMP,
                  MAX_DIMS,
                  MAX_STEP_CELLS,
                  MAX_STEPS,
                  MAX_TAU,
                  MIN_TAU,
                  RK4_STEP_BOUND,
)
from .latent import LatentDMP, LatentRollout
from .orientation import OrientationDMP, OrientationTrajectory
from .reach import MAX_REACH_STEPS, ReachAndGrasp, reach_and_grasp
from .shapes import WEIGHTINGS, NormalisedShapes, normalised_shapes
from .trajectory import Trajectory

__all__ = [
    "DEFAULT_ALPHA_X", "DEFAULT_ALPHA_Z", "DEFAULT_BASIS", "DMP", "MAX_BASIS", "MAX_DIMS",
    "MAX_REACH_STEPS", "MAX_STEPS", "MAX_STEP_CELLS", "MAX_TAU", "MIN_TAU", "RK4_STEP_BOUND",
    "WEIGHTINGS", "WIDTH_FACTOR",
    "CanonicalSystem", "GaussianBasis", "LatentDMP", "LatentRollout", "NormalisedShapes",
    "OrientationDMP", "OrientationTrajectory", "ReachAndGrasp", "ReachDemonstrations",
    "Trajectory", "reach_and_grasp",
    "normalised_shapes", "reach_demonstrations",
]

"""Numerical optimisers the seed papers use, one method per module, without any hand in them.

* :mod:`graspviz.optim.nelder_mead`: Nelder-Mead as MATLAB's ``fminsearch`` (seed 000),
  recording every simplex.
* :mod:`graspviz.optim.damped_least_squares`: damped least squares for ``r(x) = 0`` within
  bounds (inverse kinematics of seed 002; seed 001's goal estimation).

Each module's public names are re-exported here: ``from graspviz.optim import nelder_mead``.
"""

from .damped_least_squares import DampedLeastSquaresResult, damped_least_squares
from .nelder_mead import NelderMeadHistory, NelderMeadResult, nelder_mead

__all__ = ["NelderMeadHistory", "NelderMeadResult", "nelder_mead"]
__all__ += ["DampedLeastSquaresResult", "damped_least_squares"]

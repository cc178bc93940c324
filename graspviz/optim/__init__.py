"""Numerical optimisers the seed papers use, one method per module, without any hand in them.

* :mod:`graspviz.optim.nelder_mead`: Nelder-Mead as MATLAB's ``fminsearch`` (seed 000),
  recording every simplex.

Each module's public names are re-exported here: ``from graspviz.optim import nelder_mead``.
"""

from .nelder_mead import NelderMeadHistory, NelderMeadResult, nelder_mead

__all__ = ["NelderMeadHistory", "NelderMeadResult", "nelder_mead"]

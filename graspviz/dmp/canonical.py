"""The canonical system: the phase ``x`` that times every DMP (seed 001, Sec. II-C).

Seed 001 prints the canonical system as ``dx/dt = -tau x`` with ``x_0 = 1``. With ``tau``
the time scale of the transformation system (a duration, seconds: ``tau^-1`` multiplies
``dy/dt`` and ``tau^-2`` the stiffness there), that printed form would make a longer
movement's phase decay *faster*; it is inconsistent with the transformation system. graspviz
uses the canonical system of Ijspeert et al. (2013, Eq. 2.2), which the printed equation
abbreviates:

    tau dx/dt = -alpha_x x,    x(0) = 1,    so    x(t) = exp(-alpha_x t / tau).

With the default ``alpha_x = ln 100`` the phase has decayed to 0.01 at ``t = tau`` (the
end of the demonstrated movement). The phase is computed in closed form (no integration
error), so every DMP driven by one :class:`CanonicalSystem` sees the same ``x(t)``: this is
what keeps the fingers, the wrist position and its orientation synchronised in a latent
DMP.
"""

from __future__ import annotations

import math

import numpy as np

from .._checks import check_real

__all__ = ["DEFAULT_ALPHA_X", "CanonicalSystem"]

#: Phase decay rate: ``x(tau) = exp(-alpha_x) = 0.01``.
DEFAULT_ALPHA_X = math.log(100.0)


class CanonicalSystem:
    """``tau dx/dt = -alpha_x x``, ``x(0) = 1`` (see the module docstring).

    Parameters
    ----------
    alpha_x : float
        Decay rate, dimensionless, in ``(0, 100]`` (default ``ln 100``).
    """

    def __init__(self, alpha_x: float = DEFAULT_ALPHA_X) -> None:
        self.alpha_x = check_real("alpha_x", alpha_x, 0.0, 100.0, low_open=True)

    def __repr__(self) -> str:
        return f"CanonicalSystem(alpha_x={self.alpha_x:.4g})"

    def phase(self, t: np.ndarray, tau: float) -> np.ndarray:
        """``x(t) = exp(-alpha_x t / tau)``; ``t`` seconds (any shape), ``tau`` seconds."""
        tau = check_real("tau", tau, 0.0, None, unit="s", low_open=True)
        return np.exp(-self.alpha_x * np.asarray(t, dtype=float) / tau)

    def phase_of_progress(self, s: np.ndarray) -> np.ndarray:
        """The phase at normalised time ``s = t / tau`` (dimensionless, any shape)."""
        return np.exp(-self.alpha_x * np.asarray(s, dtype=float))

    def progress_of_phase(self, x: np.ndarray) -> np.ndarray:
        """Normalised time ``s = -ln(x) / alpha_x`` at phase ``x`` in ``(0, 1]``."""
        return -np.log(np.asarray(x, dtype=float)) / self.alpha_x

"""The forcing term's Gaussian basis in the phase ``x`` (seed 001, Sec. II-C).

    f(x) = sum_i psi_i(x) theta_i / sum_j psi_j(x),    psi_i(x) = exp(-h_i (x - c_i)^2).

Seed 001 says only "Gaussian basis functions". graspviz's choice (the usual one, e.g. in
Ijspeert et al. 2013's examples and the ``movement_primitives`` package): centres equally
spaced in *time* over the demonstrated movement, ``c_i = exp(-alpha_x i / (N - 1))``,
``i = 0 .. N-1`` (so from ``x = 1`` at the start to ``x = exp(-alpha_x)`` at ``t = tau``),
and widths from the gap to the next centre,

    h_i = WIDTH_FACTOR / (c_{i+1} - c_i)^2,    h_{N-1} = h_{N-2},

so neighbouring Gaussians cross at ``exp(-WIDTH_FACTOR / 4)`` of their peak (0.78 with
``WIDTH_FACTOR = 1``): smooth, overlapping bumps. A single basis function (``N = 1``) is a
constant forcing term (its width is 1).
"""

from __future__ import annotations

import numpy as np

from .._checks import check_int, check_real

__all__ = ["MAX_BASIS", "WIDTH_FACTOR", "GaussianBasis"]

#: ``h_i (c_{i+1} - c_i)^2``: the basis width rule (a choice, see the module docstring).
WIDTH_FACTOR = 1.0
#: Largest number of basis functions accepted.
MAX_BASIS = 1000


class GaussianBasis:
    """``N`` Gaussians in the phase, centred equally in time (see the module docstring).

    Parameters
    ----------
    n_basis : int
        ``N``, 1 to :data:`MAX_BASIS`.
    alpha_x : float
        The canonical system's decay rate (places the centres).
    width_factor : float
        ``h_i (c_{i+1} - c_i)^2``, in ``(0, 100]``.
    """

    def __init__(self, n_basis: int, alpha_x: float, width_factor: float = WIDTH_FACTOR) -> None:
        self.n_basis = check_int("n_basis", n_basis, 1, MAX_BASIS)
        self.alpha_x = check_real("alpha_x", alpha_x, 0.0, 100.0, low_open=True)
        self.width_factor = check_real("width_factor", width_factor, 0.0, 100.0, low_open=True)
        N = self.n_basis
        if N == 1:
            self.centres = np.ones(1)
            self.widths = np.ones(1)
        else:
            self.centres = np.exp(-self.alpha_x * np.linspace(0.0, 1.0, N))
            gaps = np.diff(self.centres)
            h = self.width_factor / gaps ** 2
            self.widths = np.append(h, h[-1])

    def __repr__(self) -> str:
        return f"GaussianBasis(n_basis={self.n_basis})"

    def activations(self, x: np.ndarray) -> np.ndarray:
        """``psi_i(x)``, shape ``x.shape + (N,)``."""
        x = np.asarray(x, dtype=float)[..., None]
        return np.exp(-self.widths * (x - self.centres) ** 2)

    def normalised(self, x: np.ndarray) -> np.ndarray:
        """``psi_i(x) / sum_j psi_j(x)``, shape ``x.shape + (N,)``; rows sum to one.

        Computed with the largest exponent subtracted, so it stays finite far from every
        centre (there the nearest Gaussian takes all the weight).
        """
        x = np.asarray(x, dtype=float)[..., None]
        e = -self.widths * (x - self.centres) ** 2
        e = e - e.max(axis=-1, keepdims=True)
        w = np.exp(e)
        return w / w.sum(axis=-1, keepdims=True)

    def forcing(self, x: np.ndarray, weights: np.ndarray) -> np.ndarray:
        """``f(x)`` for weights ``(N, D)``: shape ``x.shape + (D,)``."""
        return self.normalised(x) @ np.asarray(weights, dtype=float)

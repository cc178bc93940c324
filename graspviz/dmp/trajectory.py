"""A rolled-out movement: :class:`Trajectory` (times, positions, velocities, accelerations)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Trajectory"]


@dataclass(frozen=True)
class Trajectory:
    """Samples of a DMP rollout.

    Attributes
    ----------
    t : ndarray, shape (T,)
        Seconds from the start.
    y : ndarray, shape (T, D)
        Positions, in the demonstration's units (metres, radians, latent coordinates).
    yd, ydd : ndarray, shape (T, D)
        First and second time derivatives (units per second, per second squared).
    x : ndarray, shape (T,)
        The canonical phase at each sample (1 at the start, decaying to 0).
    """

    t: np.ndarray
    y: np.ndarray
    yd: np.ndarray
    ydd: np.ndarray
    x: np.ndarray

    def __len__(self) -> int:
        return len(self.t)

    @property
    def duration(self) -> float:
        """Seconds."""
        return float(self.t[-1] - self.t[0])

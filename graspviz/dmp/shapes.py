"""Normalised demonstration trajectories and their mean (seed 001, Fig. 5).

"The trajectories have been shifted and scaled to start at zero and end at one, in order to
allow for easier comparison of their shapes" (seed 001, Fig. 5). :func:`normalised_shapes`
resamples every demonstration ``i`` onto a common normalised time ``u = t / T_i`` in
``[0, 1]`` and scales each dimension ``d`` to

    n_id(u) = (y_id(u) - y_id(0)) / a_id,     a_id = y_id(1) - y_id(0),

and returns their mean, which a DMP (amplitude 1, from 0 to 1) then learns.

The paper's mean is the plain mean of the normalised curves. A demonstration that barely
moves in a dimension (``a_id`` near zero: the third to fifth latent components of many
synthetic demonstrations move by a few hundredths of the first's amplitude, with either
sign) is divided by almost nothing, so its noise dominates a plain mean. graspviz's
default (``weighting="amplitude"``, a choice) is the least-squares common shape

    s_d(u) = sum_i a_id (y_id(u) - y_id(0)) / sum_i a_id^2

(the mean of the normalised curves weighted by ``a_id^2``), which needs no threshold.
``weighting="plain"`` is the paper's plain mean, over the demonstrations whose
``|a_id|`` is at least ``min_fraction`` of the largest in that dimension; the others are
left out (``included`` says which). The default ``min_fraction = 0.25`` is graspviz's
choice: the paper gives no threshold. Both are plotted in lesson 05.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._checks import check_array, check_int, check_real
from ..errors import InputError

__all__ = ["WEIGHTINGS", "NormalisedShapes", "normalised_shapes"]

#: How :func:`normalised_shapes` averages.
WEIGHTINGS = ("amplitude", "plain")


@dataclass(frozen=True)
class NormalisedShapes:
    """Normalised demonstrations and their mean.

    Attributes
    ----------
    u : ndarray, shape (T,)
        Normalised time, 0 to 1.
    normalised : ndarray, shape (N, T, D)
        ``n_id(u)`` (``nan`` where ``|a_id|`` is zero).
    amplitudes : ndarray, shape (N, D)
        ``a_id``, in the data's units.
    included : ndarray of bool, shape (N, D)
        Demonstrations in the plain mean (all of them with amplitude weighting, except
        those with ``a_id = 0``).
    mean : ndarray, shape (T, D)
        The shape the DMP learns: 0 at ``u = 0``, 1 at ``u = 1``.
    duration : float
        Mean duration of the demonstrations, s.
    weighting : str
    """

    u: np.ndarray
    normalised: np.ndarray
    amplitudes: np.ndarray
    included: np.ndarray
    mean: np.ndarray
    duration: float
    weighting: str


def normalised_shapes(t: np.ndarray, y: np.ndarray, n_samples: int | None = None,
                      weighting: str = "amplitude", min_fraction: float = 0.25
                      ) -> NormalisedShapes:
    """Normalise demonstrations ``y (N, T, D)`` at times ``t (N, T)`` (s) and average them
    (see the module docstring); ``n_samples`` points of normalised time (default ``T``)."""
    t = check_array("t", t)
    y = check_array("y", y)
    if y.ndim != 3 or t.shape != y.shape[:2] or t.shape[1] < 3:
        raise InputError(f"t must have shape (N, T) and y (N, T, D) with T >= 3, got "
                         f"{t.shape} and {y.shape}", "y", y)
    if np.any(np.diff(t, axis=1) <= 0):
        raise InputError("t must increase strictly along each demonstration", "t", t)
    if weighting not in WEIGHTINGS:
        raise InputError(f"weighting must be one of {WEIGHTINGS}, got {weighting!r}",
                         "weighting", weighting)
    min_fraction = check_real("min_fraction", min_fraction, 0.0, 1.0)
    N, T, D = y.shape
    n = T if n_samples is None else check_int("n_samples", n_samples, 3, 100_000)
    u = np.linspace(0.0, 1.0, n)
    span = t[:, -1] - t[:, 0]
    Y = np.empty((N, n, D))
    for i in range(N):
        ui = (t[i] - t[i, 0]) / span[i]
        for d in range(D):
            Y[i, :, d] = np.interp(u, ui, y[i, :, d])
    shifted = Y - Y[:, :1, :]
    a = shifted[:, -1, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        normalised = np.where(a[:, None, :] != 0, shifted / a[:, None, :], np.nan)
    largest = np.abs(a).max(axis=0)
    if np.any(largest == 0):
        d = int(np.flatnonzero(largest == 0)[0])
        raise InputError(f"no demonstration moves in dimension {d}: it has no shape to learn",
                         "y", y)
    if weighting == "amplitude":
        included = a != 0
        mean = np.einsum("nd,ntd->td", a, shifted) / np.sum(a ** 2, axis=0)
    else:
        included = np.abs(a) >= min_fraction * largest
        mean = np.nanmean(np.where(included[:, None, :], normalised, np.nan), axis=0)
    mean[0], mean[-1] = 0.0, 1.0
    return NormalisedShapes(u=u, normalised=normalised, amplitudes=a, included=included,
                            mean=mean, duration=float(span.mean()), weighting=weighting)

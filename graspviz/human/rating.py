"""Rating planned grasps by their likeness to a human's (seed 002, Sec. III-C, Eq. 3) and
ranking them.

Eq. 3: ``d_z = sqrt(sum_i (p_g_i,z - p_avg(h)_i,z)^2)``, over the fingers ``i``: only the
heights (object ``z``, up) of the planned grasp's fingertips against the participant's
mean. The paper explains the choice (Sec. V): its objects are symmetric, and a full
Euclidean criterion rejects grasps that are as human-like from another side. The paper's
alternatives are offered as criteria too:

* ``"d_z"``: Eq. 3;
* ``"euclidean"``: the full distance to the mean, ``sqrt(sum_i |p_g_i - p_avg(h)_i|^2)``;
* ``"nearest"``: that distance to the *nearest* single human grasp instead of the mean
  (the paper's idea of rating a grasp by whether any human grasp is close to it).

A hand with fewer fingers (the Allegro hand has no little finger) is rated over the fingers
it has, matched by name; a finger that never touched in the human data is left out. All
functions are vectorised over grasps: fingertips ``(N, F, 3)`` give ratings ``(N,)``. The
smaller the rating, the more human-like. :func:`rank` orders hypotheses by their ratings
alone (a stable sort, ties in the given order), so the order is a pure function of them.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from .reference import HumanReference

__all__ = ["CRITERIA", "Ranking", "d_z", "euclidean_distance", "nearest_distance", "rank",
           "rank_order", "rate"]

#: The rating criteria :func:`rate` accepts.
CRITERIA = ("d_z", "euclidean", "nearest")


def _tips(x, what: str) -> np.ndarray:
    a = np.asarray(x, dtype=float)
    if a.ndim not in (2, 3) or a.shape[-1] != 3:
        raise InputError(f"{what} must have shape (F, 3) or (N, F, 3), got {a.shape}", what, x)
    return a


def d_z(grasp_fingertips: np.ndarray, human_mean: np.ndarray) -> float | np.ndarray:
    """Eq. 3: ``sqrt(sum_i (p_g_i,z - p_h_i,z)^2)`` m, over fingers where both are finite.

    ``grasp_fingertips (F, 3)`` or ``(N, F, 3)`` and ``human_mean (F, 3)``, object frame,
    same finger order; returns a float or ``(N,)``.
    """
    g = _tips(grasp_fingertips, "grasp_fingertips")
    h = _tips(human_mean, "human_mean")
    if h.ndim != 2 or g.shape[-2] != h.shape[0]:
        raise InputError(f"human_mean must have shape ({g.shape[-2]}, 3) to match the grasp's "
                         f"fingers, got {h.shape}", "human_mean", human_mean)
    diff = g[..., 2] - h[:, 2]
    out = np.sqrt(np.nansum(diff ** 2, axis=-1))
    return float(out) if g.ndim == 2 else out


def euclidean_distance(grasp_fingertips: np.ndarray, human_mean: np.ndarray
                       ) -> float | np.ndarray:
    """``sqrt(sum_i |p_g_i - p_h_i|^2)`` m (the full-distance alternative to Eq. 3)."""
    g = _tips(grasp_fingertips, "grasp_fingertips")
    h = _tips(human_mean, "human_mean")
    if h.ndim != 2 or g.shape[-2] != h.shape[0]:
        raise InputError(f"human_mean must have shape ({g.shape[-2]}, 3), got {h.shape}",
                         "human_mean", human_mean)
    out = np.sqrt(np.nansum(np.sum((g - h) ** 2, axis=-1), axis=-1))
    return float(out) if g.ndim == 2 else out


def nearest_distance(grasp_fingertips: np.ndarray, human_grasps: np.ndarray
                     ) -> float | np.ndarray:
    """The full distance to the nearest of ``human_grasps (M, F, 3)``, m."""
    g = _tips(grasp_fingertips, "grasp_fingertips")
    single = g.ndim == 2
    g = g[None] if single else g
    h = np.asarray(human_grasps, dtype=float)
    if h.ndim != 3 or h.shape[1:] != g.shape[1:]:
        raise InputError(f"human_grasps must have shape (M, {g.shape[1]}, 3), got {h.shape}",
                         "human_grasps", human_grasps)
    valid = np.all(np.isfinite(h), axis=-1)                              # (M, F)
    hz = np.where(valid[..., None], h, 0.0)
    # |g - h|^2 summed over the fingers each human grasp has: g.g - 2 g.h + h.h
    gg = np.sum(g * g, axis=-1) @ valid.T.astype(float)                 # (N, M)
    gh = g.reshape(len(g), -1) @ hz.reshape(len(hz), -1).T              # (N, M)
    hh = np.sum(hz * hz, axis=(1, 2))
    out = np.sqrt(np.maximum(gg - 2.0 * gh + hh[None], 0.0).min(axis=1))
    return float(out[0]) if single else out


def _matched(hypotheses, human: HumanReference) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Hypothesis fingertips ``(N, F', 3)``, human mean ``(F', 3)`` and grasps
    ``(M, F', 3)`` over the fingers both have (and the human touched with)."""
    names = tuple(hypotheses[0].finger_names)
    if len({tuple(h.finger_names) for h in hypotheses}) > 1:
        raise InputError("all hypotheses must come from the same hand (same fingers)",
                         "hypotheses")
    idx = [(i, human.finger_names.index(n)) for i, n in enumerate(names)
           if n in human.finger_names and np.all(np.isfinite(human.mean[human.finger_names
                                                                         .index(n)]))]
    if not idx:
        raise InputError(f"the hand's fingers {names} share none with the human data's "
                         f"{human.finger_names}", "hypotheses", names)
    gi, hi = (list(v) for v in zip(*idx, strict=True))
    tips = np.stack([h.fingertips for h in hypotheses])[:, gi]
    return tips, human.mean[hi], human.grasps[:, hi]


def rate(hypotheses: Sequence, human: HumanReference, criterion: str = "d_z") -> np.ndarray:
    """Ratings ``(N,)`` m of ``hypotheses`` (each with ``fingertips (F, 3)`` in the object
    frame and ``finger_names``) against ``human`` (already scaled to the object) by
    ``criterion`` (:data:`CRITERIA`); smaller is more human-like."""
    if criterion not in CRITERIA:
        raise InputError(f"criterion must be one of {list(CRITERIA)}, got {criterion!r}",
                         "criterion", criterion)
    if len(hypotheses) == 0:
        return np.zeros(0)
    tips, mean, grasps = _matched(hypotheses, human)
    if criterion == "d_z":
        return d_z(tips, mean)
    if criterion == "euclidean":
        return euclidean_distance(tips, mean)
    return nearest_distance(tips, grasps)


def rank_order(ratings: np.ndarray) -> np.ndarray:
    """Indices ``(N,)`` that sort ``ratings`` ascending, ties in index order (stable)."""
    r = np.asarray(ratings, dtype=float)
    if r.ndim != 1 or np.any(np.isnan(r)):
        raise InputError("ratings must be a 1-D array without NaN", "ratings", ratings)
    return np.argsort(r, kind="stable")


@dataclass(frozen=True)
class Ranking:
    """Hypotheses in order of human-likeness.

    Attributes
    ----------
    hypotheses : list
        Most human-like first.
    ratings : ndarray, shape (N,)
        Their ratings, m, ascending.
    order : ndarray of int, shape (N,)
        ``order[k]`` is the index in the input of the ``k``-th ranked hypothesis.
    criterion : str
    """

    hypotheses: list
    ratings: np.ndarray
    order: np.ndarray
    criterion: str

    def __len__(self) -> int:
        return len(self.hypotheses)

    def __iter__(self):
        return iter(self.hypotheses)

    def __getitem__(self, k):
        return self.hypotheses[k]


def rank(hypotheses: Sequence, human: HumanReference, criterion: str = "d_z") -> Ranking:
    """Rate ``hypotheses`` against ``human`` and sort them, most human-like first."""
    ratings = rate(hypotheses, human, criterion)
    order = rank_order(ratings)
    return Ranking([hypotheses[i] for i in order], ratings[order], order, criterion)

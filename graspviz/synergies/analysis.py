"""Santello's analysis of demonstrations: per subject, on final postures, across objects.

Santello, Flanders and Soechting (1998) recorded each subject's static hand postures for
57 objects and ran one PCA per subject (their Table 2: PC1 63.9 %, PC1+2 84.4 % on
average, 77.6 to 89.3 % per subject). Seed 001 instead fits one PCA per grasp type on
whole reach-and-grasp trajectories pooled over its nine subjects. This module gives the
pieces to compare the two and to see what the components hold:

* :func:`per_subject_variance`: one PCA per subject on the final postures (all the objects
  the subject grasped), as Santello et al. did;
* :func:`reconstruction_error`: how far the final postures lie from their reconstruction
  with ``k`` components, for ``k = 1 .. n`` (RMS over joints, degrees), each subject's
  postures reconstructed from a space fitted on the other subjects (leave one subject
  out), so that adding components cannot fit noise for free;
* :func:`size_variance_share`: the share of the final-posture variance that the object's
  size explains (least-squares polynomial in ``object_size``), per grasp type with
  :func:`size_variance_shares`.

All on joint angles in radians of the hand the demonstrations are mapped to
(:func:`graspviz.synergies.map_to_robot`; the human-like hand by default).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._checks import check_int
from ..demos import Demonstrations
from .mapping import hand_name, map_to_robot

__all__ = ["SubjectVariance", "per_subject_variance", "reconstruction_error",
           "size_variance_share", "size_variance_shares"]


def _finals(demos: Demonstrations, hand: str) -> np.ndarray:
    q = demos.final_postures()
    name = hand_name(hand)
    return q if name == demos.hand else map_to_robot(q, name)


def _variance_ratios(X: np.ndarray) -> np.ndarray:
    """Explained variance ratio of every principal component of ``X (N, n)``."""
    s = np.linalg.svd(X - X.mean(axis=0), compute_uv=False)
    var = s**2
    total = var.sum()
    return var / total if total > 0 else var


@dataclass(frozen=True)
class SubjectVariance:
    """One PCA per subject on final postures (:func:`per_subject_variance`).

    Attributes
    ----------
    subjects : ndarray of int, shape (S,)
    n_postures : ndarray of int, shape (S,)
        Final postures per subject.
    ratios : ndarray, shape (S, n)
        Explained variance ratio of each subject's components (``n = min(postures,
        joints)``; a subject with fewer postures is padded with 0).
    """

    subjects: np.ndarray
    n_postures: np.ndarray
    ratios: np.ndarray

    @property
    def cumulative(self) -> np.ndarray:
        """Cumulative ratios ``(S, n)``."""
        return np.cumsum(self.ratios, axis=1)

    @property
    def mean_cumulative(self) -> np.ndarray:
        """The subjects' mean cumulative ratio ``(n,)`` (as Santello's Table 2 reports)."""
        return self.cumulative.mean(axis=0)


def per_subject_variance(demos: Demonstrations, hand: str = "humanlike",
                         min_postures: int = 3) -> SubjectVariance:
    """Santello's analysis: one PCA per subject on the final postures across objects.

    Parameters
    ----------
    demos : Demonstrations
        Several subjects (e.g. every grasp type pooled: ``"multi"``).
    hand : str
        The hand the postures are mapped to first (default: as recorded).
    min_postures : int
        Subjects with fewer final postures are left out.
    """
    min_postures = check_int("min_postures", min_postures, 2)
    X = _finals(demos, hand)
    subjects = sorted(set(demos.subject.tolist()))
    keep, counts, rows = [], [], []
    for s in subjects:
        Xs = X[demos.subject == s]
        if len(Xs) >= min_postures:
            keep.append(s)
            counts.append(len(Xs))
            rows.append(_variance_ratios(Xs))
    if not rows:
        raise ValueError(f"no subject has {min_postures} or more final postures")
    n = max(len(r) for r in rows)
    ratios = np.array([np.pad(r, (0, n - len(r))) for r in rows])
    return SubjectVariance(np.array(keep), np.array(counts), ratios)


def reconstruction_error(demos: Demonstrations, hand: str = "humanlike",
                         max_components: int | None = None, cross_validate: bool = True
                         ) -> tuple[np.ndarray, np.ndarray]:
    """RMS error (degrees, over joints and postures) of final postures rebuilt from ``k``
    principal components, ``k = 1 .. max_components``.

    With ``cross_validate`` (default), each subject's postures are rebuilt from the space
    fitted on the other subjects' (leave one subject out); otherwise from the space fitted
    on all of them (the error then falls to 0 at ``k = n_joints``).

    Returns ``k (K,)`` and ``rms_deg (K,)``.
    """
    X = _finals(demos, hand)
    n = X.shape[1]
    K = n if max_components is None else check_int("max_components", max_components, 1, n)
    subjects = sorted(set(demos.subject.tolist()))
    if cross_validate and len(subjects) < 2:
        raise ValueError("cross-validation needs demonstrations of at least two subjects")
    folds = [(demos.subject != s, demos.subject == s) for s in subjects] if cross_validate \
        else [(np.ones(len(X), bool), np.ones(len(X), bool))]
    sq = np.zeros(K)
    count = 0
    for train, test in folds:
        mean = X[train].mean(axis=0)
        _, _, Vt = np.linalg.svd(X[train] - mean, full_matrices=False)
        D = X[test] - mean
        for k in range(1, K + 1):
            B = Vt[:k].T
            sq[k - 1] += np.sum((D - D @ B @ B.T) ** 2)
        count += D.size
    return np.arange(1, K + 1), np.degrees(np.sqrt(sq / count))


def size_variance_share(demos: Demonstrations, degree: int = 1, hand: str = "humanlike"
                        ) -> float:
    """Share of the final postures' variance (summed over joints) that a least-squares
    polynomial of ``degree`` in ``object_size`` explains: ``1 - SS_residual / SS_total``.

    One grasp type at a time: sizes mean radii for some types and half-widths for others.
    """
    degree = check_int("degree", degree, 1, 5)
    size = np.asarray(demos.object_size, dtype=float)
    if not np.all(np.isfinite(size)):
        raise ValueError("every demonstration needs a finite object_size")
    X = _finals(demos, hand)
    A = np.vander(size - size.mean(), degree + 1)
    coef, *_ = np.linalg.lstsq(A, X, rcond=None)
    total = np.sum((X - X.mean(axis=0)) ** 2)
    if total == 0:
        return 0.0
    return float(1.0 - np.sum((X - A @ coef) ** 2) / total)


def size_variance_shares(demos: Demonstrations, degree: int = 1, hand: str = "humanlike"
                         ) -> dict[str, float]:
    """:func:`size_variance_share` for each grasp type in ``demos``, in order of appearance."""
    types = list(dict.fromkeys(demos.grasp_type))
    return {g: size_variance_share(demos.select(grasp_type=g), degree, hand) for g in types}

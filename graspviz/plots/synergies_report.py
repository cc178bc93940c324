"""Lesson 03's printed tables (seed 001 A): the grasp types, how well the synthetic
demonstrations fit their objects, explained variance per grasp space and per subject,
reconstruction error, object-size variance.

Each table function returns text (lines joined by ``\\n``) that a lesson cell prints; the
numbers come from :mod:`graspviz.synergies` and :mod:`graspviz.demos`. Lengths are
metres in and millimetres out, variance shares fractions in and percent out.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from graspviz import demos as _demos
from graspviz import synergies
from graspviz.demos import Demonstrations
from graspviz.hypotheses.figure3 import surface_entry
from graspviz.synergies.analysis import SubjectVariance

from .synergies import wrist_pose

#: A joint value this close to a limit (rad) counts as at the limit.
AT_LIMIT = np.radians(0.5)
#: Santello et al.'s cumulative explained variance of PC1-4 (%), as seed 001 quotes it.
SANTELLO = (63.9, 84.4, 90.8, 94.9)


def grasp_types() -> str:
    """The grasp spaces graspviz fits, then each synthetic grasp type with its class and its
    Feix et al. taxonomy entry."""
    lines = [f"grasp spaces: {synergies.GRASP_TYPES}"]
    for g in _demos.SYNTHETIC_TYPES:
        lines.append(f"  {g:12s} {_demos.GRASP_CLASS[g]:12s} {_demos.TAXONOMY[g]}")
    return "\n".join(lines)


def chord(obj, direction: np.ndarray, far: float = 0.3) -> float:
    """The object's width (m) along the unit ``direction`` through its centre of mass: the
    distances to where the lines ``centre +- s direction`` leave it (bisection on the signed
    distance, up to ``far`` m each way)."""
    centre = np.asarray(obj.centre_of_mass, dtype=float)
    direction = np.asarray(direction, dtype=float)
    return float(sum(np.linalg.norm(surface_entry(obj, centre, sign * direction, far=far,
                                                  iterations=50) - centre)
                     for sign in (1.0, -1.0)))


@dataclass(frozen=True)
class DemoFit:
    """How one grasp type's demonstrations fit their objects (final postures).

    ``max_pad_gap`` m: largest ``|signed distance of a contact finger's tip - its pad
    half-thickness|``; ``at_limit``: fraction of joint values within :data:`AT_LIMIT` of a
    limit; ``max_aperture_misfit`` m: for opposition grasps the largest ``|aperture between
    the thumb and the opposing fingers' centre - the object's width along it|``, else
    ``None``."""

    grasp_type: str
    max_pad_gap: float
    at_limit: float
    max_aperture_misfit: float | None


def demonstration_fit(demos: Demonstrations, hand, grasp_type: str) -> DemoFit:
    """:class:`DemoFit` of the demonstrations of ``grasp_type`` in ``demos`` on ``hand``
    (a :class:`graspviz.robots.Hand`, the one the demonstrations were made with)."""
    d = demos.select(grasp_type=grasp_type)
    pad = 0.5 * np.array([hand.link_thickness[f][-1] for f in hand.finger_names])
    fingers = [hand.finger_names.index(f) for f in _demos.CONTACT_FINGERS[grasp_type]]
    opposing = _demos.OPPOSING.get(grasp_type)
    gaps, misfit = [], []
    for i in range(d.n_demos):
        obj = d.object(i)
        tips = hand.fingertips(d.q[i, -1], wrist_pose(d, i))
        gaps.append((obj.signed_distance(tips) - pad)[fingers])
        if opposing:
            opp = [hand.finger_names.index(f) for f in opposing]
            centre = tips[opp].mean(axis=0)
            span = np.linalg.norm(centre - tips[0])
            aperture = span - pad[0] - pad[opp].mean()
            misfit.append(aperture - chord(obj, (centre - tips[0]) / span))
    q = d.final_postures()
    at_limit = float(np.mean((q - hand.lower < AT_LIMIT) | (hand.upper - q < AT_LIMIT)))
    return DemoFit(grasp_type, float(np.max(np.abs(gaps))), at_limit,
                   float(np.max(np.abs(misfit))) if misfit else None)


def demonstration_fit_table(demos: Demonstrations, hand,
                            grasp_types: Sequence[str] | None = None) -> str:
    """One line of :func:`demonstration_fit` per grasp type (default: every synthetic one)."""
    lines = []
    for g in grasp_types or _demos.SYNTHETIC_TYPES:
        fit = demonstration_fit(demos, hand, g)
        line = (f"{g:12s} pads within {1e3 * fit.max_pad_gap:.1f} mm of the surface, "
                f"{100 * fit.at_limit:.1f} % of joint values at a limit")
        if fit.max_aperture_misfit is not None:
            line += f", aperture - width within {1e3 * fit.max_aperture_misfit:.1f} mm"
        lines.append(line)
    return "\n".join(lines)


def explained_variance_table(hand: str = "allegro") -> str:
    """PC1, PC1+2 and PC1-5's share of the variance (%) of each grasp space on ``hand``."""
    lines = []
    for g in synergies.GRASP_TYPES:
        r = synergies.grasp_space(g, hand).explained_variance_ratio
        lines.append(f"{g:12s} PC1 {100 * r[0]:5.1f} %   PC1+2 {100 * r[:2].sum():5.1f} %   "
                     f"PC1-5 {100 * r.sum():5.1f} %")
    return "\n".join(lines)


def subject_variance_table(result: SubjectVariance) -> str:
    """Per subject the cumulative explained variance of PC1-5 (%), then the mean of PC1-4
    beside Santello et al.'s (:data:`SANTELLO`)."""
    lines = []
    for s, n, c in zip(result.subjects, result.n_postures, 100 * result.cumulative,
                       strict=True):
        lines.append(f"subject {s}: {n} postures   PC1 {c[0]:5.1f} %   PC1+2 {c[1]:5.1f} %   "
                     f"PC1-3 {c[2]:5.1f} %   PC1-4 {c[3]:5.1f} %   PC1-5 {c[4]:5.1f} %")
    m = 100 * result.mean_cumulative
    lines.append(f"mean:      PC1 {m[0]:5.1f} %   PC1+2 {m[1]:5.1f} %   PC1-3 {m[2]:5.1f} %   "
                 f"PC1-4 {m[3]:5.1f} %   (Santello: {', '.join(map(str, SANTELLO))})")
    return "\n".join(lines)


def reconstruction_table(k: np.ndarray, rms: np.ndarray, chosen: int = 5,
                         rows: int = 10) -> str:
    """The RMS error (deg) with ``k`` components for the first ``rows`` values of ``k``
    (:func:`graspviz.synergies.reconstruction_error`), seed 001's ``chosen`` marked, then
    what going from 1 to ``chosen`` and from ``chosen`` to ``rows`` components gains."""
    lines = [f"{kk:2d} components: {e:5.2f} deg RMS"
             + ("   <- seed 001's choice" if kk == chosen else "")
             for kk, e in zip(k[:rows], rms[:rows], strict=True)]
    lines.append(f"going from {chosen} to {rows} components lowers the error by "
                 f"{rms[chosen - 1] - rms[rows - 1]:.2f} deg, from 1 to {chosen} by "
                 f"{rms[0] - rms[chosen - 1]:.2f} deg")
    return "\n".join(lines)


def size_shares_table(shares: Mapping[str, float]) -> str:
    """Per grasp type the share (%) of its final-posture variance that the object's size
    explains (:func:`graspviz.synergies.size_variance_shares`)."""
    return "\n".join(f"{g:12s} {100 * s:5.1f} % of the final-posture variance"
                     for g, s in shares.items())

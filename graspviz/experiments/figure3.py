"""Seed 002's Figure 3 finding, measured: where the most human-like hypotheses sit.

The paper (Sec. IV-B): "for both objects the planned grasps most similar to the human grasps
with respect to the ``d_z`` rating are located somewhere between the top and the center of
mass of the objects, just as we would anticipate from the human grasping experiments."

:func:`figure3_finding` rates the hypotheses of the paper's cylinder and box by Eq. 3
against every synthetic participant's mean grasp
(:func:`graspviz.human.synthetic_recordings`, processed by :func:`graspviz.human.process`,
averaged by :func:`graspviz.human.human_reference` and scaled to the object as the
``rate`` stage does) and, for each object x participant x seed **case**, reports where the
``n_best`` best-rated hypotheses sit. A hypothesis' height is the mean height of its
fingertips, as a fraction of the span from the object's centre of mass (0) to its top (1);
the participant's height is the mean of its mean fingertips' heights in the same unit. A
case shows the finding when every one of the ``n_best`` lies strictly between 0 and 1.

The synthetic participants have no height preference (their index finger's height is drawn
uniformly over the heights where the hand fits on the object's side): whether a case shows
the finding is measured, not built in.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from .._checks import check_int
from ..errors import InputError
from ..human import PAPER_OBJECTS, human_reference, paper_object, process, rank
from ..human import synthetic_recordings as _recordings

__all__ = ["Figure3Case", "Figure3Finding", "figure3_finding", "relative_height"]


def relative_height(obj, z: np.ndarray | float) -> np.ndarray | float:
    """Height ``z`` (m, object frame, centre of mass at 0) as a fraction of the span from
    the centre of mass (0) to the top of ``obj`` (1)."""
    top = float(np.asarray(obj.bounds()[1], dtype=float)[2])
    return np.asarray(z, dtype=float) / top if np.ndim(z) else float(z) / top


@dataclass(frozen=True)
class Figure3Case:
    """One object x participant x seed case.

    Attributes
    ----------
    kind : str
        ``"cylinder"`` or ``"box"``.
    seed, participant : int
        Of :func:`graspviz.human.synthetic_recordings`.
    best_heights : ndarray, shape (n_best,)
        The best-rated hypotheses' mean fingertip heights, best first, as fractions of the
        centre-of-mass-to-top span.
    human_height : float
        The participant's mean fingertip height, same unit.
    best_ratings : ndarray, shape (n_best,)
        Their ``d_z``, m.
    """

    kind: str
    seed: int
    participant: int
    best_heights: np.ndarray
    human_height: float
    best_ratings: np.ndarray

    @property
    def between(self) -> bool:
        """All the best hypotheses strictly between the centre of mass and the top."""
        return bool(np.all((self.best_heights > 0.0) & (self.best_heights < 1.0)))


@dataclass(frozen=True)
class Figure3Finding:
    """Every case of :func:`figure3_finding`, in object, seed, participant order."""

    cases: tuple[Figure3Case, ...]
    n_best: int

    def __len__(self) -> int:
        return len(self.cases)

    @property
    def n_between(self) -> int:
        """How many cases show the paper's finding."""
        return sum(c.between for c in self.cases)

    @property
    def human_above(self) -> int:
        """In how many cases the participant's own mean fingertip height is above the
        centre of mass."""
        return sum(c.human_height > 0.0 for c in self.cases)

    def table(self) -> str:
        """One line per case."""
        lines = [f"{'object':8s} seed participant  human  best {self.n_best} (fraction of "
                 f"centre of mass -> top)  between"]
        for c in self.cases:
            best = " ".join(f"{h:+.2f}" for h in c.best_heights)
            lines.append(f"{c.kind:8s} {c.seed:4d} {c.participant:11d}  {c.human_height:+.2f}  "
                         f"{best:38s}  {'yes' if c.between else 'no'}")
        return "\n".join(lines)

    def summary(self) -> str:
        """How many cases show the finding, and where the participants held the objects."""
        return (f"the best {self.n_best} lie between the centre of mass and the top in "
                f"{self.n_between} of {len(self)} object x participant cases; the "
                f"participant's own mean fingertip height is above the centre of mass in "
                f"{self.human_above} of them")


def figure3_finding(hypotheses: Mapping[str, tuple[object, Sequence]],
                    seeds: Iterable[int] = (0,), n_best: int = 5, n_participants: int = 5,
                    n_trials: int = 10) -> Figure3Finding:
    """Measure the Figure 3 finding (see the module docstring).

    Parameters
    ----------
    hypotheses : mapping
        ``{"cylinder": (obj, hypotheses), "box": (obj, hypotheses)}`` (either or both): the
        object (its pose is ignored) and its grasp hypotheses
        (:class:`graspviz.hypotheses.GraspHypothesis`, object frame), e.g. from
        :func:`graspviz.hypotheses.generate` or a controller's ``hypotheses`` stage.
    seeds : iterable of int
        Seeds of :func:`graspviz.human.synthetic_recordings`.
    n_best : int
        How many of the best-rated to locate (5: graspviz's reading of the paper's "the
        planned grasps most similar to the human grasps", which gives no number).
    n_participants, n_trials : int
        Of the synthetic recordings (the paper: 5 and 10).
    """
    n_best = check_int("n_best", n_best, 1, 1000)
    seeds = [check_int("seed", s, 0, None) for s in seeds]
    if not hypotheses:
        raise InputError("hypotheses must name at least one of the paper's objects "
                         f"{list(PAPER_OBJECTS)}", "hypotheses", hypotheses)
    cases = []
    for kind, (obj, hyps) in hypotheses.items():
        if kind not in PAPER_OBJECTS:
            raise InputError(f"there are synthetic human grasps of {list(PAPER_OBJECTS)} only, "
                             f"got {kind!r}", "kind", kind)
        hyps = list(hyps)
        if len(hyps) < n_best:
            raise InputError(f"{len(hyps)} hypotheses of the {kind}, fewer than n_best = "
                             f"{n_best}", "n_best", n_best)
        recorded = paper_object(kind)
        for seed in seeds:
            grasps = [process(r) for r in _recordings(kind, n_participants, n_trials, seed)]
            for p in range(n_participants):
                human = human_reference(grasps, recorded, participant=p).scaled_to(obj)
                ranking = rank(hyps, human, "d_z")
                best = ranking.hypotheses[:n_best]
                heights = np.array([h.fingertips[:, 2].mean() for h in best])
                cases.append(Figure3Case(
                    kind, seed, p, relative_height(obj, heights),
                    relative_height(obj, float(np.nanmean(human.mean[:, 2]))),
                    np.asarray(ranking.ratings[:n_best], dtype=float)))
    return Figure3Finding(tuple(cases), n_best)

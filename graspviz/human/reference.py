"""The human reference a planned grasp is rated against (seed 002, Sec. III-C and IV-B).

"``p_avg(h)_i``: the i-th fingertip position of the average of all grasps h of one human test
subject" (Sec. III-C); "we chose to use the data from a single participant since averaging
final fingertip positions between participants will not lead to meaningful results"; "we
scaled up the human grasping data to fit the size of these test objects. Scaling ... was
performed with respect to the object's center of gravity, proportionally to the scaling of
the object size" (Sec. IV-B).

:func:`human_reference` averages one participant's contacts per finger (over the trials in
which that finger touched) in the object frame, whose origin is the centre of mass;
:meth:`HumanReference.scaled_to` scales them about it, per object axis, by the ratio of the
target object's extent to the recorded object's (a cylinder: its radius in ``x`` and
``y``, its height in ``z``; a box: each side). graspviz reads "proportionally to the
scaling of the object size" as this per-axis ratio; a single factor (the ratio of the
bounding-box diagonals) is the ``uniform=True`` alternative.

:func:`human_reference` checks that ``obj`` is the recorded object: processing projected
every contact onto the recorded object's surface, so each touching contact must lie within
:data:`SURFACE_TOL` (1 mm) of ``obj``'s surface (box grasps measured 4 mm off the paper's
cylinder on average, up to 15 mm; on their own object 1e-14 m).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from .processing import HumanGrasp
from .recording import FINGERS

__all__ = ["SURFACE_TOL", "HumanReference", "human_reference"]

#: Largest distance of a touching contact from the reference object's surface, m.
SURFACE_TOL = 1e-3


def _extent(obj) -> np.ndarray:
    low, high = obj.bounds()
    return np.asarray(high, dtype=float) - np.asarray(low, dtype=float)


@dataclass(frozen=True)
class HumanReference:
    """One participant's grasps of one object, for rating (object frame, m).

    Attributes
    ----------
    mean : ndarray, shape (5, 3)
        Per finger (:data:`FINGERS`), the mean contact over the trials it touched in
        (NaN for a finger that never touched).
    grasps : ndarray, shape (M, 5, 3)
        Every trial's contacts (NaN where the finger did not touch).
    kind : str
        The object's kind (``"cylinder"``, ``"box"``).
    extent : ndarray, shape (3,)
        The object's extent along its axes, m (what :meth:`scaled_to` scales from).
    scale : ndarray, shape (3,)
        The scale applied so far (1 for the recorded object).
    participant : int
    source : str
        Where the grasps come from (``"synthetic: ..."`` for generated recordings).
    """

    mean: np.ndarray
    grasps: np.ndarray
    kind: str
    extent: np.ndarray
    scale: np.ndarray
    participant: int
    source: str

    finger_names = FINGERS

    @property
    def is_synthetic(self) -> bool:
        """True when the grasps come from synthetic recordings."""
        return self.source.startswith("synthetic")

    def scaled_to(self, obj, uniform: bool = False) -> HumanReference:
        """The reference scaled about the centre of mass to fit ``obj`` (see the module
        docstring); ``obj`` must be of the same kind."""
        kind = getattr(obj, "kind", None)
        if kind != self.kind:
            raise InputError(f"human data recorded on a {self.kind} cannot be scaled to a "
                             f"{kind}", "obj", kind)
        target = _extent(obj)
        factor = target / self.extent
        if uniform:
            factor = np.full(3, np.linalg.norm(target) / np.linalg.norm(self.extent))
        return HumanReference(self.mean * factor, self.grasps * factor, self.kind, target,
                              self.scale * factor, self.participant, self.source)


def human_reference(grasps: Sequence[HumanGrasp], obj, participant: int | None = None
                    ) -> HumanReference:
    """Average one participant's processed grasps of ``obj`` (the recorded object).

    ``participant`` selects from ``grasps`` (default: all of them, which must then be one
    participant's). ``obj`` must be the object the grasps were recorded on (see the module
    docstring): a touching contact farther than :data:`SURFACE_TOL` from its surface is an
    :class:`~graspviz.errors.InputError`.
    """
    if not hasattr(obj, "signed_distance") or not hasattr(obj, "kind"):
        raise InputError(f"obj must be a graspviz.objects.Shape, got {type(obj).__name__}",
                         "obj", obj)
    chosen = [g for g in grasps if participant is None or g.participant == participant]
    if not chosen:
        raise InputError(f"no grasps of participant {participant}", "participant", participant)
    who = {g.participant for g in chosen}
    if len(who) > 1:
        raise InputError(f"grasps of several participants {sorted(who)}: the paper averages "
                         f"one participant's grasps (pass participant=...)", "participant",
                         sorted(who))
    contacts = np.array([np.where(g.touching[:, None], g.contacts, np.nan) for g in chosen])
    touching = contacts[~np.isnan(contacts[:, :, 0])]
    if touching.size:
        off = np.abs(obj.signed_distance(obj.to_world(touching)))
        if off.max() > SURFACE_TOL:
            raise InputError(f"the grasps' contacts lie up to {1000 * off.max():.1f} mm (mean "
                             f"{1000 * off.mean():.1f} mm) off the surface of this "
                             f"{obj.kind}, more than {1000 * SURFACE_TOL:g} mm: they were "
                             f"projected onto the recorded object, so obj is not it (grasps "
                             f"of another object?)", "obj", obj.kind)
    counts = np.sum(~np.isnan(contacts[:, :, 0]), axis=0)
    mean = np.full((len(FINGERS), 3), np.nan)
    hit = counts > 0
    mean[hit] = np.nansum(contacts[:, hit], axis=0) / counts[hit, None]
    sources = sorted({g.source.split(", participant")[0] for g in chosen})
    return HumanReference(mean, contacts, obj.kind, _extent(obj), np.ones(3), who.pop(),
                          "; ".join(sources) + f", participant {chosen[0].participant}")

"""The grasp library: default grasp spaces per type and hand, and record-your-own (seed 001, II-A).

:func:`grasp_space` gives the default space of a grasp type (:data:`GRASP_TYPES`) for a
hand, fitted on the **synthetic** demonstrations of :mod:`graspviz.demos`
(:func:`default_demonstrations`, cached). :class:`GraspLibrary` holds datasets and spaces
per type and lets a student record new postures, even a brand-new grasp type
(record-your-own); :func:`graspviz.exercises.check_record_exercise` grades such a type.
Grasp types: ``"multi"`` (all demonstrations pooled) and the types of the GRASP taxonomy of
Feix et al. (2016) that the generator models (:data:`graspviz.demos.TAXONOMY`): seed 001's
tripod, surrounding and lateral, plus pinch, sphere and hook.
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING

import numpy as np

from ..demos import (
    SYNTHETIC_TYPES,
    Demonstrations,
    concatenate,
    record_posture,
    structured_jitter,
    synthetic_demonstrations,
)
from ..demos.shipped import shipped_demonstrations
from .mapping import hand_name
from .space import DEFAULT_COMPONENTS, FITTED_ON, GraspSpace, check_components, fit_space

if TYPE_CHECKING:  # for annotations only: graspviz.robots imports Pinocchio
    from ..robots import Hand

#: Grasp types with a default grasp space (``"multi"`` pools all demonstrations).
GRASP_TYPES: tuple[str, ...] = ("multi", *SYNTHETIC_TYPES)


def _check_type(grasp_type: str, extra: tuple[str, ...] = ()) -> str:
    valid = GRASP_TYPES + tuple(extra)
    if grasp_type not in valid:
        raise ValueError(f"unknown grasp type {grasp_type!r}; grasp types are {valid}")
    return grasp_type


@functools.lru_cache(maxsize=64)
def _default_space(grasp_type: str, hand: str, n_components: int, on: str,
                   seed: int) -> GraspSpace:
    demos = default_demonstrations(grasp_type, seed)
    return fit_space(demos, hand, n_components, on, grasp_type=grasp_type)


@functools.lru_cache(maxsize=16)
def _default_demos(grasp_type: str, seed: int) -> Demonstrations:
    if grasp_type == "multi":
        return concatenate([_default_demos(g, seed) for g in SYNTHETIC_TYPES])
    # the shipped copy of the generator's output (graspviz.demos.shipped: read, not
    # generated); the generator itself for any other seed or model
    shipped = shipped_demonstrations(grasp_type, seed)
    return shipped if shipped is not None else synthetic_demonstrations(grasp_type, seed=seed)


def default_demonstrations(grasp_type: str, seed: int = 0) -> Demonstrations:
    """The (synthetic, cached) demonstrations behind :func:`grasp_space`: for seed 0 the
    generator's output as shipped in ``graspviz/data/demos`` (:mod:`graspviz.demos.shipped`),
    for any other seed the generator's output itself."""
    _check_type(grasp_type)
    return _default_demos(grasp_type, int(seed))


def grasp_space(grasp_type: str = "multi", hand: str | Hand = "allegro",
                n_components: int = DEFAULT_COMPONENTS, on: str = "trajectory",
                seed: int = 0) -> GraspSpace:
    """The default grasp space of a type for a hand (cached; the arrays are read-only).

    Fitted on :func:`graspviz.demos.synthetic_demonstrations` (nine synthetic subjects, so
    the space's ``notes`` say synthetic), mapped to ``hand`` by
    :func:`graspviz.synergies.map_to_robot`.

    Parameters
    ----------
    grasp_type : str
        One of :data:`GRASP_TYPES`.
    hand : str or Hand
        ``"allegro"`` or ``"humanlike"``.
    n_components : int
        1 to the hand's number of joints (default 5, seed 001).
    on : str
        ``"trajectory"`` (default, seed 001) or ``"final"``.
    """
    _check_type(grasp_type)
    if on not in FITTED_ON:
        raise ValueError(f"on must be one of {FITTED_ON}, got {on!r}")
    return _default_space(grasp_type, hand_name(hand), check_components(n_components), on,
                          int(seed))


class GraspLibrary:
    """Demonstrations and fitted grasp spaces per grasp type, with recording.

    The built-in types start with the synthetic demonstrations of :func:`grasp_space`;
    :meth:`record` adds a posed posture of the human-like hand to a type, built-in or new
    (a brand-new name creates a custom type), and drops the fitted spaces it changes
    (that type's and ``"multi"``'s), so the next :meth:`space` call refits on the spot.
    ``"multi"`` pools every demonstration, recorded ones included.

    A type with fewer than ``min_demos`` (default ``2 * n_components``) recorded
    demonstrations and no synthetic ones is completed according to ``few``:

    * ``"jitter"`` (default): padded with copies of the recorded postures perturbed by the
      structured noise (:func:`graspviz.demos.structured_jitter`), so the
      space always has ``n_components`` components; its ``notes`` say how many were padded;
    * ``"reduce"``: fitted on the recorded data alone with as many components as they
      support (``notes`` say so).

    Parameters
    ----------
    seed : int
        Seed of the synthetic data and of the padding.
    few : str
        ``"jitter"`` or ``"reduce"``.
    min_demos : int or None
        Recorded demonstrations below which ``few`` applies (default ``2 * n_components``).
    """

    def __init__(self, seed: int = 0, few: str = "jitter", min_demos: int | None = None,
                 n_steps: int = 50) -> None:
        if few not in ("jitter", "reduce"):
            raise ValueError(f"few must be 'jitter' or 'reduce', got {few!r}")
        self.seed, self.few, self.min_demos, self.n_steps = int(seed), few, min_demos, n_steps
        self._recorded: dict[str, list[Demonstrations]] = {}
        self._spaces: dict[tuple, GraspSpace] = {}

    def __repr__(self) -> str:
        rec = {k: len(v) for k, v in self._recorded.items()}
        return f"GraspLibrary(seed={self.seed}, few={self.few!r}, recorded={rec})"

    @property
    def grasp_types(self) -> tuple[str, ...]:
        """Built-in types then custom types, in order of creation."""
        return GRASP_TYPES + tuple(self.custom_types())

    def custom_types(self) -> list[str]:
        """Types that exist only through recordings."""
        return [g for g in self._recorded if g not in GRASP_TYPES]

    def n_recorded(self, grasp_type: str) -> int:
        """How many demonstrations were recorded for a type."""
        return len(self._recorded.get(grasp_type, []))

    def recorded(self, grasp_type: str) -> Demonstrations | None:
        """The recorded demonstrations of a type (``None`` if none)."""
        items = self._recorded.get(grasp_type)
        return concatenate(items) if items else None

    def demonstrations(self, grasp_type: str) -> Demonstrations:
        """All demonstrations of a type: synthetic (built-in types) plus recorded."""
        _check_type(grasp_type, tuple(self.custom_types()))
        parts = []
        if grasp_type == "multi":
            parts.append(default_demonstrations("multi", self.seed))
            parts += [d for items in self._recorded.values() for d in items]
        else:
            if grasp_type in GRASP_TYPES:
                parts.append(default_demonstrations(grasp_type, self.seed))
            parts += self._recorded.get(grasp_type, [])
        return concatenate(parts)

    def record(self, grasp_type: str, q_human: np.ndarray, *, object_name: str = "",
               object_size: float = float("nan"), subject: int = -1) -> Demonstrations:
        """Add a posed final posture of the human-like hand to a grasp type.

        ``q_human`` ``(20,)`` radians in the human-like hand's joint order, inside its
        limits. A new name creates a custom type (not ``"multi"``). The posture becomes a
        reach-and-grasp trajectory (:func:`graspviz.demos.record_posture`); the spaces of
        this type and of ``"multi"`` are refitted on the next :meth:`space` call. Returns
        the new demonstration.
        """
        if not isinstance(grasp_type, str) or not grasp_type.strip():
            raise ValueError(f"grasp_type must be a non-empty string, got {grasp_type!r}")
        if grasp_type == "multi":
            raise ValueError("record into a grasp type, not 'multi' (it pools all of them)")
        demo = record_posture(q_human, grasp_type, subject=subject, object_name=object_name,
                              object_size=object_size, n_steps=self.n_steps)
        self._recorded.setdefault(grasp_type, []).append(demo)
        self._forget_spaces(grasp_type)
        return demo

    def discard(self, grasp_type: str, last_only: bool = False) -> int:
        """Drop the recordings of a type (or only the last one); returns how many remain."""
        items = self._recorded.get(grasp_type, [])
        if last_only and items:
            items.pop()
        else:
            items.clear()
        if not items:
            self._recorded.pop(grasp_type, None)
        self._forget_spaces(grasp_type)
        return len(items)

    def _forget_spaces(self, grasp_type: str) -> None:
        for key in [k for k in self._spaces if k[0] in (grasp_type, "multi")]:
            del self._spaces[key]

    def space(self, grasp_type: str, hand: str | Hand = "allegro",
              n_components: int = DEFAULT_COMPONENTS, on: str = "trajectory") -> GraspSpace:
        """The grasp space of a type for a hand, fitted now if the data changed."""
        _check_type(grasp_type, tuple(self.custom_types()))
        name = hand_name(hand)
        k = check_components(n_components)
        if on not in FITTED_ON:
            raise ValueError(f"on must be one of {FITTED_ON}, got {on!r}")
        key = (grasp_type, name, k, on)
        if key in self._spaces:
            return self._spaces[key]
        if not self._recorded.get(grasp_type) and grasp_type != "multi" or (
                grasp_type == "multi" and not self._recorded):
            space = grasp_space(grasp_type, name, k, on, self.seed)
        elif grasp_type in GRASP_TYPES:
            space = fit_space(self.demonstrations(grasp_type), name, k, on, grasp_type)
        else:
            space = self._fit_custom(grasp_type, name, k, on)
        self._spaces[key] = space
        return space

    def _fit_custom(self, grasp_type: str, hand: str, k: int, on: str) -> GraspSpace:
        recorded = self.recorded(grasp_type)
        assert recorded is not None
        n_min = self.min_demos if self.min_demos is not None else 2 * k
        n = recorded.n_demos
        if self.few == "reduce" or n >= n_min:
            return fit_space(recorded, hand, k, on, grasp_type, allow_fewer=True)
        n_pad = n_min - n
        finals = recorded.final_postures()
        per = [n_pad // n + (1 if i < n_pad % n else 0) for i in range(n)]
        pads = []
        for i, count in enumerate(per):
            if count == 0:
                continue
            for q in structured_jitter(finals[i], count, seed=self.seed + 17 * i):
                pads.append(record_posture(
                    q, grasp_type, subject=-1, n_steps=self.n_steps,
                    source="recorded + structured jitter padding (graspviz.demos)"))
        data = concatenate([recorded, *pads])
        note = (f"padded {n} recorded demonstration(s) with {n_pad} jittered cop(ies) of "
                f"them (structured noise, graspviz.demos.structured_jitter) to reach {n_min}")
        return fit_space(data, hand, k, on, grasp_type, allow_fewer=True, notes=(note,))

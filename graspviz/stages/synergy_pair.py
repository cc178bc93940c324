"""Stage "synergy_pair": two hands driven by the same five synergy sliders (seed 001 A).

Lesson 03's comparison: for each hand of :data:`HANDS` (the human-like and the Allegro
hand), its grasp space of the ``grasp_type`` input (``q = m + K g``,
:func:`graspviz.synergies.grasp_space`) and the posture at the latent coordinates the
``synergy_fraction`` input means. A fraction ``s_k`` in ``[-1, 1]`` moves ``g_k`` across
that hand's latent range (the demonstrations' range): ``g = c + s h`` with ``c`` the
range's centre and ``h`` its half width, so "+1" is "as far as the demonstrations went"
for both hands. Joints that would leave their limits are clipped and listed.

The result also holds both postures with synergy 1 at -1 and at +1 (the other fractions
as they are), which the view frames. It draws both hands at their ``poses`` (given to
the stage, world ``(4, 4)`` per hand) and a label above each.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .._checks import check_array
from ..errors import InputError
from ..inputs import InputSpec
from ..pipeline import Stage, StageContext
from ..robots import load_hand
from ..synergies import GRASP_TYPES, grasp_space

__all__ = ["HANDS", "LABEL_HEIGHT", "SynergyPairResult", "SynergyPairStage", "latent_at"]

#: The two hands compared and their labels in the view.
HANDS = {"humanlike": "human-like hand", "allegro": "Allegro hand"}
#: Height of a label above its hand's palm origin, metres.
LABEL_HEIGHT = 0.09


@functools.lru_cache(maxsize=len(HANDS))
def _hand(name: str) -> Any:
    return load_hand(name)


def latent_at(space: Any, fraction: np.ndarray) -> np.ndarray:
    """Latent coordinates ``g (5,)`` at ``fraction (5,)`` of ``space``'s latent range:
    ``c + s h`` (centre ``c``, half width ``h``)."""
    centre = (space.latent_upper + space.latent_lower) / 2
    half = (space.latent_upper - space.latent_lower) / 2
    return centre + np.asarray(fraction, dtype=float) * half


@dataclass
class SynergyPairResult:
    """Per hand name: ``latent`` g (5,), ``postures`` (q (nq,) rad, clipped joints),
    ``variance_ratio`` (5,), and ``ends``: the postures with synergy 1 at -1 and +1."""

    grasp_type: str
    latent: dict[str, np.ndarray] = field(default_factory=dict)
    postures: dict[str, tuple[np.ndarray, list[str]]] = field(default_factory=dict)
    variance_ratio: dict[str, np.ndarray] = field(default_factory=dict)
    ends: dict[float, dict[str, np.ndarray]] = field(default_factory=dict)


class SynergyPairStage(Stage[SynergyPairResult]):
    """Both hands at the same synergy fractions (module docstring).

    Parameters
    ----------
    poses : dict of str to ndarray (4, 4)
        Where each hand of :data:`HANDS` stands (palm frame to world).
    """

    name = "synergy_pair"
    title = "Two hands, one set of synergies (seed 001 A)"
    inputs = ("grasp_type", "synergy_fraction")
    input_specs = (
        InputSpec("grasp_type", "surrounding", choices=GRASP_TYPES, doc="grasp type"),
        InputSpec("synergy_fraction", (0.0,) * 5,
                  doc="five synergy sliders, each in [-1, 1] of the latent range"),
    )

    def __init__(self, poses: dict[str, np.ndarray]) -> None:
        missing = [h for h in HANDS if h not in poses]
        if missing:
            raise InputError(f"poses must give a pose for each of {list(HANDS)}; missing "
                             f"{missing}", "poses", poses)
        self.poses = {h: check_array(f"poses[{h!r}]", poses[h], (4, 4), unit="m")
                      for h in HANDS}

    @staticmethod
    def hand_model(name: str) -> Any:
        """The :class:`graspviz.robots.Hand` called ``name`` of :data:`HANDS` (loaded once)."""
        if name not in HANDS:
            raise InputError(f"the hands compared are {list(HANDS)}, got {name!r}", "hand",
                             name)
        return _hand(name)

    def hand(self, name: str) -> Any:
        """The :class:`graspviz.robots.Hand` called ``name`` (:meth:`hand_model`)."""
        return self.hand_model(name)

    def check_input(self, controller, name: str, value: Any) -> Any:
        if name != "synergy_fraction":
            return super().check_input(controller, name, value)
        s = check_array("synergy_fraction", value, (5,))
        if np.any(np.abs(s) > 1.0):
            raise InputError(f"synergy_fraction must be in [-1, 1] each, got {s.tolist()}",
                             name, value)
        return s

    def run(self, ctx: StageContext) -> SynergyPairResult:
        grasp = ctx.inputs["grasp_type"]
        s = np.asarray(ctx.inputs["synergy_fraction"], dtype=float)
        out = SynergyPairResult(grasp)
        ends_s = {end: np.concatenate([[end], s[1:]]) for end in (-1.0, 1.0)}
        for name in HANDS:
            hand, space = self.hand(name), grasp_space(grasp, name)
            out.latent[name] = latent_at(space, s)
            out.postures[name] = hand.clip(space.to_joints(out.latent[name]))
            out.variance_ratio[name] = np.asarray(space.explained_variance_ratio)
            for end, fraction in ends_s.items():
                q, _ = hand.clip(space.to_joints(latent_at(space, fraction)))
                out.ends.setdefault(end, {})[name] = q
        return out

    def label_position(self, name: str) -> np.ndarray:
        """Where hand ``name``'s label stands (world, m): :data:`LABEL_HEIGHT` above the
        middle of the open hand (between its palm frame's origin and its fingertips), not
        above its wrist, so that it stays inside a view framed on the hands."""
        hand, T = self.hand(name), self.poses[name]
        middle = (T[:3, 3] + hand.fingertips(hand.q_open, T).mean(axis=0)) / 2
        return np.array([middle[0], middle[1], T[2, 3] + LABEL_HEIGHT])

    def draw(self, ctx: StageContext, result: SynergyPairResult, scene) -> None:
        for name, (q, _clipped) in result.postures.items():
            scene.add_robot(name, name, q, self.poses[name])
            scene.add_label(f"label/{name}", HANDS[name], self.label_position(name))

"""Stage "grasp_space": seed 001 A's PCA grasp space of the current grasp type and hand.

Fits (or fetches, when nothing changed) ``q = m + K g`` from the controller's grasp
library: the built-in types from the **synthetic** demonstrations of
:func:`graspviz.demos.synthetic_demonstrations` (seed 0), custom types from what the
student recorded. Once it has run, the controller's ``synergy`` input moves the hand.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..pipeline import Stage


@dataclass
class GraspSpaceResult:
    """The fitted space, for which type and hand, and its explained variance."""

    space: Any
    grasp_type: str
    hand: str

    @property
    def explained_variance_ratio(self) -> np.ndarray:
        """Share of the variance of each of the five components, shape ``(5,)``."""
        return np.asarray(self.space.explained_variance_ratio)


class GraspSpaceStage(Stage):
    """PCA grasp space (5 synergies) of the current grasp type for the current hand."""

    name = "grasp_space"
    title = "Grasp space (seed 001 A)"
    # "library" changes when the student records a demonstration (Controller.record)
    inputs = ("hand", "robot", "grasp_type", "library")
    options = {"fitted_on": "trajectory"}

    def applies(self, controller) -> bool:
        from ..synergies import mapped_hands

        return controller.hand.name in mapped_hands()

    def check_option(self, key: str, value: Any) -> Any:
        if key == "fitted_on":
            from ..synergies import FITTED_ON

            if value not in FITTED_ON:
                raise ValueError(f"option grasp_space.fitted_on must be one of "
                                 f"{list(FITTED_ON)}, got {value!r}")
            return value
        return super().check_option(key, value)

    def run(self, controller, options: dict[str, Any], progress) -> GraspSpaceResult:
        grasp_type = controller.grasp_type
        progress(0.2, f"fitting the {grasp_type} grasp space (synthetic demonstrations)")
        space = controller.grasp_library.space(grasp_type, controller.hand.name,
                                               on=options["fitted_on"])
        return GraspSpaceResult(space, grasp_type, controller.hand.name)

    def draw(self, controller, result: GraspSpaceResult, scene) -> None:
        ratio = result.explained_variance_ratio
        T = controller.T_hand_to_world
        scene.add_label("grasp_space/label",
                        f"{result.grasp_type}: PC1 {100 * ratio[0]:.0f} %, "
                        f"PC1+2 {100 * ratio[:2].sum():.0f} % (synthetic data)",
                        T[:3, 3] + np.array([0.0, 0.0, 0.12]))

"""Lesson 03's side-by-side synergy explorer: the human-like and Allegro hands in one view.

One grasp-type dropdown and five synergy sliders are the inputs of the ``synergy_pair``
stage (:class:`graspviz.stages.synergy_pair.SynergyPairStage`): both hands move at once
through their own grasp spaces (``q = m + K g``, seed 001 Sec. II-A). A slider's value
``s`` in ``[-1, 1]`` moves latent coordinate ``g_k`` across that hand's latent range (the
range of the demonstrations' coordinates), so "+1" means "as far as the demonstrations
went" for both hands. Joints that would leave their limits are clipped and listed.

Each hand is labelled in the 3-D view ("human-like hand", "Allegro hand"). The view frames
both hands as they are with synergy 1 at -1 and at +1 (the other sliders where they are,
from the stage's result) whenever the grasp type changes and on *Reset view*; the
controls are a fixed-width column, so the notes below them (e.g. the clipped joints)
never narrow the view.
"""

from __future__ import annotations

import html
from typing import Any

import ipywidgets as W
import numpy as np

from graspviz.controller import Controller, hand_pose_facing_down
from graspviz.scene import Scene
from graspviz.stages.synergy_pair import HANDS, LABEL_HEIGHT, SynergyPairStage

from ..joints import joint_label
from ..lesson_panel import CONTROLS_WIDTH, MIN_VIEW_WIDTH, LessonPanel
from ..viewer import Viewer

__all__ = ["CONTROLS_WIDTH", "HAND_LABELS", "HAND_OFFSETS", "LABEL_HEIGHT", "MIN_VIEW_WIDTH",
           "SynergyComparison", "VIEW_DIRECTION"]

#: World x of each hand's palm origin in the shared view, metres (the camera looks along
#: +y, so the human-like hand is on the left and the Allegro hand on the right).
HAND_OFFSETS = {"humanlike": -0.27, "allegro": 0.05}
#: Each hand's label in the 3-D view.
HAND_LABELS = HANDS
#: Viewing direction (world, target to camera): from the front (-y), a little above.
VIEW_DIRECTION = (0.0, -1.0, 0.55)
#: The stage the explorer runs.
STAGE = SynergyPairStage.name


class SynergyComparison(LessonPanel):
    """Both hands driven by the same five synergy sliders (see the module docstring)."""

    save_default = "synergies_two_hands.html"
    view_kind = "the two hands"

    def __init__(self, grasp_type: str = "surrounding", viewer: Viewer | None = None) -> None:
        stage = SynergyPairStage(poses=self._poses())
        super().__init__(Controller(stages=[stage], grasp_type=grasp_type),
                         viewer or Viewer(camera_position=(0.0, -0.34, 0.22), height="520px"))
        self.stage = stage
        self.poses = stage.poses
        self.hands = {name: stage.hand(name) for name in HANDS}
        style = {"description_width": "90px"}
        choices = self.controller.input_specs["grasp_type"].choices
        self.grasp_type = W.Dropdown(options=list(choices), value=grasp_type,
                                     description="grasp type", style=style)
        self.sliders = [self.slider(f"synergy {k + 1}", 0.0, -1.0, 1.0, 0.02, continuous=True)
                        for k in range(5)]
        self.info = W.HTML(layout=W.Layout(width="100%"))
        self.grasp_type.observe(lambda _c: self.attempt(self._new_type), names="value")
        for s in self.sliders:
            s.observe(lambda _c: self.attempt(self.update), names="value")
        self.build([self.grasp_type, *self.sliders, self.info])
        self.attempt(self._new_type)

    @staticmethod
    def _poses() -> dict[str, np.ndarray]:
        """Each hand palm down, 7 cm up, at its :data:`HAND_OFFSETS` x."""
        poses = {}
        for name in HANDS:
            T = hand_pose_facing_down(SynergyPairStage.hand_model(name), height=0.07)
            T[0, 3] = HAND_OFFSETS[name]
            poses[name] = T
        return poses

    @property
    def result(self) -> Any:
        """The ``synergy_pair`` stage's current result (``None`` before it runs)."""
        return self.controller.results.get(STAGE)

    def _run(self) -> Any:
        c = self.controller
        c.set(grasp_type=self.grasp_type.value,
              synergy_fraction=[s.value for s in self.sliders])
        return c.run_stage(STAGE) if STAGE not in c.results else c.results[STAGE]

    def latent(self, name: str) -> np.ndarray:
        """The latent coordinates ``g (5,)`` the sliders mean for hand ``name``."""
        return self._run().latent[name]

    def postures(self) -> dict[str, tuple[np.ndarray, list[str]]]:
        """Per hand, ``q (nq,)`` radians at the sliders and the joints that clipped."""
        return self._run().postures

    def _new_type(self) -> None:
        self.update()
        self.frame()

    def scene(self, postures: dict | None = None) -> Scene:
        """Both hands at ``postures`` (default: the sliders'), each with its label."""
        if postures is None:
            self._run()
            return self.stage_scene(STAGE)
        scene = Scene()
        for name, (q, _clipped) in postures.items():
            scene.add_robot(name, name, q, self.poses[name])
            scene.add_label(f"label/{name}", HAND_LABELS[name], self.stage.label_position(name))
        return scene

    def frame(self) -> dict:
        """Frame both hands as they are with synergy 1 at -1 and at +1 (the other
        sliders where they are), labels included (:meth:`Viewer.frame`); returns the
        framing."""
        result = self._run()
        ends = Scene()
        for end, postures in result.ends.items():
            for name, q in postures.items():
                ends.add_robot(f"{name}/at{end:+.0f}", name, q, self.poses[name])
        ends.labels.extend(self.stage_scene(STAGE).labels)
        return self.viewer.frame(ends, direction=VIEW_DIRECTION)

    def update(self) -> None:
        """Recompute both postures and redraw (one viewer message)."""
        result = self._run()
        notes = []
        for name, (_q, clipped) in result.postures.items():
            ratio = result.variance_ratio[name]
            note = (f"<b>{HAND_LABELS[name]}</b>: PC1 {100 * ratio[0]:.0f} %, PC1-5 "
                    f"{100 * ratio.sum():.0f} % of the variance")
            if clipped:
                shown = ", ".join(joint_label(j) for j in clipped)
                note += f"; clipped at limits: {html.escape(shown)}"
            notes.append(note)
        self.viewer.draw(self.stage_scene(STAGE))
        self.info.value = ("<br>".join(notes)
                           + "<br><i>grasp spaces fitted on synthetic demonstrations "
                             "(graspviz.demos.synthetic_demonstrations, seed 0)</i>")

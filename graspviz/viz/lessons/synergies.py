"""Lesson 03's side-by-side synergy explorer: the human-like and Allegro hands in one view.

One grasp-type dropdown and five synergy sliders drive both hands at once through their
own grasp spaces (``q = m + K g``, seed 001 Sec. II-A). A slider's value ``s`` in
``[-1, 1]`` moves latent coordinate ``g_k`` across that hand's latent range (the range of
the demonstrations' coordinates), so "+1" means "as far as the demonstrations went" for
both hands. Joints that would leave their limits are clipped and listed.
"""

from __future__ import annotations

import html

import ipywidgets as W
import numpy as np

from graspviz import robots, synergies
from graspviz.controller import hand_pose_facing_down
from graspviz.scene import Scene

from ..viewer import Viewer

#: World x of each hand's palm origin in the shared view, metres (the camera looks along
#: +y, so the human-like hand is on the left and the Allegro hand on the right).
HAND_OFFSETS = {"humanlike": -0.21, "allegro": 0.03}


class SynergyComparison:
    """Both hands driven by the same five synergy sliders (see the module docstring)."""

    def __init__(self, grasp_type: str = "surrounding", viewer: Viewer | None = None) -> None:
        self.viewer = viewer or Viewer(camera_position=(0.0, -0.34, 0.22))
        self.hands = {name: robots.load_hand(name) for name in HAND_OFFSETS}
        self.poses = {}
        for name, hand in self.hands.items():
            T = hand_pose_facing_down(hand, height=0.07)
            T[0, 3] = HAND_OFFSETS[name]
            self.poses[name] = T
        style = {"description_width": "90px"}
        self.grasp_type = W.Dropdown(options=list(synergies.GRASP_TYPES), value=grasp_type,
                                     description="grasp type", style=style)
        self.sliders = [W.FloatSlider(value=0.0, min=-1.0, max=1.0, step=0.02,
                                      description=f"synergy {k + 1}", style=style,
                                      continuous_update=True, layout=W.Layout(width="420px"))
                        for k in range(5)]
        self.info = W.HTML()
        self.error_area = W.HTML()
        self.grasp_type.observe(lambda _c: self._safe(self.update), names="value")
        for s in self.sliders:
            s.observe(lambda _c: self._safe(self.update), names="value")
        controls = W.VBox([self.grasp_type, *self.sliders, self.info, self.error_area])
        self.viewer.widget.layout = W.Layout(flex="1 1 auto", min_width="300px")
        self.widget = W.HBox([self.viewer.widget, controls])
        self._safe(self.update)

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)

    def _safe(self, fn) -> None:
        try:
            fn()
        except Exception as exc:  # noqa: BLE001 - every engine error reaches the panel
            self.error_area.value = (f'<div style="color:#a00"><b>{type(exc).__name__}:</b> '
                                     f"{html.escape(str(exc))}</div>")
        else:
            self.error_area.value = ""

    def latent(self, name: str) -> np.ndarray:
        """The latent coordinates ``g (5,)`` the sliders mean for hand ``name``."""
        space = synergies.grasp_space(self.grasp_type.value, name)
        s = np.array([sl.value for sl in self.sliders])
        centre = (space.latent_upper + space.latent_lower) / 2
        half = (space.latent_upper - space.latent_lower) / 2
        return centre + s * half

    def postures(self) -> dict[str, tuple[np.ndarray, list[str]]]:
        """Per hand, ``q (nq,)`` radians at the sliders and the joints that clipped."""
        out = {}
        for name, hand in self.hands.items():
            space = synergies.grasp_space(self.grasp_type.value, name)
            out[name] = hand.clip(space.to_joints(self.latent(name)))
        return out

    def update(self) -> None:
        """Recompute both postures and redraw (one viewer message)."""
        scene = Scene()
        notes = []
        for name, (q, clipped) in self.postures().items():
            scene.add_robot(name, name, q, self.poses[name])
            space = synergies.grasp_space(self.grasp_type.value, name)
            ratio = space.explained_variance_ratio
            note = (f"<b>{name}</b>: PC1 {100 * ratio[0]:.0f} %, PC1-5 "
                    f"{100 * ratio.sum():.0f} % of the variance")
            if clipped:
                note += f"; clipped at limits: {html.escape(', '.join(clipped))}"
            notes.append(note)
        self.viewer.draw(scene)
        self.info.value = ("<br>".join(notes)
                           + "<br><i>grasp spaces fitted on synthetic demonstrations "
                             "(graspviz.demos.synthetic_demonstrations, seed 0)</i>")

"""Lesson 03's side-by-side synergy explorer: the human-like and Allegro hands in one view.

One grasp-type dropdown and five synergy sliders drive both hands at once through their
own grasp spaces (``q = m + K g``, seed 001 Sec. II-A). A slider's value ``s`` in
``[-1, 1]`` moves latent coordinate ``g_k`` across that hand's latent range (the range of
the demonstrations' coordinates), so "+1" means "as far as the demonstrations went" for
both hands. Joints that would leave their limits are clipped and listed.

Each hand is labelled in the 3-D view ("human-like hand", "Allegro hand"). The view frames
both hands as they are with synergy 1 at -1 and at +1 (the other sliders where they are)
whenever the grasp type changes and on *Reset view*; the controls have a fixed width, so
the notes below them (e.g. the clipped joints) never narrow the view.
"""

from __future__ import annotations

import html

import ipywidgets as W
import numpy as np

from graspviz import robots, synergies
from graspviz.controller import hand_pose_facing_down
from graspviz.scene import Scene

from ..viewer import Viewer
from ._guard import guarded

#: World x of each hand's palm origin in the shared view, metres (the camera looks along
#: +y, so the human-like hand is on the left and the Allegro hand on the right).
HAND_OFFSETS = {"humanlike": -0.21, "allegro": 0.03}
#: Each hand's label in the 3-D view.
HAND_LABELS = {"humanlike": "human-like hand", "allegro": "Allegro hand"}
#: Height of a label above its hand's palm origin, metres.
LABEL_HEIGHT = 0.09
#: Viewing direction (world, target to camera): from the front (-y), a little above.
VIEW_DIRECTION = (0.0, -1.0, 0.55)
#: Width of the controls column; the view takes the rest (at least ``MIN_VIEW_WIDTH``).
CONTROLS_WIDTH = "430px"
MIN_VIEW_WIDTH = "560px"


class SynergyComparison:
    """Both hands driven by the same five synergy sliders (see the module docstring)."""

    def __init__(self, grasp_type: str = "surrounding", viewer: Viewer | None = None) -> None:
        self.viewer = viewer or Viewer(camera_position=(0.0, -0.34, 0.22), height="520px")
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
        self.info = W.HTML(layout=W.Layout(width="100%"))
        self.error_area = W.HTML(layout=W.Layout(width="100%"))
        self.reset_view_button = W.Button(description="Reset view", icon="crosshairs",
                                          tooltip="frame both hands again",
                                          layout=W.Layout(width="110px"))
        self.reset_view_button.on_click(lambda _b: self._safe(self.frame))
        self.grasp_type.observe(lambda _c: self._safe(self._new_type), names="value")
        for s in self.sliders:
            s.observe(lambda _c: self._safe(self.update), names="value")
        controls = W.VBox([self.grasp_type, *self.sliders, self.reset_view_button, self.info,
                           self.error_area],
                          layout=W.Layout(width=CONTROLS_WIDTH, min_width=CONTROLS_WIDTH,
                                          flex="0 0 auto"))
        self.viewer.widget.layout = W.Layout(flex="1 1 auto", min_width=MIN_VIEW_WIDTH)
        self.widget = W.HBox([self.viewer.widget, controls], layout=W.Layout(width="100%"))
        self._safe(self._new_type)

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)

    def _safe(self, fn) -> None:
        guarded(self.error_area, fn)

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

    def _new_type(self) -> None:
        self.update()
        self.frame()

    def scene(self, postures: dict | None = None) -> Scene:
        """Both hands at ``postures`` (default: the sliders'), each with its label."""
        scene = Scene()
        for name, (q, _clipped) in (postures or self.postures()).items():
            scene.add_robot(name, name, q, self.poses[name])
            T = self.poses[name]
            scene.add_label(f"label/{name}", HAND_LABELS[name],
                            T[:3, 3] + np.array([0.0, 0.0, LABEL_HEIGHT]))
        return scene

    def frame(self) -> dict:
        """Frame both hands as they are with synergy 1 at -1 and at +1 (the other
        sliders where they are), labels included (:meth:`Viewer.frame`); returns the
        framing."""
        ends = Scene()
        for end in (-1.0, 1.0):
            for name, (q, _clipped) in self._postures_at(0, end).items():
                ends.add_robot(f"{name}/at{end:+.0f}", name, q, self.poses[name])
        for label in self.scene().labels:
            ends.labels.append(label)
        return self.viewer.frame(ends, direction=VIEW_DIRECTION)

    def _postures_at(self, k: int, value: float) -> dict[str, tuple[np.ndarray, list[str]]]:
        """Both postures with slider ``k`` at ``value`` (the sliders are not moved)."""
        s = np.array([sl.value for sl in self.sliders])
        s[k] = value
        out = {}
        for name, hand in self.hands.items():
            space = synergies.grasp_space(self.grasp_type.value, name)
            centre = (space.latent_upper + space.latent_lower) / 2
            half = (space.latent_upper - space.latent_lower) / 2
            out[name] = hand.clip(space.to_joints(centre + s * half))
        return out

    def update(self) -> None:
        """Recompute both postures and redraw (one viewer message)."""
        postures = self.postures()
        scene = self.scene(postures)
        notes = []
        for name, (_q, clipped) in postures.items():
            space = synergies.grasp_space(self.grasp_type.value, name)
            ratio = space.explained_variance_ratio
            note = (f"<b>{HAND_LABELS[name]}</b>: PC1 {100 * ratio[0]:.0f} %, PC1-5 "
                    f"{100 * ratio.sum():.0f} % of the variance")
            if clipped:
                note += f"; clipped at limits: {html.escape(', '.join(clipped))}"
            notes.append(note)
        self.viewer.draw(scene)
        self.info.value = ("<br>".join(notes)
                           + "<br><i>grasp spaces fitted on synthetic demonstrations "
                             "(graspviz.demos.synthetic_demonstrations, seed 0)</i>")

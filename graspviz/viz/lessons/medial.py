"""Lesson 07's explorer of the grid of medial spheres (seed 002, Sec. III-A).

An object dropdown (the paper's cylinder and box, a sphere) and sliders for the grid
resolution (mm), the filter's minimum radius (mm) and minimum object angle (deg) are the
input and options of the ``medial`` stage (:class:`graspviz.stages.medial.MedialStage`);
every change reruns it and the view draws what the stage draws: the object translucent,
every sphere centre coloured by its object angle (blue 0 deg to red 180 deg) with the
kept ones bigger, the largest kept spheres as translucent balls, and the local symmetry:
axes as black segments along the axis, planes as short black normals. The numbers below
come from the stage's result; engine errors go to the panel's error area.
"""

from __future__ import annotations

import math
from typing import Any

import ipywidgets as W

from graspviz.controller import Controller
from graspviz.scene import Scene
from graspviz.stages.medial import MEDIAL_OBJECTS, N_BALLS, MedialStage, angle_colors

from ..lesson_panel import LessonPanel
from ..viewer import Viewer

__all__ = ["N_BALLS", "OBJECTS", "MedialExplorer", "angle_colors"]

#: The objects the explorer offers.
OBJECTS = MEDIAL_OBJECTS
#: The stage the explorer runs.
STAGE = MedialStage.name


class MedialExplorer(LessonPanel):
    """Sliders bound to the ``medial`` stage (see the module docstring)."""

    save_default = "medial_spheres.html"
    #: From a little higher than the other views: the spheres inside show from above, and
    #: a tall object fills more of a wide view.
    view_direction = (0.55, -1.0, 0.9)

    def __init__(self, kind: str = "cylinder", viewer: Viewer | None = None) -> None:
        super().__init__(Controller(stages=[MedialStage()], medial_object=kind),
                         viewer or Viewer(camera_position=(0.25, -0.3, 0.2)))
        defaults = MedialStage.options
        self.kind = W.Dropdown(options=list(OBJECTS), value=kind, description="object",
                               style={"description_width": "150px"})
        self.resolution = self.slider("grid (mm)", 1000 * defaults["resolution"], 2.0, 10.0,
                                      0.5)
        self.min_radius = self.slider("min radius (mm)", 1000 * defaults["min_radius"], 0.0,
                                      35.0, 0.5)
        self.min_angle = self.slider("min object angle (deg)",
                                     math.degrees(defaults["min_angle"]), 0.0, 180.0, 5.0)
        self.info = W.HTML()
        for w in (self.kind, self.resolution, self.min_radius, self.min_angle):
            w.observe(lambda _change: self.update(), names="value")
        self.build([self.kind, self.resolution, self.min_radius, self.min_angle, self.info])
        self.update()
        self.attempt(self.frame)  # the object fills the view (Reset view does it again)

    @property
    def result(self) -> Any:
        """The ``medial`` stage's current result (``None`` before it runs or after an
        error)."""
        return self.controller.results.get(STAGE)

    @property
    def spheres(self) -> Any:
        """Every medial sphere of the current result."""
        return None if self.result is None else self.result.spheres

    @property
    def kept(self) -> Any:
        """The spheres the filter keeps."""
        return None if self.result is None else self.result.kept

    @property
    def symmetry(self) -> Any:
        """The kept spheres' local symmetry."""
        return None if self.result is None else self.result.symmetry

    def update(self) -> None:
        """Apply the controls, rerun the stage and redraw (errors to the panel)."""
        self.attempt(self._update)

    def scene(self) -> Scene:
        """What the view shows now: the stage's drawing (the object's frame lifted so that
        it rests on the floor)."""
        return self.stage_scene(STAGE)

    def _update(self) -> None:
        c = self.controller
        options = dict(c.inputs["options"])
        options[STAGE] = {"resolution": self.resolution.value / 1000,
                          "min_radius": self.min_radius.value / 1000,
                          "min_angle": math.radians(self.min_angle.value)}
        c.set(medial_object=self.kind.value, options=options)
        c.run_stage(STAGE)
        self.viewer.draw(self.scene())
        m, f, sym = self.spheres, self.kept, self.symmetry
        counts = ", ".join(f"{sym.count(k)} {k}" for k in ("axis", "plane", "point", "volume")
                           if sym.count(k))
        largest = f"{1000 * m.radii.max():.1f} mm" if len(m) else "-"
        self.info.value = (f"<b>{len(m)}</b> medial spheres (largest radius {largest}); the "
                           f"filter keeps <b>{len(f)}</b>; local symmetry: {counts or 'none'}")

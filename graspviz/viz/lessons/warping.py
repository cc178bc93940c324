"""Lesson 04's warp explorer: reshape the target mug and watch the contacts follow.

Sliders for the target mug's radius, height and handle size (``handle_radius``) and for
the number of points per shape, the handle's shape (round or square), a grasp-type menu
and a normal-constraint switch. Each change is one call on the controller
(``set(object_size=...)``, the ``warp`` stage's options, its ``warp_grasp`` input), then
the ``warp`` stage runs again and the view draws the target mug and what the stage draws
(not the hand: this lesson has none): both mugs' points in the paper's Figure 4 colours
(unassigned ones grey), a subset of the correspondences as lines, and the contacts as
large spheres. Sliders report on release (a warp of 500 + 500 points takes a few tenths
of a second). An impossible mug (a handle too large for its height) or any other engine
error is shown in the panel's error area. The view toolbar saves the scene as HTML.
"""

from __future__ import annotations

from typing import Any

import ipywidgets as W
import numpy as np

from graspviz.controller import Controller
from graspviz.stages.warp import HANDLE_SHAPES

from ..lesson_panel import LessonPanel
from ..viewer import Viewer

__all__ = ["CAMERA", "HANDLE_MM", "HEIGHT_MM", "POINTS_RANGE", "RADIUS_MM", "WarpExplorer"]

#: Slider ranges (millimetres) and the number of points.
RADIUS_MM, HEIGHT_MM, HANDLE_MM = (28.0, 55.0), (70.0, 130.0), (18.0, 45.0)
POINTS_RANGE = (100, 2000)
#: The camera sees the source mug (left) and the target (right).
CAMERA = (-0.11, -0.42, 0.28)


class WarpExplorer(LessonPanel):
    """Target-mug sliders bound to the controller's ``warp`` stage (module docstring).

    Parameters
    ----------
    controller : Controller, optional
        Default: the human-like hand with a default mug as the target.
    viewer : Viewer, optional
        Default: a new in-notebook viewer.
    grasp_type : str
        The reference grasp whose contacts are warped.
    n_points : int
        Points per shape at the start.
    """

    save_default = "warp_explorer.html"
    view_direction = CAMERA

    def __init__(self, controller: Controller | None = None, viewer: Viewer | None = None,
                 grasp_type: str = "surrounding", n_points: int = 500) -> None:
        super().__init__(controller or Controller(object="mug"),
                         viewer or Viewer(camera_position=CAMERA))
        c = self.controller
        if c.inputs["object"] != "mug":
            c.set(object="mug")
        mug = c.object
        style = {"description_width": "150px"}
        self.radius = self.slider("radius (mm)", 1000 * mug.radius, *RADIUS_MM, 0.5,
                                  fmt=".1f")
        self.height = self.slider("height (mm)", 1000 * mug.height, *HEIGHT_MM, 1.0,
                                  fmt=".1f")
        self.handle = self.slider("handle size (mm)", 1000 * mug.handle_radius, *HANDLE_MM,
                                  0.5, fmt=".1f")
        self.n_points = self.slider("points per shape", n_points, *POINTS_RANGE, 100,
                                    kind="int")
        self.handle_shape = W.ToggleButtons(options=list(HANDLE_SHAPES),
                                            value=mug.handle_shape, description="handle",
                                            style=style)
        self.grasp_type = W.Dropdown(options=list(c.input_specs["warp_grasp"].choices),
                                     value=grasp_type, description="grasp type", style=style)
        self.normal_constraint = self.checkbox("normal constraint (pairs at most 90° apart)",
                                               True)
        self.summary = W.HTML()
        self.result: Any = None
        for w in (self.radius, self.height, self.handle, self.handle_shape, self.n_points,
                  self.grasp_type, self.normal_constraint):
            w.observe(lambda _change: self.update(), names="value")
        self.build([self.radius, self.height, self.handle, self.handle_shape, self.n_points,
                    self.grasp_type, self.normal_constraint, self.summary])
        self.update()

    def update(self) -> Any:
        """Apply the widgets to the controller, rerun the warp stage and redraw.

        Returns the stage's result (``None`` after an error, which the panel shows)."""
        c = self.controller

        def run() -> Any:
            sizes = dict(c.inputs["object_size"])
            sizes.update(radius=self.radius.value / 1000, height=self.height.value / 1000,
                         handle_radius=self.handle.value / 1000,
                         handle_shape=self.handle_shape.value)
            options = dict(c.inputs["options"])
            options["warp"] = {**options.get("warp", {}), "n_points": int(self.n_points.value),
                               "normal_constraint": bool(self.normal_constraint.value)}
            c.set(object_size=sizes, options=options, warp_grasp=self.grasp_type.value)
            return c.run_stage("warp")

        ok, result = self.attempt(run)
        if not ok:
            return None
        self.result = result
        self.viewer.draw(c.scene(include_hand=False))  # the object and the warp, no hand
        self.frame_if_needed()
        w = result.warp
        moved = 1000 * result.contacts.projection_distance.max()
        flipped = int(np.sum(w.pair_angles > np.pi / 2))
        constraint = ("normal constraint <b>on</b> (pairs at most 90° apart)"
                      if self.normal_constraint.value else "normal constraint <b>off</b>")
        self.summary.value = (
            f"{constraint}: <b>{flipped}</b> pairs more than 90° apart; "
            f"<b>{len(w.pairs)}</b> pairs, <b>{len(w.unassigned_source)}</b> + "
            f"<b>{len(w.unassigned_target)}</b> unassigned (grey); alignment "
            f"{1000 * w.timings['alignment']:.0f} ms, assignment "
            f"{1000 * w.timings['assignment']:.0f} ms ({w.assignment.method}); contacts "
            f"moved at most {moved:.1f} mm onto the surface")
        return result

"""Lesson 04's warp explorer: reshape the target mug and watch the contacts follow.

Sliders for the target mug's radius, height and handle size (``handle_radius``) and for
the number of points per shape, the handle's shape (round or square), a grasp-type menu
and a normal-constraint switch. Each
change is one call on the controller (``set(object_size=...)`` or its stage options),
then the ``warp`` stage runs again and the view redraws: both mugs' points in the
paper's Figure 4 colours (unassigned ones grey), a subset of the correspondences as
lines, and the contacts as large spheres. Sliders report on release (a warp of 500 +
500 points takes a few tenths of a second). An impossible mug (a handle too large for
its height) or any other engine error is shown in the panel.
"""

from __future__ import annotations

import ipywidgets as W

from graspviz.controller import Controller
from graspviz.objects.mug import HANDLE_SHAPES
from graspviz.synergies import GRASP_TYPES

from ..viewer import Viewer
from ._guard import guarded

#: Slider ranges (millimetres) and the number of points.
RADIUS_MM, HEIGHT_MM, HANDLE_MM = (28.0, 55.0), (70.0, 130.0), (18.0, 45.0)
POINTS_RANGE = (100, 2000)
#: The camera sees the source mug (left) and the target (right).
CAMERA = (-0.11, -0.42, 0.28)


class WarpExplorer:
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

    def __init__(self, controller: Controller | None = None, viewer: Viewer | None = None,
                 grasp_type: str = "surrounding", n_points: int = 500) -> None:
        self.controller = controller or Controller(object="mug")
        c = self.controller
        if c.inputs["object"] != "mug":
            c.set(object="mug")
        self.viewer = viewer or Viewer(camera_position=CAMERA)
        mug = c.object
        style = {"description_width": "130px"}
        layout = W.Layout(width="430px")

        def slider(description, value, bounds, step):
            return W.FloatSlider(value=value, min=bounds[0], max=bounds[1], step=step,
                                 description=description, style=style, layout=layout,
                                 continuous_update=False, readout_format=".1f")

        self.radius = slider("radius (mm)", 1000 * mug.radius, RADIUS_MM, 0.5)
        self.height = slider("height (mm)", 1000 * mug.height, HEIGHT_MM, 1.0)
        self.handle = slider("handle size (mm)", 1000 * mug.handle_radius, HANDLE_MM, 0.5)
        self.n_points = W.IntSlider(value=n_points, min=POINTS_RANGE[0], max=POINTS_RANGE[1],
                                    step=100, description="points per shape", style=style,
                                    layout=layout, continuous_update=False)
        self.handle_shape = W.ToggleButtons(options=list(HANDLE_SHAPES),
                                            value=mug.handle_shape, description="handle",
                                            style=style)
        self.grasp_type = W.Dropdown(options=list(GRASP_TYPES), value=grasp_type,
                                     description="grasp type", style=style)
        self.normal_constraint = W.Checkbox(value=True, description="normal constraint "
                                            "(pairs at most 90° apart)")
        self.summary = W.HTML()
        self.error_area = W.HTML()
        self.result = None
        for w in (self.radius, self.height, self.handle, self.handle_shape, self.n_points,
                  self.grasp_type, self.normal_constraint):
            w.observe(lambda _change: self.update(), names="value")
        controls = W.VBox([self.radius, self.height, self.handle, self.handle_shape,
                           self.n_points, self.grasp_type, self.normal_constraint, self.summary,
                           self.error_area])
        self.viewer.widget.layout = W.Layout(flex="1 1 auto", min_width="300px")
        self.widget = W.HBox([self.viewer.widget, controls])
        self.update()

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)

    def update(self):
        """Apply the widgets to the controller, rerun the warp stage and redraw.

        Returns the stage's result (``None`` after an error, which the panel shows)."""
        c = self.controller

        def run():
            sizes = dict(c.inputs["object_size"])
            sizes.update(radius=self.radius.value / 1000, height=self.height.value / 1000,
                         handle_radius=self.handle.value / 1000,
                         handle_shape=self.handle_shape.value)
            options = dict(c.inputs["options"])
            options["warp"] = {**options.get("warp", {}), "n_points": int(self.n_points.value),
                               "normal_constraint": bool(self.normal_constraint.value)}
            c.set(object_size=sizes, options=options, warp_grasp=self.grasp_type.value)
            return c.run_stage("warp")

        ok, result = guarded(self.error_area, run)
        if not ok:
            return None
        self.result = result
        scene = c.scene()
        scene.robots = [r for r in scene.robots if r.name != "hand"]  # not this lesson's
        self.viewer.draw(scene)
        w = result.warp
        moved = 1000 * result.contacts.projection_distance.max()
        self.summary.value = (
            f"<b>{len(w.pairs)}</b> pairs, <b>{len(w.unassigned_source)}</b> + "
            f"<b>{len(w.unassigned_target)}</b> unassigned (grey); alignment "
            f"{1000 * w.timings['alignment']:.0f} ms, assignment "
            f"{1000 * w.timings['assignment']:.0f} ms ({w.assignment.method}); contacts "
            f"moved at most {moved:.1f} mm onto the surface")
        return result

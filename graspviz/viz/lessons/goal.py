"""Lesson 06's goal explorer: the damping W and the precisions C of Eq. 8, live.

Sliders for the damping ``W`` (one value for every unknown, log scale), the precision of
each finger's contact (``C``, 1/m², log scale), a switch between the paper's fixed ``W``
and graspviz's adaptive damping, and a menu of the warped grasp type. Each change is one
``controller.set(...)`` of the ``goal`` stage's options (the warp stays current), then
the stage runs again, the 3-D view redraws the controller's scene (contacts, the hand at
the goal, the fingertips' paths over the iterations, the animation from the downward
start) and the convergence plot is redrawn with the last few runs beside each other, so a
student sees what a larger ``W`` or a lower precision does. The view gets the panel's
width (at least 560 px); the controls and the plot are the column beside it. Engine
errors are shown in the panel's error area.
"""

from __future__ import annotations

import io
from typing import Any

import ipywidgets as W
import numpy as np
from matplotlib.figure import Figure

from graspviz.controller import Controller
from graspviz.plots import goal as plots

from ..lesson_panel import LessonPanel
from ..viewer import Viewer

__all__ = ["CAMERA", "KEEP_RUNS", "LOG_DAMPING", "LOG_PRECISION", "TYPES", "GoalExplorer"]

#: Slider ranges: log10 of the damping W and of the precisions (1/m²).
LOG_DAMPING, LOG_PRECISION = (-3.0, 3.0), (2.0, 6.0)
#: Runs kept in the convergence plot.
KEEP_RUNS = 4
#: Grasp types offered (Table I's).
TYPES = ("multi", "tripod", "surrounding", "lateral")
#: Where the camera looks from (world, from the mug towards the camera).
CAMERA = (0.25, -0.45, 0.35)


class GoalExplorer(LessonPanel):
    """Damping and precision sliders bound to the controller's ``goal`` stage.

    Parameters
    ----------
    controller : Controller, optional
        Default: the Allegro hand, a default mug, ``estimate_goal=True``.
    viewer : Viewer, optional
        Default: a new in-notebook viewer.
    grasp_type : str
        The warped reference grasp (one of :data:`TYPES`).
    n_points : int
        Points per shape of the warp (default controller only).
    """

    save_default = "goal_explorer.html"
    view_direction = CAMERA

    def __init__(self, controller: Controller | None = None, viewer: Viewer | None = None,
                 grasp_type: str = "multi", n_points: int = 400) -> None:
        super().__init__(controller or Controller(
            object="mug", hand="allegro", estimate_goal=True,
            options={"warp": {"n_points": n_points}}), viewer or Viewer(camera_position=CAMERA))
        c = self.controller
        if c.inputs["object"] != "mug" or not c.estimate_goal:
            c.set(object="mug", estimate_goal=True)
        defaults = c.stage("goal").options
        self.damping = self.slider("damping W", defaults["damping"], *LOG_DAMPING, 0.25,
                                   fmt=".3g", kind="log")
        self.precisions = [self.slider(f"C {f} (1/m²)", 1e4, *LOG_PRECISION, 0.25,
                                       fmt=".3g", kind="log")
                           for f in c.hand.finger_names]
        self.adaptive = self.checkbox("adaptive W (graspviz); off: the paper's fixed W",
                                      defaults["adaptive"])
        self.grasp_type = W.Dropdown(options=list(TYPES), value=grasp_type,
                                     description="grasp type",
                                     style={"description_width": "150px"})
        self.summary = W.HTML()
        self.figure = W.Image(format="png", layout=W.Layout(max_width="100%"))
        self.runs: dict[str, object] = {}
        self.result: Any = None
        for w in (self.damping, *self.precisions, self.adaptive, self.grasp_type):
            w.observe(lambda _change: self.update(), names="value")
        self.build([self.damping, *self.precisions, self.adaptive, self.grasp_type,
                    self.summary, self.figure])
        self.update()

    def precision_vector(self) -> np.ndarray:
        """The precisions per contact ``(F,)`` of the sliders, 1/m², in the hand's finger
        order."""
        return np.array([s.value for s in self.precisions])

    def update(self) -> Any:
        """Apply the widgets, rerun the ``goal`` stage, redraw the view and the plot.

        Returns the stage's result (``None`` after an error, which the panel shows)."""
        c = self.controller

        def run() -> Any:
            options = dict(c.inputs["options"])
            options["goal"] = {**options.get("goal", {}), "damping": float(self.damping.value),
                               "adaptive": bool(self.adaptive.value),
                               "precision": dict(zip(c.hand.finger_names,
                                                     map(float, self.precision_vector()),
                                                     strict=True))}
            c.set(options=options, warp_grasp=self.grasp_type.value)
            return c.run_stage("goal")

        ok, result = self.attempt(run)
        if not ok:
            return None
        self.result = result
        self.viewer.draw(c.scene())
        self.frame_if_needed()
        goal = result.goal
        precision = self.precision_vector()
        c_text = (f"{precision[0]:.0e}" if np.all(precision == precision[0])
                  else "/".join(f"{p:.0e}" for p in precision))
        damping = "adaptive" if self.adaptive.value else "fixed"
        label = f"{result.grasp_type}, W={self.damping.value:.3g} {damping}, C={c_text}"
        self.runs.pop(label, None)
        self.runs[label] = goal
        while len(self.runs) > KEEP_RUNS:
            self.runs.pop(next(iter(self.runs)))
        errors = ", ".join(f"{f} {1000 * e:.1f}" for f, e in zip(goal.fingers, goal.errors,
                                                                   strict=True))
        self.summary.value = (
            f"<b>{result.grasp_type}</b> space: mean error <b>{1000 * goal.mean_error:.2f} mm"
            f"</b> ({errors} mm) after <b>{goal.iterations}</b> iterations"
            f"{'' if goal.converged else ' (not converged)'}, "
            f"{'reached' if goal.reached else 'not reached'} (every fingertip within "
            f"{1000 * goal.reach_tol:g} mm), {goal.starts} start(s); "
            + ("graspviz's adaptive damping" if self.adaptive.value
               else "the paper's fixed W")
            + (f"; {_at_bound(goal.at_latent_bound)}" if goal.at_latent_bound else ""))
        fig = Figure(figsize=(5.4, 3.4))
        # fixed margins: a tight layout measured every tick label first, which cost more
        # than drawing the plot
        fig.subplots_adjust(left=0.12, right=0.98, bottom=0.15, top=0.97)
        plots.convergence(self.runs, ax=fig.add_subplot(1, 1, 1))
        buffer = io.BytesIO()
        fig.savefig(buffer, format="png", dpi=80)
        self.figure.value = buffer.getvalue()
        return result


def _at_bound(indices) -> str:
    """Which latent coordinates (0-based ``indices``) sit at the edge of the grasp space's
    range, in words, numbered from 1 as the synergy sliders are."""
    names = [f"g{k + 1}" for k in indices]
    listed = names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]
    verb = "sits" if len(names) == 1 else "sit"
    return (f"{listed} {verb} at the edge of the grasp space's range (the demonstrations' "
            f"range, widened by 10 %): the fit would go further")

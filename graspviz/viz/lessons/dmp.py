"""Lesson 05's panels (seed 001, Sec. II-C): one DMP with sliders, and the reach and grasp.

* :class:`DMPExplorer`: the ``dmp_demo`` stage
  (:class:`graspviz.stages.dmp_demo.DMPDemoStage`: a :class:`graspviz.dmp.DMP` fitted on a
  1-D minimum-jerk demonstration); sliders for the goal, the start, the duration ``tau``
  and the number of basis functions are its options: every change reruns it (a refit only
  for a new number of basis functions) and redraws the forcing term with the basis
  functions and the rollout against the demonstration; the summary gives the stage's
  reproduction error and final error to the goal. It draws 2-D plots with the toolbar of
  every panel: *Save HTML* saves both plots and the summary as a standalone page
  (:meth:`DMPExplorer.view_page`), *Reset view* redraws them (the plots have no zoom or
  pan; no slider moves).
* :class:`ReachExplorer`: a :class:`graspviz.controller.Controller` with Panda + Allegro and
  a 3-D :class:`graspviz.viz.Viewer`; a grasp-type dropdown and the **Run reach and grasp**
  button run the ``rollout`` stage (latent DMPs, differential IK, lift) and play it as an
  animation, with the wrist path coloured by phase; the view toolbar saves it as HTML.

Engine errors are shown in the panel's error area. Every action is a plain method, so
tests drive the panels headless.
"""

from __future__ import annotations

import base64
import html
import io
from typing import Any

import ipywidgets as W
import numpy as np

from graspviz.controller import Controller
from graspviz.plots import dmp as plots
from graspviz.stages.dmp_demo import DMPDemoStage, minimum_jerk_demo

from ..lesson_panel import LessonPanel
from ..viewer import Viewer

__all__ = ["CAMERA", "DMPExplorer", "ReachExplorer", "minimum_jerk_demo"]

#: Where the reach view looks from (world, m).
CAMERA = (0.9, -1.0, 0.8)
#: The stage the DMP explorer runs.
STAGE = DMPDemoStage.name


def _png(fig) -> bytes:
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=80)
    return buffer.getvalue()


class DMPExplorer(LessonPanel):
    """Goal, start, ``tau`` and number-of-basis sliders on the ``dmp_demo`` stage (see the
    module docstring)."""

    save_default = "dmp_explorer.html"
    view_kind = "the two plots"

    def __init__(self, n_basis: int = 30) -> None:
        super().__init__(Controller(stages=[DMPDemoStage()],
                                    options={STAGE: {"n_basis": n_basis}}))
        spec = {s.name: s for s in DMPDemoStage.option_specs}

        def slider(name: str, label: str, step: float, kind: str = "float") -> Any:
            s = spec[name]
            return self.slider(label, self.controller.options_for(STAGE)[name], s.low, s.high,
                               step, kind=kind)

        self.goal = slider("goal", "goal g", 0.05)
        self.start = slider("start", "start y0", 0.05)
        self.tau = slider("tau", "duration τ (s)", 0.05)
        self.n_basis = slider("n_basis", "basis functions N", 1, kind="int")
        self.summary = W.HTML()
        self.forcing_image = W.Image(format="png", layout=W.Layout(max_width="100%"))
        self.rollout_image = W.Image(format="png", layout=W.Layout(max_width="100%"))
        self.t, self.y = minimum_jerk_demo()
        for w in (self.goal, self.start, self.tau, self.n_basis):
            w.observe(lambda _change: self.update(), names="value")
        plots_box = W.VBox([self.forcing_image, self.rollout_image])
        self.build([self.goal, self.start, self.tau, self.n_basis, self.summary],
                   view=plots_box)
        self.update()

    @property
    def result(self) -> Any:
        """The ``dmp_demo`` stage's current result (``None`` before it runs)."""
        return self.controller.results.get(STAGE)

    @property
    def dmp(self) -> Any:
        """The fitted :class:`graspviz.dmp.DMP` (``None`` before the stage runs)."""
        return None if self.result is None else self.result.dmp

    @property
    def trajectory(self) -> Any:
        """The rollout to the sliders' goal (``None`` before the stage runs)."""
        return None if self.result is None else self.result.trajectory

    def update(self) -> None:
        """Rerun the stage for the sliders and redraw (errors to the panel)."""
        self.attempt(self._update)

    def frame(self) -> None:
        """Reset view: draw the plots again for the sliders (they have no zoom or pan)."""
        self._update()

    def view_page(self) -> str:
        """Save HTML: both plots (PNG, embedded) and the summary as a standalone page."""
        if self.result is None or not self.forcing_image.value:
            raise ValueError("nothing is drawn yet (see the error above)")
        images = "".join(
            f"<img alt='{alt}' style='max-width:100%' src='data:image/png;base64,"
            f"{base64.b64encode(image.value).decode('ascii')}'><br>"
            for alt, image in (("forcing term and basis functions", self.forcing_image),
                               ("rollouts", self.rollout_image)))
        return ("<!DOCTYPE html>\n<html><head><meta charset='utf-8'>"
                "<title>graspviz · one DMP</title></head><body style='font-family:sans-serif'>"
                f"<h3>graspviz · one DMP</h3>{images}"
                f"<p class='graspviz-summary'>{self.summary.value}</p></body></html>\n")

    def _update(self) -> None:
        c = self.controller
        options = dict(c.inputs["options"])
        options[STAGE] = {"goal": float(self.goal.value), "start": float(self.start.value),
                          "tau": float(self.tau.value), "n_basis": int(self.n_basis.value)}
        c.set(options=options)
        r = c.run_stage(STAGE)
        g, y0, tau = r.goal, r.start, r.tau
        a = g - y0
        rel = f"{r.final_error / abs(a):.1e} of the amplitude" if a != 0 else "g = y0: a = 0"
        self.summary.value = (
            f"N = {r.dmp.n_basis}: the demonstration is reproduced with RMS error "
            f"<b>{100 * r.rms:.3f} %</b> of its amplitude; the rollout to g = {g:.2f} from "
            f"y0 = {y0:.2f} over τ = {tau:.2f} s ends <b>{r.final_error:.1e}</b> from the goal "
            f"({rel}), speed {r.final_speed:.1e} /s")
        self.forcing_image.value = _png(plots.forcing_and_basis(r.dmp, r.t, r.y))
        self.rollout_image.value = _png(plots.rollouts(
            r.t, r.y, [("reproduction", r.reproduction),
                       (f"g={g:.2f}, y0={y0:.2f}, τ={tau:.2f}", r.trajectory)]))


class ReachExplorer(LessonPanel):
    """The reach and grasp of Panda + Allegro with latent DMPs, in the 3-D view."""

    save_default = "reach_and_grasp.html"
    view_kind = "the reach and grasp (with its animation)"

    def __init__(self, controller: Controller | None = None, viewer: Viewer | None = None,
                 grasp_type: str = "tripod") -> None:
        super().__init__(controller or Controller(robot="panda+allegro",
                                                  grasp_type=grasp_type),
                         viewer or Viewer(camera_position=CAMERA))
        c = self.controller
        self.grasp_type = W.Dropdown(options=list(c.input_specs["grasp_type"].choices),
                                     value=c.inputs["grasp_type"], description="grasp type")
        self.run_button = W.Button(description="Run reach and grasp",
                                   tooltip="latent DMPs, differential IK, lift",
                                   layout=W.Layout(width="200px"))
        self.summary = W.HTML()
        self.run_button.on_click(lambda _b: self.run())
        self.grasp_type.observe(lambda _change: self.reset(), names="value")
        self.build([self.grasp_type, self.run_button, self.summary])
        self.viewer.draw(c.scene())
        self.attempt(self.frame)  # the arm and the object fill the view

    @property
    def result(self) -> Any:
        """The ``rollout`` stage's result, or ``None``."""
        return self.controller.results.get("rollout")

    def reset(self) -> None:
        """Apply the grasp type (dropping the rollout) and redraw."""
        def go() -> None:
            self.controller.set(grasp_type=self.grasp_type.value)
            self.viewer.draw(self.controller.scene())
            self.summary.value = ""
        self.attempt(go)

    def run(self) -> None:
        """Run the rollout stage and play it."""
        def go() -> None:
            c = self.controller
            c.set(grasp_type=self.grasp_type.value)
            result = c.run_stage("rollout")
            self.viewer.draw(c.scene())
            self.frame()  # the wrist's path too
            r = result.reach
            self.summary.value = (
                f"{html.escape(result.goal_source)}<br>wrist at the grasp: "
                f"<b>{1000 * r.position_error:.2f} mm</b>, "
                f"{np.degrees(r.rotation_error):.2f}° from its goal; largest tracking error "
                f"{1000 * r.max_tracking_error:.2f} mm; {len(r.t)} samples over "
                f"{r.duration:.2f} s (reach {r.t[r.reach_end]:.2f} s, then lift)"
                + (f"<br>clipped hand joints: {html.escape(', '.join(r.clipped))}"
                   if r.clipped else ""))
        self.attempt(go)

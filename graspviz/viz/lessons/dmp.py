"""Lesson 05's panels (seed 001, Sec. II-C): one DMP with sliders, and the reach and grasp.

* :class:`DMPExplorer`: a :class:`graspviz.dmp.DMP` fitted on a 1-D minimum-jerk
  demonstration; sliders for the goal, the start, the duration ``tau`` and the number of
  basis functions refit and roll it out on every change and redraw the forcing term with
  the basis functions and the rollout against the demonstration; the summary gives the
  measured reproduction error and the final error to the goal.
* :class:`ReachExplorer`: a :class:`graspviz.controller.Controller` with Panda + Allegro and
  a 3-D :class:`graspviz.viz.Viewer`; a grasp-type dropdown and the **Run reach and grasp**
  button run the ``rollout`` stage (latent DMPs, differential IK, lift) and play it as an
  animation, with the wrist path coloured by phase.

Engine errors are shown in the panel. Every action is a plain method, so tests drive the
panels headless.
"""

from __future__ import annotations

import html
import io

import ipywidgets as W
import numpy as np

from graspviz.controller import Controller
from graspviz.dmp import DMP
from graspviz.plots import dmp as plots

from ..viewer import Viewer
from ._guard import guarded

__all__ = ["DMPExplorer", "ReachExplorer", "minimum_jerk_demo"]

#: Where the reach view looks from (world, m).
CAMERA = (0.9, -1.0, 0.8)


def minimum_jerk_demo(n: int = 101, duration: float = 1.0, y0: float = 0.0,
                      goal: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """The lesson's demonstration: ``t (n,)`` s and ``y (n, 1)``, minimum jerk."""
    t = np.linspace(0.0, duration, n)
    s = t / duration
    return t, (y0 + (goal - y0) * (10 * s**3 - 15 * s**4 + 6 * s**5))[:, None]


def _png(fig) -> bytes:
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=80)
    return buffer.getvalue()


class DMPExplorer:
    """Goal, start, ``tau`` and number-of-basis sliders on a 1-D DMP (see the module
    docstring)."""

    def __init__(self, n_basis: int = 30) -> None:
        style = {"description_width": "150px"}
        layout = W.Layout(width="480px")

        def slider(cls, value, lo, hi, step, label):
            return cls(value=value, min=lo, max=hi, step=step, description=label, style=style,
                       layout=layout, continuous_update=False)

        self.goal = slider(W.FloatSlider, 1.0, -1.0, 2.0, 0.05, "goal g")
        self.start = slider(W.FloatSlider, 0.0, -1.0, 2.0, 0.05, "start y0")
        self.tau = slider(W.FloatSlider, 1.0, 0.25, 3.0, 0.05, "duration τ (s)")
        self.n_basis = slider(W.IntSlider, n_basis, 1, 60, 1, "basis functions N")
        self.summary = W.HTML()
        self.error_area = W.HTML()
        self.forcing_image = W.Image(format="png", layout=W.Layout(max_width="100%"))
        self.rollout_image = W.Image(format="png", layout=W.Layout(max_width="100%"))
        self.t, self.y = minimum_jerk_demo()
        self.dmp: DMP | None = None
        self.trajectory = None
        for w in (self.goal, self.start, self.tau, self.n_basis):
            w.observe(lambda _change: self.update(), names="value")
        self.widget = W.VBox([self.goal, self.start, self.tau, self.n_basis, self.summary,
                              self.error_area, W.HBox([self.forcing_image,
                                                       self.rollout_image])])
        self.update()

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)

    def update(self) -> None:
        """Refit for the basis slider, roll out for the others, redraw (errors to the panel)."""
        guarded(self.error_area, self._update)

    def _update(self) -> None:
        if self.dmp is None or self.dmp.n_basis != self.n_basis.value:
            self.dmp = DMP(1, n_basis=self.n_basis.value).fit(self.t, self.y)
        dmp = self.dmp
        demo = dmp.rollout()
        rms = float(np.sqrt(np.mean((demo.y - self.y) ** 2)))
        g, y0, tau = self.goal.value, self.start.value, self.tau.value
        traj = dmp.rollout(y0=[y0], goal=[g], tau=tau)
        self.trajectory = traj
        a = g - y0
        final = abs(float(traj.y[-1, 0]) - g)
        rel = f"{final / abs(a):.1e} of the amplitude" if a != 0 else "g = y0: a = 0"
        self.summary.value = (
            f"N = {dmp.n_basis}: the demonstration is reproduced with RMS error "
            f"<b>{100 * rms:.3f} %</b> of its amplitude; the rollout to g = {g:.2f} from "
            f"y0 = {y0:.2f} over τ = {tau:.2f} s ends <b>{final:.1e}</b> from the goal "
            f"({rel}), speed {abs(float(traj.yd[-1, 0])):.1e} /s")
        self.forcing_image.value = _png(plots.forcing_and_basis(dmp, self.t, self.y))
        self.rollout_image.value = _png(plots.rollouts(
            self.t, self.y, [("reproduction", demo),
                             (f"g={g:.2f}, y0={y0:.2f}, τ={tau:.2f}", traj)]))


class ReachExplorer:
    """The reach and grasp of Panda + Allegro with latent DMPs, in the 3-D view."""

    def __init__(self, controller: Controller | None = None, viewer: Viewer | None = None,
                 grasp_type: str = "tripod") -> None:
        self.controller = controller or Controller(robot="panda+allegro",
                                                   grasp_type=grasp_type)
        c = self.controller
        self.viewer = viewer or Viewer(camera_position=CAMERA)
        from graspviz.synergies import GRASP_TYPES

        self.grasp_type = W.Dropdown(options=list(GRASP_TYPES), value=c.inputs["grasp_type"],
                                     description="grasp type")
        self.run_button = W.Button(description="Run reach and grasp",
                                   tooltip="latent DMPs, differential IK, lift",
                                   layout=W.Layout(width="200px"))
        self.summary = W.HTML()
        self.error_area = W.HTML()
        self.run_button.on_click(lambda _b: self.run())
        self.grasp_type.observe(lambda _change: self.reset(), names="value")
        # a fixed width: the summary's text must not squeeze the view when it appears
        controls = W.VBox([self.grasp_type, self.run_button, self.summary, self.error_area],
                          layout=W.Layout(width="360px", flex="0 0 360px"))
        self.viewer.widget.layout = W.Layout(flex="1 1 auto", min_width="300px")
        self.widget = W.HBox([self.viewer.widget, controls])
        self.viewer.draw(c.scene())

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)

    @property
    def result(self):
        """The ``rollout`` stage's result, or ``None``."""
        return self.controller.results.get("rollout")

    def _guard(self, fn) -> None:
        guarded(self.error_area, fn)

    def reset(self) -> None:
        """Apply the grasp type (dropping the rollout) and redraw."""
        def go():
            self.controller.set(grasp_type=self.grasp_type.value)
            self.viewer.draw(self.controller.scene())
            self.summary.value = ""
        self._guard(go)

    def run(self) -> None:
        """Run the rollout stage and play it."""
        def go():
            c = self.controller
            c.set(grasp_type=self.grasp_type.value)
            result = c.run_stage("rollout")
            self.viewer.draw(c.scene())
            r = result.reach
            self.summary.value = (
                f"{html.escape(result.goal_source)}<br>wrist at the grasp: "
                f"<b>{1000 * r.position_error:.2f} mm</b>, "
                f"{np.degrees(r.rotation_error):.2f}° from its goal; largest tracking error "
                f"{1000 * r.max_tracking_error:.2f} mm; {len(r.t)} samples over "
                f"{r.duration:.2f} s (reach {r.t[r.reach_end]:.2f} s, then lift)"
                + (f"<br>clipped hand joints: {html.escape(', '.join(r.clipped))}"
                   if r.clipped else ""))
        self._guard(go)

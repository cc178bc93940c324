"""Lesson 02's live explorer of the paper's planar preshape model (seed 000).

Sliders for the cylinder radius, the index finger's inclination and the palm thickness,
and Table 1's printed ``t3``, are the inputs and options of the ``planar_preshape``
stage (:class:`graspviz.stages.planar_preshape.PlanarPreshapeStage`: the radius is the
controller's ``object_size``, the others the stage's options); every change reruns the
stage and redraws the paper's Figure 3/4 and the wrap seen along the axis from its
result; both minima of Eq. 1 are printed below (the lower one drawn), with any finger
that does not wrap and any minimum that lies on a kink or a bound flagged. A radius the
hand cannot wrap, or any other engine error, is shown in the panel's error area.

The live drawing is a :class:`graspviz.viz.preshape_view.PreshapeView`: the browser draws
both panels as SVG from the result's numbers (a few kB), so a slider move costs the
optimisation and one small message, not a matplotlib figure. :func:`figure_png` still
gives the same two panels as a static matplotlib figure.

The panel has the toolbar of every panel: *Save HTML* saves the two panels as a standalone
page (:meth:`PreshapeExplorer.view_page`: the same SVG drawing code and the result's
numbers, with the summary; it opens without a kernel), and *Reset view* redraws them (the
figure has no zoom or pan: its axes are fitted to each result and the 3-D panel's
projection is fixed; no slider moves).
"""

from __future__ import annotations

import html
import io
import json
import math
import time
from typing import Any

import ipywidgets as W
from matplotlib.figure import Figure

from graspviz.controller import Controller
from graspviz.plots import preshape as plots
from graspviz.stages.planar_preshape import FINGER_NAMES, RADIUS_RANGE, PlanarPreshapeStage
from graspviz.viz.lesson_panel import LessonPanel
from graspviz.viz.preshape_view import PreshapeView, view_data

__all__ = ["RADIUS_RANGE", "PreshapeExplorer", "figure_page", "figure_png", "summary_html"]

#: The stage the explorer runs.
STAGE = PlanarPreshapeStage.name
#: Under the error: nothing of the previous radius stays drawn.
ERROR_NOTE = "nothing is drawn for this radius; move the slider back into range"


class PreshapeExplorer(LessonPanel):
    """Radius / inclination / palm-thickness sliders bound to the ``planar_preshape`` stage.

    Parameters
    ----------
    radius : float
        Initial cylinder radius, m (Table 1: 0.0255).
    """

    save_default = "preshape_explorer.html"
    view_kind = "the two panels"

    def __init__(self, radius: float = 0.0255) -> None:
        super().__init__(Controller(stages=[PlanarPreshapeStage()], object="cylinder",
                                    object_size={"radius": radius}))
        defaults = PlanarPreshapeStage.options
        self.radius = self.slider("radius (mm)", 1000 * radius, 1000 * RADIUS_RANGE[0],
                                  1000 * RADIUS_RANGE[1], 0.5)
        self.inclination = self.slider("index inclination (°)",
                                       math.degrees(defaults["inclination"]), -30.0, 30.0,
                                       1.0)
        self.palm = self.slider("palm thickness (mm)", 1000 * defaults["palm_thickness"],
                                10.0, 40.0, 0.5)
        self.printed = self.checkbox("Table 1's printed t3 = 25 mm", defaults["printed"])
        self.summary = W.HTML()
        # drawn in the browser from the result's numbers (no Output widget, no PNG)
        self.view = PreshapeView()
        self.result: Any = None
        for w in (self.radius, self.inclination, self.palm, self.printed):
            w.observe(lambda _change: self.update(), names="value")
        self.build([self.radius, self.inclination, self.palm, self.printed, self.summary],
                   view=self.view)
        self.update()

    def apply(self) -> None:
        """Set the controller's cylinder and the stage's options from the sliders."""
        c = self.controller
        options = dict(c.inputs["options"])
        options[STAGE] = {"inclination": math.radians(self.inclination.value),
                          "palm_thickness": self.palm.value / 1000,
                          "printed": bool(self.printed.value)}
        c.set(object_size={"radius": self.radius.value / 1000}, options=options)

    def update(self) -> Any:
        """Rerun the stage for the sliders' values and redraw (errors to the panel).

        On an error the summary, the drawing (:meth:`PreshapeView.clear`) and :attr:`result`
        are cleared, so that nothing of the previous radius stays on show beside the message.
        The summary changes before the drawing, so once the view reports a result drawn
        the summary beside it is that result's.
        """
        t0 = time.perf_counter()

        def run() -> tuple[Any, str]:
            self.apply()
            result = self.controller.run_stage(STAGE)
            return result, summary_html(result)  # before any widget changes

        ok, out = self.attempt(run, note=ERROR_NOTE)
        if not ok:
            self.result = None
            self.summary.value = ""
            self.view.clear()  # the old drawing leaves the page
            return None
        self.result, summary = out
        self.summary.value = summary
        self.view.show(self.result, compute_ms=1000 * (time.perf_counter() - t0))
        return self.result

    def frame(self) -> None:
        """Reset view: draw the current result again (the figure has no zoom or pan to
        reset); nothing to draw after an error."""
        if self.result is not None:
            self.view.show(self.result)

    def view_page(self) -> str:
        """Save HTML: the two panels of the current result as a standalone page
        (:func:`figure_page`)."""
        if self.result is None:
            raise ValueError("nothing is drawn (see the error above): move the slider back "
                             "into range, then save")
        return figure_page(self.result, self.summary.value)


def figure_page(result: Any, summary: str = "") -> str:
    """A standalone HTML page (opens from ``file://``, no kernel, no network) drawing
    ``result``'s two panels with the explorer's own SVG code (:class:`PreshapeView`'s
    front end) from :func:`~graspviz.viz.preshape_view.view_data`, ``summary`` (HTML)
    under them."""
    data = json.dumps({"id": 1, **view_data(result)}).replace("</", "<\\/")
    title = html.escape(f"graspviz · planar preshape, r = {1000 * result.radius:.1f} mm")
    return (
        "<!DOCTYPE html>\n<html><head><meta charset='utf-8'>"
        f"<title>{title}</title></head><body style='font-family:sans-serif'>"
        f"<h3>{title}</h3><div id='graspviz-figure'></div>"
        f"<p class='graspviz-summary'>{summary}</p>"
        "<script type='module'>\n" + PreshapeView._esm.replace("</script", "<\\/script")
        + f"\nconst DATA = {data};\n"
        "render({model: {get: () => DATA, on() {}, off() {}}, "
        "el: document.getElementById('graspviz-figure')});\n"
        "</script></body></html>\n")


def figure_png(result: Any) -> bytes:
    """The explorer's two panels of ``result`` (a planar
    :class:`~graspviz.preshape.PreshapeResult`) as a static matplotlib figure, PNG bytes:
    the paper's Figure 3/4 (3-D) and the wrap seen along the axis, each titled with the
    radius it shows (the live explorer draws the same in the browser,
    :mod:`graspviz.viz.preshape_view`)."""
    fig = Figure(figsize=(11, 4.5))
    r = 1000 * result.radius
    plots.joint_positions(result, f"r = {r:.1f} mm: x = {1000 * result.x:.1f} mm, "
                          f"α = {math.degrees(result.alpha):.1f}°",
                          ax=fig.add_subplot(1, 2, 1, projection="3d"))
    plots.side_view(result, ax=fig.add_subplot(1, 2, 2))
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=80)
    return buffer.getvalue()


def summary_html(result: Any) -> str:
    """Both minima of ``result`` as HTML lines: ``x`` (mm), ``alpha`` (deg), Eq. 1 (mm), which
    grasp, and the flags (did not converge, on a bound or kink, fingers that do not wrap)."""
    lines = []
    for k, m in enumerate(result.minima or (result,)):
        flags = []
        if not m.converged:
            flags.append("did not converge")
        if m.on_bound:
            flags.append(f"on a bound or kink: {html.escape(m.bound_reason)}")
        loose = [f for f, ok in zip(FINGER_NAMES, m.wrapped, strict=True) if not ok]
        if loose:
            flags.append(f"does not wrap: {', '.join(loose)}")
        flag = "".join(f" <b style='color:#a00'>({f})</b>" for f in flags)
        head = "optimum (the lower minimum, drawn)" if k == 0 else "other minimum"
        lines.append(
            f"{head}: <b>x = {1000 * m.x:.1f} mm</b>, <b>α = {math.degrees(m.alpha):.1f}°</b>, "
            f"objective <b>{1000 * m.objective:.2f} mm</b>, {html.escape(m.grasp)}{flag}")
    lines.append(f"{result.n_evaluations} evaluations, {result.model} reading")
    return "<br>".join(lines)

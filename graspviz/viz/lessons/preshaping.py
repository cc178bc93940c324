"""Lesson 02's live explorer of the paper's planar preshape model (seed 000).

Sliders for the cylinder radius, the index finger's inclination and the palm thickness
rerun :func:`graspviz.preshape.optimize_power_grasp` on every change and redraw the
paper's Figure 3/4 and the wrap seen along the axis; both minima of Eq. 1 are printed
below (the lower one drawn), with any finger that does not wrap and any minimum that lies
on a kink or a bound flagged. A radius the hand cannot wrap, or any other engine error, is
shown in the panel.

The live drawing is a :class:`graspviz.viz.preshape_view.PreshapeView`: the browser draws
both panels as SVG from the result's numbers (a few kB), so a slider move costs the
optimisation and one small message, not a matplotlib figure (about 190 ms of CPU per PNG).
:func:`figure_png` still gives the same two panels as a static matplotlib figure.
"""

from __future__ import annotations

import html
import io
import math
import time
from dataclasses import replace

import ipywidgets as W
from matplotlib.figure import Figure

from graspviz import preshape
from graspviz.plots import preshape as plots
from graspviz.viz.preshape_view import PreshapeView

#: Radius slider range of the lesson, metres (validated by the engine as well).
RADIUS_RANGE = (0.010, 0.060)


class PreshapeExplorer:
    """Radius / inclination / palm-thickness sliders bound to the planar optimiser.

    Parameters
    ----------
    radius : float
        Initial cylinder radius, m (Table 1: 0.0255).
    """

    def __init__(self, radius: float = 0.0255) -> None:
        style = {"description_width": "150px"}
        layout = W.Layout(width="480px")
        self.radius = W.FloatSlider(value=1000 * radius, min=1000 * RADIUS_RANGE[0],
                                    max=1000 * RADIUS_RANGE[1], step=0.5,
                                    description="radius (mm)", style=style, layout=layout,
                                    continuous_update=False)
        self.inclination = W.FloatSlider(value=0.0, min=-30.0, max=30.0, step=1.0,
                                         description="index inclination (°)", style=style,
                                         layout=layout, continuous_update=False)
        self.palm = W.FloatSlider(value=25.0, min=10.0, max=40.0, step=0.5,
                                  description="palm thickness (mm)", style=style,
                                  layout=layout, continuous_update=False)
        self.printed = W.Checkbox(value=False, description="Table 1's printed t3 = 25 mm")
        self.summary = W.HTML()
        self.error_area = W.HTML()
        # drawn in the browser from the result's numbers (no Output widget, no PNG)
        self.view = PreshapeView()
        self.result: preshape.PreshapeResult | None = None
        self._largest: dict[tuple[bool, float], float] = {}  # (printed, palm mm) -> m
        self._wraps: dict[tuple[bool, float], float] = {}  # largest radius seen to wrap, m
        for w in (self.radius, self.inclination, self.palm, self.printed):
            w.observe(lambda _change: self.update(), names="value")
        self.widget = W.VBox([self.radius, self.inclination, self.palm, self.printed,
                              self.summary, self.error_area, self.view])
        self.update()

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)

    def update(self) -> preshape.PreshapeResult | None:
        """Rerun the optimisation for the sliders' values and redraw (errors to the panel).

        On an error the summary, the drawing (:meth:`PreshapeView.clear`) and :attr:`result`
        are cleared, so that nothing of the previous radius stays on show beside the message.
        The summary changes before the drawing, so once the view reports a result drawn
        the summary beside it is that result's.
        """
        t0 = time.perf_counter()
        try:
            params = replace(preshape.HandParams.table1(printed=self.printed.value),
                             palm_thickness=self.palm.value / 1000)
            radius = self.radius.value / 1000
            # the largest wrappable radius is a bisection (about 25 ms) per hand, so a new
            # palm thickness asks can_wrap (one fixed-alpha search, about 2 ms) whether this
            # radius wraps, and a smaller radius of the same hand then wraps too (the
            # bisection's own assumption); the bisection runs only where it does not, and
            # the engine's check (cached) raises its CannotWrapError with the allowed range
            key = (bool(self.printed.value), float(self.palm.value))
            if key in self._largest:
                check = radius > self._largest[key]
            elif radius <= self._wraps.get(key, 0.0):
                check = False
            else:
                check = not preshape.can_wrap(radius, params)
                if check:
                    self._largest[key] = preshape.largest_wrappable_radius(params)
                else:
                    self._wraps[key] = radius
            result = preshape.optimize_power_grasp(
                radius, params, inclination=math.radians(self.inclination.value),
                check_wrap=check)
            summary = summary_html(result)  # before any widget changes: they change together
        except Exception as exc:  # noqa: BLE001 - every engine error reaches the panel
            self.result = None
            self.summary.value = ""
            self.view.clear()  # the old drawing leaves the page
            self.error_area.value = (
                '<div class="graspviz-explorer-error" style="color:#a00"><b>'
                f"{type(exc).__name__}:</b> {html.escape(str(exc))}<br><i>nothing is drawn "
                "for this radius; move the slider back into range</i></div>")
            return None
        self.result = result
        self.summary.value = summary
        self.error_area.value = ""
        self.view.show(result, compute_ms=1000 * (time.perf_counter() - t0))
        return result


def figure_png(result: preshape.PreshapeResult) -> bytes:
    """The explorer's two panels of ``result`` as a static matplotlib figure, PNG bytes: the
    paper's Figure 3/4 (3-D) and the wrap seen along the axis, each titled with the radius it
    shows (the live explorer draws the same in the browser, :mod:`graspviz.viz.preshape_view`)."""
    fig = Figure(figsize=(11, 4.5))
    r = 1000 * result.radius
    plots.joint_positions(result, f"r = {r:.1f} mm: x = {1000 * result.x:.1f} mm, "
                          f"α = {math.degrees(result.alpha):.1f}°",
                          ax=fig.add_subplot(1, 2, 1, projection="3d"))
    plots.side_view(result, ax=fig.add_subplot(1, 2, 2))
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=80)
    return buffer.getvalue()


def summary_html(result: preshape.PreshapeResult) -> str:
    """Both minima of ``result`` as HTML lines: ``x`` (mm), ``alpha`` (deg), Eq. 1 (mm), which
    grasp, and the flags (did not converge, on a bound or kink, fingers that do not wrap)."""
    lines = []
    for k, m in enumerate(result.minima or (result,)):
        flags = []
        if not m.converged:
            flags.append("did not converge")
        if m.on_bound:
            flags.append(f"on a bound or kink: {html.escape(m.bound_reason)}")
        loose = [f for f, ok in zip(preshape.FINGER_NAMES, m.wrapped, strict=True) if not ok]
        if loose:
            flags.append(f"does not wrap: {', '.join(loose)}")
        flag = "".join(f" <b style='color:#a00'>({f})</b>" for f in flags)
        head = "optimum (the lower minimum, drawn)" if k == 0 else "other minimum"
        lines.append(
            f"{head}: <b>x = {1000 * m.x:.1f} mm</b>, <b>α = {math.degrees(m.alpha):.1f}°</b>, "
            f"objective <b>{1000 * m.objective:.2f} mm</b>, {html.escape(m.grasp)}{flag}")
    lines.append(f"{result.n_evaluations} evaluations, {result.model} reading")
    return "<br>".join(lines)

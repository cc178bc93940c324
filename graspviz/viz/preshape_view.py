"""Lesson 02's preshape explorer drawn in the browser: the result's numbers in, SVG out.

:class:`PreshapeView` is an `anywidget <https://anywidget.dev>`_ whose front end
(``preshape_svg.js`` helpers, ``preshape_3d.js`` and ``preshape_view.js``, one ES module)
draws the same two panels as :func:`graspviz.viz.lessons.preshaping.figure_png` (the
paper's Figure 3/4 in 3-D and the wrap seen along the axis) as SVG. Python sends only the
data of one result (:func:`view_data`: joint and fingertip positions in mm, the cylinder,
``x``, ``alpha``, the other minimum, the flags), under 4 kB, instead of a PNG that
matplotlib renders on every redraw: a slider move costs the optimisation and one small
message.

The 3-D panel is a fixed parallel (orthographic) projection, from azimuth -60 degrees and
elevation 30 degrees (matplotlib's default view of the static figure), and says so.
After each drawing the view writes the update id of the data it drew into its
``data-graspviz-drawn`` attribute, in the animation frame that paints it (browser tests
time slider key -> drawn with it). An empty result (:meth:`PreshapeView.clear`) removes the
drawing.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import anywidget
import numpy as np
import traitlets

from graspviz.preshape import FINGER_NAMES, PreshapeResult, wrap_shortfall
from graspviz.scene import FINGER_COLORS

_HERE = Path(__file__).parent

#: Half length of the cylinder drawn in the 3-D panel, mm (as in the static figure).
CYLINDER_HALF_LENGTH_MM = 60.0

#: Azimuth and elevation of the 3-D panel's fixed projection, degrees.
VIEW_AZIMUTH_DEG, VIEW_ELEVATION_DEG = -60.0, 30.0


def _hex(color: tuple[float, float, float]) -> str:
    return "#" + "".join(f"{round(255 * c):02x}" for c in color)


def _mm(a: Any) -> Any:
    """Metres to mm, rounded to a micrometre, as nested lists of floats."""
    return np.round(1000.0 * np.asarray(a, dtype=float), 3).tolist()


def finger_label(result: PreshapeResult, k: int) -> str:
    """Legend text of finger ``k``: its name, and how far round it got if it does not wrap."""
    name = FINGER_NAMES[k]
    if result.wrapped.size and not result.wrapped[k]:
        return f"{name} (does not wrap: {wrap_shortfall(result.wrap.sweep[k])})"
    return name


def _minimum(m: Any) -> dict[str, Any]:
    return {"x_mm": round(1000 * m.x, 3), "alpha_deg": round(math.degrees(m.alpha), 3),
            "objective_mm": round(1000 * m.objective, 3), "on_bound": bool(m.on_bound),
            "bound_reason": m.bound_reason, "converged": bool(m.converged),
            "grasp": m.grasp}


def view_data(result: PreshapeResult) -> dict[str, Any]:
    """What :class:`PreshapeView` draws of ``result`` (every length in mm, angles in degrees).

    Keys: ``radius_mm``, ``x_mm``, ``alpha_deg``, ``objective_mm``, ``model``; ``cmc``
    ``(3,)`` and ``joints`` ``(4, 4, 3)`` (finger x [MCP, PIP, DIP, TIP] x xyz, paper's CMC
    frame); the cylinder (``axis_point`` ``(3,)``, unit ``axis_direction`` ``(3,)``,
    ``half_length_mm``); the section along the axis (``section`` ``(4, 4, 2)``, the axis at
    the origin, ``palm_y_mm``, ``palm_x_mm`` its two ends, ``half_width`` ``(4, 3)`` each
    link's half thickness, ``contact`` ``(4, 3)``: 1 touches, 0 at its joint limit);
    ``fingers``, ``colors`` (CMC first), ``labels``, ``wrapped`` ``(4,)``, ``sweep_deg``;
    ``other`` (the other minimum or ``None``), ``flags`` (words), the two panel ``titles``
    and ``view`` (azimuth, elevation of the 3-D projection).
    """
    wrap = result.wrap
    r = result.radius
    section = np.asarray(wrap.section, dtype=float)
    h0 = -section[0, 0, 1]
    half = np.maximum(np.asarray(wrap.bounds, dtype=float)[:, 1:] - r, 0.0)
    e = np.asarray(wrap.axis_direction, dtype=float)
    flags = []
    if not result.converged:
        flags.append("did not converge")
    if result.on_bound:
        flags.append(f"on a bound or kink: {result.bound_reason}")
    loose = [f for f, ok in zip(FINGER_NAMES, result.wrapped, strict=True) if not ok]
    if loose:
        flags.append(f"does not wrap: {', '.join(loose)}")
    minima = result.minima or (result,)
    r_mm, x_mm, a_deg = 1000 * r, 1000 * result.x, math.degrees(result.alpha)
    return {
        "radius_mm": round(r_mm, 3), "x_mm": round(x_mm, 3), "alpha_deg": round(a_deg, 3),
        "objective_mm": round(1000 * result.objective, 3), "model": result.model,
        "cmc": _mm(wrap.cmc), "joints": _mm(wrap.joints),
        "axis_point": _mm(wrap.axis_point),
        "axis_direction": np.round(e / np.linalg.norm(e), 9).tolist(),
        "half_length_mm": CYLINDER_HALF_LENGTH_MM,
        "section": _mm(section), "half_width": _mm(half),
        "contact": np.asarray(wrap.contact, dtype=int).tolist(),
        "palm_y_mm": round(-1000 * h0, 3),
        "palm_x_mm": _mm([section[:, 0, 0].min() - 0.08, section[:, 0, 0].max()]),
        "fingers": list(FINGER_NAMES),
        "colors": [_hex(FINGER_COLORS["cmc"])] + [_hex(FINGER_COLORS[f]) for f in FINGER_NAMES],
        "labels": [finger_label(result, k) for k in range(len(FINGER_NAMES))],
        "wrapped": [bool(w) for w in (result.wrapped if result.wrapped.size
                                       else np.ones(len(FINGER_NAMES), dtype=bool))],
        "sweep_deg": np.round(np.degrees(wrap.sweep), 3).tolist(),
        "other": _minimum(minima[1]) if len(minima) > 1 else None,
        "flags": flags,
        "titles": [f"r = {r_mm:.1f} mm: x = {x_mm:.1f} mm, α = {a_deg:.1f}°",
                   f"seen along the axis, r = {r_mm:.1f} mm ({result.model} reading)"],
        "view": [VIEW_AZIMUTH_DEG, VIEW_ELEVATION_DEG],
    }


class PreshapeView(anywidget.AnyWidget):
    """The explorer's two panels, drawn as SVG in the browser from :func:`view_data`.

    :attr:`data` holds ``{"id": n}`` plus the result's :func:`view_data` (nothing but the id
    when cleared); ``n`` grows by one per :meth:`show` or :meth:`clear`.
    """

    _esm = "\n".join((_HERE / name).read_text(encoding="utf-8")
                      for name in ("preshape_svg.js", "preshape_3d.js", "preshape_view.js"))
    data = traitlets.Dict().tag(sync=True)

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.update_id = 0

    def show(self, result: PreshapeResult, compute_ms: float | None = None) -> int:
        """Draw ``result``; returns the update id the view will report once drawn.
        ``compute_ms``: how long the kernel took to compute it (ms), passed on to the view
        for latency measurements (its ``data-graspviz-timing``)."""
        self.update_id += 1
        data = {"id": self.update_id, **view_data(result)}
        if compute_ms is not None:
            data["compute_ms"] = round(float(compute_ms), 2)
        self.data = data
        return self.update_id

    def clear(self) -> int:
        """Remove the drawing (an error is shown instead); returns the update id."""
        self.update_id += 1
        self.data = {"id": self.update_id}
        return self.update_id

    @property
    def drawn(self) -> bool:
        """Whether a result is on show (not cleared)."""
        return "radius_mm" in self.data

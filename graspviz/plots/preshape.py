"""Plots for lesson 02 (seed 000): the objective landscape and the paper's Figures 3 and 4.

Matplotlib only, without pyplot's global state (works with the Agg back end, no display);
each function returns its ``Figure`` so a notebook shows it and a test can inspect it.
Every plot of a result says which reading it shows (``model``) and flags each finger that
does not wrap the object (dashed, its tip crossed, "does not wrap" in the legend).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
from matplotlib.figure import Figure

from graspviz.preshape import (
    ALPHA_DOMAIN,
    FINGER_NAMES,
    HandParams,
    PreshapeResult,
    objective_grid,
    wrap_shortfall,
)
from graspviz.scene import FINGER_COLORS

#: The paper's Figure 4 colours: CMC red; index green, middle blue, ring magenta, little black.
FIGURE4_COLORS = FINGER_COLORS  # seed 000, Figure 4 (graspviz.scene holds the palette)

#: Marker colour of a finger that does not wrap.
NOT_WRAPPED = "red"


def _finger_label(result: PreshapeResult, k: int) -> str:
    finger = FINGER_NAMES[k]
    if result.wrapped.size and not result.wrapped[k]:
        return f"{finger} (does not wrap: {wrap_shortfall(result.wrap.sweep[k])})"
    return finger


def _is_wrapped(result: PreshapeResult, k: int) -> bool:
    return bool(result.wrapped[k]) if result.wrapped.size else True


def landscape(result: PreshapeResult, xs: np.ndarray | None = None,
              alphas: np.ndarray | None = None, ax=None) -> Figure:
    """Contour of Eq. 1 over ``(x, alpha)`` with the Nelder-Mead path and every minimum.

    ``xs`` (metres) and ``alphas`` (radians) default to a window around the minima and the
    whole range of ``alpha`` searched (+-89.5 degrees). The reported optimum is a star,
    the other minima circles; a minimum on a bound or a kink is drawn hollow.
    """
    minima = result.minima or (result,)
    best = result.history.best
    if xs is None:
        pts = np.concatenate([best[:, 0], [m.x for m in minima]])
        lo, hi = pts.min(), pts.max()
        pad = max(0.02, 0.3 * (hi - lo))
        xs = np.linspace(lo - pad, hi + pad, 61)
    if alphas is None:
        alphas = np.linspace(-ALPHA_DOMAIN, ALPHA_DOMAIN, 73)
    F = objective_grid(result.radius, result.params, xs, alphas, result.inclination,
                       result.object_position, mcp_inclination=result.mcp_inclination,
                       model=result.model)
    fig, ax = _figure(ax, (6.0, 4.5))
    X, A = np.meshgrid(1000 * np.asarray(xs), np.degrees(alphas))
    finite = np.isfinite(F)
    # colour levels over the lower 90 % of the values: the steep rim (a finger nearly along
    # the axis) would otherwise take the whole colour scale
    levels = np.quantile(1000 * F[finite], np.linspace(0.0, 0.9, 31)) if finite.any() else 30
    cs = ax.contourf(X, A, np.where(finite, 1000 * F, np.nan), levels=np.unique(levels),
                     cmap="viridis", extend="max")
    fig.colorbar(cs, ax=ax, label="objective Eq. 1 (mm)")
    ax.plot(1000 * best[:, 0], np.degrees(best[:, 1]), "w.-", lw=1, ms=3,
            label="Nelder-Mead best vertex")
    for k, m in enumerate(minima):
        face = "none" if m.on_bound else ("red" if k == 0 else "white")
        ax.plot(1000 * m.x, math.degrees(m.alpha), "*" if k == 0 else "o", ms=14 if k == 0
                else 9, mfc=face, mec="red" if k == 0 else "black",
                label=(f"{'lowest' if k == 0 else 'other'} minimum, f = {1000 * m.objective:.2f}"
                       f" mm{' (on a bound/kink)' if m.on_bound else ''}"))
    ax.set_xlabel("CMC position x (mm)")
    ax.set_ylabel("axis inclination α (deg)")
    ax.set_title(f"Eq. 1, {result.model} reading, r = {1000 * result.radius:.1f} mm "
                 f"({result.n_evaluations} evaluations)")
    ax.legend(loc="upper right", fontsize=7)
    return fig


def alpha_profile(radius: float, models: Sequence[str] = ("exact", "paper"),
                  params: HandParams | None = None, xs: np.ndarray | None = None,
                  alphas: np.ndarray | None = None, ax=None) -> Figure:
    """The best value of Eq. 1 over ``x`` at each ``alpha``, one curve per reading: where
    each reading puts its optimum ``alpha`` (radius in metres; ``xs`` metres and ``alphas``
    radians default to -60..80 mm and the whole range searched)."""
    xs = np.linspace(-0.06, 0.08, 141) if xs is None else np.asarray(xs, dtype=float)
    alphas = (np.linspace(-ALPHA_DOMAIN, ALPHA_DOMAIN, 121) if alphas is None
              else np.asarray(alphas, dtype=float))
    fig, ax = _figure(ax, (6.0, 4.0))
    for model in models:
        best = objective_grid(radius, params, xs, alphas, model=model).min(axis=1)
        ax.plot(np.degrees(alphas), 1000 * best, lw=1.5, label=f"{model} reading")
        k = int(np.argmin(best))
        ax.plot(math.degrees(alphas[k]), 1000 * best[k], "k.", ms=8)
    ax.set_xlabel("axis inclination α (deg)")
    ax.set_ylabel("best Eq. 1 over x (mm)")
    ax.set_title(f"where the optimum α comes from, r = {1000 * radius:.1f} mm")
    ax.legend(fontsize=8)
    return fig


def joint_positions(result: PreshapeResult, title: str = "", ax=None) -> Figure:
    """The paper's Figure 3/4: joint centres and the object, 3-D, paper's CMC frame.

    Dots: CMC red; MCP, PIP, DIP (and tip) per finger in the Figure 4 colours; links as
    lines (dashed, tip crossed in red, for a finger that does not wrap); the cylinder as a
    translucent surface around its axis.
    """
    fig = ax.figure if ax is not None else Figure(figsize=(6.5, 5.5), layout="constrained")
    if ax is None:
        ax = fig.add_subplot(projection="3d")
    wrap = result.wrap
    mm = 1000.0
    cmc = wrap.cmc * mm
    ax.scatter(*cmc, color=FIGURE4_COLORS["cmc"], s=50, label="CMC")
    for k, finger in enumerate(FINGER_NAMES):
        pts = wrap.joints[k] * mm
        chain = np.vstack([cmc, pts])
        color = FIGURE4_COLORS[finger]
        ok = _is_wrapped(result, k)
        ax.plot(*chain.T, color=color, lw=1.2, ls="-" if ok else "--")
        ax.scatter(*pts[:3].T, color=color, s=25, label=_finger_label(result, k))
        if not ok:
            ax.scatter(*pts[3], color=NOT_WRAPPED, marker="x", s=60)
    # the cylinder around its axis
    e = wrap.axis_direction / np.linalg.norm(wrap.axis_direction)
    u = np.cross(e, [0.0, 0.0, 1.0])
    if np.linalg.norm(u) < 1e-9:
        u = np.cross(e, [1.0, 0.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(e, u)
    t = np.linspace(-0.06, 0.06, 2)
    th = np.linspace(0, 2 * np.pi, 40)
    T, TH = np.meshgrid(t, th)
    r = result.radius
    surf = (wrap.axis_point[:, None, None] + e[:, None, None] * T
            + r * (u[:, None, None] * np.cos(TH) + v[:, None, None] * np.sin(TH))) * mm
    ax.plot_surface(*surf, color="orange", alpha=0.25, linewidth=0)
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_zlabel("z (mm)")
    ax.set_title(title or f"{result.model} reading: x = {mm * result.x:.1f} mm, α = "
                 f"{math.degrees(result.alpha):.1f}°")
    _equal_3d(ax, np.vstack([wrap.joints.reshape(-1, 3) * mm, cmc[None]]))
    ax.legend(loc="upper left", fontsize=7)
    return fig


def side_view(result: PreshapeResult, ax=None) -> Figure:
    """The wrap seen along the object's axis, in the plane where the reading wraps each
    finger (``wrap.section``): the palm, each finger's joints and the circle of radius r.

    Each link is drawn as its capsule (shaded, its reading's thickness: the joint centres
    lie ``r + t/2`` from the axis in the exact reading, ``r + t`` in the paper's), so a
    link that touches the object touches the circle; a joint that stopped at its flexion
    limit instead (its link short of the object) is a hollow square. A finger that does
    not wrap is dashed and named so in the legend.
    """
    from matplotlib.patches import Circle, Polygon

    fig, ax = _figure(ax, (5.0, 5.0))
    wrap = result.wrap
    mm = 1000.0
    r = result.radius
    th = np.linspace(0, 2 * np.pi, 100)
    ax.fill(mm * r * np.cos(th), mm * r * np.sin(th), color="orange",
            alpha=0.3, label=f"object r = {mm * r:.1f} mm")
    h0 = -wrap.section[0, 0, 1]
    ax.plot(mm * np.array([wrap.section[:, 0, 0].min() - 0.08, wrap.section[:, 0, 0].max()]),
            [-mm * h0] * 2, color=FIGURE4_COLORS["cmc"], lw=2, label="palm (centre plane)")
    at_limit = False
    for k, finger in enumerate(FINGER_NAMES):
        pts = mm * wrap.section[k]
        color = FIGURE4_COLORS[finger]
        for j in range(3):  # link j from joint j to joint j + 1, half its thickness
            a, b, h = pts[j], pts[j + 1], mm * max(wrap.bounds[k, j + 1] - r, 0.0)
            d = b - a
            n = np.array([-d[1], d[0]]) / max(float(np.linalg.norm(d)), 1e-12) * h
            ax.add_patch(Polygon([a + n, b + n, b - n, a - n], closed=True, color=color,
                                 alpha=0.18, lw=0))
            ax.add_patch(Circle(tuple(b), h, color=color, alpha=0.18, lw=0))
            if wrap.contact[k, j] == 0:
                at_limit = True
                ax.plot(*a, "s", ms=7, mfc="none", mec=color, mew=1.2)
        ok = _is_wrapped(result, k)
        ax.plot(*pts.T, "o-" if ok else "o--", color=FIGURE4_COLORS[finger], ms=4,
                label=_finger_label(result, k))
        if not ok:
            ax.plot(*pts[-1], "x", color=NOT_WRAPPED, ms=10, mew=2)
    if at_limit:
        ax.plot([], [], "s", ms=7, mfc="none", mec="0.3", label="joint at its flexion limit")
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("mm")
    ax.set_ylabel("mm")
    ax.set_title(f"seen along the axis, r = {mm * r:.1f} mm ({result.model} reading)")
    ax.legend(fontsize=7)
    return fig


def _figure(ax, size):
    if ax is None:
        fig = Figure(figsize=size, layout="constrained")
        return fig, fig.add_subplot()
    return ax.figure, ax


def _equal_3d(ax, points: np.ndarray) -> None:
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre, half = (lo + hi) / 2, (hi - lo).max() / 2 + 10
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)


def side_by_side(draw, items: Sequence, size: tuple[float, float] = (12.0, 4.5),
                 projection: str | None = None) -> Figure:
    """One row of panels, ``draw(item, ax=ax)`` for each of ``items`` (e.g.
    :func:`alpha_profile` at two radii, :func:`landscape` of two readings); ``size`` in
    inches, ``projection="3d"`` for 3-D axes."""
    fig = Figure(figsize=size, layout="constrained")
    for k, item in enumerate(items):
        draw(item, ax=fig.add_subplot(1, len(items), k + 1, projection=projection))
    return fig


def figure4_grid(results: Mapping[str, PreshapeResult]) -> Figure:
    """:func:`joint_positions` of each titled result, two per row (the Figure 3 and 4
    cases of :func:`graspviz.plots.preshape_report.figure4_cases`)."""
    rows = math.ceil(len(results) / 2)
    fig = Figure(figsize=(13, 5 * rows), layout="constrained")
    for k, (title, result) in enumerate(results.items()):
        joint_positions(result, title, ax=fig.add_subplot(rows, 2, k + 1, projection="3d"))
    return fig

"""Plots for lesson 02 (seed 000): the objective landscape and the paper's Figures 3 and 4.

Matplotlib only, without pyplot's global state (works with the Agg back end, no display);
each function returns its ``Figure`` so a notebook shows it and a test can inspect it.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure

from graspviz.preshape import FINGER_NAMES, PreshapeResult, objective_grid
from graspviz.scene import FINGER_COLORS

#: The paper's Figure 4 colours: CMC red; index green, middle blue, ring magenta, little black.
FIGURE4_COLORS = FINGER_COLORS  # seed 000, Figure 4 (graspviz.scene holds the palette)


def landscape(result: PreshapeResult, xs: np.ndarray | None = None,
              alphas: np.ndarray | None = None, ax=None) -> Figure:
    """Contour of Eq. 1 over ``(x, alpha)`` with the Nelder-Mead path of ``result``.

    ``xs`` (metres) and ``alphas`` (radians) default to a window around the path.
    """
    best = result.history.best
    if xs is None:
        lo, hi = best[:, 0].min(), best[:, 0].max()
        pad = max(0.02, 0.3 * (hi - lo))
        xs = np.linspace(lo - pad, hi + pad, 61)
    if alphas is None:
        alphas = np.radians(np.linspace(-45, 45, 61))
    F = objective_grid(result.radius, result.params, xs, alphas, result.inclination)
    fig, ax = _figure(ax, (6.0, 4.5))
    X, A = np.meshgrid(1000 * np.asarray(xs), np.degrees(alphas))
    cs = ax.contourf(X, A, 1000 * F, levels=30, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="objective Eq. 1 (mm)")
    ax.plot(1000 * best[:, 0], np.degrees(best[:, 1]), "w.-", lw=1, ms=4,
            label="Nelder-Mead best vertex")
    ax.plot(1000 * result.x, math.degrees(result.alpha), "r*", ms=14, label="optimum")
    ax.set_xlabel("CMC position x (mm)")
    ax.set_ylabel("axis inclination α (deg)")
    ax.set_title(f"Eq. 1 landscape, r = {1000 * result.radius:.1f} mm "
                 f"({result.n_evaluations} evaluations)")
    ax.legend(loc="upper right", fontsize=8)
    return fig


def joint_positions(result: PreshapeResult, title: str = "", ax=None) -> Figure:
    """The paper's Figure 3/4: joint centres and the object, 3-D, paper's CMC frame.

    Dots: CMC red; MCP, PIP, DIP (and tip) per finger in the Figure 4 colours; links as
    lines; the cylinder as a translucent surface around its axis.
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
        ax.plot(*chain.T, color=color, lw=1.2)
        ax.scatter(*pts[:3].T, color=color, s=25, label=finger)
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
    ax.set_title(title or f"optimum x = {mm * result.x:.1f} mm, α = "
                 f"{math.degrees(result.alpha):.1f}°")
    _equal_3d(ax, np.vstack([wrap.joints.reshape(-1, 3) * mm, cmc[None]]))
    ax.legend(loc="upper left", fontsize=8)
    return fig


def side_view(result: PreshapeResult, ax=None) -> Figure:
    """The wrap seen along the object's axis: projected joints and the circle of radius r."""
    fig, ax = _figure(ax, (5.0, 5.0))
    wrap = result.wrap
    e = wrap.axis_direction / np.linalg.norm(wrap.axis_direction)
    # 2-D coordinates in the plane perpendicular to the axis: the palm's x-like and z
    b1 = np.cross([0.0, 0.0, 1.0], e)
    b1 /= np.linalg.norm(b1)
    b2 = np.cross(e, b1)
    mm = 1000.0

    def proj(p: np.ndarray) -> np.ndarray:
        d = p - wrap.axis_point
        return mm * np.column_stack([d @ b1, d @ b2])

    th = np.linspace(0, 2 * np.pi, 100)
    ax.fill(mm * result.radius * np.cos(th), mm * result.radius * np.sin(th), color="orange",
            alpha=0.3, label=f"object r = {mm * result.radius:.1f} mm")
    for k, finger in enumerate(FINGER_NAMES):
        pts = proj(np.vstack([wrap.cmc, wrap.joints[k]]))
        ax.plot(*pts.T, "o-", color=FIGURE4_COLORS[finger], ms=4, label=finger)
    ax.set_aspect("equal")
    ax.set_xlabel("mm")
    ax.set_ylabel("mm")
    ax.set_title("seen along the object's axis")
    ax.legend(fontsize=8)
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

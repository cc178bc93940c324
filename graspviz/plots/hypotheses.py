"""Plots for lesson 08 (seed 002, Sec. IV-B): the paper's Figure 3 in matplotlib.

:func:`figure3_plot` draws, from :func:`graspviz.hypotheses.figure3` (the same arrays the 3-D
scene uses), the approach rays (green: index finger above the little finger; orange: the
other way round), the magenta hand orientations, the black human fingertips and the purple
wrists sized by rating, in a 3-D axes of the object frame. :func:`ratings_against_height`
plots each hypothesis' rating against the mean height of its fingertips, with the object's
centre of mass and top marked: the paper's finding that the most human-like grasps hold
the object between them.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from graspviz.hypotheses import FIGURE3_COLORS, figure3


def figure3_plot(hypotheses, obj, ratings=None, human=None, title: str = "",
                 ax=None) -> Figure:
    """The paper's Figure 3 for ``hypotheses`` on ``obj`` (object frame, mm)."""
    if ax is None:
        fig = Figure(figsize=(5.5, 5.5), layout="constrained")
        ax = fig.add_subplot(projection="3d")
    else:
        fig = ax.figure
    f = figure3(hypotheses, obj, np.eye(4), ratings=ratings, human=human)
    mm = 1000.0
    vertices, faces = obj.with_pose(np.eye(4)).mesh(24)
    ax.plot_trisurf(*(mm * vertices.T), triangles=faces, color=(0.95, 0.75, 0.35), alpha=0.25,
                    linewidth=0)
    for k in range(len(f.ray_starts)):
        ax.plot(*(mm * np.array([f.ray_starts[k], f.ray_ends[k]]).T), color=f.ray_colors[k],
                linewidth=0.8)
        ax.plot(*(mm * np.array([f.segment_starts[k], f.segment_ends[k]]).T),
                color=FIGURE3_COLORS["orientation"], linewidth=1.5)
    if len(f.wrists):
        ax.scatter(*(mm * f.wrists.T), s=(f.wrist_sizes / 0.004) ** 2 * 6,
                   color=FIGURE3_COLORS["wrist"], alpha=0.8)
    if len(f.human):
        ax.scatter(*(mm * f.human.T), s=30, color=FIGURE3_COLORS["human"])
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_zlabel("z (mm)")
    pts = mm * np.vstack([vertices, f.wrists]) if len(f.wrists) else mm * vertices
    centre, half = pts.mean(axis=0), (pts.max(axis=0) - pts.min(axis=0)).max() / 2
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre, strict=True):
        setter(c - half, c + half)
    ax.set_title(title or f"{len(hypotheses)} hypotheses, bigger purple = more human-like")
    return fig


def ratings_against_height(ranking, obj, ax=None) -> Figure:
    """Rating (mm) against the mean fingertip height (mm) of every ranked hypothesis."""
    fig = Figure(figsize=(5.5, 3.8), layout="constrained") if ax is None else ax.figure
    ax = ax or fig.add_subplot()
    z = 1000 * np.array([h.fingertips[:, 2].mean() for h in ranking.hypotheses])
    r = 1000 * np.asarray(ranking.ratings)
    ax.scatter(z, r, s=10, color=FIGURE3_COLORS["wrist"])
    if len(z):
        ax.scatter(z[:5], r[:5], s=40, facecolor="none", edgecolor="k", label="best five")
    top = 1000 * obj.with_pose(np.eye(4)).bounds()[1][2]
    ax.axvline(0.0, color="0.5", linestyle="--", linewidth=1, label="centre of mass")
    ax.axvline(top, color="0.2", linestyle=":", linewidth=1, label="top")
    ax.set_xlabel("mean fingertip height (mm, object frame)")
    ax.set_ylabel(f"{ranking.criterion} (mm)")
    ax.legend(fontsize=8)
    return fig

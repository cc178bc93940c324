"""Plots for lesson 07 (seed 002, Sec. III-A): the grid of medial spheres and its filter.

* :func:`medial_projection`: sphere centres projected on two object axes, coloured by object
  angle, drawn as circles of their radius, over the object's outline.
* :func:`angle_radius_scatter`: every sphere's object angle against its radius, with the
  filter's thresholds: what ``filter(min_radius, min_angle)`` keeps.

Matplotlib without pyplot; each function returns its ``Figure``.
"""

from __future__ import annotations

import numpy as np
from matplotlib.collections import PatchCollection
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from graspviz.medial import MedialSpheres

_AXES = {"x": 0, "y": 1, "z": 2}


def _figure(ax, size):
    if ax is not None:
        return ax.figure, ax
    fig = Figure(figsize=size, layout="constrained")
    return fig, fig.add_subplot()


def medial_projection(spheres: MedialSpheres, obj=None, axes: tuple[str, str] = ("x", "z"),
                      kept: MedialSpheres | None = None, ax=None) -> Figure:
    """Centres (mm) on the ``axes`` plane of the object frame, coloured by object angle
    (deg), each with a circle of its radius; ``kept`` spheres ringed in black; ``obj``'s
    bounds as a rectangle."""
    i, j = (_AXES[a] for a in axes)
    fig, ax = _figure(ax, (5.0, 5.0))
    c = 1000 * spheres.centres
    sc = ax.scatter(c[:, i], c[:, j], c=np.degrees(spheres.angles), cmap="viridis", s=8,
                    vmin=0, vmax=180, zorder=3)
    circles = [Circle((x, y), 1000 * r) for x, y, r in zip(c[:, i], c[:, j], spheres.radii,
                                                          strict=True)]
    ax.add_collection(PatchCollection(circles, facecolor="none", edgecolor="0.8",
                                      linewidth=0.3, zorder=1))
    if kept is not None and len(kept):
        k = 1000 * kept.centres
        ax.scatter(k[:, i], k[:, j], s=30, facecolor="none", edgecolor="k", linewidth=0.8,
                   zorder=4, label=f"kept by the filter ({len(kept)})")
        ax.legend(loc="upper right", fontsize=8)
    if obj is not None:
        low, high = (1000 * np.asarray(b) for b in obj.with_pose(np.eye(4)).bounds())
        ax.plot([low[i], high[i], high[i], low[i], low[i]],
                [low[j], low[j], high[j], high[j], low[j]], "k-", linewidth=1)
    ax.set_aspect("equal")
    ax.set_xlabel(f"{axes[0]} (mm)")
    ax.set_ylabel(f"{axes[1]} (mm)")
    ax.set_title(f"{len(spheres)} medial spheres ({spheres.kind}, "
                 f"{1000 * spheres.resolution:.0f} mm grid)")
    fig.colorbar(sc, ax=ax, label="object angle (deg)", shrink=0.8)
    return fig


def angle_radius_scatter(spheres: MedialSpheres, min_radius: float = 0.0,
                         min_angle: float = 0.0, ax=None) -> Figure:
    """Object angle (deg) against radius (mm) per sphere; the kept region shaded."""
    fig, ax = _figure(ax, (5.5, 3.8))
    r, a = 1000 * spheres.radii, np.degrees(spheres.angles)
    keep = (spheres.radii >= min_radius) & (spheres.angles >= min_angle)
    ax.scatter(r[~keep], a[~keep], s=8, color="0.6", label=f"removed ({(~keep).sum()})")
    ax.scatter(r[keep], a[keep], s=10, color="tab:blue", label=f"kept ({keep.sum()})")
    ax.axvline(1000 * min_radius, color="tab:red", linestyle="--", linewidth=1)
    ax.axhline(np.degrees(min_angle), color="tab:red", linestyle="--", linewidth=1)
    ax.set_xlabel("radius (mm)")
    ax.set_ylabel("object angle (deg)")
    ax.set_ylim(0, 185)
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title("the filter keeps large spheres with large object angles")
    return fig

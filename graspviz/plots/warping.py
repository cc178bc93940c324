"""Plots for lesson 04 (seed 001, Sec. II-B): contact warping between mugs.

* :func:`figure4`: the paper's Figure 4: source points (top row) and their images on the
  target (bottom row), each column coloured by one source coordinate.
* :func:`correspondences`: both point sets side by side with a subset of the pairs.
* :func:`contacts`: a grasp's contacts on the source and where the warp puts them.
* :func:`pair_angles`: the angles between the normals of paired points, for several
  warps (e.g. with and without the normal constraint).
* :func:`timings`: warp time against the number of points (the benchmark's figures).

Matplotlib only, on :class:`matplotlib.figure.Figure` without pyplot; every function
returns its ``Figure``. Lengths are shown in millimetres.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from matplotlib.figure import Figure

from graspviz.scene import COLORS, FINGER_COLORS
from graspviz.warping import Warp

__all__ = ["contacts", "correspondences", "figure4", "pair_angles", "timings"]

MM = 1000.0
AXES = ("x", "y", "z")


def _equal_3d(ax, points: np.ndarray) -> None:
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre, half = (lo + hi) / 2, (hi - lo).max() / 2 + 5
    for set_lim, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre, strict=True):
        set_lim(c - half, c + half)


def _axes3d(fig: Figure, rows: int, cols: int, k: int):
    ax = fig.add_subplot(rows, cols, k, projection="3d")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_zticks([])
    return ax


def figure4(warp: Warp, cmap: str = "jet", size: float = 2.0) -> Figure:
    """The paper's Figure 4 for ``warp``.

    Top row: the source points; bottom row: their images under the warp
    (:meth:`Warp.map`, so unassigned source points are mapped too); column ``k`` colours
    every point by its *source* coordinate ``k`` (x, y, z), so equal colours show where
    each part of the source went.
    """
    src = warp.source_points
    mapped = warp.map(src)
    fig = Figure(figsize=(11.0, 7.0), layout="constrained")
    for k in range(3):
        value = src[:, k]
        for row, (pts, what) in enumerate(((src, "source"), (mapped, "mapped to target"))):
            ax = _axes3d(fig, 2, 3, 1 + k + 3 * row)
            ax.scatter(*(MM * pts).T, c=value, cmap=cmap, s=size, depthshade=False)
            _equal_3d(ax, MM * pts)
            ax.set_title(f"{what}: colour = source {AXES[k]}", fontsize=9)
    fig.suptitle("Figure 4: points coloured by their three source coordinates")
    return fig


def correspondences(warp: Warp, max_lines: int = 150, offset: Sequence[float] | None = None,
                    seed: int = 0, ax=None) -> Figure:
    """Source points (moved by ``offset``, default beside the target) and target points in
    the Figure 4 colours, unassigned points grey, and ``max_lines`` random pairs as lines."""
    if ax is None:
        fig = Figure(figsize=(8.0, 5.0), layout="constrained")
        ax = fig.add_subplot(projection="3d")
    fig = ax.figure
    src = warp.aligned(warp.source_points)
    if offset is None:
        width = np.ptp(warp.target_points[:, 0]) + np.ptp(src[:, 0])
        offset = (-0.6 * width, 0.0, 0.0)
    src = src + np.asarray(offset, dtype=float)
    grey = np.array(COLORS["grey"])
    colors = np.tile(grey, (len(src), 1))
    colors[warp.pairs[:, 0]] = warp.source_colors()[warp.pairs[:, 0]]
    ax.scatter(*(MM * src).T, c=colors, s=3, depthshade=False)
    ax.scatter(*(MM * warp.target_points).T, c=warp.target_colors(grey), s=3,
               depthshade=False)
    pairs = warp.pairs
    if len(pairs) > max_lines:
        pairs = pairs[np.sort(np.random.default_rng(seed).choice(len(pairs), max_lines,
                                                                 replace=False))]
    for i, j in pairs:
        seg = MM * np.vstack([src[i], warp.target_points[j]])
        ax.plot(*seg.T, color="0.5", lw=0.4)
    _equal_3d(ax, MM * np.vstack([src, warp.target_points]))
    ax.set_title(f"{len(warp.pairs)} pairs ({len(pairs)} drawn), "
                 f"{len(warp.unassigned_source)} + {len(warp.unassigned_target)} "
                 "unassigned (grey)")
    return fig


def contacts(warp: Warp, source_contacts: np.ndarray, warped: np.ndarray,
             fingers: Sequence[str] = (), ax=None) -> Figure:
    """The target's points with the warped contacts (large dots), and the source's with
    its contacts, side by side (the source moved beside the target)."""
    if ax is None:
        fig = Figure(figsize=(8.0, 5.0), layout="constrained")
        ax = fig.add_subplot(projection="3d")
    fig = ax.figure
    src = warp.aligned(warp.source_points)
    shift = np.array([-0.6 * (np.ptp(warp.target_points[:, 0]) + np.ptp(src[:, 0])), 0, 0])
    ax.scatter(*(MM * (src + shift)).T, color="0.75", s=2, depthshade=False)
    ax.scatter(*(MM * warp.target_points).T, color="0.75", s=2, depthshade=False)
    c_src = warp.aligned(np.asarray(source_contacts)) + shift
    warped = np.asarray(warped)
    colors = [FINGER_COLORS.get(f, COLORS["orange"]) for f in fingers] or ["red"] * len(warped)
    ax.scatter(*(MM * c_src).T, c=colors, s=60, depthshade=False)
    ax.scatter(*(MM * warped).T, c=colors, s=60, depthshade=False)
    for a, b in zip(c_src, warped, strict=True):
        ax.plot(*(MM * np.vstack([a, b])).T, color="0.3", lw=0.8, ls="--")
    _equal_3d(ax, MM * np.vstack([src + shift, warp.target_points]))
    ax.set_title("contacts on the source (left) and warped onto the target (right)")
    return fig


def pair_angles(warps: Mapping[str, Warp], ax=None, counts: bool = True) -> Figure:
    """Histograms of the angle between the normals of each pair, one per warp (degrees);
    the paper's constraint allows up to 90. ``counts``: the legend says how many pairs
    are above 90 degrees (a lesson whose exercise asks for that count leaves it out)."""
    if ax is None:
        fig = Figure(figsize=(6.0, 3.5), layout="constrained")
        ax = fig.add_subplot()
    fig = ax.figure
    bins = np.linspace(0, 180, 37)
    for label, w in warps.items():
        angles = np.degrees(w.pair_angles)
        ax.hist(angles, bins=bins, histtype="step", lw=1.5,
                label=f"{label}: {np.sum(angles > 90)} pairs above 90°" if counts else label)
    ax.axvline(90, color="k", ls=":")
    ax.set_xlabel("angle between the paired normals (°)")
    ax.set_ylabel("pairs")
    ax.legend(fontsize=8)
    return fig


def timings(n_points: Sequence[int], seconds: Mapping[str, Sequence[float]],
            target: tuple[int, float] | None = None, ax=None) -> Figure:
    """Time (s) against points per shape, log-log, one line per method; ``target`` marks
    ``(N, seconds)``."""
    if ax is None:
        fig = Figure(figsize=(6.0, 4.0), layout="constrained")
        ax = fig.add_subplot()
    fig = ax.figure
    for label, t in seconds.items():
        ax.loglog(n_points, t, "o-", label=label)
    if target is not None:
        ax.plot(*target, "k*", ms=12, label=f"target {target[1]} s at N = {target[0]}")
    ax.set_xlabel("points per shape N")
    ax.set_ylabel("seconds")
    ax.legend(fontsize=8)
    return fig

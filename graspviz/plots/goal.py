"""Plots for lesson 06 (seed 001, Sec. II-D and Table I): goal estimation.

* :func:`convergence`: mean fingertip error against the iteration of Eq. 8, one line per
  run (e.g. per damping ``W`` or precision ``C``).
* :func:`table1`: Table I as bars, ours (mean and standard deviation over the trials)
  beside the paper's, per grasp space; optional further tables (variants) beside them.
* :func:`finger_errors`: per grasp space, the distribution of each finger's error.

Matplotlib only, on :class:`matplotlib.figure.Figure` without pyplot; every function
returns its ``Figure``. Lengths are shown in millimetres.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from matplotlib.figure import Figure

from graspviz.scene import FINGER_COLORS

__all__ = ["convergence", "finger_errors", "table1"]

MM = 1000.0


def convergence(runs: Mapping[str, object], ax=None, log: bool = True) -> Figure:
    """Mean fingertip error (mm) per iteration for ``{label: GoalResult}``.

    The start (iteration 0) is the hand pointing downwards above the contacts; a marker
    shows where each run stopped (filled: converged).
    """
    if ax is None:
        fig = Figure(figsize=(6.0, 3.6))
        ax = fig.add_subplot(1, 1, 1)
    else:
        fig = ax.figure
    for label, result in runs.items():
        e = MM * np.asarray(result.history_errors)
        (line,) = ax.plot(np.arange(len(e)), e, label=f"{label}: {e[-1]:.2f} mm")
        ax.plot(len(e) - 1, e[-1], "o", color=line.get_color(),
                fillstyle="full" if result.converged else "none")
    if log:
        ax.set_yscale("log")
    ax.set_xlabel("iteration of Eq. 8")
    ax.set_ylabel("mean fingertip error (mm)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def table1(table, others: Mapping[str, object] | None = None, ax=None) -> Figure:
    """Table I as bars: the paper's value and ours (mean ± std) per grasp space.

    ``table`` is a :class:`graspviz.experiments.Table1`; ``others`` optional
    ``{label: Table1}`` drawn beside ours (e.g. the space variants).
    """
    if ax is None:
        fig = Figure(figsize=(7.0, 3.8))
        ax = fig.add_subplot(1, 1, 1)
    else:
        fig = ax.figure
    types = list(table.rows)
    series = [("paper", [table.rows[t].paper or np.nan for t in types], None),
              (f"ours (n={table.n})", [table.rows[t].mean for t in types],
               [table.rows[t].std for t in types])]
    for label, other in (others or {}).items():
        series.append((label, [other.rows[t].mean for t in types],
                       [other.rows[t].std for t in types]))
    width = 0.8 / len(series)
    x = np.arange(len(types))
    for k, (label, values, spread) in enumerate(series):
        pos = x - 0.4 + width * (k + 0.5)
        bars = ax.bar(pos, MM * np.asarray(values, dtype=float), width, label=label,
                      yerr=None if spread is None else MM * np.asarray(spread),
                      capsize=3, color="0.55" if label == "paper" else None)
        for b, v in zip(bars, values, strict=True):
            if np.isfinite(v):
                ax.annotate(f"{MM * v:.1f}", (b.get_x() + b.get_width() / 2, b.get_height()),
                            ha="center", va="bottom", fontsize=7)
    ax.set_xticks(x, [t.capitalize() for t in types])
    ax.set_ylabel("fingertip to contact (mm)")
    ax.set_title("Table I: distance after grasping")
    ax.legend(fontsize=8)
    ax.grid(True, axis="y", alpha=0.3)
    return fig


def finger_errors(table) -> Figure:
    """Per grasp space, a box per finger of the fingertip-to-contact distances (mm)."""
    types = list(table.rows)
    fig = Figure(figsize=(2.4 * len(types), 3.0))
    for k, t in enumerate(types):
        row = table.rows[t]
        ax = fig.add_subplot(1, len(types), k + 1)
        box = ax.boxplot(MM * row.finger_errors, patch_artist=True)
        for patch, f in zip(box["boxes"], row.fingers, strict=True):
            patch.set_facecolor(FINGER_COLORS.get(f, (0.6, 0.6, 0.6)))
        ax.set_xticks(range(1, len(row.fingers) + 1), row.fingers, fontsize=7)
        ax.set_title(t.capitalize(), fontsize=9)
        if k == 0:
            ax.set_ylabel("mm")
    fig.tight_layout()
    return fig

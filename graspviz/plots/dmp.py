"""Plots for lesson 05 (seed 001, Sec. II-C): DMPs and latent-space DMPs.

* :func:`forcing_and_basis`: a DMP's forcing target from its demonstration, the learned
  forcing term ``f(x)`` and the Gaussian basis functions over time.
* :func:`rollouts`: a demonstration and rollouts of its DMP (new start, goal, ``tau``).
* :func:`figure5`: seed 001's Fig. 5: the normalised latent trajectories of the
  demonstrations (blue), their mean (red) and the DMP learned from it (black, dashed).
* :func:`synchronisation`: a reach and grasp over time: the phase, the share of the wrist's
  way and of the hand's latent change done, so the fingers closing while the arm moves
  shows.

Matplotlib only, on :class:`matplotlib.figure.Figure` without pyplot; each function
returns its ``Figure``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from graspviz.dmp import DMP, LatentDMP, ReachAndGrasp, Trajectory
from graspviz.scene import COLORS

__all__ = ["figure5", "forcing_and_basis", "rollouts", "synchronisation"]


#: Margins of the two-row figures that lesson 05's explorer redraws on every change
#: (fractions of the figure): fixed, since a constrained layout measures every label first,
#: which cost more than the drawing.
TWO_ROWS = {"left": 0.11, "right": 0.98, "bottom": 0.1, "top": 0.95, "hspace": 0.32}


def forcing_and_basis(dmp: DMP, t: np.ndarray, y: np.ndarray, dim: int = 0) -> Figure:
    """Top: forcing target of the demonstration ``(t (T,), y (T, D))`` and the learned
    ``f(x)`` of dimension ``dim``; bottom: the normalised basis functions, against time."""
    fig = Figure(figsize=(7.0, 4.8))
    fig.subplots_adjust(**TWO_ROWS)
    top, bottom = fig.subplots(2, 1, sharex=True)
    x, f, _ = dmp.forcing_target(t, y)
    tt = np.asarray(t) - t[0]
    top.plot(tt, f[:, dim], color=COLORS["grey"], lw=3, label="forcing target (demonstration)")
    top.plot(tt, dmp.forcing(x)[:, dim], color=COLORS["red"], label=f"learned f(x), "
             f"{dmp.n_basis} basis functions")
    top.set_ylabel("f (per unit amplitude)")
    top.legend(loc="best", fontsize=8)
    psi = dmp.basis.normalised(x)
    for i in range(dmp.n_basis):
        bottom.plot(tt, psi[:, i], lw=1)
    bottom.set_xlabel("t (s)")
    bottom.set_ylabel("ψ_i(x) / Σψ_j(x)")
    bottom.set_title(f"normalised Gaussian basis in the phase x = exp(-{dmp.alpha_x:.2f} t/τ)",
                     fontsize=9)
    return fig


def rollouts(t: np.ndarray, y: np.ndarray, trajectories: Sequence[tuple[str, Trajectory]],
             dim: int = 0) -> Figure:
    """The demonstration and labelled rollouts: position (top) and velocity (bottom)."""
    fig = Figure(figsize=(7.0, 4.8))
    fig.subplots_adjust(**{**TWO_ROWS, "top": 0.97, "hspace": 0.12})
    top, bottom = fig.subplots(2, 1, sharex=True)
    tt = np.asarray(t) - t[0]
    y = np.asarray(y).reshape(len(tt), -1)
    top.plot(tt, y[:, dim], color=COLORS["grey"], lw=4, label="demonstration")
    bottom.plot(tt, np.gradient(y[:, dim], tt), color=COLORS["grey"], lw=4)
    for label, tr in trajectories:
        (line,) = top.plot(tr.t, tr.y[:, dim], label=label)
        bottom.plot(tr.t, tr.yd[:, dim], color=line.get_color())
    top.set_ylabel("y")
    top.legend(loc="best", fontsize=8)
    bottom.set_ylabel("dy/dt (1/s)")
    bottom.set_xlabel("t (s)")
    return fig


def figure5(ldmp: LatentDMP, dims: Sequence[int] = (0, 1, 2), part: str = "latent",
            max_demos: int = 40) -> Figure:
    """Seed 001, Fig. 5: normalised demonstration trajectories (blue), their mean (red) and
    the fitted DMP's rollout of it (black, dashed), one panel per dimension of ``part``
    (``"latent"``, ``"position"`` or ``"orientation"``). With ``weighting="plain"`` only
    the demonstrations in the mean are drawn."""
    sh = ldmp.shapes[part]
    dmp = ldmp.dmps[part]
    roll = dmp.rollout(tau=1.0, n_steps=len(sh.u))
    fig = Figure(figsize=(3.0 * len(dims), 3.0), layout="constrained")
    axes = np.atleast_1d(fig.subplots(1, len(dims), sharey=True))
    for ax, d in zip(axes, dims, strict=True):
        shown = 0
        for i in range(sh.normalised.shape[0]):
            if not sh.included[i, d] or shown >= max_demos:
                continue
            ax.plot(sh.u, sh.normalised[i, :, d], color=COLORS["blue"], lw=0.6, alpha=0.5)
            shown += 1
        ax.plot(sh.u, sh.mean[:, d], color=COLORS["red"], lw=2.5, label="mean")
        ax.plot(roll.t, roll.y[:, d], color="k", ls="--", lw=1.2, label="DMP")
        name = {"latent": "latent dimension", "position": "wrist axis",
                "orientation": "rotation-vector axis"}[part]
        ax.set_title(f"{name} {d + 1} ({shown} shown)", fontsize=9)
        ax.set_xlabel("normalised time")
        ax.set_ylim(-0.6, 1.6)
    axes[0].set_ylabel("normalised value")
    axes[0].legend(loc="upper left", fontsize=8)
    fig.suptitle(f"{ldmp.space.grasp_type}: shifted and scaled to run from 0 to 1 "
                 f"({sh.weighting} mean); synthetic demonstrations", fontsize=9)
    return fig


def synchronisation(reach: ReachAndGrasp) -> Figure:
    """A reach and grasp over time: the phase, and the share of the wrist's way to the
    grasp and of the hand's latent change done."""
    fig = Figure(figsize=(7.0, 3.2), layout="constrained")
    ax = fig.add_subplot()
    e = reach.reach_end
    path = reach.wrist_path
    way = np.linalg.norm(path[0] - path[e])
    done_wrist = 1.0 - np.linalg.norm(path - path[e], axis=1) / max(way, 1e-12)
    change = np.linalg.norm(reach.g[e] - reach.g[0])
    done_hand = np.linalg.norm(reach.g - reach.g[0], axis=1) / max(change, 1e-12)
    ax.plot(reach.t, reach.phase, color="k", ls="--", label="phase x")
    ax.plot(reach.t, done_wrist, color=COLORS["blue"], label="wrist: share of its way")
    ax.plot(reach.t, done_hand, color=COLORS["red"], label="hand: share of its latent change")
    ax.axvline(reach.t[e], color=COLORS["grey"], lw=0.8)
    ax.text(reach.t[e], 0.02, " grasp, then lift", fontsize=8)
    ax.set_xlabel("t (s)")
    ax.legend(loc="center right", fontsize=8)
    return fig

"""Plots for lesson 03 (seed 001, Sec. II-A): grasp spaces and their latent trajectories.

* :func:`explained_variance`: cumulative explained variance per grasp type (scree).
* :func:`latent_trajectories`: the demonstrations' latent coordinates normalised to start at
  0 and end at 1, with their mean (seed 001, Fig. 5).
* :func:`synergy_grid`: hands at ``m + K g`` on a grid along two components, drawn as 2-D
  stick figures of the joint centres (seed 001, Fig. 3).

Matplotlib only, built on :class:`matplotlib.figure.Figure` without pyplot (works with any
back end, Agg included); each function returns its ``Figure``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from matplotlib.figure import Figure

from graspviz._checks import check_int
from graspviz.demos import Demonstrations
from graspviz.scene import COLORS, FINGER_COLORS
from graspviz.synergies import GRASP_TYPES, GraspSpace, grasp_space, map_to_robot

#: Santello et al. 1998, Table 2: mean variance explained by PC1+2 of 15 joint angles.
SANTELLO_PC12 = 0.844



def _figure(ax, size: tuple[float, float]):
    if ax is not None:
        return ax.figure, ax
    fig = Figure(figsize=size, layout="constrained")
    return fig, fig.add_subplot()


def explained_variance(spaces: Mapping[str, GraspSpace] | None = None, hand="allegro",
                       n_show: int = 8, on: str = "trajectory", ax=None) -> Figure:
    """Cumulative explained variance (%) against the number of components, per grasp type.

    Parameters
    ----------
    spaces : mapping of grasp type to GraspSpace, optional
        Default: :func:`graspviz.synergies.grasp_space` for every type of
        :data:`~graspviz.synergies.GRASP_TYPES` on ``hand`` (synthetic demonstrations).
    n_show : int
        Components on the x axis (at most the number of joints).

    A dotted line marks five components (seed 001); a star marks Santello et al.'s 84.4 %
    for two components (human recordings, static postures).
    """
    if spaces is None:
        spaces = {g: grasp_space(g, hand, on=on) for g in GRASP_TYPES}
    if not spaces:
        raise ValueError("spaces is empty: give at least one grasp space")
    fig, ax = _figure(ax, (6.0, 4.0))
    for name, space in spaces.items():
        ratio = np.cumsum(space.variance_ratio_all)[:n_show]
        k = np.arange(1, len(ratio) + 1)
        style = "k-" if name == "multi" else "-"
        ax.plot(k, 100 * ratio, style, marker="o", ms=3, lw=2 if name == "multi" else 1.2,
                label=f"{name} ({100 * ratio[min(1, len(ratio) - 1)]:.0f} % with 2)")
    ax.axvline(5, color="grey", ls=":", lw=1)
    ax.plot([2], [100 * SANTELLO_PC12], "r*", ms=10, label="Santello 1998: 84.4 % with 2")
    ax.set_xlabel("number of principal components")
    ax.set_ylabel("cumulative explained variance (%)")
    first = next(iter(spaces.values()))
    synthetic = any("synthetic" in n for s in spaces.values() for n in s.notes)
    ax.set_title(f"Grasp spaces ({first.hand}, fitted on {first.fitted_on})"
                 + (" - synthetic data" if synthetic else ""), fontsize=10)
    ax.set_ylim(top=101)
    ax.legend(fontsize=7, loc="lower right")
    ax.grid(alpha=0.3)
    return fig


def normalised_latent(demos: Demonstrations, space: GraspSpace, phase: str = "closing",
                      n_samples: int = 50) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Latent trajectories shifted and scaled to run from 0 to 1 (seed 001, Fig. 5).

    The demonstrations are mapped to the space's hand, projected (``g = K^T (q - m)``) and,
    over ``phase`` (``"closing"``: from ``t_preshape`` to the end, or ``"whole"``),
    resampled on ``n_samples`` points of normalised time and normalised per component:
    ``(g(t) - g(start)) / (g(end) - g(start))``.

    Returns
    -------
    s : ndarray, shape (n_samples,)
        Normalised time, 0 to 1.
    g : ndarray, shape (n_demos, n_samples, n_components)
        Normalised latent trajectories (``nan`` where a demonstration's start and end differ
        by less than 10 % of the largest such change for that component).
    change : ndarray, shape (n_demos, n_components)
        ``g(end) - g(start)`` before normalising.
    """
    if phase not in ("closing", "whole"):
        raise ValueError(f"phase must be 'closing' or 'whole', got {phase!r}")
    q = demos.q if space.hand == demos.hand else map_to_robot(demos.q, space.hand)
    latent = space.to_latent(q.reshape(-1, q.shape[-1])).reshape(
        demos.n_demos, demos.n_steps, space.n_components)
    s = np.linspace(0.0, 1.0, n_samples)
    out = np.empty((demos.n_demos, n_samples, space.n_components))
    for d in range(demos.n_demos):
        t = demos.t[d]
        t0 = demos.t_preshape[d] if phase == "closing" and np.isfinite(
            demos.t_preshape[d]) else t[0]
        ts = t0 + s * (t[-1] - t0)
        out[d] = np.column_stack([np.interp(ts, t, latent[d, :, j])
                                  for j in range(space.n_components)])
    change = out[:, -1, :] - out[:, 0, :]
    scale = np.max(np.abs(change), axis=0, initial=0.0)
    ok = np.abs(change) >= 0.1 * np.where(scale > 0, scale, np.inf)
    with np.errstate(invalid="ignore", divide="ignore"):
        norm = (out - out[:, :1, :]) / change[:, None, :]
    norm[~np.broadcast_to(ok[:, None, :], norm.shape)] = np.nan
    return s, norm, change


def latent_trajectories(demos: Demonstrations, space: GraspSpace,
                        components: Sequence[int] = (0, 1, 2), phase: str = "closing",
                        max_demos: int | None = 60) -> Figure:
    """Seed 001, Fig. 5: normalised latent trajectories (blue) and their mean (red).

    One panel per component in ``components`` (0-based). ``phase="closing"`` shows the
    closing of the hand (preshape to grasp, as the paper), ``"whole"`` the whole reach.
    ``max_demos`` thin blue lines at most (every demonstration counts in the mean).
    """
    comps = list(components)
    if not comps or any(not 0 <= c < space.n_components for c in comps):
        raise ValueError(f"components must be in [0, {space.n_components - 1}], got {comps}")
    s, g, _ = normalised_latent(demos, space, phase)
    fig = Figure(figsize=(3.2 * len(comps), 3.0), layout="constrained")
    axes = fig.subplots(1, len(comps), squeeze=False)[0]
    shown = range(demos.n_demos) if max_demos is None else range(min(max_demos, demos.n_demos))
    for ax, c in zip(axes, comps, strict=True):
        valid = ~np.isnan(g[:, 0, c])
        for d in shown:
            if valid[d]:
                ax.plot(s, g[d, :, c], color="tab:blue", lw=0.6, alpha=0.5)
        if valid.any():
            ax.plot(s, np.nanmean(g[valid, :, c], axis=0), color="red", lw=2.2, label="mean")
        ax.set_title(f"PC{c + 1} ({int(valid.sum())} of {demos.n_demos} demos)", fontsize=9)
        ax.set_xlabel("normalised time" + (" (closing)" if phase == "closing" else ""))
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("normalised latent coordinate")
    axes[0].legend(fontsize=8, loc="upper left")
    label = "synthetic demonstrations" if demos.is_synthetic else "demonstrations"
    fig.suptitle(f"{space.grasp_type}: latent trajectories of the {label} ({space.hand})",
                 fontsize=10)
    return fig


def _projection(hand) -> np.ndarray:
    """2 x 3 oblique projection: across the palm horizontally, distal up, curl to the right."""
    distal = hand.distal / np.linalg.norm(hand.distal)
    normal = hand.palm_normal / np.linalg.norm(hand.palm_normal)
    across = np.cross(distal, normal)
    return np.array([across + 0.45 * normal, distal + 0.25 * normal])


def draw_hand(ax, hand, q: np.ndarray, lw: float = 1.5) -> None:
    """A 2-D stick figure of ``hand`` at ``q``: joint centres per finger, palm polyline."""
    P = _projection(hand)
    centres = hand.joint_centres(q)
    roots = []
    for finger, pts in centres.items():
        uv = pts @ P.T
        roots.append(uv[0])
        ax.plot(uv[:, 0], uv[:, 1], "-o", color=FINGER_COLORS.get(finger, COLORS["grey"]), lw=lw,
                ms=2)
    wrist = np.zeros(2)
    palm = np.array([wrist, *roots, wrist])     # thumb root, finger roots, back to the wrist
    ax.plot(palm[:, 0], palm[:, 1], "-", color="0.6", lw=lw * 0.8)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])


def synergy_grid(space: GraspSpace, hand, n: int = 5, components: tuple[int, int] = (0, 1),
                 ranges: tuple[tuple[float, float], tuple[float, float]] | None = None
                 ) -> Figure:
    """Seed 001, Fig. 3: hands at ``m + K g`` on an ``n x n`` grid along two components.

    Columns step the first component (opening to closing), rows the second; the other
    latent coordinates stay 0 (the mean). ``ranges`` default to 80 % of the space's latent
    bounds about their centre.
    Postures are clipped into the joint limits; panels where that happened say so.

    Parameters
    ----------
    space : GraspSpace
    hand : Hand
        The hand the space belongs to (its joints must be ``space.joint_names``).
    """
    if list(hand.joint_names) != list(space.joint_names):
        raise ValueError(f"hand {hand.name!r} does not match the space's joints "
                         f"(space is for {space.hand!r})")
    n = check_int("n", n, 2, 9)
    a, b = components
    if not (0 <= a < space.n_components and 0 <= b < space.n_components and a != b):
        raise ValueError(f"components must be two different indices in "
                         f"[0, {space.n_components - 1}], got {components}")
    if ranges is None:
        c = (space.latent_lower + space.latent_upper) / 2
        h = 0.8 * (space.latent_upper - space.latent_lower) / 2
        ranges = ((c[a] - h[a], c[a] + h[a]), (c[b] - h[b], c[b] + h[b]))
    ga, gb = np.linspace(*ranges[0], n), np.linspace(*ranges[1], n)
    fig = Figure(figsize=(1.9 * n, 1.9 * n), layout="constrained")
    axes = fig.subplots(n, n, squeeze=False)
    lims = []
    for i, vb in enumerate(gb[::-1]):           # PC2 increases upwards
        for j, va in enumerate(ga):
            g = np.zeros(space.n_components)
            g[a], g[b] = va, vb
            q, clipped = space.to_joints_clipped(g)
            ax = axes[i, j]
            draw_hand(ax, hand, q)
            lims.append((ax.get_xlim(), ax.get_ylim()))
            if clipped:
                ax.set_title(f"clipped: {len(clipped)} joint(s)", fontsize=6, color="red")
            if i == n - 1:
                ax.set_xlabel(f"g{a + 1} = {va:.2f}", fontsize=8)
            if j == 0:
                ax.set_ylabel(f"g{b + 1} = {vb:.2f}", fontsize=8)
    x0 = min(lim[0][0] for lim in lims)
    x1 = max(lim[0][1] for lim in lims)
    y0 = min(lim[1][0] for lim in lims)
    y1 = max(lim[1][1] for lim in lims)
    for ax in axes.flat:
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
    fig.suptitle(f"{space.grasp_type} grasp space on {space.hand}: PC{a + 1} (columns) x "
                 f"PC{b + 1} (rows)", fontsize=10)
    return fig

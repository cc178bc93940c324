"""Plots for lesson 03 (seed 001, Sec. II-A): grasp spaces and their latent trajectories.

* :func:`explained_variance`: cumulative explained variance per grasp type (scree).
* :func:`latent_trajectories`: the demonstrations' latent coordinates normalised to start at
  0 and end at 1, with their mean (seed 001, Fig. 5).
* :func:`synergy_grid`: hands at ``m + K g`` on a grid along two components, drawn as 2-D
  stick figures of the joint centres (seed 001, Fig. 3).
* :func:`subject_variance`: Santello's analysis, one PCA per subject on final postures,
  beside his Table 2.
* :func:`reconstruction_error`: RMS error of final postures rebuilt from ``k`` components.
* :func:`size_variance`: the share of final-posture variance object size explains, per
  grasp type.
* :func:`grasp_on_object`: one demonstration's final grasp on its object, in 3-D.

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
from graspviz.synergies import (
    GRASP_TYPES,
    GraspSpace,
    SubjectVariance,
    grasp_space,
    map_to_robot,
    per_subject_variance,
    size_variance_shares,
)
from graspviz.synergies import reconstruction_error as _reconstruction_error

#: Santello et al. 1998, Table 2: mean variance explained by PC1+2 of 15 joint angles.
SANTELLO_PC12 = 0.844
#: Santello et al. 1998, Table 2: mean cumulative variance explained by PC1 .. PC1-4.
SANTELLO_CUMULATIVE = (0.639, 0.844, 0.908, 0.949)
#: Santello et al. 1998, Table 2: PC1+2 per subject, lowest and highest.
SANTELLO_PC12_RANGE = (0.776, 0.893)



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


def subject_variance(result: SubjectVariance | None = None, demos: Demonstrations | None = None,
                     hand: str = "humanlike", n_show: int = 8, ax=None) -> Figure:
    """Santello's analysis: each subject's cumulative explained variance (one PCA per
    subject on the final postures, :func:`graspviz.synergies.per_subject_variance`), their
    mean, and Santello et al.'s Table 2 (mean PC1 .. PC1-4, the PC1+2 range over subjects).

    ``result`` default: the per-subject analysis of ``demos`` (default: the synthetic
    ``"multi"`` demonstrations).
    """
    if result is None:
        if demos is None:
            from graspviz.synergies import default_demonstrations

            demos = default_demonstrations("multi")
        result = per_subject_variance(demos, hand)
    fig, ax = _figure(ax, (6.0, 4.0))
    cum = 100 * result.cumulative[:, :n_show]
    k = np.arange(1, cum.shape[1] + 1)
    for row in cum:
        ax.plot(k, row, color="tab:blue", lw=0.8, alpha=0.5)
    ax.plot(k, cum.mean(axis=0), "b-o", ms=3, lw=2, label="mean of the subjects")
    ks = np.arange(1, len(SANTELLO_CUMULATIVE) + 1)
    ax.plot(ks, 100 * np.array(SANTELLO_CUMULATIVE), "r*--", ms=9, lw=1,
            label="Santello 1998, Table 2 (mean)")
    lo, hi = SANTELLO_PC12_RANGE
    ax.vlines(2, 100 * lo, 100 * hi, color="red", lw=3, alpha=0.5,
              label="Santello: PC1+2 per subject")
    ax.set_xlabel("number of principal components")
    ax.set_ylabel("cumulative explained variance (%)")
    ax.set_title(f"One PCA per subject on final postures ({len(result.subjects)} subjects)",
                 fontsize=10)
    ax.set_ylim(top=101)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    return fig


def reconstruction_error(demos: Demonstrations, hand: str = "humanlike",
                         max_components: int = 12, mark: int = 5, ax=None) -> Figure:
    """RMS error (degrees) of the final postures rebuilt from ``k`` components, each
    subject's from the other subjects' space (:func:`graspviz.synergies.reconstruction_error`),
    and fitted on all of them; a dotted line marks ``mark`` components (seed 001's five)."""
    fig, ax = _figure(ax, (6.0, 4.0))
    k, cv = _reconstruction_error(demos, hand, max_components)
    _, fit = _reconstruction_error(demos, hand, max_components, cross_validate=False)
    ax.plot(k, cv, "o-", color="tab:blue", ms=3, label="other subjects' space (left out)")
    ax.plot(k, fit, "s--", color="tab:gray", ms=3, label="space fitted on everyone")
    ax.axvline(mark, color="grey", ls=":", lw=1)
    ax.set_xlabel("number of principal components")
    ax.set_ylabel("RMS joint-angle error (deg)")
    ax.set_title(f"Reconstruction of final postures ({hand}, {demos.n_demos} postures)",
                 fontsize=10)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def size_variance(shares: Mapping[str, float] | None = None, demos: Demonstrations | None = None,
                  degree: int = 1, hand: str = "humanlike", ax=None) -> Figure:
    """Bars: the share (%) of each grasp type's final-posture variance that object size
    explains (:func:`graspviz.synergies.size_variance_shares`; default: the synthetic
    ``"multi"`` demonstrations)."""
    if shares is None:
        if demos is None:
            from graspviz.synergies import default_demonstrations

            demos = default_demonstrations("multi")
        shares = size_variance_shares(demos, degree, hand)
    if not shares:
        raise ValueError("shares is empty: give at least one grasp type")
    fig, ax = _figure(ax, (6.0, 3.5))
    names = list(shares)
    values = [100 * shares[n] for n in names]
    bars = ax.bar(names, values, color="tab:blue")
    for b, v in zip(bars, values, strict=True):
        ax.text(b.get_x() + b.get_width() / 2, v + 1, f"{v:.0f}", ha="center", fontsize=8)
    ax.set_ylabel("variance explained by size (%)")
    ax.set_ylim(0, 100)
    ax.set_title(f"Final postures: share of variance explained by object size "
                 f"(polynomial of degree {degree})", fontsize=10)
    ax.grid(alpha=0.3, axis="y")
    return fig


def wrist_pose(demos: Demonstrations, i: int, step: int = -1) -> np.ndarray:
    """``T_hand_to_object (4, 4)``: demonstration ``i``'s wrist pose (XYZQUAT) at ``step``."""
    import pinocchio as pin

    return pin.XYZQUATToSE3(np.asarray(demos.wrist[i, step], dtype=float)).homogeneous


def grasp_on_object(demos: Demonstrations, i: int, hand=None, n_points: int = 4000,
                    ax=None) -> Figure:
    """Demonstration ``i``'s final grasp: its object (``demos.object(i)``, surface points)
    and the hand's joint centres per finger at ``q[i, -1]`` and ``wrist[i, -1]``, in the
    object's frame (millimetres); each finger's pad distance from the surface is in the
    legend."""
    if hand is None:
        from graspviz.robots import load_hand

        hand = load_hand(demos.hand)
    obj = demos.object(i)
    T = wrist_pose(demos, i)
    q = demos.q[i, -1]
    if ax is None:
        fig = Figure(figsize=(5.0, 5.0), layout="constrained")
        ax = fig.add_subplot(projection="3d")
    fig = ax.figure
    centres = hand.joint_centres(q, T)
    allc = np.vstack(list(centres.values()))
    lo, hi = allc.min(axis=0) - 0.015, allc.max(axis=0) + 0.015
    pts, _ = obj.sample_surface(n_points, seed=0)
    pts = pts[np.all((pts >= lo) & (pts <= hi), axis=1)]   # the part of the object in reach
    ax.scatter(*(1e3 * pts.T), s=2, color="0.45", alpha=0.5)
    tips = hand.fingertips(q, T)
    gaps = obj.signed_distance(tips) - 0.5 * np.array(
        [hand.link_thickness[f][-1] for f in hand.finger_names])
    for k, (finger, P) in enumerate(centres.items()):
        ax.plot(*(1e3 * P.T), "-o", ms=2, lw=2, color=FINGER_COLORS.get(finger, COLORS["grey"]),
                label=f"{finger}: pad {1e3 * gaps[k]:+.1f} mm")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_zlabel("z (mm)")
    ax.set_xlim(1e3 * lo[0], 1e3 * hi[0])
    ax.set_ylim(1e3 * lo[1], 1e3 * hi[1])
    ax.set_zlim(1e3 * lo[2], 1e3 * hi[2])
    ax.set_aspect("equal")
    ax.legend(fontsize=7, loc="upper left")
    size = 1e3 * demos.object_size[i]
    ax.set_title(f"{demos.grasp_type[i]}: {demos.object_name[i]} ({size:.1f} mm)"
                 + (" - synthetic" if demos.source[i].startswith("synthetic") else ""),
                 fontsize=9)
    return fig


def first_grasps(demos: Demonstrations, grasp_types: Sequence[str] = ("surrounding", "pinch"),
                 hand=None) -> Figure:
    """:func:`grasp_on_object` of the first demonstration of each of ``grasp_types`` in
    ``demos``, side by side."""
    fig = Figure(figsize=(5.0 * len(grasp_types), 5.0), layout="constrained")
    for k, g in enumerate(grasp_types):
        grasp_on_object(demos, demos.grasp_type.index(g), hand=hand,
                        ax=fig.add_subplot(1, len(grasp_types), k + 1, projection="3d"))
    return fig

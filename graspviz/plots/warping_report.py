"""Lesson 04's printed tables (seed 001 B): the reference grasps, the alignment against a
known motion, dense and sparse assignment, the dummy cost, smoothing, and every reference
grasp carried to each target mug.

Each function returns text (lines joined by ``\\n``) that a lesson cell prints; the numbers
come from :mod:`graspviz.warping`. Lengths are metres in and millimetres out, rotations
degrees out.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence

import numpy as np

from graspviz import warping


def reference_table(grasps: Mapping[str, object]) -> str:
    """Per reference grasp (:func:`graspviz.warping.reference_grasps`): its fingers, the
    largest gap of a fingertip from the mug (mm) and how many contacts are on the handle."""
    lines = [f"{'grasp type':12s} {'fingers':36s} {'tip gap (mm)':>12s}  on the handle"]
    for name, g in grasps.items():
        lines.append(f"{name:12s} {', '.join(g.fingers):36s} "
                     f"{1000 * g.tip_clearance.max():12.3f}  "
                     f"{int(g.on_handle.sum())} of {len(g.fingers)}")
    return "\n".join(lines)


def rotation_error_deg(T: np.ndarray, R: np.ndarray) -> float:
    """The angle (deg) of the rotation between ``T``'s ``(4, 4)`` rotation part and ``R``."""
    c = (np.trace(T[:3, :3].T @ R) - 1.0) / 2.0
    return float(np.degrees(np.arccos(np.clip(c, -1.0, 1.0))))


def alignment_trials(source, trials: Sequence[int] = range(6), n_points: int = 1000,
                     spread: float = 0.2) -> np.ndarray:
    """``(len(trials), 2)`` deg: per trial a random rotation and a translation uniform in
    ``+-spread`` m (seeded by the trial), two independent samples of ``source``'s surface,
    and the rotation error of :func:`graspviz.warping.align` with graspviz's check and with
    the densest cluster only."""
    from scipy.spatial.transform import Rotation

    out = []
    for trial in trials:
        R = Rotation.random(random_state=trial).as_matrix()
        t = np.random.default_rng(trial).uniform(-spread, spread, 3)
        x, n = source.sample_surface(n_points, seed=100 + trial)
        y, m = source.sample_surface(n_points, seed=200 + trial)
        target = (y @ R.T + t, m @ R.T)
        ours = warping.align((x, n), target, seed=trial)
        paper = warping.align((x, n), target, seed=trial, densest_only=True)
        out.append((rotation_error_deg(ours.T_source_to_target, R),
                    rotation_error_deg(paper.T_source_to_target, R)))
    return np.array(out)


def alignment_table(source, trials: Sequence[int] = range(6)) -> str:
    """:func:`alignment_trials` as a table."""
    errors = alignment_trials(source, trials)
    lines = ["trial  graspviz's check  densest cluster only   (rotation error, degrees)"]
    lines += [f"{trial:5d}  {ours:16.2f}  {paper:20.2f}"
              for trial, (ours, paper) in zip(trials, errors, strict=True)]
    return "\n".join(lines)


def assignment_comparison(source, target, n_points: int = 500) -> str:
    """Dense against sparse assignment of the same warp (cost in m, pairs, rounds), and the
    sparse method's first round alone (nearest neighbours, no certificate of optimality)."""
    dense = warping.warp(source, target, n_points=n_points, assignment="dense")
    sparse = warping.warp(source, target, n_points=n_points, assignment="sparse")
    T = dense.T_source_to_target
    aligned = (dense.source_points @ T[:3, :3].T + T[:3, 3], dense.source_normals @ T[:3, :3].T)
    first = warping.assign(aligned, (dense.target_points, dense.target_normals),
                           method="sparse", certify=False)
    return (f"dense:  cost {dense.assignment.cost:.4f} m, {len(dense.pairs)} pairs\n"
            f"sparse: cost {sparse.assignment.cost:.4f} m, {len(sparse.pairs)} pairs, "
            f"{sparse.assignment.rounds} rounds, same pairs as dense: "
            f"{np.array_equal(dense.pairs, sparse.pairs)}\n"
            f"nearest neighbours only (no certificate): cost {first.cost:.4f} m, "
            f"{len(first.unassigned_source)} source point(s) left to the dummy")


def longest_pair(w) -> float:
    """The longest distance (m) between an aligned source point and its target point."""
    return float(np.linalg.norm(w.aligned(w.source_points[w.pairs[:, 0]])
                                - w.target_points[w.pairs[:, 1]], axis=1).max())


def dummy_cost_table(source, target, costs: Sequence[float | None] = (None, 0.01, 0.004),
                     n_points: int = 500) -> str:
    """Per dummy cost ``L`` (m; ``None``: the paper's, above every distance): how many
    source points are left to the dummy and the longest pair kept (mm)."""
    lines = []
    for L in costs:
        w = warping.warp(source, target, n_points=n_points, dummy_cost=L)
        label = "paper (L > every distance)" if L is None else f"L = {1000 * L:.0f} mm"
        lines.append(f"{label:28s} {len(w.unassigned_source):4d} unassigned, longest pair "
                     f"{1000 * longest_pair(w):5.1f} mm")
    return "\n".join(lines)


def scaled_mug(mug, factor: float):
    """``mug`` with every length multiplied by ``factor`` (same pose and handle shape)."""
    return dataclasses.replace(mug, **{f: factor * getattr(mug, f) for f in
                                       ("radius", "height", "handle_radius",
                                        "handle_thickness", "wall")})


def smoothing_errors(source, contacts: np.ndarray, factor: float = 1.1,
                     seeds: Sequence[int] = range(3), n_points: int = 1000
                     ) -> dict[str, np.ndarray]:
    """Contact errors (m) of the warp from ``source`` to ``source`` scaled by ``factor``
    about its origin, where each contact ``c`` ``(N, 3)`` should land at ``factor c``:
    with graspviz's smoothing (``"smoothed"``) and with the raw correspondences
    (``"raw"``), over the warps of every seed."""
    target = scaled_mug(source, factor)
    out = {}
    for key, smoothing in (("smoothed", None), ("raw", 0.0)):
        errors = []
        for seed in seeds:
            w = warping.warp(source, target, n_points=n_points, seed=seed, smoothing=smoothing)
            errors.append(np.linalg.norm(w.map_contacts(contacts).points - factor * contacts,
                                         axis=1))
        out[key] = np.concatenate(errors)
    return out


def smoothing_table(source, contacts: np.ndarray, factor: float = 1.1,
                    seeds: Sequence[int] = range(3)) -> str:
    """:func:`smoothing_errors` as mean and largest error (mm)."""
    labels = {"smoothed": "smoothed (graspviz)", "raw": "raw correspondences"}
    return "\n".join(f"{labels[k]:20s} contact error: mean {1000 * e.mean():4.1f} mm, "
                     f"max {1000 * e.max():4.1f} mm"
                     for k, e in smoothing_errors(source, contacts, factor, seeds).items())


def family_table(source, grasps: Mapping[str, object], targets: Mapping[str, object] | None
                 = None, n_points: int = 1000, on_handle: float = 0.002) -> str:
    """Per target mug (default :func:`graspviz.warping.mug_family`): the largest distance
    of a warped contact from its surface (mm) and how many handle contacts stay within
    ``on_handle`` m of the handle."""
    lines = [f"{'target':14s} {'max gap (mm)':>12s}  handle contacts kept"]
    for name, mug in (targets or warping.mug_family()).items():
        w = warping.warp(source, mug, n_points=n_points)
        gap, kept, total = 0.0, 0, 0
        for g in grasps.values():
            c = w.map_contacts(g)
            gap = max(gap, float(np.abs(mug.signed_distance(c.points)).max()))
            on = np.abs(mug.part_distances(c.points)[1]) < on_handle
            kept += int(np.sum(on & g.on_handle))
            total += int(g.on_handle.sum())
        lines.append(f"{name:14s} {1000 * gap:12.4f}  {kept} of {total}")
    return "\n".join(lines)

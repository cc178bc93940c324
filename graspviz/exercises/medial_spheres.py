"""Lesson 07 (*medial spheres*, seed 002 Sec. III-A): choose the filter's thresholds.

The student picks ``min_radius`` (m) and ``min_angle`` (rad) so that
``filter(min_radius, min_angle)`` removes the sheets towards the edges and corners of both
of the paper's objects and keeps their symmetry: on the cylinder only spheres on its axis,
on the box only spheres on its mid-plane ``y = 0``, at least ``min_kept`` of each, and a
local symmetry of the right kind (an axis along ``z``, a plane with normal ``y``).
"""

from __future__ import annotations

import numpy as np

from ..human import paper_object
from ..medial import local_symmetry, medial_spheres
from .result import ExerciseResult, not_answered

__all__ = ["check_medial_filter"]


def check_medial_filter(min_radius: float | None, min_angle: float | None,
                        resolution: float = 0.004, min_kept: int = 5) -> ExerciseResult:
    """Grade thresholds for :meth:`graspviz.medial.MedialSpheres.filter` (see the module
    docstring); ``value`` holds the filtered spheres per object."""
    if min_radius is None or min_angle is None:
        return not_answered("set min_radius (m) and min_angle (rad)")
    try:
        r, a = float(min_radius), float(min_angle)
    except (TypeError, ValueError):
        return ExerciseResult(False, f"Not yet: min_radius and min_angle must be numbers, got "
                              f"{min_radius!r} and {min_angle!r}")
    if a > np.pi + 1e-9 or a < 0 or r < 0:
        return ExerciseResult(False, f"Not yet: min_angle is in radians within [0, pi] and "
                              f"min_radius in metres >= 0 (got {a:.3g} rad, {r:.3g} m); "
                              f"use numpy.radians(degrees)")
    msgs, ok, kept = [], True, {}
    h = resolution / 2
    for kind, on_it, what, sym_kind, direction in (
            ("cylinder", lambda c: np.linalg.norm(c[:, :2], axis=1) <= h * np.sqrt(2),
             "on the axis", "axis", [0, 0, 1]),
            ("box", lambda c: np.abs(c[:, 1]) <= h, "on the mid-plane y = 0", "plane",
             [0, 1, 0])):
        spheres = medial_spheres(paper_object(kind), resolution)
        f = spheres.filter(min_radius=r, min_angle=min(a, np.pi))
        kept[kind] = f
        if len(f) < min_kept:
            ok = False
            msgs.append(f"fix: the {kind} keeps {len(f)} spheres; keep at least {min_kept} "
                        f"(largest radius {1000 * spheres.radii.max():.1f} mm, thresholds too "
                        "high?)")
            continue
        off = ~on_it(f.centres)
        if off.any():
            ok = False
            msgs.append(f"fix: {off.sum()} of the {kind}'s {len(f)} spheres are not {what}: "
                        f"the sheets towards its edges are still there (raise min_angle; "
                        f"their object angle is about 90 deg)")
            continue
        sym = local_symmetry(f)
        right = np.mean((sym.kinds == sym_kind) & (np.abs(sym.directions @ direction) > 0.99))
        if right < 0.9:
            ok = False
            msgs.append(f"fix: the {kind}'s spheres do not show a {sym_kind} "
                        f"({100 * right:.0f} % do)")
            continue
        msgs.append(f"ok: the {kind} keeps {len(f)} spheres, all {what}, a local {sym_kind}")
    summary = ("Correct: the filter keeps the symmetry and drops edges and corners" if ok
               else "Not yet: see the details")
    return ExerciseResult(ok, summary, tuple(msgs), value=kept)

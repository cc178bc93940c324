"""Lesson 07's printed tables (seed 002 A): the medial spheres of the paper's objects, what
the filter keeps, and the local symmetry of the spheres it keeps.

Each function returns text (lines joined by ``\\n``) that a lesson cell prints; the numbers
come from :mod:`graspviz.medial`. The filter's thresholds are given as in the lesson: the
minimum radius as a fraction of the largest sphere's radius, the minimum object angle in
degrees.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from graspviz.medial import MedialSpheres, local_symmetry
from graspviz.medial.symmetry import SYMMETRY_KINDS


def kept(spheres: MedialSpheres, radius_fraction: float = 0.4,
         min_angle_deg: float = 120.0) -> MedialSpheres:
    """The spheres the filter keeps: radius at least ``radius_fraction`` of the largest
    sphere's, object angle at least ``min_angle_deg`` degrees."""
    return spheres.filter(min_radius=radius_fraction * spheres.radii.max(),
                          min_angle=np.radians(min_angle_deg))


def spheres_summary(shapes: Mapping[str, object], spheres: Mapping[str, MedialSpheres]) -> str:
    """Each object, then each object's spheres, then for each object with a ``radius`` (a
    cylinder) its largest sphere's radius beside its own (mm)."""
    lines = [str(obj) for obj in shapes.values()]
    lines += [f"{name} {m}" for name, m in spheres.items()]
    for name, obj in shapes.items():
        if hasattr(obj, "radius"):
            lines.append(f"largest {name} sphere: {1000 * spheres[name].radii.max():g} mm; "
                         f"its radius: {1000 * obj.radius:g} mm")
    return "\n".join(lines)


def filter_counts(spheres: Mapping[str, MedialSpheres], radius_fraction: float = 0.4,
                  min_angle_deg: float = 120.0) -> str:
    """Per object: how many spheres there are and how many :func:`kept` keeps."""
    return "\n".join(f"{name}: {len(m)} spheres, the filter keeps "
                     f"{len(kept(m, radius_fraction, min_angle_deg))}"
                     for name, m in spheres.items())


def symmetry_counts(spheres: MedialSpheres) -> dict[str, int]:
    """How many of ``spheres`` have each kind of local symmetry (kinds with none left out)."""
    sym = local_symmetry(spheres)
    return {k: sym.count(k) for k in SYMMETRY_KINDS if sym.count(k)}


def symmetry_table(spheres: Mapping[str, MedialSpheres], radius_fraction: float = 0.4,
                   min_angle_deg: float = 120.0) -> str:
    """Per object, the local symmetry of the spheres :func:`kept` keeps: the count of each
    kind and the distinct directions (axis directions and plane normals, rounded to
    0.001)."""
    lines = []
    for name, m in spheres.items():
        k = kept(m, radius_fraction, min_angle_deg)
        directions = np.unique(np.round(local_symmetry(k).directions, 3), axis=0)
        lines.append(f"{name}: {symmetry_counts(k)}; directions {directions}")
    return "\n".join(lines)


def angle_sweep(spheres: MedialSpheres, angles_deg: Sequence[float] = (60, 90, 120, 150),
                radius_fraction: float = 0.4) -> str:
    """For each minimum object angle (deg): how many spheres the filter keeps and their
    local symmetry."""
    lines = []
    for deg in angles_deg:
        k = kept(spheres, radius_fraction, deg)
        lines.append(f"min angle {deg:3.0f} deg: {len(k):3d} spheres; {symmetry_counts(k)}")
    return "\n".join(lines)

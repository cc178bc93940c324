"""Lesson 07's printed tables (graspviz.plots.medial_report): the filter keeps exactly the
spheres past both thresholds (brute force over every sphere), a cylinder's kept spheres
lie on its axis and a box's on its mid-plane, and the summary gives the cylinder's radius."""

from __future__ import annotations

import re

import numpy as np
import pytest

from graspviz.medial import MedialSpheres, medial_spheres
from graspviz.objects import Box, Cylinder
from graspviz.plots import medial_report as report


@pytest.fixture(scope="module")
def shapes():
    return {"cylinder": Cylinder(radius=0.03, height=0.1), "box": Box(0.08, 0.05, 0.12)}


@pytest.fixture(scope="module")
def spheres(shapes):
    return {name: medial_spheres(obj, resolution=0.005) for name, obj in shapes.items()}


def test_kept_is_every_sphere_past_both_thresholds():
    rng = np.random.default_rng(0)
    m = MedialSpheres(centres=rng.uniform(-0.05, 0.05, (200, 3)),
                      radii=rng.uniform(0.001, 0.02, 200), angles=rng.uniform(0, np.pi, 200),
                      resolution=0.004)
    k = report.kept(m, radius_fraction=0.4, min_angle_deg=120)
    expected = [(c, r) for c, r, a in zip(m.centres, m.radii, m.angles, strict=True)
                if r >= 0.4 * m.radii.max() and a >= np.radians(120)]
    assert len(k) == len(expected) > 0
    assert np.allclose(np.sort(k.radii), np.sort([r for _, r in expected]))
    counts = report.filter_counts({"random": m}, 0.4, 120)
    assert counts == f"random: 200 spheres, the filter keeps {len(expected)}"


def test_a_cylinder_s_kept_spheres_lie_on_its_axis_and_a_box_s_on_its_mid_plane(spheres):
    table = report.symmetry_table(spheres, 0.4, 120).splitlines()
    cyl = report.kept(spheres["cylinder"])
    assert np.allclose(cyl.centres[:, :2], 0.0, atol=1e-9) and len(cyl) > 0
    assert table[0] == f"cylinder: {{'axis': {len(cyl)}}}; directions [[0. 0. 1.]]"
    box = report.kept(spheres["box"])
    assert np.allclose(box.centres[:, 1], 0.0, atol=1e-9)  # the 50 mm side's mid-plane
    assert table[1].startswith(f"box: {{'plane': {len(box)}}}")
    assert report.symmetry_counts(cyl) == {"axis": len(cyl)}


def test_angle_sweep_keeps_fewer_spheres_as_the_angle_rises(spheres):
    lines = report.angle_sweep(spheres["cylinder"], (60, 120, 170), 0.4).splitlines()
    counts = [int(re.search(r"deg: +(\d+) spheres", line).group(1)) for line in lines]
    assert len(lines) == 3 and counts == sorted(counts, reverse=True)
    assert counts[1] == len(report.kept(spheres["cylinder"], 0.4, 120))


def test_summary_gives_the_cylinder_s_largest_sphere_beside_its_radius(shapes, spheres):
    text = report.spheres_summary(shapes, spheres)
    largest, radius = map(float, re.findall(r"(\d+(?:\.\d+)?) mm", text.splitlines()[-1]))
    assert radius == 30.0 and largest == pytest.approx(30.0, abs=2.5)  # within a grid cell
    assert text.count("MedialSpheres(") == 2 and "largest box" not in text

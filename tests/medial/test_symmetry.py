"""Local symmetry by PCA: the cylinder's axis and the box's mid-plane."""

import numpy as np
import pytest

from graspviz import objects
from graspviz.medial import MedialSpheres, local_symmetry, medial_spheres


def _filtered(obj, h=0.004):
    m = medial_spheres(obj, h)
    return m.filter(min_radius=0.5 * m.radii.max(), min_angle=np.radians(120))


def test_the_cylinder_has_a_symmetry_axis_along_z():
    sym = local_symmetry(_filtered(objects.Cylinder(radius=0.0315, height=0.122)))
    assert sym.count("axis") == len(sym) > 5
    assert np.allclose(sym.directions, [0.0, 0.0, 1.0], atol=1e-9)


def test_the_box_has_a_symmetry_plane_between_its_widest_faces():
    sym = local_symmetry(_filtered(objects.Box(size_x=0.084, size_y=0.052, size_z=0.154)))
    assert sym.count("plane") == len(sym) > 50
    assert np.allclose(sym.directions, [0.0, 1.0, 0.0], atol=1e-9)


def test_a_tilted_cylinder_in_a_tilted_frame_still_gives_its_axis():
    # PCA of synthetic centres on a known line and a known plane, with grid-like jitter
    rng = np.random.default_rng(0)
    axis = np.array([1.0, 2.0, 2.0]) / 3.0
    line = np.outer(np.linspace(-0.03, 0.03, 31), axis) + rng.normal(0, 2e-4, (31, 3))
    normal = np.array([0.0, 0.6, 0.8])
    u = np.cross(normal, [1.0, 0, 0])
    u /= np.linalg.norm(u)
    v = np.cross(normal, u)
    a, b = np.meshgrid(np.linspace(-0.02, 0.02, 11), np.linspace(-0.02, 0.02, 11))
    sheet = a.reshape(-1, 1) * u + b.reshape(-1, 1) * v + 0.2
    for pts, kind, expected in ((line, "axis", axis), (sheet, "plane", normal)):
        m = MedialSpheres(pts, np.full(len(pts), 0.01), np.full(len(pts), np.pi), 0.004)
        sym = local_symmetry(m, neighbourhood=0.012)
        inner = sym.counts >= 5
        assert np.all(sym.kinds[inner] == kind)
        assert np.allclose(np.abs(sym.directions[inner] @ expected), 1.0, atol=1e-2)


def test_an_isolated_sphere_is_a_point_and_parameters_are_checked():
    m = medial_spheres(objects.Sphere(radius=0.03), 0.004)
    assert local_symmetry(m).kinds.tolist() == ["point"]
    with pytest.raises(ValueError, match="ratio"):
        local_symmetry(m, ratio=1.5)

"""A triangle mesh's signed distance against the analytic shape it was made from."""

import numpy as np
import pytest

from graspviz import objects
from graspviz.medial import TriangleMesh, closest_points_on_triangles, medial_spheres


def test_box_mesh_signed_distance_equals_the_analytic_box():
    box = objects.Box().with_pose(objects.pose_xyz_yaw(0.1, 0.0, 0.05, 0.4))
    mesh = TriangleMesh.from_shape(box)
    rng = np.random.default_rng(0)
    pts = rng.uniform(-0.15, 0.25, (3000, 3))
    assert np.allclose(mesh.signed_distance(pts), box.signed_distance(pts), atol=1e-12)
    assert np.allclose(mesh.centre_of_mass, box.centre_of_mass, atol=1e-12)


def test_closest_point_on_a_triangle_by_brute_force():
    rng = np.random.default_rng(1)
    a, b, c = np.array([[0.0, 0, 0]]), np.array([[1.0, 0, 0]]), np.array([[0.2, 1.0, 0.3]])
    p = rng.normal(size=(50, 3))
    q = closest_points_on_triangles(p, a, b, c)[:, 0]
    s, t = np.meshgrid(np.linspace(0, 1, 401), np.linspace(0, 1, 401))
    keep = s + t <= 1
    samples = a + (b - a) * s[keep][:, None] + (c - a) * t[keep][:, None]
    brute = np.min(np.linalg.norm(samples[None] - p[:, None], axis=-1), axis=1)
    got = np.linalg.norm(q - p, axis=1)
    assert np.all(got <= brute + 1e-12) and np.all(brute - got < 5e-3)


def test_medial_spheres_of_a_box_mesh_equal_those_of_the_box():
    box = objects.Box()
    h = 0.004
    a = medial_spheres(box, h)
    b = medial_spheres(TriangleMesh.from_shape(box), h)
    order_a = np.lexsort(a.centres.T)
    order_b = np.lexsort(b.centres.T)
    assert np.allclose(a.centres[order_a], b.centres[order_b])
    assert np.allclose(a.radii[order_a], b.radii[order_b])
    # object angles agree except where a probe sits exactly on a medial surface (a tie
    # between two faces): the mesh then picks one nearest face, the analytic field skips
    # the probe; the difference stays within the probes' spread 2 atan(s / r)
    diff = np.abs(a.angles[order_a] - b.angles[order_b])
    assert np.mean(diff < 1e-6) > 0.95
    assert np.all(diff <= 2 * np.arctan(h / 2 / a.radii[order_a]) + 1e-9)


def test_bad_meshes_are_refused():
    with pytest.raises(ValueError, match="faces"):
        TriangleMesh(np.zeros((4, 3)), np.array([[0, 1, 7]] * 4))

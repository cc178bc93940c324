"""Medial spheres of analytic shapes against their known medial axes."""

import numpy as np
import pytest

from graspviz import objects
from graspviz.medial import medial_spheres

H = 0.004  # grid cell, m


@pytest.fixture(scope="module")
def cylinder():
    obj = objects.Cylinder(radius=0.0315, height=0.122)  # the paper's cylinder
    return obj, medial_spheres(obj, H)


@pytest.fixture(scope="module")
def box():
    obj = objects.Box(size_x=0.084, size_y=0.052, size_z=0.154)  # the paper's box
    return obj, medial_spheres(obj, H)


def test_cylinder_largest_radius_is_its_radius_and_centres_lie_on_the_axis(cylinder):
    obj, m = cylinder
    assert abs(m.radii.max() - obj.radius) <= H
    largest = m.radii >= m.radii.max() - 1e-9
    assert largest.sum() >= 5
    assert np.all(np.linalg.norm(m.centres[largest, :2], axis=1) <= H * np.sqrt(2) / 2 + 1e-12)
    # the axis segment of full radius runs from -(H/2 - R) to +(H/2 - R)
    z = m.centres[largest, 2]
    assert z.min() >= -(obj.height / 2 - obj.radius) - H
    assert z.max() <= obj.height / 2 - obj.radius + H


def test_cylinder_axis_spheres_have_object_angle_180_and_cone_sheets_90(cylinder):
    obj, m = cylinder
    on_axis = np.linalg.norm(m.centres[:, :2], axis=1) < 1e-12
    mid = on_axis & (np.abs(m.centres[:, 2]) < obj.height / 2 - obj.radius - H)
    assert np.allclose(np.degrees(m.angles[mid]), 180.0, atol=1e-6)
    # the sheets towards the cap rims (equidistant from side and cap) meet at 90 degrees,
    # widened by at most the probes' spread (atan of half a cell over the radius)
    rho = np.linalg.norm(m.centres[:, :2], axis=1)
    to_side = obj.radius - rho
    to_cap = obj.height / 2 - np.abs(m.centres[:, 2])
    cone = (rho > 2 * H) & (np.abs(to_side - to_cap) <= H / 2)
    assert cone.sum() > 10
    spread = 2 * np.degrees(np.arctan(H / (2 * m.radii[cone])))
    assert np.all(np.degrees(m.angles[cone]) >= 90.0 - 1e-6)
    assert np.all(np.degrees(m.angles[cone]) <= 90.0 + spread + 1e-6)


def test_box_centres_lie_on_its_medial_surface(box):
    obj, m = box
    h = obj.half_extents
    faces = np.sort(np.concatenate([h - m.centres, h + m.centres], axis=1), axis=1)
    # each centre is (within the band of one cell) equidistant from its two nearest faces,
    # and its radius is the distance to the nearest face
    assert np.all(faces[:, 1] - faces[:, 0] <= H / 2 + 1e-12)
    assert np.allclose(m.radii, faces[:, 0])
    # the largest spheres (radius c/2 = 26 mm) fill the mid-plane sheet y = 0
    assert m.radii.max() == pytest.approx(0.026)
    big = m.centres[m.radii > 0.026 - 1e-9]
    assert np.allclose(big[:, 1], 0.0)
    assert big[:, 0].max() == pytest.approx(0.042 - 0.026, abs=H)
    assert big[:, 2].max() == pytest.approx(0.077 - 0.026, abs=H)


def test_the_medial_sphere_of_a_sphere_is_the_sphere_itself():
    ball = objects.Sphere(radius=0.03)
    m = medial_spheres(ball, H)
    assert len(m) == 1
    assert np.allclose(m.centres[0], 0.0) and m.radii[0] == pytest.approx(0.03)
    assert m.angles[0] == pytest.approx(np.pi)


def test_filter_removes_edges_and_corners(cylinder, box):
    for _obj, m in (cylinder, box):
        f = m.filter(min_radius=0.5 * m.radii.max(), min_angle=np.radians(120))
        assert 0 < len(f) < len(m)
        assert np.all(f.radii >= 0.5 * m.radii.max()) and np.all(f.angles >= np.radians(120))
    obj, m = cylinder
    f = m.filter(min_radius=0.5 * m.radii.max(), min_angle=np.radians(120))
    assert np.allclose(f.centres[:, :2], 0.0)  # only the axis is left
    obj, m = box
    f = m.filter(min_radius=0.5 * m.radii.max(), min_angle=np.radians(120))
    assert np.allclose(f.centres[:, 1], 0.0)  # only the mid-plane sheet is left
    assert len(m.filter()) == len(m)


def test_spheres_do_not_depend_on_the_object_pose():
    obj = objects.Cylinder(radius=0.03, height=0.1)
    moved = obj.with_pose(objects.pose_xyz_yaw(0.2, -0.1, 0.3, 0.7))
    a, b = medial_spheres(obj, H), medial_spheres(moved, H)
    assert np.array_equal(a.centres, b.centres) and np.array_equal(a.radii, b.radii)
    world = b.to_world(moved.T_object_to_world)
    assert np.allclose(-moved.signed_distance(world), b.radii, atol=1e-12)


def test_bad_resolution_and_thresholds_are_refused():
    obj = objects.Box()
    with pytest.raises(ValueError, match="resolution must be in"):
        medial_spheres(obj, 0.0)
    with pytest.raises(ValueError, match="at most"):
        medial_spheres(objects.Box(size_x=0.3, size_y=0.3, size_z=0.3), 0.001)
    m = medial_spheres(obj, 0.01)
    with pytest.raises(ValueError, match="min_angle"):
        m.filter(min_angle=4.0)
    with pytest.raises(ValueError, match="signed_distance"):
        medial_spheres("box")

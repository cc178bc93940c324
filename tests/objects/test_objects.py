"""Objects: surface samples on the surface, outward unit normals, sizes, poses, errors."""

import math

import numpy as np
import pytest

from graspviz import objects as O
from graspviz.errors import InputError


def _shapes():
    T = O.pose_xyz_yaw(0.3, -0.1, 0.05, 0.7)
    return [
        O.Cylinder(radius=0.03, height=0.1),
        O.Box(0.05, 0.06, 0.07),
        O.Sphere(radius=0.04),
        O.Cylinder(radius=0.02, height=0.2, T_object_to_world=T),
        O.Box(0.084, 0.052, 0.154, T_object_to_world=T),
    ]


def _numerical_gradient(obj, points, h=1e-7):
    return np.stack([(obj.signed_distance(points + h * e) - obj.signed_distance(points - h * e))
                     / (2 * h) for e in np.eye(3)], axis=1)


@pytest.mark.parametrize("obj", _shapes(), ids=lambda o: o.kind)
def test_analytic_surface_samples_lie_on_surface_with_outward_unit_normals(obj):
    points, normals = obj.sample_surface(2000, seed=4)
    assert points.shape == normals.shape == (2000, 3)
    assert np.abs(obj.signed_distance(points)).max() < 1e-9
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0)
    assert np.allclose(_numerical_gradient(obj, points), normals, atol=1e-5)
    # outward: a small step along the normal leaves the solid, against it enters
    assert np.all(obj.signed_distance(points + 1e-4 * normals) > 0)
    assert np.all(obj.signed_distance(points - 1e-4 * normals) < 0)


@pytest.mark.parametrize("mug", [O.Mug(), O.Mug(radius=0.035, height=0.11, handle_radius=0.035,
                                                 handle_thickness=0.01, wall=0.004)])
def test_mug_samples_on_surface_and_normals_match_gradient(mug):
    mug = mug.with_pose(O.pose_xyz_yaw(0.1, 0.2, 0.3, 1.0))
    points, normals = mug.sample_surface(3000, seed=1)
    assert np.abs(mug.signed_distance(points)).max() < 1e-3
    grad = _numerical_gradient(mug, points)
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0)
    assert np.median(np.linalg.norm(grad - normals, axis=1)) < 1e-5
    assert np.mean(np.linalg.norm(grad - normals, axis=1) < 1e-3) > 0.995
    # some samples are on the handle (beyond the body's outer radius on the +x side)
    local = mug.to_local(points) - mug.body_centre
    assert np.sum(np.hypot(local[:, 0], local[:, 1]) > mug.radius + 1e-6) > 50


def test_mug_origin_is_centre_of_mass_by_grid_integration():
    mug = O.Mug()
    lo, hi = mug.bounds()
    step = 0.0008
    axes = [np.arange(a + step / 2, b, step) for a, b in zip(lo, hi, strict=True)]
    X, Y, Z = np.meshgrid(*axes, indexing="ij")
    cells = np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])
    inside = cells[mug.signed_distance(cells) < 0]
    assert np.linalg.norm(inside.mean(axis=0)) < 5e-4


def test_mug_family_differs():
    a, b = O.Mug(radius=0.04), O.Mug(radius=0.03, height=0.08, handle_radius=0.025)
    assert not np.allclose(a.bounds()[1], b.bounds()[1])


def test_cylinder_and_sphere_distance_analytic():
    c = O.Cylinder(radius=0.03, height=0.1)
    assert c.signed_distance([[0.0, 0.0, 0.0]])[0] == pytest.approx(-0.03)
    assert c.signed_distance([[0.05, 0.0, 0.0]])[0] == pytest.approx(0.02)
    assert c.signed_distance([[0.06, 0.0, 0.09]])[0] == pytest.approx(math.hypot(0.03, 0.04))
    s = O.Sphere(radius=0.04, T_object_to_world=O.pose_xyz_yaw(1, 2, 3, 0.0))
    assert s.signed_distance([[1.0, 2.0, 3.1]])[0] == pytest.approx(0.06)
    assert s.centre_of_mass == pytest.approx([1, 2, 3])


def test_sampling_is_seeded():
    c = O.Cylinder()
    a, _ = c.sample_surface(100, seed=7)
    b, _ = c.sample_surface(100, seed=7)
    d, _ = c.sample_surface(100, seed=8)
    assert np.array_equal(a, b) and not np.array_equal(a, d)


@pytest.mark.parametrize("obj", _shapes() + [O.Mug()], ids=lambda o: o.kind)
def test_display_mesh_is_valid_and_on_surface(obj):
    vertices, faces = obj.mesh()
    assert vertices.ndim == 2 and vertices.shape[1] == 3 and faces.shape[1] == 3
    assert faces.min() >= 0 and faces.max() < len(vertices)
    sd = obj.signed_distance(obj.to_world(vertices))
    # no vertex floats outside; the mug's handle ends are hidden inside its wall
    assert sd.max() < 1e-6
    assert np.mean(np.abs(sd) < 1e-6) > (0.9 if obj.kind == "mug" else 1 - 1e-12)


@pytest.mark.parametrize(
    "make, param",
    [
        (lambda v: O.Cylinder(radius=v), "radius"),
        (lambda v: O.Cylinder(height=v), "height"),
        (lambda v: O.Sphere(radius=v), "radius"),
        (lambda v: O.Box(size_x=v), "size_x"),
        (lambda v: O.Box(size_z=v), "size_z"),
        (lambda v: O.Mug(radius=v), "radius"),
        (lambda v: O.Mug(handle_radius=v), "handle_radius"),
    ],
)
@pytest.mark.parametrize("value", [-0.01, 0.0, math.inf, math.nan, "big"])
def test_bad_sizes_raise_naming_parameter_and_value(make, param, value):
    with pytest.raises(ValueError, match=param) as info:
        make(value)
    assert repr(value) in str(info.value)


def test_bad_mug_proportions_and_pose_and_sample_count():
    with pytest.raises(ValueError, match="handle_thickness"):
        O.Mug(handle_thickness=0.03)
    with pytest.raises(ValueError, match="handle_radius"):
        O.Mug(handle_radius=0.06)
    with pytest.raises(ValueError, match="T_object_to_world"):
        O.Cylinder(T_object_to_world=np.zeros((3, 3)))
    with pytest.raises(ValueError, match="n "):
        O.Cylinder().sample_surface(0)
    with pytest.raises(ValueError, match="unknown object type"):
        O.make_object("torus")


# -- issue 11, item 5: numbers are real numbers, never booleans or strings; sizes bounded ---
@pytest.mark.parametrize("kind", O.OBJECT_TYPES)
@pytest.mark.parametrize("value", [True, False, np.bool_(True), "0.03", None, 0.03j,
                                   np.array(0.03), 1e-300, 1e300, 10**400, 5e-5, 1.5])
def test_every_size_of_every_object_refuses_non_numbers_and_out_of_range(kind, value):
    for name in O.size_names(kind):
        with pytest.raises(ValueError, match=name) as info:
            O.make_object(kind, **{name: value})
        assert isinstance(info.value, InputError) and info.value.name == name
        assert "[0.0001, 1] m" in str(info.value)


def test_sizes_at_the_stated_bounds_sample_and_mesh():
    assert O.SIZE_RANGE == (1e-4, 1.0)
    for radius in O.SIZE_RANGE:  # the bounds themselves are table-top sizes that work
        c = O.Cylinder(radius=radius, height=radius)
        points, normals = c.sample_surface(200, seed=0)
        assert np.abs(c.signed_distance(points)).max() < 1e-9 * radius
        assert np.allclose(np.linalg.norm(normals, axis=1), 1.0)
        assert np.isfinite(c.mesh()[0]).all()


def test_size_names_and_unknown_sizes():
    assert O.size_names("cylinder") == ("radius", "height")
    assert O.size_names("box") == ("size_x", "size_y", "size_z")
    with pytest.raises(InputError, match="object 'cylinder' has no size 'T_object_to_world'"):
        O.make_object("cylinder", T_object_to_world=np.eye(4))
    with pytest.raises(InputError, match="unknown object type"):
        O.size_names(np.array(["cylinder"]))


@pytest.mark.parametrize("n", [True, np.bool_(True), 2.0, "10", None, 0, -3,
                               O.MAX_SAMPLES + 1])
def test_sample_count_is_a_bounded_integer(n):
    with pytest.raises(InputError, match=r"n \(number of samples\) must be a positive integer "
                       r"in \[1, 1000000\]"):
        O.Sphere().sample_surface(n, seed=0)


# -- issue 11, item 12: seeds are named, and never silently random --------------------------
@pytest.mark.parametrize("seed, match", [
    (None, "seed must be an integer >= 0, got None: graspviz never draws unseeded random"),
    (-1, r"seed must be an integer in \[0, inf\), got -1"),
    (True, "seed must be an integer"),
    (1.5, "seed must be an integer"),
    ("0", "seed must be an integer"),
])
def test_sample_surface_seed_is_checked(seed, match):
    with pytest.raises(InputError, match=match) as info:
        O.Cylinder().sample_surface(10, seed=seed)
    assert info.value.name == "seed"


def test_mesh_resolution_is_a_bounded_integer():
    assert len(O.Cylinder().mesh(3)[0]) == 12
    for bad in (2, 2.5, True, 10**6):
        with pytest.raises(InputError, match="resolution must be an integer in"):
            O.Cylinder().mesh(bad)

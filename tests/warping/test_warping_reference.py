"""The reference grasps really touch the source mug; the mug family is valid, including the
square handle (checked against the signed distance and a grid integration)."""

import numpy as np
import pytest

from graspviz import objects as O
from graspviz import robots
from graspviz.errors import InputError
from graspviz.synergies import GRASP_TYPES
from graspviz.warping import (
    SOURCE_MUG,
    box_family,
    cylinder_family,
    family,
    mug_family,
    reference_grasps,
)


@pytest.fixture(scope="module")
def grasps():
    return reference_grasps()


@pytest.fixture(scope="module")
def hand():
    return robots.load_hand("humanlike")


def capsule_clearance(hand, q, T, obj, finger, n=25):
    """Smallest signed distance minus half thickness along a finger's links (independent of
    close_hand's own sampling)."""
    centres = hand.joint_centres(q, T)[finger]
    thickness = hand.link_thickness[finger][-(len(centres) - 1):]
    u = np.linspace(0.0, 1.0, n)[:, None]
    return min(float(np.min(obj.signed_distance(a + (b - a) * u))) - t / 2
               for a, b, t in zip(centres[:-1], centres[1:], thickness, strict=True))


def test_one_grasp_per_grasp_type_with_four_or_five_touching_fingertips(grasps, hand):
    assert list(grasps) == list(GRASP_TYPES)
    for name, g in grasps.items():
        assert g.grasp_type == name and g.hand == "humanlike" and g.object is SOURCE_MUG
        assert len(g.fingers) in (4, 5)
        assert g.contacts.shape == g.normals.shape == (len(g.fingers), 3)
        # fingertip contacts: the distal links touch (0 to 0.5 mm), contacts on the surface
        assert np.all(g.tip_clearance >= -1e-9) and np.all(g.tip_clearance < 5e-4), name
        assert np.all(np.abs(SOURCE_MUG.signed_distance(g.contacts)) < 1e-6)
        step = SOURCE_MUG.signed_distance(g.contacts + 1e-4 * g.normals)
        assert np.all(step > 0.5e-4)  # outward normals
        # each contact is on the distal link: within its length (and half its thickness)
        # of the fingertip frame
        centres = hand.joint_centres(g.q, g.T_hand_to_world)
        for k, finger in enumerate(g.fingers):
            reach = np.linalg.norm(centres[finger][-1] - centres[finger][-2])
            reach += hand.link_thickness[finger][-1] / 2
            assert np.linalg.norm(g.contacts[k] - g.fingertips[k]) <= reach + 1e-6, name


def test_no_link_and_no_palm_inside_the_mug(grasps, hand):
    gx, gy, gz = np.meshgrid(np.linspace(0, 0.075, 16), np.linspace(-0.049, 0.0355, 16),
                             np.linspace(-0.0125, 0.0125, 5), indexing="ij")
    palm = np.column_stack([gx.ravel(), gy.ravel(), gz.ravel()])  # the palm box, palm frame
    for name, g in grasps.items():
        T = g.T_hand_to_world
        for finger in hand.finger_names:
            assert capsule_clearance(hand, g.q, T, SOURCE_MUG, finger) > -5e-4, (name, finger)
        assert SOURCE_MUG.signed_distance(palm @ T[:3, :3].T + T[:3, 3]).min() > 0.0, name


def test_handle_grasps_touch_the_handle(grasps):
    assert grasps["hook"].on_handle.all()
    assert grasps["lateral"].on_handle.sum() == 3
    assert not grasps["surrounding"].on_handle.any()
    body, handle = SOURCE_MUG.part_distances(grasps["hook"].contacts)
    assert np.all(np.abs(handle) < 1e-6) and np.all(body > 0.005)


def test_one_grasp_by_name_and_a_bad_name(grasps):
    assert reference_grasps("tripod") is grasps["tripod"]
    with pytest.raises(InputError, match="no reference grasp of type 'pen'"):
        reference_grasps("pen")


def test_the_families_hold_valid_distinct_objects():
    mugs = mug_family()
    assert {"source", "wide", "tall", "small", "big handle", "square handle"} <= set(mugs)
    sizes = {(m.radius, m.height, m.handle_radius, m.handle_shape) for m in mugs.values()}
    assert len(sizes) == len(mugs)
    assert len(cylinder_family()) >= 3 and len(box_family()) >= 3
    assert set(family("box")) == set(box_family())
    with pytest.raises(InputError, match="no family of 'torus'"):
        family("torus")


@pytest.mark.parametrize("mug", [O.Mug(handle_shape="square"),
                                 O.Mug(radius=0.035, height=0.11, handle_radius=0.035,
                                       handle_thickness=0.01, wall=0.004,
                                       handle_shape="square")])
def test_square_handle_mug_surface_normals_mass_centre_and_mesh(mug):
    posed = mug.with_pose(O.pose_xyz_yaw(0.1, 0.2, 0.3, 1.0))
    p, n = posed.sample_surface(3000, seed=1)
    assert np.abs(posed.signed_distance(p)).max() < 1e-9
    h = 1e-6
    grad = np.column_stack([(posed.signed_distance(p + h * e) - posed.signed_distance(p - h * e))
                            / (2 * h) for e in np.eye(3)])
    assert np.mean(np.linalg.norm(grad - n, axis=1) < 1e-3) > 0.995
    on = posed.on_handle(p, 1e-9)
    assert on.sum() > 100
    # the bounds hold every sample, and the handle reaches them (as far out as a round
    # handle of the same size)
    local, _ = mug.sample_surface(3000, seed=1)
    lo, hi = mug.bounds()
    assert np.all(local >= lo - 1e-12) and np.all(local <= hi + 1e-12)
    assert hi[0] - local[:, 0].max() < 1e-3
    lo, hi = mug.bounds()
    step = 0.0008
    axes = [np.arange(a + step / 2, b, step) for a, b in zip(lo, hi, strict=True)]
    X, Y, Z = np.meshgrid(*axes, indexing="ij")
    cells = np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])
    inside = cells[mug.signed_distance(cells) < 0]
    assert np.linalg.norm(inside.mean(axis=0)) < 5e-4  # the origin is the centre of mass
    vertices, faces = mug.mesh()
    assert faces.min() >= 0 and faces.max() < len(vertices)
    assert mug.signed_distance(vertices).max() < 1e-6  # no vertex outside the solid


def test_handle_shape_is_checked_and_the_default_mug_is_unchanged():
    with pytest.raises(InputError, match="handle_shape must be one of"):
        O.Mug(handle_shape="oval")
    assert O.Mug().handle_shape == "round"
    mug = O.Mug()
    side = mug.body_centre + np.array([0.0, -mug.radius, 0.0])  # outer wall, away from the
    body, handle = mug.part_distances(side[None])                # handle
    assert abs(body[0]) < 1e-12 and handle[0] > 0.02
    assert not mug.on_handle(side[None])[0]

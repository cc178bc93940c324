"""The whole warp: contacts from a mug to scaled and reshaped mugs, Figure 4's colours, the
dummies, and a target given as surflets."""

import numpy as np
import pytest

from graspviz import objects as O
from graspviz.warping import (
    SOURCE_MUG,
    coordinate_colors,
    facing,
    mug_family,
    reference_grasps,
    warp,
)


def scaled_mug(s):
    return O.Mug(radius=0.04 * s, height=0.095 * s, handle_radius=0.03 * s,
                 handle_thickness=0.012 * s, wall=0.005 * s)


TARGETS = {
    "scaled 0.9": scaled_mug(0.9),
    "scaled 1.1": scaled_mug(1.1),
    "wider": O.Mug(radius=0.044),
    "taller": O.Mug(height=0.105),
    "big handle": mug_family()["big handle"],
    "square handle": mug_family()["square handle"],
}


@pytest.fixture(scope="module")
def grasps():
    return reference_grasps()


@pytest.mark.parametrize("name", TARGETS)
def test_warped_contacts_lie_on_the_target_and_handle_contacts_stay_on_the_handle(name,
                                                                                 grasps):
    target = TARGETS[name].with_pose(O.pose_xyz_yaw(0.1, -0.05, 0.06, 0.7))
    for seed in range(2):
        w = warp(SOURCE_MUG, target, n_points=1000, seed=seed)
        for grasp in grasps.values():
            c = w.map_contacts(grasp)
            assert np.all(np.abs(target.signed_distance(c.points)) < 0.002), grasp.grasp_type
            body, handle = target.part_distances(c.points)
            assert np.all(np.abs(handle[grasp.on_handle]) < 0.002), (grasp.grasp_type, seed)
            assert c.names == grasp.fingers
            # the normals given are the target's outward normals there
            step = target.signed_distance(c.points + 1e-4 * c.normals)
            assert np.all(step > 0.5e-4)


def test_a_scaled_mug_gets_the_contacts_near_where_the_scaling_puts_them(grasps):
    # ground truth for a mug scaled by 1.1 about its centre of mass: the scaled contact
    target = scaled_mug(1.1)
    contacts = np.vstack([g.contacts for g in grasps.values()])
    errors = []
    for seed in range(3):
        w = warp(SOURCE_MUG, target, n_points=1000, seed=seed)
        errors.append(np.linalg.norm(w.map_contacts(contacts).points - 1.1 * contacts, axis=1))
    errors = np.concatenate(errors)
    assert np.mean(errors) < 0.006 and np.max(errors) < 0.02


def test_figure4_colours_follow_the_pairs_and_unassigned_points_are_grey():
    w = warp(SOURCE_MUG, O.Mug(radius=0.045), n_points=300)
    src = w.source_colors()
    lo, hi = w.source_points.min(axis=0), w.source_points.max(axis=0)
    assert np.allclose(src, (w.source_points - lo) / (hi - lo))
    tgt = w.target_colors()
    assert np.allclose(tgt[w.pairs[:, 1]], src[w.pairs[:, 0]])
    assert np.allclose(tgt[w.unassigned_target], 0.6)
    assert np.allclose(coordinate_colors(np.array([[0.0, 0, 0], [1, 2, 3]])), [[0, 0, 0],
                                                                             [1, 1, 1]])


def test_a_single_view_of_the_target_leaves_the_back_of_the_source_unassigned():
    # a crude range scan: only the target surflets facing the camera (+y) are seen
    points, normals = O.Mug(radius=0.044).sample_surface(800, seed=2)
    seen = facing(points, normals, [0.0, 1.0, 0.0], min_cos=0.2)
    w = warp(SOURCE_MUG.sample_surface(800, seed=1), seen, n_points=800)
    assert len(w.unassigned_target) == 0 and len(w.unassigned_source) > 0
    assert len(w.pairs) == len(seen[0])
    # the dummy takes the excess and the points with no compatible partner: every source
    # point whose aligned normal faces away from all seen normals is among the unassigned
    n = w.source_normals @ w.T_source_to_target[:3, :3].T
    no_partner = np.all(n @ seen[1].T < 0, axis=1)
    assert no_partner.any()
    assert set(np.nonzero(no_partner)[0]) <= set(w.unassigned_source)


def test_a_target_given_as_surflets_gets_contacts_on_its_tangent_planes(grasps):
    target = O.Mug(radius=0.044)
    points, normals = target.sample_surface(1500, seed=3)
    w = warp(SOURCE_MUG, (points, normals), n_points=1000)
    assert w.target is None
    c = w.map_contacts(grasps["surrounding"])
    # on the plane of a sampled surflet: within the sampling's curvature error of the mug
    assert np.all(np.abs(target.signed_distance(c.points)) < 0.002)
    assert np.allclose(np.linalg.norm(c.normals, axis=1), 1.0)


def test_warping_is_seeded():
    a = warp(SOURCE_MUG, O.Mug(radius=0.045), n_points=300, seed=4)
    b = warp(SOURCE_MUG, O.Mug(radius=0.045), n_points=300, seed=4)
    assert np.array_equal(a.pairs, b.pairs)
    assert np.array_equal(a.T_source_to_target, b.T_source_to_target)


def test_dense_and_sparse_warps_agree():
    src, tgt = SOURCE_MUG, O.Mug(radius=0.045, handle_radius=0.034)
    dense = warp(src, tgt, n_points=500, assignment="dense")
    sparse = warp(src, tgt, n_points=500, assignment="sparse")
    assert sparse.assignment.exact and sparse.assignment.method == "sparse"
    assert np.array_equal(dense.pairs, sparse.pairs)

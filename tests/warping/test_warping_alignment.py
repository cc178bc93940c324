"""Step 1, rigid alignment: known transforms are recovered; features are pose-invariant."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from graspviz import objects as O
from graspviz.warping import align, pair_features, warp


def rotation_error_deg(R1, R2):
    return float(np.degrees(np.arccos(np.clip((np.trace(R1.T @ R2) - 1) / 2, -1, 1))))


def moved(points, normals, R, t):
    return points @ R.T + t, normals @ R.T


@pytest.mark.parametrize("trial", range(4))
def test_known_transform_and_permutation_are_recovered(trial):
    rng = np.random.default_rng(trial)
    x, n = O.Mug().sample_surface(1000, seed=10 + trial)
    R = Rotation.random(random_state=100 + trial).as_matrix()
    t = rng.uniform(-0.2, 0.2, 3)
    perm = rng.permutation(len(x))
    y, m = moved(x, n, R, t)
    y, m = y[perm], m[perm]
    w = warp((x, n), (y, m), seed=trial)
    T = w.T_source_to_target
    assert rotation_error_deg(T[:3, :3], R) < 2.0
    assert np.linalg.norm(T[:3, 3] - t) < 0.002
    # the assignment recovers the true pairs: source i belongs with target inverse(perm)[i]
    truth = np.argsort(perm)
    recovered = np.mean(truth[w.pairs[:, 0]] == w.pairs[:, 1]) * len(w.pairs) / len(x)
    assert recovered >= 0.98


@pytest.mark.parametrize("trial", range(3))
def test_two_samplings_of_one_mug_under_a_random_rotation(trial):
    # independent samples: no point has an exact partner, the pose is still the truth
    rng = np.random.default_rng(trial)
    x, n = O.Mug().sample_surface(1000, seed=20 + trial)
    y0, m0 = O.Mug().sample_surface(1000, seed=40 + trial)
    R = Rotation.random(random_state=200 + trial).as_matrix()
    t = rng.uniform(-0.2, 0.2, 3)
    a = align((x, n), moved(y0, m0, R, t), seed=trial)
    assert rotation_error_deg(a.T_source_to_target[:3, :3], R) < 2.0
    assert np.linalg.norm(a.T_source_to_target[:3, 3] - t) < 0.002
    assert a.residual < 0.006  # about the sampling spacing, no handle left over


def test_mugs_of_other_proportions_are_aligned_upright_with_the_handles_together():
    src = O.Mug()
    for target in (O.Mug(radius=0.046), O.Mug(height=0.11, handle_radius=0.035),
                   O.Mug(handle_shape="square")):
        a = align(src.sample_surface(1000, seed=1), target.sample_surface(1000, seed=2))
        R = a.T_source_to_target[:3, :3]
        up, handle = R @ [0.0, 0.0, 1.0], R @ [1.0, 0.0, 0.0]
        assert np.degrees(np.arccos(up[2])) < 10.0, target
        assert abs(np.degrees(np.arctan2(handle[1], handle[0]))) < 15.0, target


def test_pair_features_do_not_change_under_a_rigid_motion():
    rng = np.random.default_rng(3)
    x, n = O.Mug().sample_surface(200, seed=3)
    i, j = rng.integers(0, 200, 300), rng.integers(0, 200, 300)
    keep = i != j
    i, j = i[keep], j[keep]
    R = Rotation.random(random_state=3).as_matrix()
    y, m = moved(x, n, R, np.array([0.3, -0.1, 0.2]))
    assert np.allclose(pair_features(x, n, i, j), pair_features(y, m, i, j), atol=1e-9)
    # and they tell pairs apart: swapping the order changes the feature
    assert not np.allclose(pair_features(x, n, i, j), pair_features(x, n, j, i))


def test_an_ellipsoid_lands_on_one_of_its_symmetric_poses():
    # an ellipsoid has four proper symmetries (identity and half turns about its axes):
    # the alignment may land on any, and must land on one of them
    rng = np.random.default_rng(5)
    abc = np.array([0.06, 0.04, 0.025])

    def ellipsoid(n, seed):
        u = np.random.default_rng(seed).normal(size=(n, 3))
        p = abc * u / np.linalg.norm(u, axis=1, keepdims=True)
        g = p / abc**2
        return p, g / np.linalg.norm(g, axis=1, keepdims=True)

    x, n = ellipsoid(1000, 1)
    y0, m0 = ellipsoid(1000, 2)
    R = Rotation.random(random_state=5).as_matrix()
    t = rng.uniform(-0.1, 0.1, 3)
    a = align((x, n), moved(y0, m0, R, t))
    symmetries = [np.eye(3)] + [np.diag(d) for d in ((1, -1, -1), (-1, 1, -1), (-1, -1, 1))]
    errors = [rotation_error_deg(a.T_source_to_target[:3, :3], R @ S) for S in symmetries]
    assert min(errors) < 2.0
    assert np.linalg.norm(a.T_source_to_target[:3, 3] - t) < 0.002

"""Grasp spaces (graspviz.synergies.space): PCA recovers known subspaces, maps and their checks."""

import numpy as np
import pytest
from scipy.linalg import subspace_angles

from graspviz import synergies
from graspviz.synergies import GraspSpace


def _known_subspace(seed=0, n=20, k=5, N=400, noise=1e-3):
    rng = np.random.default_rng(seed)
    basis, _ = np.linalg.qr(rng.normal(size=(n, k)))
    latent = rng.normal(size=(N, k)) * np.array([1.0, 0.8, 0.6, 0.4, 0.3])[:k]
    mean = rng.normal(size=n)
    return mean + latent @ basis.T + noise * rng.normal(size=(N, n)), basis, mean


def test_pca_recovers_a_known_five_dimensional_subspace():
    X, basis, _ = _known_subspace()
    space = GraspSpace.fit(X, 5)
    angles = np.degrees(subspace_angles(space.basis, basis))
    assert angles.max() < 1.0
    assert space.mean.shape == (20,) and space.basis.shape == (20, 5)
    assert space.explained_variance_ratio.shape == (5,)
    assert np.allclose(space.basis.T @ space.basis, np.eye(5), atol=1e-12)
    assert space.cumulative_variance_ratio[-1] > 0.999


def test_latent_round_trip_is_exact():
    X, _, _ = _known_subspace(seed=1)
    space = GraspSpace.fit(X, 5)
    g = np.random.default_rng(2).normal(size=(7, 5))
    assert np.allclose(space.to_latent(space.to_joints(g)), g, atol=1e-10, rtol=0)
    assert np.allclose(space.to_latent(space.to_joints(g[0])), g[0], atol=1e-10, rtol=0)
    assert space.to_joints(g).shape == (7, 20) and space.to_latent(X[:3]).shape == (3, 5)


def test_fit_is_deterministic_with_sign_convention():
    X, _, _ = _known_subspace(seed=3)
    a, b = GraspSpace.fit(X, 5), GraspSpace.fit(X.copy(), 5)
    assert np.array_equal(a.basis, b.basis)
    assert np.all(a.basis.sum(axis=0) > 0)


@pytest.mark.parametrize("postures, k, match", [
    (np.zeros((10, 4, 2)), 2, r"postures must have shape \(N, n_joints\)"),
    (np.full((10, 4), np.nan), 2, r"non-finite value at index \(0, 0\)"),
    (np.random.default_rng(0).normal(size=(10, 4)), 0, r"n_components must be in \[1, 4\]"),
    (np.random.default_rng(0).normal(size=(10, 4)), 7, r"n_components must be in \[1, 4\].*7"),
    (np.random.default_rng(0).normal(size=(3, 6)), 5, r"allowed range \[1, 2\]"),
    (np.random.default_rng(0).normal(size=(10, 4)), 2.5, "n_components must be an integer"),
])
def test_fit_rejects_bad_input_naming_the_range(postures, k, match):
    with pytest.raises(ValueError, match=match):
        GraspSpace.fit(postures, k)


def test_fit_with_few_postures_reduces_and_says_so():
    X = np.random.default_rng(0).normal(size=(3, 6))
    space = GraspSpace.fit(X, 5, allow_fewer=True)
    assert space.n_components == 2 and "reduced to 2 component(s)" in space.notes[0]


def test_maps_reject_wrong_shapes_and_non_finite():
    space = synergies.grasp_space("tripod", "humanlike")
    with pytest.raises(ValueError, match=r"g must have shape \(5,\) or \(M, 5\)"):
        space.to_joints(np.zeros(4))
    with pytest.raises(ValueError, match="g contains non-finite"):
        space.to_joints(np.array([0, 0, np.inf, 0, 0]))
    with pytest.raises(ValueError, match=r"q must have shape \(20,\)"):
        space.to_latent(np.zeros(16))


def test_robot_space_is_the_pca_of_the_mapped_demonstrations():
    d = synergies.default_demonstrations("pinch")
    mapped = synergies.map_to_robot(d.postures(), "allegro")
    space = synergies.grasp_space("pinch", "allegro")
    direct = GraspSpace.fit(mapped, 5)
    assert np.allclose(space.mean, direct.mean)
    assert np.degrees(subspace_angles(space.basis, direct.basis)).max() < 1e-6

"""Santello's analysis (graspviz.synergies.analysis) against direct computations."""

import numpy as np
import pytest

from graspviz import demos, synergies
from graspviz.demos import Demonstrations

#: The data of these tests are scaled by this factor about a posture inside every joint's
#: limits (the datasets refuse angles outside them); PCA ratios, subspaces and variance
#: shares do not change under a common scale and shift, errors scale with it.
SCALE = 0.1


def _dataset(q_final: np.ndarray, subject, size=None, grasp_type="custom") -> Demonstrations:
    """Demonstrations of one sample each (the final posture), human-like joints."""
    n = len(q_final)
    names, lower, upper = demos.human_joints()
    centre = 0.5 * (lower.max() + upper.min())  # inside every joint's range
    q_final = centre + SCALE * (q_final - q_final.mean())
    assert np.all(q_final >= lower) and np.all(q_final <= upper)
    return Demonstrations(q=q_final[:, None, :], t=np.zeros((n, 1)),
                          wrist=np.tile([0, 0, 0, 0, 0, 0, 1.0], (n, 1, 1)), subject=subject,
                          grasp_type=grasp_type, object_name="thing",
                          object_size=np.full(n, np.nan) if size is None else size,
                          t_preshape=np.full(n, np.nan), source="synthetic (test)",
                          joint_names=names)


def test_per_subject_variance_is_one_pca_per_subject():
    rng = np.random.default_rng(0)
    X = rng.normal(size=(30, 20)) @ rng.normal(size=(20, 20)) * 0.05
    subject = np.repeat([0, 1, 2], 10)
    result = synergies.per_subject_variance(_dataset(X, subject))
    assert list(result.subjects) == [0, 1, 2] and list(result.n_postures) == [10, 10, 10]
    for s in range(3):
        cov = np.cov(X[subject == s].T)  # scale-free ratios: the raw data will do
        eig = np.sort(np.linalg.eigvalsh(cov))[::-1]
        assert np.allclose(result.ratios[s, :9], eig[:9] / eig.sum())
    assert np.allclose(result.mean_cumulative, result.cumulative.mean(axis=0))
    assert np.allclose(result.cumulative[:, -1], 1.0)


def test_reconstruction_error_vanishes_once_the_shared_subspace_is_spanned():
    rng = np.random.default_rng(1)
    basis = np.linalg.qr(rng.normal(size=(20, 2)))[0]          # two shared directions
    X = 0.3 + rng.normal(size=(40, 2)) @ basis.T * 0.2
    d = _dataset(X, np.repeat(np.arange(4), 10))
    for cv in (True, False):
        k, rms = synergies.reconstruction_error(d, cross_validate=cv, max_components=5)
        assert list(k) == [1, 2, 3, 4, 5]
        assert rms[0] > 0.5 * SCALE and np.allclose(rms[1:], 0.0, atol=1e-9)
    # noisy: never increases with k on the data it was fitted on, and is 0 with every one
    Y = X + rng.normal(0, 0.01, X.shape)
    _, fit = synergies.reconstruction_error(_dataset(Y, np.repeat(np.arange(4), 10)),
                                            cross_validate=False)
    assert np.all(np.diff(fit) <= 1e-12) and fit[-1] == pytest.approx(0.0, abs=1e-9)
    with pytest.raises(ValueError, match="at least two subjects"):
        synergies.reconstruction_error(_dataset(Y, np.zeros(40, int)))


def test_size_share_is_the_explained_sum_of_squares():
    rng = np.random.default_rng(2)
    size = rng.uniform(0.01, 0.05, 50)
    signal = np.outer(size - size.mean(), rng.normal(size=20))
    A = np.column_stack([np.ones(50), size])
    noise = rng.normal(size=(50, 20)) * 0.01
    noise -= A @ np.linalg.lstsq(A, noise, rcond=None)[0]     # orthogonal to 1 and size
    X = 0.2 + signal + noise
    share = synergies.size_variance_share(_dataset(X, np.zeros(50, int), size))
    expected = np.sum(signal**2) / (np.sum(signal**2) + np.sum(noise**2))
    assert share == pytest.approx(expected, rel=1e-9)
    assert synergies.size_variance_share(_dataset(0.2 + signal, np.zeros(50, int), size)) \
        == pytest.approx(1.0)
    with pytest.raises(ValueError, match="finite object_size"):
        synergies.size_variance_share(_dataset(X, np.zeros(50, int)))


def test_size_shares_per_type_and_what_lesson_03_says_about_them():
    multi = synergies.default_demonstrations("multi")
    shares = synergies.size_variance_shares(multi)
    assert list(shares) == list(demos.SYNTHETIC_TYPES)
    # the hook's demonstrations hold bars and a mug's handle, two placements (the fingers
    # through the handle keep their MCPs straight whatever its size): lesson 03 says so
    power = [shares[g] for g, c in demos.GRASP_CLASS.items() if c == "power" and g != "hook"]
    precision = [shares[g] for g, c in demos.GRASP_CLASS.items() if c == "precision"]
    assert min(power) > max(precision)              # lesson 03: size explains less there
    assert min(shares, key=shares.get) == "tripod"  # ... and least for the tripod
    assert min(power) > 0.5                          # size is a main source in power grasps
    assert shares["hook"] < 0.5

"""Step 3, the continuous map: it reproduces the correspondences and does not jump."""

import numpy as np
import pytest
from scipy.spatial import cKDTree

from graspviz import objects as O
from graspviz.warping import ShepardMap, warp


def plain_idw(points, displacements, k):
    """The alternative the module rejects: 1 / d^2 weights over the k nearest."""
    tree = cKDTree(points)

    def f(p):
        d, j = tree.query(p, k=k)
        w = 1.0 / np.maximum(d, 1e-12) ** 2
        return p + np.einsum("kl,klc->kc", w, displacements[j]) / w.sum(axis=1, keepdims=True)

    return f


@pytest.fixture(scope="module")
def correspondences():
    rng = np.random.default_rng(0)
    x = rng.uniform(-0.05, 0.05, (300, 3))
    delta = 0.01 * np.sin(20 * x[:, [1, 2, 0]]) + rng.normal(0, 0.002, (300, 3))
    return x, delta


def test_the_map_reproduces_every_correspondence_without_smoothing(correspondences):
    x, delta = correspondences
    f = ShepardMap(x, delta, k=8)
    assert np.max(np.abs(f(x) - (x + delta))) < 1e-12


def test_with_smoothing_it_reproduces_the_smoothed_correspondences(correspondences):
    x, delta = correspondences
    sigma = 0.01
    f = ShepardMap(x, delta, k=8, smoothing=sigma)
    assert np.max(np.abs(f(x) - (x + f.displacements))) < 1e-12
    # the smoothed displacement is the Gaussian average, computed here by brute force
    d = np.linalg.norm(x[:, None] - x[None], axis=2)
    g = np.exp(-0.5 * (d / sigma) ** 2) * (d <= 3.5 * sigma)
    assert np.allclose(f.displacements, g @ delta / g.sum(axis=1, keepdims=True), atol=1e-12)
    assert np.array_equal(f.raw_displacements, delta)


def test_small_input_changes_give_small_output_changes(correspondences):
    x, delta = correspondences
    f = ShepardMap(x, delta, k=8)
    rng = np.random.default_rng(1)
    p = rng.uniform(-0.04, 0.04, (500, 3))
    step = 1e-7 * rng.normal(size=(500, 3))
    change = np.linalg.norm(f(p + step) - f(p), axis=1)
    assert np.max(change / np.linalg.norm(step, axis=1)) < 50.0


def _switch(tree, a, b, k):
    """A point on the segment a-b where the set of the k nearest points changes, found by
    bisection to 1e-13 m: (just before, just after)."""
    def nearest(p):
        return frozenset(tree.query(p, k=k)[1].tolist())
    lo, hi = 0.0, 1.0
    start = nearest(a)
    if nearest(b) == start:
        return None
    while hi - lo > 1e-13:
        mid = (lo + hi) / 2
        if nearest(a + mid * (b - a)) == start:
            lo = mid
        else:
            hi = mid
    return a + lo * (b - a), a + hi * (b - a)


def test_no_jump_where_the_set_of_nearest_correspondences_changes(correspondences):
    # the modified Shepard map is continuous where the k-th and (k+1)-th nearest swap;
    # the plain 1/d^2 average of the k nearest (the rejected alternative) jumps there
    x, delta = correspondences
    k = 8
    ours, plain = ShepardMap(x, delta, k=k), plain_idw(x, delta, k)
    tree = cKDTree(x)
    rng = np.random.default_rng(2)
    jumps_ours, jumps_plain = [], []
    while len(jumps_ours) < 20:
        a, b = rng.uniform(-0.04, 0.04, (2, 3))
        found = _switch(tree, a, a + 0.004 * (b - a) / np.linalg.norm(b - a), k)
        if found is None:
            continue
        p = np.array(found)
        jumps_ours.append(np.linalg.norm(np.diff(ours(p), axis=0)))
        jumps_plain.append(np.linalg.norm(np.diff(plain(p), axis=0)))
    assert max(jumps_ours) < 1e-9
    assert min(jumps_plain) > 1e-6 and np.median(jumps_plain) > 1e-4


def test_k_below_two_is_refused():
    from graspviz.errors import WarpError

    with pytest.raises(WarpError, match="k must be an integer in \\[2, 1000\\]"):
        ShepardMap(np.zeros((3, 3)), np.zeros((3, 3)), k=1)


def test_a_warp_maps_its_source_points_onto_their_partners():
    src, tgt = O.Mug(), O.Mug(radius=0.045)
    exact = warp(src, tgt, n_points=400, smoothing=0.0)
    i, j = exact.pairs.T
    assert np.max(np.abs(exact.map(exact.source_points[i]) - exact.target_points[j])) < 1e-12
    smooth = warp(src, tgt, n_points=400)  # default smoothing: within its tolerance
    assert smooth.smoothing == pytest.approx(
        0.065 * np.linalg.norm(np.ptp(smooth.target_points, axis=0)))
    i, j = smooth.pairs.T
    err = np.linalg.norm(smooth.map(smooth.source_points[i]) - smooth.target_points[j], axis=1)
    raw_minus_smoothed = np.linalg.norm(smooth.interpolator.raw_displacements
                                        - smooth.interpolator.displacements, axis=1)
    assert np.allclose(err, raw_minus_smoothed, atol=1e-12)
    assert np.sqrt(np.mean(err**2)) < 2 * smooth.smoothing

"""The walks on the polar polytope (graspviz.quality.polar: an upper bound on epsilon, the
start of graspviz.quality.epsilon's proof) against Qhull's exact facets."""

import numpy as np
import pytest

from graspviz.quality import contact_wrenches, epsilon, force_closure
from graspviz.quality.polar import direction_set, polar_epsilon

#: How close the walks alone come to Qhull on these seeded sets with n_starts = 12.
TOLERANCE = 1e-6


def walks(p, n, mu, n_starts=12, **kw):
    """The walks' bound alone (``polar_epsilon``), 0 without force closure."""
    return polar_epsilon(contact_wrenches(p, n, mu, **kw), force_closure(p, n, mu, **kw),
                         n_starts=n_starts)


def random_grasps(seed, G, K, spread=0.4):
    """Contacts on a unit sphere, normals turned off the radius by Gaussian noise."""
    rng = np.random.default_rng(seed)
    p = rng.normal(size=(G, K, 3))
    p /= np.linalg.norm(p, axis=-1, keepdims=True)
    n = p + spread * rng.normal(size=p.shape)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    return p, n


def box_grasps(seed, G):
    """Five contacts on the sides of a 8.4 x 5.2 x 15.4 cm box (the paper's box), thumb
    opposing four fingers as a side grasp does, points moved and normals turned."""
    rng = np.random.default_rng(seed)
    half = np.array([0.042, 0.026, 0.077])
    z = rng.uniform(-0.06, 0.06, (G, 5))
    x = rng.uniform(-0.035, 0.035, (G, 5))
    side = np.array([1.0, -1.0, -1.0, -1.0, -1.0])
    p = np.stack([x, np.broadcast_to(side * half[1], (G, 5)), z], axis=-1)
    n = np.broadcast_to(np.array([0.0, 1.0, 0.0]) * side[:, None], (G, 5, 3)).copy()
    n += rng.uniform(-0.1, 0.1, n.shape)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    return p, n, float(np.linalg.norm(half))


@pytest.mark.parametrize(("seed", "K", "mu"), [(0, 3, 0.6), (1, 4, 0.5), (2, 5, 0.3),
                                               (3, 5, 1.0)])
def test_polar_epsilon_matches_qhull_on_seeded_random_grasps(seed, K, mu):
    p, n = random_grasps(seed, 120, K)
    exact = epsilon(p, n, mu, method="qhull")
    fast = walks(p, n, mu)
    assert np.array_equal(fast > 0.0, exact > 0.0)       # decided by the same closure test
    closed = exact > 0.0
    assert 10 < closed.sum() < len(exact)                # both cases occur
    assert np.all(np.abs(fast[closed] / exact[closed] - 1.0) <= TOLERANCE)


def test_polar_epsilon_matches_qhull_on_side_grasps_of_the_paper_box():
    p, n, rho = box_grasps(4, 150)
    kw = dict(centre=np.zeros(3), torque_scale=rho)
    exact = epsilon(p, n, 0.5, method="qhull", **kw)
    fast = walks(p, n, 0.5, **kw)
    closed = exact > 0.0
    assert closed.sum() > 50
    assert np.array_equal(fast > 0.0, closed)
    assert np.all(np.abs(fast[closed] / exact[closed] - 1.0) <= TOLERANCE)


def test_polar_epsilon_matches_qhull_in_the_plane():
    rng = np.random.default_rng(6)
    a = rng.uniform(0, 2 * np.pi, (200, 3))
    p = np.stack([np.cos(a), np.sin(a)], axis=-1)
    n = p + 0.3 * rng.normal(size=p.shape)
    exact = epsilon(p, n, 0.4, method="qhull")
    fast = walks(p, n, 0.4)
    closed = exact > 0.0
    assert closed.sum() > 20 and np.array_equal(fast > 0.0, closed)
    assert np.all(np.abs(fast[closed] / exact[closed] - 1.0) <= TOLERANCE)


@pytest.mark.parametrize(("name", "make", "mu"), [
    ("paper-box side grasps", lambda: box_grasps(11, 1500), 0.5),
    ("5 contacts on a sphere", lambda: random_grasps(12, 1500, 5) + (None,), 0.5),
    ("4 contacts on a sphere", lambda: random_grasps(13, 1500, 4) + (None,), 0.8),
])
def test_polar_epsilon_matches_qhull_on_hundreds_of_grasps(name, make, mu):
    # the first 500 of each seeded set of 1,500 (about 300 closing grasps per case, about
    # 1,000 in all; the Qhull reference costs about 20 ms a grasp, and all 1,500 made this
    # the suite's slowest test)
    p, n, rho = make()
    p, n = p[:500], n[:500]
    kw = {} if rho is None else dict(centre=np.zeros(3), torque_scale=rho)
    exact = epsilon(p, n, mu, method="qhull", **kw)
    fast = walks(p, n, mu, **kw)
    closed = exact > 0.0
    assert closed.sum() > 300
    assert np.array_equal(fast > 0.0, closed)
    rel = fast[closed] / exact[closed] - 1.0
    assert rel.min() >= -1e-10                     # an upper bound, up to round-off
    assert rel.max() <= TOLERANCE


def test_polar_epsilon_is_an_upper_bound_that_falls_with_more_walks():
    # whatever the number of walks, every value is the support function in some direction,
    # so never below the exact epsilon; more walks (a superset of starts) never raise it
    p, n = random_grasps(8, 150, 5)
    exact = epsilon(p, n, 0.5, method="qhull")
    previous = None
    for starts in (1, 2, 4, 12):
        fast = walks(p, n, 0.5, n_starts=starts)
        assert np.all(fast >= exact * (1.0 - 1e-9))
        if previous is not None:
            assert np.all(fast <= previous * (1.0 + 1e-12))
        previous = fast
    one = walks(p, n, 0.5, n_starts=1)
    assert np.mean(one > exact * (1.0 + 1e-6)) > 0.05  # one walk alone often stops short
    # epsilon itself proves its walks' value or takes Qhull's: exact even from one walk
    np.testing.assert_allclose(epsilon(p, n, 0.5, n_starts=1), exact, rtol=2e-9, atol=0.0)


def test_sampled_directions_alone_overestimate_what_the_walks_find():
    # the starting bound (support function on 64 directions) is far from the minimum;
    # the walks are what brings the value near the minimum
    p, n = random_grasps(9, 60, 5)
    W = contact_wrenches(p, n, 0.5)
    closed = force_closure(p, n, 0.5)
    W = W[closed]
    scale = np.max(np.linalg.norm(W, axis=-1), axis=1)
    D = direction_set(64, 6)
    sampled = np.matmul(W / scale[:, None, None], D.T).max(axis=1).min(axis=1) * scale
    exact = epsilon(p[closed], n[closed], 0.5, method="qhull")
    walked = polar_epsilon(W, np.ones(len(W), dtype=bool))
    assert np.median(sampled / exact) > 1.2
    assert np.allclose(walked, exact, rtol=TOLERANCE)


def test_polar_epsilon_is_zero_without_closure_and_for_degenerate_sets():
    p = np.array([[1.0, 0, 0], [-1.0, 0, 0]])   # antipodal hard contacts: rank 5
    assert epsilon(p, p, 0.8) == 0.0
    top = np.column_stack([np.zeros(4), np.linspace(0, 0.03, 4), np.full(4, 0.05)])
    assert epsilon(top, np.tile([0.0, 0.0, 1.0], (4, 1)), 1.0) == 0.0


def test_direction_set_is_seeded_and_unit():
    D = direction_set(64, 6, seed=3)
    assert D.shape == (64, 6) and np.allclose(np.linalg.norm(D, axis=1), 1.0)
    assert np.array_equal(D, direction_set(64, 6, seed=3))
    assert np.allclose(D[:12], np.vstack([np.eye(6), -np.eye(6)]))


def test_an_unknown_method_names_the_allowed_ones():
    p = np.array([[1.0, 0, 0], [-0.5, 0.8, 0], [-0.5, -0.8, 0]])
    with pytest.raises(ValueError, match="method must be one of .*polar.*qhull"):
        epsilon(p, p, 0.5, method="sampled")
    with pytest.raises(ValueError, match="n_starts"):
        epsilon(p, p, 0.5, n_starts=0)


def test_threads_do_not_change_the_values():
    # chunks of walks and of simplex problems are independent: one thread or two give the
    # same bits (several chunks are needed for the threads to matter)
    from graspviz.quality import positive_span
    p, n = random_grasps(14, 400, 5)
    old = positive_span.MIN_CHUNK
    positive_span.MIN_CHUNK = 50
    try:
        one = (epsilon(p, n, 0.5, workers=1), force_closure(p, n, 0.5, workers=1))
        two = (epsilon(p, n, 0.5, workers=2), force_closure(p, n, 0.5, workers=2))
    finally:
        positive_span.MIN_CHUNK = old
    assert one[1].sum() > 50
    assert np.array_equal(one[0], two[0]) and np.array_equal(one[1], two[1])
    assert np.array_equal(one[0] > 0.0, one[1])

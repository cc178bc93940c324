"""Step 2, the assignment: the paper's Eqs. 1-6 against brute force, dense against sparse."""

import itertools

import numpy as np
import pytest

from graspviz import objects as O
from graspviz.warping import assign, assignment_cost, default_dummy_cost


def random_surflets(n, rng, spread=0.05):
    p = rng.normal(0.0, spread, (n, 3))
    u = rng.normal(size=(n, 3))
    return p, u / np.linalg.norm(u, axis=1, keepdims=True)


def brute_force(x, n, y, m, L, constrained=True):
    """The paper's objective (Eq. 6) minimised by enumerating every one-to-one partial
    matching that obeys Eq. 5: ``(cost, set of pairs)``."""
    d = np.linalg.norm(x[:, None] - y[None], axis=2)
    ok = (n @ m.T >= 0) if constrained else np.ones(d.shape, bool)
    best = (np.inf, None)
    Ns, Nt = len(x), len(y)
    for k in range(min(Ns, Nt) + 1):
        for rows in itertools.combinations(range(Ns), k):
            for cols in itertools.permutations(range(Nt), k):
                if not all(ok[i, j] for i, j in zip(rows, cols, strict=True)):
                    continue
                cost = sum(d[i, j] for i, j in zip(rows, cols, strict=True)) \
                    + L * (Ns - k) + L * (Nt - k)
                if cost < best[0] - 1e-12:
                    best = (cost, set(zip(rows, cols, strict=True)))
    return best


@pytest.mark.parametrize("seed", range(12))
def test_small_instances_equal_the_brute_force_optimum(seed):
    rng = np.random.default_rng(seed)
    Ns, Nt = int(rng.integers(1, 7)), int(rng.integers(1, 7))
    x, n = random_surflets(Ns, rng)
    y, m = random_surflets(Nt, rng)
    # the paper's dummy cost, and a small one that makes the dummy take far pairs
    for L in (None, 0.03):
        cost_ref, pairs_ref = brute_force(x, n, y, m, default_dummy_cost(x, y) if L is None
                                          else L)
        for method in ("dense", "sparse"):
            a = assign((x, n), (y, m), dummy_cost=L, method=method, neighbours=2)
            assert a.cost == pytest.approx(cost_ref, abs=1e-12), (method, L)
            assert set(map(tuple, a.pairs.tolist())) == pairs_ref, (method, L)
            # the unassigned points are exactly those the dummy absorbs in the optimum
            assert set(a.unassigned_source) == set(range(Ns)) - {i for i, _ in pairs_ref}
            assert set(a.unassigned_target) == set(range(Nt)) - {j for _, j in pairs_ref}
            # no returned pair violates the normal constraint (Eq. 5)
            assert np.all(np.sum(n[a.pairs[:, 0]] * m[a.pairs[:, 1]], axis=1) >= 0)


def test_eight_points_against_all_permutations():
    # N = 8 with no dummy needed: all 8! one-to-one assignments enumerated
    rng = np.random.default_rng(42)
    x, n = random_surflets(8, rng)
    y, m = random_surflets(8, rng)
    n, m = np.abs(n), np.abs(m)  # every normal in one octant: every pair is compatible
    d = np.linalg.norm(x[:, None] - y[None], axis=2)
    perms = np.array(list(itertools.permutations(range(8))))
    costs = d[np.arange(8), perms].sum(axis=1)
    best = perms[np.argmin(costs)]
    for method in ("dense", "sparse"):
        a = assign((x, n), (y, m), method=method, neighbours=3)
        assert np.array_equal(a.pairs[:, 1], best) and len(a.unassigned_source) == 0
        assert a.cost == pytest.approx(costs.min(), abs=1e-12)


def test_points_without_a_compatible_partner_are_left_unassigned():
    rng = np.random.default_rng(7)
    x, n = random_surflets(6, rng)
    y, m = random_surflets(6, rng)
    n[0] = [0.0, 0.0, 1.0]
    m[:] = np.where((m @ n[0])[:, None] >= 0, -m, m)  # every target faces away from x_0
    a = assign((x, n), (y, m))
    assert 0 in a.unassigned_source
    cost, pairs = brute_force(x, n, y, m, default_dummy_cost(x, y))
    assert set(map(tuple, a.pairs.tolist())) == pairs


def test_unequal_sizes_without_the_constraint_leave_exactly_the_excess():
    rng = np.random.default_rng(8)
    x, n = random_surflets(40, rng)
    y, m = random_surflets(25, rng)
    a = assign((x, n), (y, m), normal_constraint=False)
    assert len(a.pairs) == 25 and len(a.unassigned_source) == 15
    assert len(a.unassigned_target) == 0


def test_the_dummy_cost_bounds_every_pair():
    # a pair longer than 2 L costs more than leaving both points to the dummies
    x, n = O.Mug().sample_surface(300, seed=1)
    y, m = O.Mug(radius=0.05).sample_surface(300, seed=2)
    L = 0.004
    a = assign((x, n), (y, m), dummy_cost=L)
    assert np.all(np.linalg.norm(x[a.pairs[:, 0]] - y[a.pairs[:, 1]], axis=1) < 2 * L)
    assert len(a.unassigned_source) > 0
    assert a.cost == pytest.approx(assignment_cost(a.pairs, x, y, L))
    assert default_dummy_cost(x, y) > np.max(np.linalg.norm(x[:, None] - y[None], axis=2))


@pytest.mark.parametrize("target", [O.Mug(), O.Mug(radius=0.046, height=0.1),
                                    O.Mug(handle_shape="square")])
def test_sparse_certified_equals_dense_on_mugs(target):
    x, n = O.Mug().sample_surface(400, seed=3)
    y, m = target.sample_surface(400, seed=4)
    dense = assign((x, n), (y, m), method="dense")
    sparse = assign((x, n), (y, m), method="sparse", neighbours=8)
    assert sparse.exact
    assert np.array_equal(sparse.pairs, dense.pairs)
    assert sparse.cost == pytest.approx(dense.cost, abs=1e-12)
    # the first round alone (nearest neighbours only) is not the optimum here: the
    # certificate had to add pairs, which shows it is needed
    first = assign((x, n), (y, m), method="sparse", neighbours=8, certify=False)
    assert not first.exact
    assert sparse.rounds > 1 and first.cost > dense.cost + 1e-9


def test_without_the_normal_constraint_the_assignment_pairs_inside_with_outside():
    # the mug's wall is 5 mm thick: without the constraint, the cheapest pairs cross it
    x, n = O.Mug().sample_surface(400, seed=5)
    y, m = O.Mug(radius=0.044).sample_surface(400, seed=6)
    free = assign((x, n), (y, m), normal_constraint=False)
    kept = assign((x, n), (y, m))
    flipped = np.sum(np.sum(n[free.pairs[:, 0]] * m[free.pairs[:, 1]], axis=1) < 0)
    assert flipped > 20
    assert np.all(np.sum(n[kept.pairs[:, 0]] * m[kept.pairs[:, 1]], axis=1) >= 0)
    assert free.cost <= kept.cost  # fewer constraints, never a costlier optimum

"""The compiled loops (numba) against the numpy lock-step code: the same algorithms, so the
same closure decisions and the same epsilon to round-off; the faster rank test and the
cone wrenches against their plain definitions."""

import numpy as np
import pytest

from graspviz.errors import InputError
from graspviz.quality import _backend, contact_wrenches, epsilon, force_closure
from graspviz.quality.positive_span import origin_inside_hull, rank_full
from graspviz.quality.wrenches import friction_cone_edges


def mixed_grasps(seed, G, K, spread=0.25):
    """Contacts on a unit sphere, normals turned off the radius: about half in closure."""
    rng = np.random.default_rng(seed)
    p = rng.normal(size=(G, K, 3))
    p /= np.linalg.norm(p, axis=-1, keepdims=True)
    n = p + spread * rng.normal(size=p.shape)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    return p, n


@pytest.mark.parametrize(("seed", "K", "mu", "kw"), [
    (0, 3, 0.5, {}), (1, 4, 0.3, {}), (2, 5, 0.6, {}), (3, 2, 0.8, {"torsion": 0.05}),
    (4, 4, 0.4, {"n_edges": 5}),
])
def test_the_backends_agree_on_closure_and_epsilon(seed, K, mu, kw):
    p, n = mixed_grasps(seed, 600, K)
    fc = {b: force_closure(p, n, mu, backend=b, **kw) for b in _backend.BACKENDS}
    eps = {b: epsilon(p, n, mu, backend=b, **kw) for b in _backend.BACKENDS}
    assert np.array_equal(fc["compiled"], fc["numpy"])
    assert 30 <= fc["compiled"].sum() <= 570          # both outcomes are tested
    closed = fc["compiled"]
    assert np.array_equal(eps["compiled"] > 0, closed)
    assert np.array_equal(eps["numpy"] > 0, closed)
    rel = np.abs(eps["compiled"][closed] / eps["numpy"][closed] - 1.0)
    assert rel.max(initial=0.0) < 1e-9


def test_the_backends_agree_in_the_plane():
    rng = np.random.default_rng(5)
    p = rng.normal(size=(800, 3, 2))
    p /= np.linalg.norm(p, axis=-1, keepdims=True)
    n = p + 0.5 * rng.normal(size=p.shape)
    fc = [force_closure(p, n, 0.4, backend=b) for b in _backend.BACKENDS]
    eps = [epsilon(p, n, 0.4, backend=b) for b in _backend.BACKENDS]
    assert np.array_equal(*fc) and 50 < fc[0].sum() < 750
    assert np.allclose(eps[0], eps[1], rtol=1e-9, atol=0.0)


def test_the_analytic_closure_cases_hold_on_both_backends():
    # three contacts 120 degrees apart on the equator: closure with friction, not without;
    # two antipodal hard contacts: never (no torque about the line through them)
    a = 2 * np.pi * np.arange(3) / 3
    p = np.stack([np.cos(a), np.sin(a), np.zeros(3)], axis=1)
    for b in _backend.BACKENDS:
        assert force_closure(p, p, 0.5, backend=b)
        assert not force_closure(p, p, 0.0, backend=b)
        two = np.array([[1.0, 0, 0], [-1.0, 0, 0]])
        assert not force_closure(two, two, 2.0, backend=b)
        assert epsilon(two, two, 2.0, backend=b) == 0.0


def with_singular_values(seed, G, N, s):
    """``G`` sets of ``N`` points in ``R^len(s)`` whose singular values are ``s``."""
    rng = np.random.default_rng(seed)
    d = len(s)
    U = np.linalg.qr(rng.normal(size=(G, N, d)))[0]
    V = np.linalg.qr(rng.normal(size=(G, d, d)))[0]
    return U @ (np.asarray(s)[:, None] * V)


@pytest.mark.parametrize("ratio", [1e-3, 1e-7, 2e-9, 5e-10, 1e-12, 0.0])
def test_the_gram_rank_test_decides_as_the_svd_does(ratio):
    W = with_singular_values(7, 50, 40, [3.0, 2.0, 1.5, 1.0, 0.5, 3.0 * ratio])
    svd = rank_full(W)
    assert np.array_equal(rank_full(W, gram=True), svd)
    assert svd.all() == (ratio > 1e-9) and svd.any() == (ratio > 1e-9)  # tol = 1e-9


def test_cone_wrenches_are_the_edges_and_their_torques():
    # the reference: every edge of friction_cone_edges and its own cross product
    p, n = mixed_grasps(8, 30, 4)
    c, rho = np.array([0.1, -0.2, 0.05]), 0.7
    f = friction_cone_edges(n, 0.45, 7)                          # (G, K, E, 3)
    tau = np.cross((p - c)[:, :, None, :], f) / rho
    expected = np.concatenate([f, tau], axis=-1).reshape(30, -1, 6)
    got = contact_wrenches(p, n, 0.45, n_edges=7, centre=c, torque_scale=rho)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-15)


def test_a_backend_is_named_and_checked(monkeypatch):
    p, n = mixed_grasps(9, 5, 3)
    with pytest.raises(InputError, match="backend must be one of .*compiled.*numpy"):
        force_closure(p, n, 0.5, backend="fortran")
    monkeypatch.setattr(_backend, "compiled_available", lambda: False)
    assert _backend.resolve(None) == "numpy"        # without numba: the numpy code
    with pytest.raises(InputError, match="needs numba"):
        origin_inside_hull(contact_wrenches(p, n, 0.5), backend="compiled")
    assert np.array_equal(force_closure(p, n, 0.5), force_closure(p, n, 0.5, backend="numpy"))

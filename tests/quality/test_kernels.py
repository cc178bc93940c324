"""The compiled kernels against the numpy lock-step oracle (``lockstep.py``): the same
algorithms, so the same closure decisions and the same epsilon to round-off; each kernel
compiled against its own Python source (``.py_func``); the faster rank test and the cone
wrenches against their plain definitions."""

import numpy as np
import pytest

from graspviz.quality import (
    certificate,
    contact_wrenches,
    force_closure,
    polar,
    positive_span,
)
from graspviz.quality.positive_span import rank_full
from graspviz.quality.wrenches import friction_cone_edges

from .lockstep import lockstep_origin_inside_hull, lockstep_polar_epsilon
from .test_polar import random_grasps


def both(p, n, mu, **kw):
    """Closure and the walks' epsilon bound by the package, then by the lock-step oracle on
    its wrenches."""
    W = contact_wrenches(p, n, mu, **kw)
    W = W[None] if W.ndim == 2 else W
    fc = {"compiled": np.atleast_1d(force_closure(p, n, mu, **kw)),
          "numpy": lockstep_origin_inside_hull(W)}
    eps = {"compiled": polar.polar_epsilon(W, fc["compiled"]),
           "numpy": lockstep_polar_epsilon(W, fc["numpy"])}
    return fc, eps


def mixed_grasps(seed, G, K, spread=0.25):
    """Contacts on a unit sphere, normals turned off the radius: about half in closure."""
    return random_grasps(seed, G, K, spread)


@pytest.mark.parametrize(("seed", "K", "mu", "kw"), [
    (0, 3, 0.5, {}), (1, 4, 0.3, {}), (2, 5, 0.6, {}), (3, 2, 0.8, {"torsion": 0.05}),
    (4, 4, 0.4, {"n_edges": 5}),
])
def test_the_kernels_and_the_oracle_agree_on_closure_and_epsilon(seed, K, mu, kw):
    p, n = mixed_grasps(seed, 600, K)
    fc, eps = both(p, n, mu, **kw)
    assert np.array_equal(fc["compiled"], fc["numpy"])
    assert 30 <= fc["compiled"].sum() <= 570          # both outcomes are tested
    closed = fc["compiled"]
    assert np.array_equal(eps["compiled"] > 0, closed)
    assert np.array_equal(eps["numpy"] > 0, closed)
    rel = np.abs(eps["compiled"][closed] / eps["numpy"][closed] - 1.0)
    assert rel.max(initial=0.0) < 1e-9


def test_the_kernels_and_the_oracle_agree_in_the_plane():
    rng = np.random.default_rng(5)
    p = rng.normal(size=(800, 3, 2))
    p /= np.linalg.norm(p, axis=-1, keepdims=True)
    n = p + 0.5 * rng.normal(size=p.shape)
    fc, eps = both(p, n, 0.4)
    assert np.array_equal(fc["compiled"], fc["numpy"]) and 50 < fc["numpy"].sum() < 750
    assert np.allclose(eps["compiled"], eps["numpy"], rtol=1e-9, atol=0.0)


def test_the_analytic_closure_cases_hold_for_the_kernels_and_the_oracle():
    # three contacts 120 degrees apart on the equator: closure with friction, not without;
    # two antipodal hard contacts: never (no torque about the line through them)
    a = 2 * np.pi * np.arange(3) / 3
    p = np.stack([np.cos(a), np.sin(a), np.zeros(3)], axis=1)
    two = np.array([[1.0, 0, 0], [-1.0, 0, 0]])
    for pts, mu, closes in ((p, 0.5, True), (p, 0.0, False), (two, 2.0, False)):
        fc, eps = both(pts, pts, mu)
        assert bool(fc["compiled"][0]) is closes and bool(fc["numpy"][0]) is closes
        assert bool(eps["compiled"][0] > 0.0) is closes and bool(eps["numpy"][0] > 0.0) is closes


def test_each_kernel_compiled_agrees_with_its_python_source():
    # numba's .py_func is the very source the package compiles: the same numbers from both
    rng = np.random.default_rng(21)
    p, n = mixed_grasps(22, 40, 4)
    W = contact_wrenches(p, n, 0.5)
    W = W / np.max(np.linalg.norm(W, axis=-1), axis=1)[:, None, None]
    A = np.ascontiguousarray(np.swapaxes(W, 1, 2))
    b = -A.sum(axis=2)
    kern = positive_span.phase_one_objectives
    got, ref = kern(A, b, 1e-9), kern.py_func(A, b, 1e-9)
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-12)
    assert (got <= 1e-6).sum() > 5 and (got > 1e-6).sum() > 5      # both outcomes
    ids = np.flatnonzero(force_closure(p, n, 0.5))
    D = polar.direction_set(64, 6, 0)
    jog = 1.0 + 1e-7 * rng.uniform(size=W.shape[:2])
    args = (np.ascontiguousarray(W), jog, ids, np.ascontiguousarray(D.T), 12, polar.TOL,
            polar.MAX_PIVOTS, polar.REFACTOR, True, polar.direction_set(13, 6, 1)[-1])
    best, best_ref = (np.zeros((ids.size, 6), dtype=np.int64) for _ in range(2))
    got = polar.polar_bounds(*args, best)
    ref = polar.polar_bounds.py_func(*args, best_ref)
    assert ids.size > 5 and np.all(got > 0.0)
    np.testing.assert_allclose(got, ref, rtol=1e-12, atol=0.0)
    assert np.array_equal(best, best_ref) and np.all(best >= 0)
    # the proof, on a few grasps and few cones (the Python source is slow)
    few = slice(0, 6)
    cargs = (np.ascontiguousarray(W), ids[few], best[few], got[few], certificate.DELTA,
             certificate.TOL, 20)
    status = certificate.certify_bounds(*cargs)
    assert np.array_equal(status, certificate.certify_bounds.py_func(*cargs))
    assert np.any(status == certificate.CERTIFIED)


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

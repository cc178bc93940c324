"""The proof that no facet is nearer than the walks' (graspviz.quality.certificate), and the
exact epsilon it gives, against Qhull and scipy's linear programmes."""

import numpy as np
import pytest
from scipy.optimize import linprog

from graspviz.quality import contact_wrenches, epsilon, hull_epsilon
from graspviz.quality.certificate import (
    BEYOND,
    CERTIFIED,
    DELTA,
    UNDECIDED,
    _lp_max,
    certify,
)
from graspviz.quality.polar import polar_walks
from graspviz.quality.positive_span import origin_inside_hull

from .test_polar import box_grasps, random_grasps


@pytest.mark.parametrize("seed", range(4))
def test_the_tableau_simplex_finds_scipys_optimum(seed):
    # max c.x, A x <= b, x >= 0, b >= 0 (some b = 0: degenerate starts), as the cones pose it
    rng = np.random.default_rng(seed)
    m, n = 40, 6
    A = rng.normal(size=(m, n))
    A[:8] = np.abs(A[:8])                 # a bounded region
    A[8] = 1.0
    b = np.abs(rng.normal(size=m))
    b[rng.choice(m, 5, replace=False)] = 0.0
    c = rng.uniform(0.1, 2.0, n)
    T = np.zeros((m + 1, n + 1))
    T[:m, :n], T[:m, n], T[m, :n] = A, b, -c
    bs, nb = np.arange(n, n + m), np.arange(n)
    assert _lp_max(T, bs, nb, 1e-10)
    ref = linprog(-c, A_ub=A, b_ub=b, bounds=(0, None), method="highs")
    assert ref.status == 0
    assert T[m, n] == pytest.approx(-ref.fun, rel=1e-9, abs=1e-12)
    x = np.zeros(n + m)
    x[bs] = T[:m, n]
    assert np.all(A @ x[:n] <= b + 1e-9) and c @ x[:n] == pytest.approx(T[m, n])


def test_a_cube_is_certified_at_its_inradius_and_not_beyond():
    # P = conv(+-1)^3: every facet at distance 1, Q the octahedron |y|_1 <= 1 (R = 1)
    W = np.array(np.meshgrid([-1.0, 1.0], [-1.0, 1.0], [-1.0, 1.0])).reshape(3, -1).T
    Wn = (W / np.sqrt(3.0))[None]         # largest norm 1: inradius 1 / sqrt(3)
    ids = np.array([0])
    walks = polar_walks(W[None], np.array([True]))
    assert walks[3][0] * walks[1][0] == pytest.approx(1.0, rel=1e-12)
    basis = walks[4]
    r = 1.0 / np.sqrt(3.0)
    assert certify(Wn, ids, basis, np.array([r]))[0] == CERTIFIED
    assert certify(Wn, ids, basis, np.array([0.9 * r]))[0] == CERTIFIED   # a weaker claim
    # claiming a larger epsilon: the apex itself lies beyond the ball, no proof
    assert certify(Wn, ids, basis, np.array([1.01 * r]))[0] != CERTIFIED


def test_the_walks_overestimate_grasp_340_and_the_proof_says_so():
    # grasp 340 of random_grasps(12, 500, 5) at mu = 0.5: the walks end on a local maximum
    # of |y| (0.176643) above the nearest facet (Qhull: 0.175985)
    p, n = random_grasps(12, 500, 5)
    W = contact_wrenches(p[340:341], n[340:341], 0.5)
    Wn, scale, go, bounds, bases = polar_walks(W, np.array([True]))
    exact = hull_epsilon(W[0])
    assert exact == pytest.approx(0.175985, abs=1e-6)
    assert bounds[0] * scale[0] == pytest.approx(0.176643, abs=1e-6)   # the old answer
    assert certify(Wn, go, bases, bounds)[0] == BEYOND
    assert epsilon(p[340], n[340], 0.5) == pytest.approx(exact, rel=1e-12)


def planar_grasps(seed, G):
    rng = np.random.default_rng(seed)
    a = rng.uniform(0, 2 * np.pi, (G, 3))
    p = np.stack([np.cos(a), np.sin(a)], axis=-1)
    n = p + 0.3 * rng.normal(size=p.shape)
    return p, n / np.linalg.norm(n, axis=-1, keepdims=True)


@pytest.mark.parametrize(("name", "make", "mu"), [
    ("5 contacts on a sphere, the set of grasp 340",
     lambda: tuple(a[240:360] for a in random_grasps(12, 500, 5)), 0.5),
    ("4 contacts on a sphere", lambda: random_grasps(13, 200, 4), 0.8),
    ("paper-box side grasps", lambda: box_grasps(11, 200)[:2], 0.5),
    ("3 contacts on a disc", lambda: planar_grasps(6, 300), 0.4),
])
def test_epsilon_is_qhulls_on_hundreds_of_random_grasps(name, make, mu):
    # exact: every certified value within DELTA of Qhull's, the rest are Qhull's; never the
    # walks' local maxima (grasp 340 is one of the first set)
    p, n = make()
    kw = dict(centre=np.zeros(3), torque_scale=0.0962) if "box" in name else {}
    exact = epsilon(p, n, mu, method="qhull", **kw)
    got = epsilon(p, n, mu, **kw)
    closed = exact > 0.0
    assert closed.sum() > 50 and np.array_equal(got > 0.0, closed)
    rel = got[closed] / exact[closed] - 1.0
    assert np.all(np.abs(rel) <= 2 * DELTA), (name, np.flatnonzero(closed)[np.argmax(rel)])
    # and the proof itself: what it certifies is within DELTA, whatever it does not is
    # left to Qhull (some of each occur)
    W = contact_wrenches(p, n, mu, **kw)
    Wn, scale, go, bounds, bases = polar_walks(W, origin_inside_hull(W))
    status = certify(Wn, go, bases, bounds)
    ok = status == CERTIFIED
    assert ok.sum() > 0.5 * go.size
    walked = bounds * scale[go] / exact[go] - 1.0
    assert np.all(np.abs(walked[ok]) <= 2 * DELTA)
    assert np.all(walked[status == BEYOND] > DELTA)          # BEYOND: truly an overestimate
    assert set(np.unique(status)) <= {CERTIFIED, BEYOND, UNDECIDED}


def test_a_grasp_qhull_cannot_hull_without_joggle_gets_the_joggled_value(monkeypatch):
    # Qhull stops with a topology error (QH6271) on some large, nearly degenerate wrench
    # sets (a whole hand's touching points: 1,664 wrenches); a grasp in force closure whose
    # proof failed must then get the joggled hull's value, not 0
    from scipy.spatial import ConvexHull, QhullError

    from graspviz.quality import closure

    def fussy(points, qhull_options=None):
        if qhull_options is None:
            raise QhullError("QH6271 qhull topology error (qh_check_dupridge)")
        return ConvexHull(points, qhull_options=qhull_options)

    p, n = random_grasps(13, 40, 4)
    want = epsilon(p, n, 0.8, method="qhull")
    assert (want > 0).sum() > 10
    monkeypatch.setattr(closure, "ConvexHull", fussy)
    monkeypatch.setattr(closure, "certify",
                        lambda W, ids, *a, **k: np.full(len(ids), UNDECIDED))
    for method in ("polar", "qhull"):
        got = epsilon(p, n, 0.8, method=method)
        np.testing.assert_allclose(got, want, rtol=1e-8, atol=0.0)   # QJ: about 1e-10

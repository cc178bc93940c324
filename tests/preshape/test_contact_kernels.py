"""The contact kernels, compiled, against their own Python source (numba's ``.py_func``),
and Eq. 1's fast sum against the wrap it shortcuts."""

import math

import numpy as np
import pytest

from graspviz import preshape
from graspviz.preshape import planar
from graspviz.preshape.contact import (
    _joint_flexion,
    chain_distance_sum,
    fingers_distance_sum,
    wrap_chain,
)
from graspviz.preshape.models import finger_offsets


def random_chain(rng):
    """Seeded chains: joints anywhere around the axis, inclined fingers (c < 1) and c = 1
    (the law-of-cosines branch), thin and thick links, upper limits small and large."""
    w = rng.uniform(-0.08, 0.08, 4)
    z = float(rng.uniform(-0.06, -0.005))
    c = np.where(rng.random(4) < 0.3, 1.0, rng.uniform(0.2, 1.0, 4))
    lengths = rng.uniform(0.015, 0.05, 3)
    radii = rng.uniform(0.005, 0.05) + rng.uniform(0.0, 0.01, 3)
    upper = rng.uniform(0.3, 2.0, 3)
    return w, z, c, lengths, radii, upper


def test_the_compiled_kernels_equal_their_python_source_on_random_chains():
    rng = np.random.default_rng(0)
    codes = set()
    for _ in range(400):
        w, z, c, lengths, radii, upper = random_chain(rng)
        got = fingers_distance_sum(w, z, c, lengths, radii, upper)
        ref = fingers_distance_sum.py_func(w, z, c, lengths, radii, upper)
        assert math.isclose(got, ref, rel_tol=1e-13), (got, ref)
        for i in range(4):
            for j in range(3):
                args = (float(w[i]), z, 0.3 * j, float(c[i]), lengths, radii, j,
                        float(upper[j]))
                a, b = _joint_flexion(*args), _joint_flexion.py_func(*args)
                assert a[1:] == b[1:] and math.isclose(a[0], b[0], abs_tol=1e-13)
                codes.add(a[1])
    assert codes >= {0, 1}          # limits and contacts both exercised


def test_the_finger_offsets_compiled_equal_their_python_source():
    rng = np.random.default_rng(1)
    for exact in (True, False):
        for _ in range(50):
            xs, ys, phis = rng.uniform(0.05, 0.1, 4), rng.uniform(-0.04, 0.04, 4), \
                rng.uniform(-0.4, 0.4, 4)
            x, alpha, ox = rng.uniform(-0.05, 0.05), rng.uniform(-1.2, 1.2), 0.07
            out = [np.empty(4) for _ in range(4)]
            finger_offsets(x, alpha, exact, xs, ys, ox, phis, out[0], out[1])
            finger_offsets.py_func(x, alpha, exact, xs, ys, ox, phis, out[2], out[3])
            np.testing.assert_allclose(out[0], out[2], rtol=0, atol=1e-15)
            np.testing.assert_allclose(out[1], out[3], rtol=0, atol=1e-15)
            if exact:   # the geometry, written out: the MCP's in-palm distance to the axis
                ca, sa = math.cos(alpha), math.sin(alpha)
                np.testing.assert_allclose(out[0], (x + xs - ox) * ca - ys * sa, atol=1e-15)


def test_the_fast_sum_is_the_wraps_distance_sum():
    # chain_distance_sum skips the last joint's flexion: it must equal the wrap's sum of
    # the MCP, PIP and DIP distances
    rng = np.random.default_rng(2)
    for _ in range(200):
        w, z, c, lengths, radii, upper = random_chain(rng)
        for i in range(4):
            dists = wrap_chain(float(w[i]), z, 0.0, float(c[i]), lengths, radii, upper)[4]
            got = chain_distance_sum(float(w[i]), z, float(c[i]), lengths, radii, upper)
            assert math.isclose(got, sum(dists[:-1]), rel_tol=1e-14)


@pytest.mark.parametrize("model", ["exact", "paper"])
def test_the_compiled_objective_equals_its_python_source_at_the_optimum(model):
    params = preshape.HandParams.table1()
    for radius, inclination in ((0.012, 0.0), (0.0255, 0.2), (0.04, -0.3)):
        res = preshape.optimize_power_grasp(radius, params, inclination=inclination,
                                            model=model)
        problem = planar.PlanarProblem.checked(radius, params, inclination, model=model)
        args = problem._objective_args()
        ref = planar._objective.py_func(res.x, res.alpha, *args)
        assert math.isclose(res.objective, ref, rel_tol=1e-12)
        assert math.isclose(problem.objective(res.x, res.alpha), ref, rel_tol=1e-12)

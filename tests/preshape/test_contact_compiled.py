"""Eq. 1's finger sums compiled (numba) against the Python closed forms they copy."""

import math

import numpy as np
import pytest

from graspviz import preshape
from graspviz.preshape import planar
from graspviz.preshape._contact_compiled import fingers_distance_sum
from graspviz.preshape.contact import chain_distance_sum


def test_the_compiled_sums_equal_the_python_ones_on_random_chains():
    # seeded chains: joints anywhere around the axis, inclined fingers (c < 1) and c = 1
    # (the law-of-cosines branch), thin and thick links, upper limits small and large
    rng = np.random.default_rng(0)
    worst = 0.0
    for _ in range(3000):
        w = rng.uniform(-0.08, 0.08, 4)
        z = float(rng.uniform(-0.06, -0.005))
        c = np.where(rng.random(4) < 0.3, 1.0, rng.uniform(0.2, 1.0, 4))
        lengths = rng.uniform(0.015, 0.05, 3)
        radii = rng.uniform(0.005, 0.05) + rng.uniform(0.0, 0.01, 3)
        upper = rng.uniform(0.3, 2.0, 3)
        expected = sum(chain_distance_sum(float(w[i]), z, float(c[i]), lengths.tolist(),
                                          radii.tolist(), upper.tolist()) for i in range(4))
        got = fingers_distance_sum(w, z, c, lengths, radii, upper)
        worst = max(worst, abs(got - expected) / expected)
    assert worst < 1e-13, worst


@pytest.mark.parametrize("model", ["exact", "paper"])
def test_the_optimum_is_the_same_with_and_without_compiling(model, monkeypatch):
    params = preshape.HandParams.table1()
    for radius, inclination in ((0.012, 0.0), (0.0255, 0.2), (0.04, -0.3)):
        monkeypatch.setattr(planar, "COMPILED", True)
        a = preshape.optimize_power_grasp(radius, params, inclination=inclination,
                                          model=model)
        monkeypatch.setattr(planar, "COMPILED", False)
        b = preshape.optimize_power_grasp(radius, params, inclination=inclination,
                                          model=model)
        assert a.x == pytest.approx(b.x, abs=1e-9) and a.alpha == pytest.approx(b.alpha,
                                                                                 abs=1e-9)
        assert math.isclose(a.objective, b.objective, rel_tol=1e-12)

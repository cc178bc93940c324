"""Property-based test (issue 23) of ``epsilon`` and ``force_closure`` over random grasps.

Hypothesis draws grasps of 1 to 6 contacts (one grasp or a batch of up to 3), planar or
3-D, with finite coordinates up to 100 m, normals of any non-trivial length, friction
coefficients over the whole allowed range ``[0, MAX_MU]``, both methods.
Every call returns finite values (epsilon >= 0, positive exactly where the grasp is in
force closure) or raises a named :class:`graspviz.errors.GraspvizError`; traced memory
stays under 50 MB. Derandomized (the same examples every run) and bounded.
"""

import tracemalloc

import numpy as np
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from graspviz.errors import GraspvizError
from graspviz.quality import MAX_MU, epsilon, force_closure

SETTINGS = settings(max_examples=60, derandomize=True, deadline=None, database=None,
                    suppress_health_check=[HealthCheck.too_slow])
MEMORY_BOUND = 50e6   # bytes traced per call (a 6-contact grasp needs a few kB)


@st.composite
def grasps(draw):
    dim = draw(st.sampled_from([2, 3]))
    k = draw(st.integers(1, 6))
    batch = draw(st.sampled_from([None, 1, 3]))
    shape = (k, dim) if batch is None else (batch, k, dim)
    coords = st.floats(-100.0, 100.0, allow_nan=False, allow_infinity=False)
    points = draw(hnp.arrays(np.float64, shape, elements=coords, fill=st.nothing()))
    if draw(st.booleans()):   # values hypothesis picks (edge cases: zeros, repeats, ...)
        normals = draw(hnp.arrays(np.float64, shape, elements=st.floats(-1.0, 1.0),
                                  fill=st.nothing()))
    else:                     # seeded random directions (mostly valid normals)
        normals = np.random.default_rng(draw(st.integers(0, 2**32 - 1))).normal(size=shape)
    mu = draw(st.one_of(st.floats(0.0, 2.0), st.floats(0.0, MAX_MU), st.just(MAX_MU)))
    return points, normals, mu


@SETTINGS
@given(grasp=grasps(), method=st.sampled_from(["polar", "qhull"]))
def test_epsilon_is_finite_or_a_named_error(grasp, method):
    points, normals, mu = grasp
    tracemalloc.start()
    try:
        try:
            eps = np.atleast_1d(epsilon(points, normals, mu, method=method))
            fc = np.atleast_1d(force_closure(points, normals, mu))
        except GraspvizError as exc:
            event(f"{type(exc).__name__}: {str(exc)[:40]}")
            assert str(exc)  # a message, naming the input
            return
        finally:
            peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < MEMORY_BOUND
    assert np.all(np.isfinite(eps)) and np.all(eps >= 0.0)
    assert np.array_equal(eps > 0.0, fc)

"""Property-based test (issue 23) of ``warp`` over random surflet sets and settings.

Hypothesis draws two surflet sets of 10 to 40 points (finite coordinates within a metre,
or repeated points; unit normals), and settings over their allowed ranges. Every call
returns a warp whose transform, correspondences and mapped points are finite and valid,
or raises a named :class:`graspviz.errors.WarpError`; traced memory stays under 100 MB.
Derandomized (the same examples every run) and bounded.
"""

import tracemalloc

import numpy as np
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from graspviz.errors import WarpError
from graspviz.warping import warp

SETTINGS = settings(max_examples=30, derandomize=True, deadline=None, database=None,
                    suppress_health_check=[HealthCheck.too_slow])
MEMORY_BOUND = 100e6   # bytes traced per warp of at most 40 + 40 points


@st.composite
def surflet_sets(draw):
    n = draw(st.integers(10, 40))
    if draw(st.booleans()):   # values hypothesis picks (edge cases: zeros, repeats, ...)
        coords = st.floats(-1.0, 1.0, allow_nan=False, allow_infinity=False)
        points = draw(hnp.arrays(np.float64, (n, 3), elements=coords, fill=st.nothing()))
        raw = draw(hnp.arrays(np.float64, (n, 3), elements=st.floats(-1.0, 1.0),
                              fill=st.nothing()))
    else:                     # a seeded random set at a drawn scale (mostly warpable)
        rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
        points = draw(st.floats(1e-3, 1.0)) * rng.normal(size=(n, 3))
        raw = rng.normal(size=(n, 3))
    if draw(st.integers(0, 4)) == 0:   # sometimes few distinct points, repeated
        points = points[np.arange(n) % draw(st.integers(1, n))]
    length = np.linalg.norm(raw, axis=1, keepdims=True)
    normals = np.where(length > 1e-3, raw / np.where(length > 0, length, 1.0), [0.0, 0.0, 1.0])
    return points, normals


@SETTINGS
@given(source=surflet_sets(), target=surflet_sets(),
       assignment=st.sampled_from(["auto", "dense", "sparse"]),
       constrained=st.booleans(), seed=st.integers(0, 2**32 - 1),
       smoothing=st.one_of(st.none(), st.floats(0.0, 1.0)),
       dummy=st.one_of(st.none(), st.floats(1e-6, 1e3)))
def test_warp_is_finite_or_a_named_error(source, target, assignment, constrained, seed,
                                         smoothing, dummy):
    tracemalloc.start()
    try:
        try:
            w = warp(source, target, seed=seed, assignment=assignment,
                     normal_constraint=constrained, smoothing=smoothing, dummy_cost=dummy,
                     n_pairs=100, icp_iterations=5)
            mapped = w.map(source[0]) if len(w.pairs) else None
        except WarpError as exc:
            event(f"{type(exc).__name__}: {str(exc)[:40]}")
            assert exc.name and str(exc)
            return
        finally:
            peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < MEMORY_BOUND
    T = w.T_source_to_target
    assert np.all(np.isfinite(T)) and np.allclose(T[:3, :3] @ T[:3, :3].T, np.eye(3))
    assert np.isfinite(w.assignment.cost)
    pairs = w.pairs
    assert np.all((pairs[:, 0] >= 0) & (pairs[:, 0] < len(source[0])))
    assert np.all((pairs[:, 1] >= 0) & (pairs[:, 1] < len(target[0])))
    assert len(np.unique(pairs[:, 0])) == len(pairs) == len(np.unique(pairs[:, 1]))
    if mapped is not None:
        assert np.all(np.isfinite(mapped))

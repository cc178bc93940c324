"""Bad input to contact warping (issue 23, item 1): no silent wrong result."""

import re
import warnings

import numpy as np
import pytest

from graspviz import objects as O
from graspviz.errors import WarpError
from graspviz.warping import SOURCE_MUG, reference_grasps, warp
from graspviz.warping.warp import CONTACT_SPACINGS, CONTACT_TOLERANCE


@pytest.fixture(scope="module")
def surflets():
    return O.Mug().sample_surface(60, seed=0)


@pytest.fixture(scope="module")
def mug_warp():
    # source given as an object: contacts are checked against its signed distance
    return warp(SOURCE_MUG, O.Mug(radius=0.045), n_points=150)


@pytest.fixture(scope="module")
def surflet_warp():
    # source given as surflets: contacts are checked against the nearest surflet
    return warp(SOURCE_MUG.sample_surface(150, seed=0), O.Mug(radius=0.045), n_points=150)


def test_repeated_points_are_refused_not_warped(surflets):
    p, n = surflets
    copies = (np.tile(p[:2], (150, 1)), np.tile(n[:2], (150, 1)))   # 300 rows, 2 points
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no raw divide-by-zero warning either
        for source, target in ((copies, surflets), (surflets, copies), (copies, copies)):
            with pytest.raises(WarpError, match=r"only 2 distinct points among its 300"):
                warp(source, target)


def test_nine_distinct_points_among_many_are_refused_ten_pass(surflets):
    p, n = surflets
    nine = (np.tile(p[:9], (5, 1)), np.tile(n[:9], (5, 1)))
    with pytest.raises(WarpError, match=r"target surflet set has only 9 distinct.*at least 10"):
        warp(surflets, nine)


@pytest.mark.parametrize("kind", ["str", "numeric str", "object", "complex", "complex 0j",
                                  "bool"])
def test_strings_objects_complex_and_bools_are_refused(surflets, kind):
    p, n = surflets
    bad = {"str": p.astype(str), "numeric str": np.array([[f"{v}" for v in row] for row in p]),
           "object": np.array([[v, None, "x"] for v in p[:, 0]], dtype=object),
           "complex": p + 1e-3j, "complex 0j": p + 0j, "bool": p > 0}[kind]
    with pytest.raises(WarpError, match=r"target points must be a numeric array.*not "
                                        r"booleans, strings or complex"):
        warp(surflets, (bad, n))
    with pytest.raises(WarpError, match=r"source normals must be a numeric array"):
        warp((p, bad if kind != "bool" else n > 0), surflets)


def test_object_arrays_of_real_numbers_still_count_as_numbers(surflets):
    p, n = surflets
    a = warp(surflets, (p.astype(object), n), n_pairs=200)
    b = warp(surflets, (p, n), n_pairs=200)
    assert np.array_equal(a.pairs, b.pairs)


@pytest.mark.parametrize("which", ["mug_warp", "surflet_warp"])
def test_a_contact_far_from_the_source_surface_is_refused(request, which):
    w = request.getfixturevalue(which)
    grasp = reference_grasps("surrounding")
    good = w.map_contacts(grasp)                          # on the surface: accepted
    assert good.points.shape == grasp.contacts.shape
    far = grasp.contacts.copy()
    far[2] += np.array([10.0, 0.0, 0.0])                  # 10 m away
    with pytest.raises(WarpError, match=r"1 do not, contact 2 is [\d.]+ m from") as info:
        w.map_contacts(far, grasp.normals)
    assert info.value.name == "contacts" and info.value.allowed
    # the stated distance: 10 m less at most the mug's size (about 0.15 m) on the way
    stated = float(re.search(r"contact 2 is ([\d.]+) m", str(info.value)).group(1))
    assert 9.8 < stated <= 10.0 + 1e-9


def test_the_tolerance_is_the_stated_one_on_a_source_object(mug_warp):
    grasp = reference_grasps("surrounding")
    c, n = grasp.contacts, grasp.normals
    inside = mug_warp.map_contacts(c + 0.9 * CONTACT_TOLERANCE * n, n)   # accepted
    assert np.all(np.isfinite(inside.points))
    with pytest.raises(WarpError, match=r"5 do not.*\|signed distance\| <= 0.005 m"):
        mug_warp.map_contacts(c + 1.1 * CONTACT_TOLERANCE * n, n)


def test_the_tolerance_on_surflets_grows_with_their_spacing(surflet_warp):
    from scipy.spatial import cKDTree
    tree = cKDTree(surflet_warp.source_points)
    spacing = float(np.median(tree.query(surflet_warp.source_points, k=2)[0][:, 1]))
    limit = CONTACT_TOLERANCE + CONTACT_SPACINGS * spacing
    # beyond the surflet of largest x along +x: every surflet is at least that far
    start = surflet_warp.source_points[np.argmax(surflet_warp.source_points[:, 0])][None]
    near = start + np.array([[0.95 * limit, 0, 0]])
    assert np.all(np.isfinite(surflet_warp.map_contacts(near).points))
    far = start + np.array([[1.05 * limit, 0, 0]])
    assert tree.query(far)[0][0] > limit
    with pytest.raises(WarpError, match=rf"<= {limit:.4g} m"):
        surflet_warp.map_contacts(far)


@pytest.mark.parametrize("scale, match", [(0.0, "has length 0"), (100.0, "has length 100"),
                                          (1.01, "has length 1.01")])
def test_zero_long_and_short_normals_are_refused(mug_warp, scale, match):
    grasp = reference_grasps("surrounding")
    normals = grasp.normals.copy()
    normals[3] *= scale
    with pytest.raises(WarpError, match=rf"normals must be unit vectors: 1 are not.*contact 3, "
                                        rf"{match}") as info:
        mug_warp.map_contacts(grasp.contacts, normals)
    assert info.value.name == "normals"


# ------------------------------------------------ item 8: bounded memory, stated limit
def test_more_surflets_than_the_limit_are_refused_with_it(surflets):
    from graspviz.warping import MAX_POINTS
    assert MAX_POINTS == 10_000
    with pytest.raises(WarpError, match=r"n_points must be an integer in \[10, 10000\], got "
                                        r"10001"):
        warp(SOURCE_MUG, O.Mug(radius=0.045), n_points=MAX_POINTS + 1)
    rng = np.random.default_rng(3)
    big = rng.normal(size=(MAX_POINTS + 1, 3))
    normals = big / np.linalg.norm(big, axis=1, keepdims=True)
    with pytest.raises(WarpError, match=r"target surflet set has 10001 surflets, at most "
                                        r"10000 .*1 GB"):
        warp(surflets, (big, normals))


@pytest.fixture(scope="module")
def mugs_1500():
    return (O.Mug().sample_surface(1500, seed=0),
            O.Mug(radius=0.045).sample_surface(1500, seed=1))


@pytest.mark.parametrize("method", ["dense", "sparse"])
def test_the_assignment_holds_about_one_matrix_not_several(mugs_1500, method):
    import tracemalloc

    from graspviz.warping import assign
    src, tgt = mugs_1500
    tracemalloc.start()
    try:
        result = assign(src, tgt, method=method)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    # one N x N float64 matrix is 8 N^2 bytes; before, dense held 25 N^2 and sparse 36 N^2
    assert peak < 12 * 1500 ** 2
    assert result.exact and len(result.pairs) > 0


def test_the_sparse_method_beyond_its_candidate_budget_solves_densely(mugs_1500, monkeypatch):
    from graspviz.warping import assign, assignment
    src, tgt = (tuple(a[:300] for a in surflet_set) for surflet_set in mugs_1500)
    dense = assign(src, tgt, method="dense")
    monkeypatch.setattr(assignment, "MAX_CANDIDATES_PER_POINT", 1)
    sparse = assign(src, tgt, method="sparse")
    assert sparse.exact and sparse.rounds == 2   # one sparse round, then the dense solve
    assert np.array_equal(sparse.pairs, dense.pairs) and sparse.cost == dense.cost


def test_auto_solves_densely_beyond_the_old_2000_x_2000_switch():
    from graspviz.warping import MAX_POINTS
    from graspviz.warping.warp import DENSE_LIMIT
    assert DENSE_LIMIT >= MAX_POINTS ** 2   # every accepted size: dense was cheaper
    src = SOURCE_MUG.sample_surface(2050, seed=0)
    w = warp(src, (src[0] + 0.01, src[1]), n_pairs=200, icp_iterations=2)
    assert w.assignment.method == "dense" and len(w.pairs) == 2050

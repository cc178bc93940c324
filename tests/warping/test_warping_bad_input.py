"""Bad input gets a WarpError (a graspviz InputError and a ValueError) naming the value."""

import numpy as np
import pytest

from graspviz import objects as O
from graspviz.errors import GraspvizError, InputError, WarpError
from graspviz.warping import SOURCE_MUG, as_surflets, assign, warp


@pytest.fixture(scope="module")
def surflets():
    return O.Mug().sample_surface(50, seed=0)


def bad(points=None, normals=None, base=None):
    p, n = base
    return (p if points is None else points, n if normals is None else normals)


@pytest.mark.parametrize("case, match", [
    ("empty", "target surflet set is empty"),
    ("tiny", r"too small \(3 surflets\).*N >= 10"),
    ("nan point", r"target points contain 1 non-finite row.*index 7"),
    ("nan normal", r"target normals contain 1 non-finite row.*index 2"),
    ("long normal", r"target normals must be unit vectors.*index 5 has length 2"),
    ("zero normal", r"target normals must be unit vectors.*has length 0"),
    ("mismatched", r"target points \(50, 3\) and normals \(49, 3\).*same shape"),
    ("2-D points", r"target points must have shape \(N, 3\), got \(50, 2\)"),
    ("not arrays", r"target points must be a numeric array"),
    ("not a pair", r"target must be an object .* or a pair"),
])
def test_bad_surflet_sets_are_named(surflets, case, match):
    p, n = surflets
    target = {
        "empty": (np.empty((0, 3)), np.empty((0, 3))),
        "tiny": (p[:3], n[:3]),
        "nan point": bad(points=np.where(np.arange(50)[:, None] == 7, np.nan, p), base=surflets),
        "nan normal": bad(normals=np.where(np.arange(50)[:, None] == 2, np.nan, n),
                          base=surflets),
        "long normal": bad(normals=np.where(np.arange(50)[:, None] == 5, 2 * n, n),
                           base=surflets),
        "zero normal": bad(normals=np.where(np.arange(50)[:, None] == 9, 0.0, n),
                           base=surflets),
        "mismatched": (p, n[:49]),
        "2-D points": (p[:, :2], n),
        "not arrays": (["a"] * 50, n),
        "not a pair": "mug",
    }[case]
    with pytest.raises(WarpError, match=match) as info:
        warp(surflets, target)
    err = info.value
    assert isinstance(err, InputError) and isinstance(err, ValueError)
    assert isinstance(err, GraspvizError)
    assert err.name.startswith("target") and err.allowed


def test_the_source_is_checked_the_same_way(surflets):
    p, n = surflets
    with pytest.raises(WarpError, match="source normals must be unit vectors"):
        warp((p, 1.5 * n), surflets)


@pytest.mark.parametrize("kwargs, match", [
    ({"n_points": 5}, r"n_points must be an integer in \[10, 10000\], got 5"),
    ({"n_points": 2.5}, r"n_points must be an integer"),
    ({"assignment": "hungarian"}, r"assignment must be one of \['auto', 'sparse', 'dense'\]"),
    ({"seed": -1}, r"seed must be an integer in \[0, "),
    ({"neighbours": 1}, r"neighbours must be an integer in \[2, 1000\]"),
    ({"smoothing": -0.01}, r"smoothing must be in \[0, 1\] m, got -0.01"),
    ({"dummy_cost": 0.0}, r"dummy_cost must be in \(0, inf\) m, got 0.0"),
    ({"normal_constraint": "yes"}, r"normal_constraint must be True or False"),
])
def test_bad_settings_are_named(kwargs, match):
    with pytest.raises(WarpError, match=match):
        warp(SOURCE_MUG, O.Mug(radius=0.045), **{"n_points": 50, **kwargs})


def test_assignment_and_map_inputs_are_checked(surflets):
    with pytest.raises(WarpError, match="method must be one of"):
        assign(surflets, surflets, method="greedy")
    w = warp(SOURCE_MUG, O.Mug(radius=0.045), n_points=100)
    with pytest.raises(WarpError, match=r"points must have shape \(N, 3\)"):
        w.map(np.zeros((4, 2)))
    with pytest.raises(WarpError, match="non-finite"):
        w.map_contacts(np.full((2, 3), np.nan))
    with pytest.raises(WarpError, match=r"normals \(3, 3\) must match the contacts \(2, 3\)"):
        w.map_contacts(np.zeros((2, 3)), normals=np.eye(3))
    with pytest.raises(WarpError, match="n_points"):
        as_surflets("source", SOURCE_MUG, n_points=True)

"""The Demonstrations dataset (graspviz.demos.dataset): validation of shapes and values."""

import numpy as np
import pytest

from graspviz import demos
from graspviz.demos import Demonstrations
from graspviz.errors import DemoDataError


@pytest.fixture(scope="module")
def tripod():
    return demos.synthetic_demonstrations("tripod", n_subjects=3, n_per_subject=2, n_steps=20)


def test_dataset_rejects_bad_shapes_and_non_finite(tripod):
    with pytest.raises(ValueError, match="t must have shape"):
        Demonstrations(tripod.q, tripod.t[:, :-1], tripod.wrist, tripod.subject,
                       tripod.grasp_type, tripod.object_name, tripod.object_size,
                       tripod.t_preshape, tripod.source, tripod.joint_names)
    q = tripod.q.copy()
    q[1, 2, 3] = np.nan
    with pytest.raises(ValueError, match=r"non-finite value at index \(1, 2, 3\)"):
        Demonstrations(q, tripod.t, tripod.wrist, tripod.subject, tripod.grasp_type,
                       tripod.object_name, tripod.object_size, tripod.t_preshape,
                       tripod.source, tripod.joint_names)


def _fields(d):
    return dict(q=d.q, t=d.t, wrist=d.wrist, subject=d.subject, grasp_type=d.grasp_type,
                object_name=d.object_name, object_size=d.object_size, t_preshape=d.t_preshape,
                source=d.source, joint_names=d.joint_names)


def _changed(d, field, fn):
    kw = _fields(d)
    value = np.array(kw[field]) if isinstance(kw[field], np.ndarray) else kw[field]
    kw[field] = fn(value.copy() if isinstance(value, np.ndarray) else value)
    return kw


def _set(index, value):
    def fn(a):
        a[index] = value
        return a
    return fn


@pytest.mark.parametrize("field, fn, index, column, match", [
    ("q", _set((2, 3, 1), 100.0), (2, 3, 1), "index_mcp",
     r"q\[2, 3, 1\] = 100 rad: joint index_mcp must be in \[0, 1.571\] rad"),
    ("q", _set((0, 0, 0), -0.3), (0, 0, 0), "index_mcp_abd", r"joint index_mcp_abd must be in"),
    ("wrist", _set((1, 2, slice(3, 7)), 0.0), (1, 2), "wrist_qx",
     r"wrist\[1, 2\] quaternion .* has norm 0; it must be a unit quaternion"),
    ("wrist", _set((1, 2, slice(3, 7)), [0.0, 0.0, 0.0, 1.1]), (1, 2), "wrist_qx",
     r"= \(0, 0, 0, 1.1\) has norm 1.1;"),
    ("object_size", _set(3, -0.02), (3,), "object_size",
     r"object_size\[3\] must be a positive size in \[0.0001, 1\] m or nan"),
    ("object_size", _set(3, 0.0), (3,), "object_size", r"object_size\[3\] must be a positive"),
    ("object_size", _set(3, 1e300), (3,), "object_size", r"object_size\[3\] must be"),
    ("subject", lambda a: a.astype(float) + 0.5, (0,), "subject",
     r"subject\[0\] must be an integer in \[-1, 2147483647\]"),
    ("subject", _set(1, -5), (1,), "subject", r"subject\[1\] must be an integer"),
    ("t_preshape", _set(0, np.inf), (0,), "t_preshape", r"t_preshape\[0\] must be a finite"),
    ("joint_names", lambda n: ("j0",) + tuple(n[1:]), (0,), "j0",
     r"'j0' is not a joint of the human-like hand"),
    ("joint_names", lambda n: (n[1],) + tuple(n[1:]), (1,), "index_mcp",
     r"joint 'index_mcp' appears twice"),
    ("grasp_type", lambda g: [1.0] * len(g), (0,), "grasp_type",
     r"grasp_type\[0\] must be a string, got 1.0"),
    ("grasp_type", lambda g: [" "] * len(g), (0,), "grasp_type", r"non-empty"),
])
def test_dataset_checks_every_value_and_says_where(tripod, field, fn, index, column, match):
    with pytest.raises(DemoDataError, match=match) as info:
        Demonstrations(**_changed(tripod, field, fn))
    err = info.value
    assert isinstance(err, ValueError) and err.field == field
    assert err.index == index and err.column == column


def test_dataset_refuses_other_hands_and_booleans_and_missing_joints(tripod):
    with pytest.raises(DemoDataError, match="hand must be 'humanlike'.*got 'allegro'"):
        Demonstrations(**_fields(tripod), hand="allegro")
    with pytest.raises(DemoDataError, match="q must be an array of real numbers .*not booleans"):
        Demonstrations(**_changed(tripod, "q", lambda q: q > 0.5))
    kw = _changed(tripod, "q", lambda q: q[:, :, 1:])
    kw["joint_names"] = tripod.joint_names[1:]
    with pytest.raises(DemoDataError, match=r"missing joint\(s\) \['index_mcp_abd'\]"):
        Demonstrations(**kw)


def test_dataset_accepts_the_limits_themselves_and_nan_sizes(tripod):
    names, lower, upper = demos.human_joints()
    q = tripod.q.copy()
    q[0, 0], q[0, 1] = lower, upper  # exactly at the limits is inside
    kw = _fields(tripod)
    kw["q"] = q
    kw["object_size"] = np.full(tripod.n_demos, np.nan)
    d = Demonstrations(**kw)
    assert np.array_equal(d.q[0, 0], lower) and np.isnan(d.object_size).all()

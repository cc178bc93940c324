"""Recording (graspviz.demos.recording): a posed posture becomes a labelled reach; jitter."""

import numpy as np
import pytest

from graspviz import demos
from graspviz.demos import Demonstrations


@pytest.fixture(scope="module")
def tripod():
    return demos.synthetic_demonstrations("tripod", n_subjects=3, n_per_subject=2, n_steps=20)


def _col(d: Demonstrations, name: str) -> int:
    return d.joint_names.index(name)


def test_record_posture_builds_a_labelled_reach(tripod):
    q = tripod.final_postures()[0]
    rec = demos.record_posture(q, "my_grip", object_size=0.02)
    assert rec.n_demos == 1 and rec.source[0].startswith("recorded")
    assert np.allclose(rec.q[0, -1], q) and np.allclose(rec.q[0, 0], demos.rest_posture())
    assert rec.t_preshape[0] == pytest.approx(0.75)
    bad = q.copy()
    bad[_col(tripod, "index_mcp")] = np.radians(120)
    with pytest.raises(ValueError, match="outside the human-like hand's joint limits"):
        demos.record_posture(bad, "x")
    with pytest.raises(ValueError, match=r"q_human must have shape \(20,\)"):
        demos.record_posture(q[:5], "x")


def test_structured_jitter_is_seeded_small_and_keeps_limits(tripod):
    q = tripod.final_postures()[0]
    a = demos.structured_jitter(q, 6, seed=1)
    assert a.shape == (6, 20) and np.array_equal(a, demos.structured_jitter(q, 6, seed=1))
    dev = np.degrees(np.abs(a - q))
    assert 0.5 < dev.mean() < 8.0
    _, lower, upper = demos.human_joints()
    assert np.all(a >= lower) and np.all(a <= upper)

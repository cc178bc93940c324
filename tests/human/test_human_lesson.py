"""Lesson 08's plots and checker."""

import numpy as np
import pytest
from matplotlib.figure import Figure

from graspviz.exercises import D_Z_CASES, check_d_z
from graspviz.human import d_z, paper_object, process, synthetic_recordings
from graspviz.plots import human as plots


@pytest.fixture(scope="module")
def data():
    recs = synthetic_recordings("box", n_participants=2, n_trials=3, seed=0)
    return recs, [process(r) for r in recs]


def test_plots_return_figures(data):
    recs, grasps = data
    fig = plots.speed_profile(grasps[0])
    assert isinstance(fig, Figure)
    lines = fig.axes[0].get_lines()
    assert np.allclose(lines[0].get_ydata(), grasps[0].wrist_speed)
    assert isinstance(plots.contact_positions(grasps, paper_object("box")), Figure)
    assert isinstance(plots.finger_trajectories(recs[0], grasps[0]), Figure)
    fig = plots.filter_response()
    gain_zero_phase = fig.axes[0].get_lines()[1]
    f = gain_zero_phase.get_xdata()
    assert gain_zero_phase.get_ydata()[np.argmin(np.abs(f - 15.0))] == pytest.approx(0.5,
                                                                                     abs=0.01)


def test_the_d_z_exercise():
    for g, h, expected in D_Z_CASES:
        assert d_z(g, h) == pytest.approx(expected)   # the cases agree with the engine
    assert check_d_z(lambda g, h: np.sqrt(np.sum((g[:, 2] - h[:, 2]) ** 2))).passed
    wrong = check_d_z(lambda g, h: np.linalg.norm(g - h))
    assert not wrong and "only the z components" in str(wrong)
    broken = check_d_z(lambda g, h: g.nonexistent)
    assert not broken and "AttributeError" in broken.summary
    assert not check_d_z(None).answered

"""Plots of grasp spaces (graspviz.plots.synergies): headless figures of lesson 03."""

import matplotlib
import numpy as np
import pytest

from graspviz import robots, synergies
from graspviz.synergies import GRASP_TYPES

matplotlib.use("Agg")


def test_plots_return_figures_headless():
    from matplotlib.figure import Figure

    from graspviz.plots import synergies as plots

    fig = plots.explained_variance(hand="humanlike")
    assert isinstance(fig, Figure) and len(fig.axes[0].lines) >= len(GRASP_TYPES)
    d = synergies.default_demonstrations("tripod")
    space = synergies.grasp_space("tripod", "allegro")
    s, g, _ = plots.normalised_latent(d, space)
    valid = ~np.isnan(g[:, 0, 0])
    assert valid.all() and np.allclose(g[:, 0, 0], 0) and np.allclose(g[:, -1, 0], 1)
    mean = np.nanmean(g[:, :, 0], axis=0)
    assert np.all(np.diff(mean) > -1e-9)  # sigmoid: monotone on average (Fig. 5)
    fig = plots.latent_trajectories(d, space)
    assert isinstance(fig, Figure) and len(fig.axes) == 3
    fig = plots.synergy_grid(space, robots.load_hand("allegro"), n=3)
    assert isinstance(fig, Figure) and len(fig.axes) == 9
    fig.canvas.draw()
    with pytest.raises(ValueError, match="does not match the space's joints"):
        plots.synergy_grid(space, robots.load_hand("humanlike"))


def test_lesson_03_analysis_figures_are_drawn_headless():
    from matplotlib.figure import Figure

    from graspviz.plots import synergies as plots

    multi = synergies.default_demonstrations("multi")
    fig = plots.subject_variance(demos=multi)
    assert isinstance(fig, Figure) and len(fig.axes[0].lines) >= 9 + 2  # subjects, mean, Table 2
    fig = plots.reconstruction_error(multi, max_components=8)
    assert len(fig.axes[0].lines[0].get_xdata()) == 8
    shares = synergies.size_variance_shares(multi)
    fig = plots.size_variance(shares)
    assert [t.get_text() for t in fig.axes[0].get_xticklabels()] == list(shares)
    fig = plots.grasp_on_object(multi, 0)
    assert len(fig.axes[0].lines) == 5   # one chain per finger
    for f in (fig,):
        f.canvas.draw()
    with pytest.raises(ValueError, match="shares is empty"):
        plots.size_variance({})

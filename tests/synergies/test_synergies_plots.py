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

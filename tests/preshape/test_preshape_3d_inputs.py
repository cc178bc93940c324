"""Every argument of optimize_power_grasp_3d is used or refused, and its wrap check.

Issue 11, items 3 and 4: the planar solver used to drop ``alpha_max``, ``maxiter`` and the
rest when called with a hand; the 3-D solver had no wrap check and no radius bound (a 1 m
cylinder "converged", 1e300 gave an infinite objective), and ``alpha_max=nan`` gave NaN.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from graspviz import preshape as ps
from graspviz.objects import Box, Cylinder
from graspviz.robots import load_hand

CYL = Cylinder(radius=0.0255)


@pytest.fixture(scope="module")
def hand():
    return load_hand("humanlike")


@pytest.fixture(scope="module")
def default(hand):
    return ps.optimize_power_grasp_3d(hand, CYL)


def test_alpha_max_is_honoured_and_reported_as_a_bound(hand, default):
    res = ps.optimize_power_grasp_3d(hand, CYL, alpha_max=0.1)
    assert all(abs(m.alpha) == pytest.approx(0.1) for m in res.minima)
    assert res.on_bound and "alpha_max" in res.bound_reason
    assert res.objective > default.objective


def test_maxiter_is_honoured(hand):
    with pytest.warns(ps.PreshapeConvergenceWarning, match="did not converge"):
        res = ps.optimize_power_grasp_3d(hand, CYL, maxiter=3)
    assert not res.converged and "iterations" in res.message
    assert all(m.n_iterations <= 3 for m in res.minima)


def test_x0_runs_one_fminsearch_from_there(hand):
    start = [0.01, -0.4]
    res = ps.optimize_power_grasp_3d(hand, CYL, x0=start)
    assert len(res.minima) == 1
    np.testing.assert_allclose(np.sort(res.history.simplices[0], axis=0),
                               np.sort([start, [0.0105, -0.4], [0.01, -0.42]], axis=0))
    assert res.alpha < 0  # this start stays in the human diagonal's basin


def test_fix_alpha_is_honoured(hand):
    res = ps.optimize_power_grasp_3d(hand, CYL, fix_alpha=0.2)
    assert res.alpha == 0.2 and np.all(res.history.simplices[:, :, 1] == 0.2)


def test_include_thumb_adds_the_thumbs_joints_to_the_objective(hand, default):
    res = ps.optimize_power_grasp_3d(hand, CYL, include_thumb=True)
    assert res.include_thumb and not default.include_thumb
    thumb = res.wrap.finger_names.index("thumb")
    assert res.objective == pytest.approx(res.wrap.distances[:, :-1].sum(), abs=1e-12)
    rows = [k for k in range(len(default.wrap.finger_names)) if k != thumb]
    assert default.objective == pytest.approx(default.wrap.distances[rows, :-1].sum(),
                                              abs=1e-12)
    assert not res.wrap.penetrating[thumb]  # in the objective, the thumb is never cut


def test_method_is_honoured(hand, default):
    slow = ps.optimize_power_grasp_3d(hand, CYL, method="sampling", maxiter=40)
    assert slow.method == "sampling" and default.method == "auto"
    assert slow.objective == pytest.approx(default.objective, abs=2e-4)


@pytest.mark.parametrize("radius", [0.06, 0.5, 1.0])
def test_a_cylinder_the_hand_cannot_wrap_is_refused(hand, radius):
    largest = ps.largest_wrappable_radius_3d(hand)
    assert 0.03 < largest < radius
    with pytest.raises(ps.CannotWrapError) as info:
        ps.optimize_power_grasp_3d(hand, Cylinder(radius=radius))
    assert info.value.largest_radius == largest and info.value.radius == radius
    # unchecked, the result says which fingers do not reach round
    if radius == 0.06:
        res = ps.optimize_power_grasp_3d(hand, Cylinder(radius=radius), check_wrap=False)
        assert not res.wrap.wrapped and not res.wrapped[1:].all()


def test_the_3d_wrap_check_agrees_with_the_planar_one(hand):
    assert ps.largest_wrappable_radius_3d(hand) == pytest.approx(
        ps.largest_wrappable_radius(), abs=2e-4)
    assert ps.can_wrap_3d(hand, 0.05) and not ps.can_wrap_3d(hand, 0.055)


def test_a_huge_radius_is_a_clear_error_not_an_infinite_optimum(hand):
    # the cylinder itself refuses it (table-top sizes); the 3-D solver's own bound is (0, 1] m
    with pytest.raises(ValueError, match=r"radius must be .*\[0.0001, 1\] m.*got 1e\+300") as e:
        ps.optimize_power_grasp_3d(hand, Cylinder(radius=1e300))
    assert max(len(run) for run in re.findall(r"\d+", str(e.value))) < 10


@pytest.mark.parametrize("kwargs, name", [
    ({"alpha_max": float("nan")}, "alpha_max"),
    ({"alpha_max": -0.1}, "alpha_max"),
    ({"maxiter": 0}, "maxiter"),
    ({"maxiter": True}, "maxiter"),
    ({"x0": [0.0]}, "x0"),
    ({"x0": [float("inf"), 0.0]}, "x0"),
    ({"include_thumb": "yes"}, "include_thumb"),
    ({"method": "fast"}, "method"),
    ({"check_wrap": 1}, "check_wrap"),
    ({"fix_alpha": math.pi / 2}, "fix_alpha"),
    ({"fix_alpha": float("nan")}, "fix_alpha"),
])
def test_every_bad_argument_is_a_clear_error(hand, kwargs, name):
    with pytest.raises(ValueError, match=name):
        ps.optimize_power_grasp_3d(hand, CYL, **kwargs)


def test_a_bad_hand_or_object_is_a_clear_error(hand):
    with pytest.raises(ValueError, match="hand must be a graspviz.robots.Hand"):
        ps.optimize_power_grasp_3d("humanlike", CYL)
    with pytest.raises(ValueError, match="needs a cylinder, got a box"):
        ps.optimize_power_grasp_3d(hand, Box())
    with pytest.raises(ValueError, match="hand must be"):
        ps.wrap_hand_3d(None, CYL, 0.0, 0.0)
    with pytest.raises(ValueError, match="alpha"):
        ps.wrap_hand_3d(hand, CYL, 0.0, float("nan"))


def test_a_sampled_contact_is_not_mistaken_for_a_kink(hand, default):
    """Sampling makes Eq. 1 a staircase of about 1e-6 m; the kink test allows for it."""
    from graspviz.contact.chains import closing_chains
    from graspviz.preshape.placement3d import SAMPLING_NOISE, objective_function
    from graspviz.preshape.search import kink_reason

    chains = closing_chains(hand)
    rows = [k for k, f in enumerate(chains.names) if f != "thumb"]
    sampled = objective_function(hand, chains, rows, 0.0255, "sampling")
    exact = objective_function(hand, chains, rows, 0.0255, "auto")
    for m in default.minima:
        assert abs(sampled(m.x, m.alpha) - exact(m.x, m.alpha)) < SAMPLING_NOISE
        assert kink_reason(exact, m.x, m.alpha) == ""
        assert kink_reason(sampled, m.x, m.alpha, noise=SAMPLING_NOISE) == ""

"""Tests of graspviz.preshape.planar and .optimize: seed 000's planar model and its optimum.

Independent references: a dense grid over (x, alpha), hand-computed objective values, and a
3-D check of the wrap (no penetration) that does not use the module's 2-D geometry
(``wrap_geometry``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from wrap_geometry import check_no_penetration, finger_frame

from graspviz import preshape as ps

WRAPPABLE_RADII = [0.02, 0.0255, 0.035, 0.045]


# ---------------------------------------------------------------------------------------
# The Nelder-Mead history of the optimum
# ---------------------------------------------------------------------------------------


def test_history_keeps_every_simplex_with_its_values():
    res = ps.optimize_power_grasp(0.0255)
    h = res.history
    assert h.simplices.shape == (len(h.steps) + 1, 3, 2)
    assert h.values.shape == (len(h.steps) + 1, 3)
    assert set(h.steps) <= {"reflect", "expand", "contract outside", "contract inside", "shrink"}
    # initial simplex as fminsearch: x0 = (0, a0); 0.00025 for the zero x, 5 % for a0
    a0 = ps.DEFAULT_ALPHA0
    np.testing.assert_allclose(
        np.sort(h.simplices[0], axis=0), np.sort([[0, a0], [0.00025, a0], [0, 1.05 * a0]], axis=0)
    )
    # every stored value is the objective at its vertex; the best never gets worse
    rng = np.random.default_rng(0)
    for k in rng.choice(len(h.values), size=10, replace=False):
        for vertex, value in zip(h.simplices[k], h.values[k], strict=True):
            assert value == pytest.approx(ps.objective(vertex[0], vertex[1], 0.0255), abs=1e-15)
    assert np.all(np.diff(h.best_values) <= 0)
    assert h.best[-1] == pytest.approx([res.x, res.alpha])
    assert res.n_evaluations <= 400 and res.converged


# ---------------------------------------------------------------------------------------
# The optimum against a dense grid
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("radius", WRAPPABLE_RADII)
def test_optimum_is_within_half_a_percent_of_dense_grid_minimum(radius):
    xs = np.arange(-0.03, 0.0601, 0.001)  # 1 mm
    alphas = np.radians(np.arange(-45.0, 45.01, 1.0))  # 1 degree, the optimiser's range
    grid = ps.objective_grid(radius, None, xs, alphas)
    res = ps.optimize_power_grasp(radius)
    assert res.converged
    assert abs(res.alpha) <= ps.ALPHA_MAX + 1e-12
    assert res.objective <= 1.005 * grid.min()
    assert res.objective == pytest.approx(ps.objective(res.x, res.alpha, radius))


def test_objective_grid_layout_matches_pointwise_objective():
    xs = np.array([0.0, 0.01, 0.02])
    alphas = np.array([-0.3, 0.1])
    grid = ps.objective_grid(0.03, None, xs, alphas, inclination=0.2)
    assert grid.shape == (2, 3)
    for k, a in enumerate(alphas):
        for j, x in enumerate(xs):
            assert grid[k, j] == ps.objective(x, a, 0.03, inclination=0.2)


# ---------------------------------------------------------------------------------------
# The wrap at the optimum: no penetration, wrapped
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("printed", [False, True])
@pytest.mark.parametrize("radius", WRAPPABLE_RADII)
def test_optimum_never_penetrates_and_wraps_every_finger(radius, printed):
    params = ps.HandParams.table1(printed=printed)
    if radius > ps.largest_wrappable_radius(params):  # then it must say so, not wrap badly
        with pytest.raises(ps.CannotWrapError):
            ps.optimize_power_grasp(radius, params)
        return
    res = ps.optimize_power_grasp(radius, params)
    check_no_penetration(res.wrap, radius, params)
    assert not np.any(res.wrap.contact == ps.PENETRATING)
    # every finger wrapped: the distal joint within a few millimetres of its bound
    dip_gap = res.wrap.distances[:, 2] - res.wrap.bounds[:, 2]
    assert np.all(dip_gap <= 0.005)
    if not printed and radius <= 0.04:
        # near the largest radius the diagonal optimum may leave the index short of the
        # side (wrap.wrapped flags it); well inside the range every fingertip passes it
        assert res.wrap.wrapped
        assert np.all(res.wrap.sweep > math.pi / 2)
    assert res.joints.shape == (4, 4, 3) and res.joint_angles.shape == (4, 3)
    assert np.all(res.joint_angles >= 0) and np.all(res.joint_angles <= math.pi / 2 + 1e-12)


# ---------------------------------------------------------------------------------------
# Objective values computed by hand
# ---------------------------------------------------------------------------------------


def test_straight_open_hand_objective_matches_hand_computation():
    # joints that cannot flex: the fingers stay straight along the palm's line
    params = ps.HandParams(flexion_upper=np.zeros(3))
    radius = 0.03
    h0 = radius + 0.0125
    cum = np.array([0.0, 0.045, 0.070])  # MCP, PIP, DIP along the finger from the MCP
    for x in (-0.01, 0.02, 0.05):
        u = x + 0.075 - 0.095  # MCP overshoot past the axis, all MCPs at x = a0
        expected = 4 * np.sum(np.hypot(h0, u + cum))
        assert ps.objective(x, 0.0, radius, params) == pytest.approx(expected, rel=1e-12)
    # inclined axis: finger i's joints at x-offset u_i (Eq. 5) from where the axis crosses
    # its line; the in-palm distance to the axis is u_i cos(alpha)
    alpha = 0.3
    x = 0.02
    ys = params.mcp_positions[:, 1]
    u = x + 0.075 - 0.095 - ys * math.tan(alpha)
    expected = np.sum(np.hypot(h0, (u[:, None] + cum / 1.0) * math.cos(alpha)))
    # the straight finger runs along x, so the joint's offset along x is u_i + cum
    assert ps.objective(x, alpha, radius, params) == pytest.approx(expected, rel=1e-12)


# ---------------------------------------------------------------------------------------
# Inclined fingers (Eqs. 6-7)
# ---------------------------------------------------------------------------------------


def test_inclined_index_finger_wraps_without_penetration():
    params = ps.HandParams.table1()
    radius = 0.0255
    res = ps.optimize_power_grasp(radius, params, inclination=ps.FIGURE4_INCLINATION)
    assert res.converged
    np.testing.assert_allclose(res.inclination, [ps.FIGURE4_INCLINATION, 0, 0, 0])
    check_no_penetration(res.wrap, radius, params)
    # the index's joints lie in its own plane, turned 20 degrees towards the thumb
    u, n = finger_frame(ps.FIGURE4_INCLINATION)
    n_o = np.cross(n, u)
    rel = res.joints[0] - res.joints[0, 0]
    np.testing.assert_allclose(rel @ n_o, 0.0, atol=1e-12)
    # its links keep their lengths in 3-D
    np.testing.assert_allclose(
        np.linalg.norm(np.diff(res.joints[0], axis=0), axis=1), params.link_lengths, rtol=1e-12
    )
    # projections as Eq. 6 on the optimum: recompute from the angles
    c = math.cos(res.alpha - ps.FIGURE4_INCLINATION)
    phi_abs = np.cumsum(res.joint_angles[0])
    for k in range(3):
        length, phi = ps.project_link(params.link_lengths[k], phi_abs[k], c)
        assert res.wrap.link_projections[0, k] == pytest.approx(length)
        assert res.wrap.projected_angles[0, k] == pytest.approx(phi)


# ---------------------------------------------------------------------------------------
# Bad input and the optimiser's limits
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("radius", [0.0, -0.01, float("nan"), float("inf")])
def test_bad_radius_is_a_clear_error(radius):
    with pytest.raises(ValueError, match="radius"):
        ps.optimize_power_grasp(radius)
    with pytest.raises(ValueError, match="radius"):
        ps.objective(0.0, 0.0, radius)


def test_other_bad_inputs_are_clear_errors():
    with pytest.raises(ValueError, match="x0"):
        ps.optimize_power_grasp(0.0255, x0=[float("nan"), 0.0])
    with pytest.raises(ValueError, match="x and alpha"):
        ps.objective(float("inf"), 0.0, 0.0255)
    with pytest.raises(ValueError, match="inclination"):
        ps.objective(0.0, 0.0, 0.0255, inclination=[0.1, 0.2])
    with pytest.raises(ValueError, match="inclination"):
        ps.objective(0.0, 0.0, 0.0255, inclination=float("nan"))
    with pytest.raises(ValueError, match="link_thickness"):
        ps.HandParams(link_thickness=np.array([0.01, -0.001, 0.007]))
    with pytest.raises(ValueError, match="link_lengths"):
        ps.HandParams(link_lengths=np.array([0.045, np.nan, 0.023]))


def test_optimiser_that_does_not_converge_is_flagged():
    with pytest.warns(ps.PreshapeConvergenceWarning):
        res = ps.optimize_power_grasp(0.0255, maxiter=5)
    assert not res.converged
    assert "iterations" in res.message


def test_fixed_alpha_optimises_x_only():
    res = ps.optimize_power_grasp(0.0255, fix_alpha=0.0)
    assert res.alpha == 0.0
    assert np.all(res.history.simplices[:, :, 1] == 0.0)
    xs = np.arange(-0.02, 0.06, 0.0002)
    line = ps.objective_grid(0.0255, None, xs, [0.0])[0]
    assert res.objective <= line.min() + 1e-6



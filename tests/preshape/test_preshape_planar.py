"""Tests of graspviz.preshape.planar and .optimize: seed 000's planar model and its optimum.

Independent references: hand-computed objective values, a 3-D check of the wrap (no
penetration) that does not use the module's 2-D geometry (``wrap_geometry``), the sweep of
each finger recomputed from its 3-D joints, and translation invariance. The optimum against
a fine grid is ``test_preshape_minima``; the two readings ``test_preshape_models``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from wrap_geometry import check_no_penetration, finger_frame

from graspviz import preshape as ps

WRAPPABLE_RADII = [0.02, 0.0255, 0.035, 0.045]


# ---------------------------------------------------------------------------------------
# The Nelder-Mead history of each minimum
# ---------------------------------------------------------------------------------------


def test_history_keeps_every_simplex_with_its_values():
    res = ps.optimize_power_grasp(0.0255)
    assert res.n_evaluations >= sum(m.n_evaluations for m in res.minima)
    for m in res.minima:
        h = m.history
        assert h.simplices.shape == (len(h.steps) + 1, 3, 2)
        assert h.values.shape == (len(h.steps) + 1, 3)
        assert set(h.steps) <= {"reflect", "expand", "contract outside", "contract inside",
                                "shrink", "restart"}
        # each stored value is the objective at its vertex; past alpha = 0 the run is kept
        # in its half by a linear penalty of ALPHA_PENALTY m/rad
        sign = np.sign(m.alpha)
        rng = np.random.default_rng(0)
        for k in rng.choice(len(h.values), size=10, replace=False):
            for (x, a), value in zip(h.simplices[k], h.values[k], strict=True):
                inside = a if a * sign >= 0 else 0.0
                expected = ps.objective(x, inside, 0.0255) + ps.ALPHA_PENALTY * abs(a - inside)
                assert value == pytest.approx(expected, abs=1e-15)
        assert np.all(np.diff(h.best_values) <= 0)
        assert h.best[-1] == pytest.approx([m.x, m.alpha])
        assert m.converged and m.n_evaluations <= 3 * 400


def test_fixed_alpha_optimises_x_only():
    res = ps.optimize_power_grasp(0.0255, fix_alpha=0.0)
    assert res.alpha == 0.0 and len(res.minima) == 1
    assert np.all(res.history.simplices[:, :, 1] == 0.0)
    xs = np.arange(-0.02, 0.06, 0.0002)
    line = ps.objective_grid(0.0255, None, xs, [0.0])[0]
    assert res.objective <= line.min() + 1e-6


def test_optimiser_that_does_not_converge_is_flagged():
    with pytest.warns(ps.PreshapeConvergenceWarning):
        res = ps.optimize_power_grasp(0.0255, maxiter=5)
    assert not res.converged
    assert "iterations" in res.message
    assert all(m.n_iterations <= 5 for m in res.minima)


def test_object_position_moves_the_optimum_with_the_object():
    """The grasp is the same relative to the object: x shifts with the object's x, the
    joints with the whole object (an argument that is used, not dropped)."""
    base = ps.optimize_power_grasp(0.0255)
    shift = np.array([0.01, -0.02, 0.03])
    moved = ps.optimize_power_grasp(0.0255, object_position=np.add(ps.PAPER_OBJECT_POSITION,
                                                                   shift))
    assert moved.x == pytest.approx(base.x + shift[0], abs=2e-4)
    assert moved.alpha == pytest.approx(base.alpha, abs=2e-3)
    assert moved.objective == pytest.approx(base.objective, abs=1e-6)
    np.testing.assert_allclose(moved.joints - moved.cmc, base.joints - base.cmc, atol=5e-4)
    assert moved.cmc[1:] == pytest.approx(base.cmc[1:] + shift[1:])
    # the animation frames use the result's own object position
    np.testing.assert_allclose(moved.wraps_at(len(moved.history.steps)).joints, moved.joints,
                               atol=1e-12)


# ---------------------------------------------------------------------------------------
# The wrap at the optimum: no penetration, and which fingers wrap
# ---------------------------------------------------------------------------------------


def _sweep_from_3d(wrap: ps.Wrap, i: int) -> float:
    """Angle of finger i's tip around the axis from the palm's contact line, from its 3-D
    joints (exact reading), in (-pi/2, 3pi/2)."""
    e = wrap.axis_direction
    palmar = np.array([0.0, 0.0, 1.0])  # paper frame: the axis is palmar of the palm
    along = np.cross(palmar, e)  # in the palm, perpendicular to the axis
    if along @ np.array([1.0, 0.0, 0.0]) < 0:
        along = -along
    d = wrap.joints[i, 3] - wrap.axis_point
    angle = math.atan2(d @ along, -(d @ palmar))
    return angle if angle > -math.pi / 2 else angle + 2 * math.pi


@pytest.mark.parametrize("printed", [False, True])
@pytest.mark.parametrize("radius", WRAPPABLE_RADII)
def test_minima_never_penetrate_and_say_which_fingers_wrap(radius, printed):
    params = ps.HandParams.table1(printed=printed)
    if radius > ps.largest_wrappable_radius(params):  # then it must say so, not wrap badly
        with pytest.raises(ps.CannotWrapError):
            ps.optimize_power_grasp(radius, params)
        return
    res = ps.optimize_power_grasp(radius, params)
    for m in res.minima:
        check_no_penetration(m.wrap, radius, params)
        assert not np.any(m.wrap.contact == ps.PENETRATING)
        assert m.wrapped.shape == (4,) and m.wrapped.dtype == bool
        np.testing.assert_array_equal(m.wrapped, m.wrap.finger_wrapped)
        for i in range(4):
            sweep = _sweep_from_3d(m.wrap, i)
            assert m.wrap.sweep[i] == pytest.approx(sweep, abs=1e-9)
            assert m.wrapped[i] == (sweep > math.pi / 2)
        assert m.joints.shape == (4, 4, 3) and m.joint_angles.shape == (4, 3)
        assert np.all(m.joint_angles >= 0) and np.all(m.joint_angles <= math.pi / 2 + 1e-12)


def test_which_fingers_do_not_wrap_at_the_issues_cases():
    """The printed t3 = 25 mm at Table 1's cylinder; 20 mm, where both minima leave one
    finger short of the side; 25.5 mm with 7 mm, where every finger wraps."""
    printed = ps.optimize_power_grasp(0.0255, ps.HandParams.table1(printed=True))
    assert not all(m.wrapped.all() for m in printed.minima)
    for m in ps.optimize_power_grasp(0.0255).minima:
        assert m.wrapped.all() and m.wrap.wrapped
    small = ps.optimize_power_grasp(0.02).minima
    assert [list(m.wrapped) for m in small] == [[True, True, True, False],
                                                [False, True, True, True]]
    assert not any(m.wrap.wrapped for m in small)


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
    expected = np.sum(np.hypot(h0, (u[:, None] + cum) * math.cos(alpha)))
    assert ps.objective(x, alpha, radius, params) == pytest.approx(expected, rel=1e-12)


def test_objective_grid_layout_matches_pointwise_objective():
    xs = np.array([0.0, 0.01, 0.02])
    alphas = np.array([-0.3, 0.1])
    for model in ps.MODELS:
        grid = ps.objective_grid(0.03, None, xs, alphas, inclination=0.2, model=model,
                                 mcp_inclination=-0.1)
        assert grid.shape == (2, 3)
        for k, a in enumerate(alphas):
            for j, x in enumerate(xs):
                assert grid[k, j] == ps.objective(x, a, 0.03, inclination=0.2, model=model,
                                                  mcp_inclination=-0.1)
                w = ps.wrap_hand(x, a, 0.03, inclination=0.2, model=model,
                                 mcp_inclination=-0.1)
                assert grid[k, j] == pytest.approx(w.distances[:, :3].sum(), abs=1e-15)


# ---------------------------------------------------------------------------------------
# Inclined fingers (Eqs. 6-7)
# ---------------------------------------------------------------------------------------


def test_inclined_index_finger_wraps_without_penetration():
    params = ps.HandParams.table1()
    radius = 0.0255
    res = ps.optimize_power_grasp(radius, params, inclination=ps.FIGURE4_INCLINATION)
    assert res.converged
    np.testing.assert_allclose(res.inclination, [ps.FIGURE4_INCLINATION, 0, 0, 0])
    for m in res.minima:
        check_no_penetration(m.wrap, radius, params)
        # the index's joints lie in its own plane, turned by its inclination
        u, n = finger_frame(ps.FIGURE4_INCLINATION)
        n_o = np.cross(n, u)
        rel = m.joints[0] - m.joints[0, 0]
        np.testing.assert_allclose(rel @ n_o, 0.0, atol=1e-12)
        # its links keep their lengths in 3-D
        np.testing.assert_allclose(np.linalg.norm(np.diff(m.joints[0], axis=0), axis=1),
                                   params.link_lengths, rtol=1e-12)
        # projections as Eq. 6 on the optimum: recompute from the angles
        c = math.cos(m.alpha - ps.FIGURE4_INCLINATION)
        phi_abs = np.cumsum(m.joint_angles[0])
        for k in range(3):
            length, phi = ps.project_link(params.link_lengths[k], phi_abs[k], c)
            assert m.wrap.link_projections[0, k] == pytest.approx(length)
            assert m.wrap.projected_angles[0, k] == pytest.approx(phi)


def test_mcp_inclination_turns_the_metacarpal_about_the_cmc():
    """The paper's "MCP joints inclined with respect to the CMC": the index's MCP moves on
    the circle of its CMC-MCP length and its finger turns with it."""
    beta = math.radians(20.0)
    for model in ps.MODELS:
        plain = ps.wrap_hand(0.02, -0.3, 0.03, model=model)
        turned = ps.wrap_hand(0.02, -0.3, 0.03, mcp_inclination=beta, model=model)
        r0 = plain.joints[0, 0] - plain.cmc
        r1 = turned.joints[0, 0] - turned.cmc
        assert np.linalg.norm(r1) == pytest.approx(np.linalg.norm(r0), abs=1e-15)
        assert math.atan2(-r1[1], r1[0]) - math.atan2(-r0[1], r0[0]) == pytest.approx(beta)
        u, n = finger_frame(beta)  # the finger points along the turned metacarpal
        rel = turned.joints[0] - turned.joints[0, 0]
        np.testing.assert_allclose(rel @ np.cross(n, u), 0.0, atol=1e-12)
        np.testing.assert_array_equal(turned.joints[1:], plain.joints[1:])  # others unmoved
    # and it enters the optimum
    res = ps.optimize_power_grasp(0.0255, mcp_inclination=ps.FIGURE4_MCP_INCLINATION)
    np.testing.assert_allclose(res.mcp_inclination, [ps.FIGURE4_MCP_INCLINATION, 0, 0, 0])
    assert res.objective != ps.optimize_power_grasp(0.0255).objective


@pytest.mark.parametrize("degrees", [70.0, 75.0, 79.9, -75.0])
def test_every_documented_inclination_below_80_degrees_works(degrees):
    """Inclinations of 70-79.9 degrees used to fail with a confusing alpha message."""
    res = ps.optimize_power_grasp(0.0255, inclination=math.radians(degrees))
    assert math.isfinite(res.objective) and res.minima
    for m in res.minima:
        assert abs(m.alpha - math.radians(degrees)) < math.pi / 2  # the index crosses the axis
        assert math.isfinite(m.objective)
    with pytest.raises(ValueError, match=r"inclination .*< 80 deg.*got \[80"):
        ps.optimize_power_grasp(0.0255, inclination=math.radians(80.0))


# ---------------------------------------------------------------------------------------
# Bad input
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("radius", [0.0, -0.01, float("nan"), float("inf"), 1e300, True, "1"])
def test_bad_radius_is_a_clear_error(radius):
    with pytest.raises(ValueError, match="radius"):
        ps.optimize_power_grasp(radius)
    with pytest.raises(ValueError, match="radius"):
        ps.objective(0.0, 0.0, radius)


def test_other_bad_inputs_are_clear_errors():
    cases = [
        ({"x0": [float("nan"), 0.0]}, "x0"),
        ({"x0": [0.0]}, "x0"),
        ({"alpha_max": float("nan")}, "alpha_max"),
        ({"alpha_max": 0.0}, "alpha_max"),
        ({"alpha_max": math.pi / 2}, "alpha_max"),
        ({"fix_alpha": float("inf")}, "fix_alpha"),
        ({"fix_alpha": math.pi / 2}, "fix_alpha"),
        ({"maxiter": 0}, "maxiter"),
        ({"maxiter": 2.5}, "maxiter"),
        ({"check_wrap": "no"}, "check_wrap"),
        ({"model": "literal"}, "model"),
        ({"object_position": (0.1, 0.0)}, "object_position"),
        ({"mcp_inclination": [0.1, 0.2]}, "mcp_inclination"),
        ({"inclination": True}, "inclination"),
    ]
    for kwargs, name in cases:
        with pytest.raises(ValueError, match=name):
            ps.optimize_power_grasp(0.0255, **kwargs)
    with pytest.raises(ValueError, match="x must be"):
        ps.objective(float("inf"), 0.0, 0.0255)
    with pytest.raises(ValueError, match="inclination"):
        ps.objective(0.0, 0.0, 0.0255, inclination=[0.1, 0.2])
    with pytest.raises(ValueError, match="inclination"):
        ps.objective(0.0, 0.0, 0.0255, inclination=float("nan"))
    with pytest.raises(ValueError, match="link_thickness"):
        ps.HandParams(link_thickness=np.array([0.01, -0.001, 0.007]))
    with pytest.raises(ValueError, match="link_lengths"):
        ps.HandParams(link_lengths=np.array([0.045, np.nan, 0.023]))
    with pytest.raises(TypeError, match="HandParams"):
        ps.optimize_power_grasp(0.0255, params={"palm_length": 0.075})
    with pytest.raises(ValueError, match="every finger must cross the axis"):
        ps.wrap_hand(0.0, math.pi / 2 - 1e-12, 0.0255)


def test_an_axis_along_the_fingers_is_an_infinite_objective_not_an_error():
    assert ps.objective(0.0, math.pi / 2, 0.0255) == math.inf
    assert ps.objective(0.0, math.pi / 2, 0.0255, model="paper") > 1.0  # tan(90°) is huge

"""Tests of graspviz.preshape: seed 000's planar power-grasp preshaping model.

Independent references: a dense grid over (x, alpha), hand-computed objective values, and
a brute-force 3-D check of the wrap (no penetration, and no earlier contact) that does not
use the module's 2-D geometry. Nelder-Mead itself is tested in tests/optim.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from graspviz import preshape as ps

ROOT = Path(__file__).resolve().parents[1]
WRAPPABLE_RADII = [0.02, 0.0255, 0.035, 0.045]


# ---------------------------------------------------------------------------------------
# Independent 3-D geometry helpers (numpy, no use of the module's projected plane)
# ---------------------------------------------------------------------------------------


def axis_distance(points: np.ndarray, wrap: ps.Wrap) -> np.ndarray:
    """Distance of points (..., 3) to the object's axis line, m."""
    d = points - wrap.axis_point
    e = wrap.axis_direction / np.linalg.norm(wrap.axis_direction)
    return np.linalg.norm(d - (d @ e)[..., None] * e, axis=-1)


def finger_frame(inclination: float) -> tuple[np.ndarray, np.ndarray]:
    """Finger direction in the palm (paper frame) and palmar direction."""
    return np.array([math.cos(inclination), -math.sin(inclination), 0.0]), np.array([0, 0, 1.0])


def straight_rest(mcp, u, n, lengths, start_angles_sum, joint_index, joints, theta):
    """Joint positions of one finger when joint ``joint_index`` is at ``theta`` and the rest
    of the finger is straight (brute force, 3-D)."""
    pts = [joints[k] for k in range(joint_index + 1)]
    phi = start_angles_sum + theta
    p = joints[joint_index].copy()
    for k in range(joint_index, 3):
        p = p + lengths[k] * (math.cos(phi) * u + math.sin(phi) * n)
        pts.append(p)
    return np.array(pts)


def link_min_distances(pts: np.ndarray, wrap: ps.Wrap, n_samples: int = 400) -> np.ndarray:
    """Minimum axis distance along each of the three links (polyline pts (4, 3)), m."""
    t = np.linspace(0.0, 1.0, n_samples)[:, None]
    return np.array(
        [axis_distance(pts[k] + t * (pts[k + 1] - pts[k]), wrap).min() for k in range(3)]
    )


def link_bounds(radius: float, params: ps.HandParams) -> np.ndarray:
    return radius + 0.5 * params.link_thickness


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
# The wrap: no penetration, wrapped, first contact
# ---------------------------------------------------------------------------------------


def check_no_penetration(wrap: ps.Wrap, radius: float, params: ps.HandParams):
    d = axis_distance(wrap.joints, wrap)  # (4, 4), independent of wrap.distances
    np.testing.assert_allclose(d, wrap.distances, atol=1e-12)
    assert np.all(d >= wrap.bounds - 1e-6)
    for i in range(4):
        gaps = link_min_distances(wrap.joints[i], wrap) - link_bounds(radius, params)
        assert np.all(gaps >= -1e-6)
    # the palm lies on the cylinder: its centre plane (CMC, MCPs) is r + t0/2 from the axis
    h0 = radius + 0.5 * params.palm_thickness
    assert wrap.axis_point[2] - wrap.cmc[2] == pytest.approx(h0)
    np.testing.assert_allclose(wrap.joints[:, 0, 2], wrap.cmc[2])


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


def test_wrap_is_the_first_contact_by_brute_force():
    """For random placements, each joint stops at the first touch of the straight rest of
    the finger (3-D brute force over the flexion angle), or at its limit."""
    rng = np.random.default_rng(12345)
    params = ps.HandParams.table1()
    lengths = params.link_lengths
    for _ in range(12):
        radius = rng.uniform(0.015, 0.045)
        x = rng.uniform(-0.01, 0.04)
        alpha = rng.uniform(-0.7, 0.7)
        incl = rng.uniform(-0.35, 0.35, size=4)
        wrap = ps.wrap_hand(x, alpha, radius, params, incl)
        check_no_penetration(wrap, radius, params)
        bounds = link_bounds(radius, params)
        for i in range(4):
            u, n = finger_frame(incl[i])
            joints = wrap.joints[i]
            phi_before = 0.0
            for j in range(3):
                theta_j = wrap.joint_angles[i, j]
                # before theta_j, the straight rest of the finger never touched
                for theta in np.linspace(0.0, theta_j, 40)[:-1]:
                    pts = straight_rest(joints[0], u, n, lengths, phi_before, j, joints, theta)
                    gap = link_min_distances(pts, wrap, 200)[j:] - bounds[j:]
                    assert np.all(gap > -1e-9), (i, j, theta, theta_j, gap)
                if wrap.contact[i, j] == ps.CONTACT and theta_j + 2e-3 <= math.pi / 2:
                    # a little further and some piece would penetrate
                    pts = straight_rest(
                        joints[0], u, n, lengths, phi_before, j, joints, theta_j + 2e-3
                    )
                    gap = link_min_distances(pts, wrap, 2000)[j:] - bounds[j:]
                    assert gap.min() < 0.0, (i, j, gap)
                elif wrap.contact[i, j] == ps.LIMIT:
                    assert theta_j == pytest.approx(math.pi / 2)
                phi_before += theta_j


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


def test_tight_wrap_objective_matches_hand_computation():
    # MCP right over the axis (x = 0.095 - 0.075), fingers perpendicular to the axis: the
    # proximal link is tangent to the circle r + t1/2, then the medial to r + t2/2.
    params = ps.HandParams.table1()
    r = 0.0255
    h0, r1, r2 = r + 0.0125, r + 0.005, r + 0.00375
    a1, a2 = 0.045, 0.025
    s1 = math.sqrt(h0**2 - r1**2)  # tangent length from the MCP
    d_pip = math.hypot(r1, a1 - s1)
    s2 = math.sqrt(d_pip**2 - r2**2)
    assert s1 < a1 and s2 < a2  # both tangent points lie on their links
    d_dip = math.hypot(r2, a2 - s2)
    expected = 4 * (h0 + d_pip + d_dip)
    assert ps.objective(0.02, 0.0, r, params) == pytest.approx(expected, rel=1e-12)
    wrap = ps.wrap_hand(0.02, 0.0, r, params)
    theta_mcp = math.acos(r1 / h0)  # the tangent from the MCP
    np.testing.assert_allclose(wrap.joint_angles[:, 0], theta_mcp, rtol=1e-12)
    # the PIP turns from the proximal direction (at acos(b / d_pip) from the PIP's position
    # vector, b = a1 - s1 past the tangent point) to the tangent of r2, which makes
    # pi - asin(r2 / d_pip) with it
    b = a1 - s1
    theta_pip = math.pi - math.asin(r2 / d_pip) - math.acos(b / d_pip)
    np.testing.assert_allclose(wrap.joint_angles[:, 1], theta_pip, rtol=1e-10)
    np.testing.assert_allclose(wrap.distances[:, :3], [[h0, d_pip, d_dip]] * 4, rtol=1e-12)


# ---------------------------------------------------------------------------------------
# Inclined fingers (Eqs. 6-7)
# ---------------------------------------------------------------------------------------


def test_link_projection_and_angle_mapping_round_trip():
    rng = np.random.default_rng(7)
    for _ in range(200):
        alpha = rng.uniform(-1.0, 1.0)
        gamma = rng.uniform(-0.5, 0.5)
        phi_o = rng.uniform(-1.5, 3.0)
        a = rng.uniform(0.01, 0.05)
        c = math.cos(alpha - gamma)
        # independent 3-D projection along the axis
        u, n = finger_frame(gamma)
        e = np.array([math.sin(alpha), math.cos(alpha), 0.0])
        link = a * (math.cos(phi_o) * u + math.sin(phi_o) * n)
        perp = link - (link @ e) * e
        n_in_plane = np.array([math.cos(alpha), -math.sin(alpha), 0.0])  # e's normal in palm
        l_ref = np.linalg.norm(perp)
        phi_ref = math.atan2(perp @ n, perp @ n_in_plane)
        length, phi = ps.project_link(a, phi_o, c)
        assert length == pytest.approx(l_ref, rel=1e-12)
        assert phi == pytest.approx(phi_ref, abs=1e-12)
        # Eq. 7 back: tan(phi_o) = c tan(phi)
        back = ps.unproject_angle(phi, c)
        assert math.remainder(back - phi_o, 2 * math.pi) == pytest.approx(0.0, abs=1e-12)
    # a link lying flat projects to a * (n_p . n_o), the paper's Eq. 6 projection
    assert ps.project_link(0.045, 0.0, math.cos(0.35))[0] == pytest.approx(0.045 * math.cos(0.35))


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
# Parameters and bad input
# ---------------------------------------------------------------------------------------


def test_table1_values_and_the_printed_distal_thickness():
    p = ps.HandParams.table1()
    assert p.palm_length == 0.075 and p.palm_thickness == 0.025
    np.testing.assert_array_equal(p.link_lengths, [0.045, 0.025, 0.023])
    np.testing.assert_array_equal(p.link_thickness, [0.010, 0.0075, 0.007])
    printed = ps.HandParams.table1(printed=True)
    assert printed.link_thickness[2] == 0.025
    assert p.with_distal_thickness(0.009).link_thickness[2] == 0.009
    # the same hand as robots/humanlike_hand.json (y flips: paper frame y is ulnar)
    table = json.loads((ROOT / "robots" / "humanlike_hand.json").read_text())
    for i, name in enumerate(ps.FINGER_NAMES):
        finger = table["fingers"][name]
        np.testing.assert_allclose(p.link_lengths, finger["lengths"])
        np.testing.assert_allclose(p.link_thickness, finger["thickness"])
        np.testing.assert_allclose(p.mcp_positions[i], [finger["mcp"][0], -finger["mcp"][1]])
    assert table["palm_thickness"] == p.palm_thickness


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


def test_too_large_cylinder_reports_largest_wrappable_radius():
    largest = ps.largest_wrappable_radius()
    assert 0.03 < largest < 0.1
    assert ps.can_wrap(largest - 1e-4) and not ps.can_wrap(largest + 1e-4)
    with pytest.raises(ps.CannotWrapError) as info:
        ps.optimize_power_grasp(largest + 0.005)
    assert isinstance(info.value, ValueError)
    assert info.value.largest_radius == largest
    assert f"{largest * 1e3:.2f} mm" in str(info.value)
    # just past the limit the fingertips no longer pass the cylinder's side
    res = ps.optimize_power_grasp(largest + 0.005, fix_alpha=0.0, check_wrap=False)
    assert not res.wrap.wrapped and np.any(res.wrap.sweep <= math.pi / 2)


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


def test_largest_wrappable_radius_does_not_depend_on_earlier_calls():
    """The cache is keyed by the bracket too: a call with another bracket first (here one
    whose top the hand wraps, so its answer is that top) must not change later answers."""
    params = ps.HandParams.table1().with_distal_thickness(0.0071)  # a key no other test uses
    assert ps.largest_wrappable_radius(params, hi=0.03) == 0.03
    largest = ps.largest_wrappable_radius(params)
    assert 0.03 < largest < 0.1
    assert ps.can_wrap(largest - 1e-4, params) and not ps.can_wrap(largest + 1e-4, params)
    # the smallest radius of the bracket is wrapped, down to a few millimetres
    assert all(ps.can_wrap(r, params) for r in (0.003, 0.005, 0.01, 0.015, 0.02))

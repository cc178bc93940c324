"""Tests of graspviz.preshape.contact: the planar contact geometry (Eqs. 2-4 and 6-7).

Independent references: a 3-D projection of a link along the axis, tangent and
law-of-cosines contacts computed by hand, and a brute-force 3-D search over each joint's
flexion (``wrap_geometry``) that does not use the module's projected plane.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from wrap_geometry import (
    check_no_penetration,
    finger_frame,
    link_bounds,
    link_min_distances,
    straight_rest,
)

from graspviz import preshape as ps

# ---------------------------------------------------------------------------------------
# The wrap: first contact
# ---------------------------------------------------------------------------------------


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
# A tight wrap computed by hand
# ---------------------------------------------------------------------------------------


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



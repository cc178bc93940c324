"""Tests of graspviz.preshape.models: the exact and the paper reading of seed 000's Eqs. 2-5.

Independent references: Table 1's a0 and the hand file's MCPs, hand-computed objective
values of straight fingers in each reading, a 2-D check that no link of the paper reading
comes within ``r + t_j`` of the axis, a least-squares fit of Eq. 5's offsets, and the sign
claims of Figure 4 recomputed from the fingers' sweeps.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from graspviz import preshape as ps
from graspviz.preshape.models import mcp_layout

A0 = 0.075  # Table 1


def test_the_paper_reading_puts_every_mcp_at_a0_from_the_cmc():
    params = ps.HandParams.table1()
    exact = mcp_layout(params, "exact", np.zeros(4))
    paper = mcp_layout(params, "paper", np.zeros(4))
    # the hand file: every MCP at x = a0, so the CMC-MCP links are not a0 long
    np.testing.assert_allclose(np.linalg.norm(exact, axis=1) * 1e3, [79.1, 75.0, 77.6, 84.1],
                               atol=0.05)
    np.testing.assert_allclose(np.linalg.norm(paper, axis=1), A0, rtol=1e-12)
    np.testing.assert_array_equal(paper[:, 1], exact[:, 1])  # same lateral positions


def test_straight_fingers_give_each_readings_printed_terms():
    """Joints that cannot flex: every distance follows from the placement by hand."""
    params = ps.HandParams(flexion_upper=np.zeros(3))
    radius, x = 0.03, 0.02
    cum = np.array([0.0, 0.045, 0.070])  # MCP, PIP, DIP along the finger from its MCP
    y = params.mcp_positions[:, 1]
    xm = np.sqrt(A0**2 - y**2)  # the paper's MCPs, a0 from the CMC
    for alpha in (0.0, 0.3, -0.5):
        t = math.tan(alpha)
        # Eq. 5 as printed, relative to the little finger; Eq. 2's r + t0
        u4 = x + xm[3] - 0.095 - y[3] * t
        u = u4 + (xm[3] - xm) + (y[3] - y) * t
        h0 = radius + 0.025
        expected = np.sum(np.hypot(h0, u[:, None] + cum))
        assert ps.objective(x, alpha, radius, params, model="paper") == pytest.approx(
            expected, rel=1e-12)
        # exact: MCPs at x = a0, palm centre r + t0/2, true distances (times cos alpha)
        u = x + A0 - 0.095 - y * t
        expected = np.sum(np.hypot(radius + 0.0125, (u[:, None] + cum) * math.cos(alpha)))
        assert ps.objective(x, alpha, radius, params) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("radius", [0.015, 0.0255, 0.04])
def test_no_link_of_the_paper_reading_comes_within_r_plus_t(radius):
    """The paper reading's wrap in its own plane (``wrap.section``): every link's centre
    segment stays at least r + t_j from the axis, and a touching link reaches it."""
    params = ps.HandParams.table1()
    res = ps.optimize_power_grasp(radius, model="paper")
    t = np.linspace(0.0, 1.0, 2001)[:, None]
    for m in res.minima:
        sec = m.wrap.section
        for i in range(4):
            for j in range(3):
                seg = sec[i, j] + t * (sec[i, j + 1] - sec[i, j])
                gap = np.linalg.norm(seg, axis=1).min() - (radius + params.link_thickness[j])
                assert gap > -1e-9
                if m.wrap.contact[i, j] == ps.CONTACT:
                    assert gap < 1e-6
        # the MCPs on the palm's centre plane, r + t0 below the axis
        np.testing.assert_allclose(sec[:, 0, 1], -(radius + params.palm_thickness))
        np.testing.assert_allclose(np.linalg.norm(sec, axis=2), m.wrap.distances, atol=1e-15)


def test_the_paper_reading_optimum_is_where_eq5_lines_the_fingers_up():
    """In the paper reading alpha only shifts the fingers (Eq. 5), so the best alpha makes
    their offsets as equal as possible: a least-squares fit of Eq. 5 gives 5.1 degrees,
    at every radius, with no mirror basin."""
    mcp = mcp_layout(ps.HandParams.table1(), "paper", np.zeros(4))
    a = mcp[3, 0] - mcp[:, 0]  # (X4 - Xi)
    b = mcp[3, 1] - mcp[:, 1]  # (Y4 - Yi)
    tan_fit = -np.cov(a, b, bias=True)[0, 1] / np.var(b)
    for radius in (0.015, 0.0255, 0.04):
        res = ps.optimize_power_grasp(radius, model="paper")
        assert math.degrees(res.alpha) == pytest.approx(math.degrees(math.atan(tan_fit)),
                                                        abs=0.1)
        assert math.degrees(res.alpha) == pytest.approx(5.1, abs=0.1)
        assert all(m.alpha > -math.radians(0.5) for m in res.minima)  # nothing diagonal
        assert res.wrapped.all() and res.grasp.startswith("nearly transverse")


def test_the_two_readings_differ_as_the_lesson_says():
    exact = ps.optimize_power_grasp(0.0255)
    paper = ps.optimize_power_grasp(0.0255, model="paper")
    assert len(exact.minima) == 2 and abs(math.degrees(exact.alpha)) > 30
    assert len(paper.minima) == 1 and abs(math.degrees(paper.alpha)) < 6
    assert paper.objective > exact.objective  # full thicknesses keep every joint further out
    # and wrap less: the largest wrappable radius is smaller
    assert ps.largest_wrappable_radius(model="paper") < ps.largest_wrappable_radius() - 0.005


# ---------------------------------------------------------------------------------------
# Figure 4: the sign of the 20 degrees, at the MCP and at the CMC
# ---------------------------------------------------------------------------------------


def test_figure4_sign_is_the_one_at_which_every_finger_wraps():
    g = math.radians(20.0)
    assert ps.FIGURE4_INCLINATION == -g and ps.FIGURE4_MCP_INCLINATION == g
    plus = ps.optimize_power_grasp(0.0255, inclination=g)
    minus = ps.optimize_power_grasp(0.0255, inclination=-g)
    # +20 degrees at the MCP: the optimum's index sweeps 79 degrees, short of the side
    assert not plus.wrapped[0] and plus.wrapped[1:].all()
    assert math.degrees(plus.wrap.sweep[0]) == pytest.approx(79.3, abs=0.5)
    assert plus.x == pytest.approx(0.0145, abs=2e-4)
    assert math.degrees(plus.alpha) == pytest.approx(-34.5, abs=0.1)
    # -20 degrees: every finger wraps
    assert minus.wrapped.all()
    assert minus.x == pytest.approx(0.0237, abs=2e-4)
    assert math.degrees(minus.alpha) == pytest.approx(31.9, abs=0.1)
    # at the CMC (the metacarpal turned) the signs swap
    assert ps.optimize_power_grasp(0.0255, mcp_inclination=g).wrapped.all()
    assert not ps.optimize_power_grasp(0.0255, mcp_inclination=-g).wrapped.all()


def test_in_the_paper_reading_the_sign_of_a_finger_inclination_does_not_matter():
    plus = ps.optimize_power_grasp(0.0255, inclination=-ps.FIGURE4_INCLINATION, model="paper")
    minus = ps.optimize_power_grasp(0.0255, inclination=ps.FIGURE4_INCLINATION, model="paper")
    assert plus.objective == minus.objective and plus.alpha == minus.alpha
    np.testing.assert_array_equal(plus.wrap.section, minus.wrap.section)


def test_where_the_diagonal_comes_from_as_the_lesson_shows_it():
    """Lesson 02 holds the hand at x = 20 mm (the middle finger's MCP over the axis): in the
    exact reading the middle finger's share of Eq. 1 falls as alpha grows (foreshortening)
    and the little finger's rises (stagger); in the paper reading the middle's stays."""
    alphas = [math.radians(d) for d in (0, 15, 33.6, 55)]
    exact = np.array([ps.wrap_hand(0.02, a, 0.0255).distances[:, :3].sum(axis=1)
                      for a in alphas])
    assert np.all(np.diff(exact[:, 1]) < 0) and np.all(np.diff(exact[1:, 3]) > 0)
    paper = np.array([ps.wrap_hand(0.02, a, 0.0255, model="paper").distances[:, :3].sum(axis=1)
                      for a in alphas])
    np.testing.assert_allclose(paper[:, 1], paper[0, 1], rtol=1e-12)


def test_the_paper_readings_tilt_is_the_same_at_every_radius_it_wraps():
    largest = ps.largest_wrappable_radius(model="paper")
    for radius in np.arange(0.010, largest, 0.005):
        res = ps.optimize_power_grasp(radius, model="paper")
        assert math.degrees(res.alpha) == pytest.approx(5.13, abs=0.05)
        assert len(res.minima) == 1 or all(m.alpha > -math.radians(0.5) for m in res.minima)


def test_eq1_rises_again_towards_an_axis_along_the_fingers():
    """The old bound's claim, that Eq. 1 keeps falling as the fingers turn along the axis,
    is false: at 25.5 mm the best value over x at +-89.5 degrees is 0.457 m, against
    0.4165 m at the minima."""
    xs = np.linspace(-0.06, 0.08, 281)
    for sign in (-1, 1):
        edge = ps.objective_grid(0.0255, None, xs, [sign * ps.ALPHA_DOMAIN]).min()
        assert edge == pytest.approx(0.457, abs=1e-3)
    assert ps.optimize_power_grasp(0.0255).objective == pytest.approx(0.4165, abs=1e-4)

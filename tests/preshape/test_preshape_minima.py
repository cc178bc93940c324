"""Both minima of Eq. 1 against a fine grid, in both readings, for radii of 10-60 mm.

The reference is a coarse-to-fine grid of each half of ``alpha`` (no Nelder-Mead in it):
2 mm × 3 degrees over x in [-40, 60] mm and alpha in [-89, 89] degrees, then around each
half's best point 0.25 mm × 0.25 degree over +-2.5 mm / +-2.5 degrees, then 0.02 mm ×
0.02 degree over +-0.3 mm / +-0.3 degree. Every reported minimum must lie within 0.01 % of
its half's grid minimum (the two basins differ by 0.05 % at 25.5 mm, so a looser test could
not tell which basin was found), each half with a minimum inside it must be reported, and
the reported optimum is the lower one.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from graspviz import preshape as ps

RADII = [round(0.010 + 0.0025 * k, 4) for k in range(21)]  # 10 to 60 mm
REL = 1e-4  # 0.01 %


def _grid_minimum(problem: ps.PlanarProblem, sign: int) -> tuple[float, float, float]:
    """(f, x, alpha) of the grid minimum of the half sign * alpha >= 0 (coarse to fine)."""
    lo_a, hi_a = (-math.radians(89.0), 0.0) if sign < 0 else (0.0, math.radians(89.0))
    xs = np.arange(-0.040, 0.0601, 0.002)
    alphas = np.linspace(lo_a, hi_a, 31)  # about 3 degrees
    best = (math.inf, 0.0, 0.0)
    for x in xs:
        for a in alphas:
            f = problem.objective(x, a)
            if f < best[0]:
                best = (f, x, a)
    for half_width, n in ((0.0025, 21), (0.0003, 31)):
        f0, x0, a0 = best
        da = math.radians(1000 * half_width)  # 2.5 mm <-> 2.5 degrees
        for x in np.linspace(x0 - half_width, x0 + half_width, n):
            for a in np.linspace(max(lo_a, a0 - da), min(hi_a, a0 + da), n):
                f = problem.objective(x, a)
                if f < best[0]:
                    best = (f, x, a)
    return best


@pytest.mark.parametrize("model", ps.MODELS)
@pytest.mark.parametrize("radius", RADII)
def test_every_minimum_is_its_halfs_grid_minimum_and_the_lower_one_is_returned(radius, model):
    problem = ps.PlanarProblem.checked(radius, model=model)
    ref = {sign: _grid_minimum(problem, sign) for sign in (-1, 1)}
    largest = ps.largest_wrappable_radius(model=model)
    if radius > largest:  # refused unless asked not to check
        with pytest.raises(ps.CannotWrapError):
            ps.optimize_power_grasp(radius, model=model)
    res = ps.optimize_power_grasp(radius, model=model, check_wrap=radius <= largest)
    assert res.minima and res.minima[0].objective == res.objective
    assert [m.objective for m in res.minima] == sorted(m.objective for m in res.minima)
    for m in res.minima:
        sign = -1 if m.alpha < 0 else 1
        f_ref = ref[sign][0] if abs(m.alpha) > 1e-6 else min(r[0] for r in ref.values())
        assert abs(m.objective - f_ref) <= REL * f_ref, (m.alpha, m.objective, ref[sign])
        assert m.objective == pytest.approx(problem.objective(m.x, m.alpha), abs=1e-15)
        assert m.model == model and m.radius == radius
    # a half whose grid minimum lies inside it (not at alpha = 0) has its minimum reported
    for sign, (f_ref, _, a_ref) in ref.items():
        if abs(a_ref) > math.radians(0.5):
            assert any(m.alpha * sign > 0 and abs(m.objective - f_ref) <= REL * f_ref
                       for m in res.minima), (sign, a_ref)
    # the reported optimum is the lower of the two halves
    f_low = min(r[0] for r in ref.values())
    assert abs(res.objective - f_low) <= REL * f_low


def test_at_table1s_radius_the_global_minimum_is_the_mirror_diagonal():
    """The issue's figures at 25.5 mm: the optimiser used to return the higher basin."""
    res = ps.optimize_power_grasp(0.0255)
    low, high = res.minima
    assert low.alpha > 0 > high.alpha
    assert low.x == pytest.approx(0.0247, abs=2e-4) and math.degrees(low.alpha) == pytest.approx(
        33.6, abs=0.1)
    assert low.objective == pytest.approx(0.416539, abs=1e-6)
    assert high.x == pytest.approx(0.0142, abs=2e-4)
    assert math.degrees(high.alpha) == pytest.approx(-32.9, abs=0.1)
    assert high.objective == pytest.approx(0.416744, abs=1e-6)
    assert res is not low and res.objective == low.objective and res.minima == (low, high)
    assert not any(m.on_bound for m in res.minima) and all(m.converged for m in res.minima)
    assert high.human_diagonal and not low.human_diagonal
    assert res.human_diagonal_minimum is high


@pytest.mark.parametrize("radius", [0.0255, 0.035])
def test_the_human_diagonal_is_the_minimum_whose_axis_runs_from_hypothenar_to_index(radius):
    """Independent of the sign convention: the axis line's ulnar end (y > 0, the little
    finger's side) must lie towards the heel (smaller x), its radial end towards the MCPs."""
    for m in ps.optimize_power_grasp(radius).minima:
        e = m.wrap.axis_direction
        ulnar_end = m.wrap.axis_point + 0.05 * e * np.sign(e[1])  # the end with y > 0
        towards_heel = ulnar_end[0] < m.wrap.axis_point[0]
        assert m.human_diagonal == towards_heel
        assert ("hypothenar" in m.grasp) == towards_heel


def test_the_old_45_degree_bound_is_reported_as_a_bound_not_an_optimum():
    """At 20 mm the minima lie near +-55 degrees: the old bound cuts them off."""
    free = ps.optimize_power_grasp(0.02)
    assert all(abs(m.alpha) > math.radians(50) for m in free.minima)
    bounded = ps.optimize_power_grasp(0.02, alpha_max=ps.ALPHA_MAX)
    for m in bounded.minima:
        assert abs(abs(m.alpha) - ps.ALPHA_MAX) < 1e-9
        assert m.on_bound and "alpha_max" in m.bound_reason
        assert m.objective > free.objective  # the bound costs, so it is no minimum of Eq. 1
    assert bounded.on_bound
    # a bound the optimum does not reach is not reported
    wide = ps.optimize_power_grasp(0.035, alpha_max=math.radians(60))
    assert not wide.on_bound and wide.bound_reason == ""


def _one_sided_slopes(problem, x, alpha, d, h):
    f0 = problem.objective(x, alpha)
    up = (problem.objective(x + h * d[0], alpha + h * d[1]) - f0) / h
    down = (f0 - problem.objective(x - h * d[0], alpha - h * d[1])) / h
    return up, down


def test_a_minimum_at_a_kink_is_reported_and_a_smooth_one_is_not():
    """At 20 mm each minimum has a finger joint exactly at its flexion limit: the slope of
    Eq. 1 jumps there (one-sided slopes that do not meet as the step shrinks). At 35 mm
    the minima are smooth (the slopes meet)."""
    for m in ps.optimize_power_grasp(0.02).minima:
        assert m.on_bound and "kink" in m.bound_reason and "flexion limit" in m.bound_reason
        problem = m.problem()
        jumps = [abs(up - down) for up, down in (
            _one_sided_slopes(problem, m.x, m.alpha, d, 1e-6) for d in ((1, 0), (0, 1)))]
        assert max(jumps) > 0.1  # m/m or m/rad: a corner, not a rounded minimum
    for m in ps.optimize_power_grasp(0.035).minima:
        assert not m.on_bound and m.bound_reason == ""
        problem = m.problem()
        for d in ((1, 0), (0, 1)):
            up, down = _one_sided_slopes(problem, m.x, m.alpha, d, 1e-6)
            assert abs(up - down) < 1e-3


def test_a_start_runs_one_fminsearch_as_the_paper_did():
    res = ps.optimize_power_grasp(0.0255, x0=[0.0, ps.DEFAULT_ALPHA0])
    assert len(res.minima) == 1 and res.minima[0].objective == res.objective
    a0 = ps.DEFAULT_ALPHA0
    np.testing.assert_allclose(  # fminsearch's initial simplex
        np.sort(res.history.simplices[0], axis=0),
        np.sort([[0, a0], [0.00025, a0], [0, 1.05 * a0]], axis=0))
    assert "restart" not in res.history.steps
    assert res.alpha < 0  # this start finds the human diagonal, the higher basin
    assert res.objective > ps.optimize_power_grasp(0.0255).objective

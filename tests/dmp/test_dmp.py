"""The DMP in seed 001's printed form: reproduction, new goals, time scaling, g = y0, bad input."""

import numpy as np
import pytest

from graspviz.dmp import DMP, CanonicalSystem, GaussianBasis
from graspviz.errors import InputError


def minimum_jerk(n=101, duration=1.0, y0=0.1, g=0.4):
    t = np.linspace(0.0, duration, n)
    s = t / duration
    return t, (y0 + (g - y0) * (10 * s**3 - 15 * s**4 + 6 * s**5))[:, None]


def test_reproduces_its_demonstration_within_one_percent_of_the_amplitude():
    t, y = minimum_jerk()
    dmp = DMP(1).fit(t, y)
    traj = dmp.rollout()
    amplitude = float(y[-1, 0] - y[0, 0])
    rms = float(np.sqrt(np.mean((traj.y - y) ** 2)))
    assert rms < 0.01 * amplitude
    assert np.allclose(traj.t, t)


def test_reproduces_a_two_dimensional_non_monotone_demonstration():
    t = np.linspace(0.0, 2.0, 201)
    s = t / 2.0
    mj = 10 * s**3 - 15 * s**4 + 6 * s**5
    y = np.column_stack([mj + np.sin(np.pi * s) ** 2, 0.3 * mj])  # overshoots in dim 0
    traj = DMP(2).fit(t, y).rollout()
    for d in range(2):
        assert np.sqrt(np.mean((traj.y[:, d] - y[:, d]) ** 2)) < 0.01 * np.ptp(y[:, d])


def test_reaches_a_changed_goal_with_velocity_near_zero():
    t, y = minimum_jerk()
    dmp = DMP(1).fit(t, y)
    for goal in (1.0, -0.5, 0.2):
        traj = dmp.rollout(goal=[goal])
        amplitude = abs(goal - 0.1)
        assert abs(traj.y[-1, 0] - goal) < 1e-3 * amplitude
        # near zero: below 1 % of the demonstration's peak speed, scaled to the amplitude
        peak = 1.875 * amplitude / 1.0
        assert abs(traj.yd[-1, 0]) < 0.01 * peak


def test_a_changed_goal_scales_the_shape_by_the_amplitude():
    # y(t) - y0 = a * shape(t): the same trajectory, scaled, for any goal (a = g - y0)
    t, y = minimum_jerk()
    dmp = DMP(1).fit(t, y)
    a = dmp.rollout()
    b = dmp.rollout(y0=[1.0], goal=[1.0 + 3 * 0.3])
    assert np.allclose(b.y - 1.0, 3 * (a.y - 0.1), atol=1e-12)


def test_tau_stretches_the_movement_in_time():
    t, y = minimum_jerk()
    dmp = DMP(1).fit(t, y)
    one = dmp.rollout(tau=1.0)
    two = dmp.rollout(tau=2.0)
    assert np.allclose(two.t, 2 * one.t)
    assert np.allclose(two.y, one.y, atol=1e-12)  # y_2(2 t) = y_1(t)
    assert np.allclose(two.yd, one.yd / 2, atol=1e-12)
    assert np.allclose(two.ydd, one.ydd / 4, atol=1e-10)
    # with the same dt (so twice as many steps), every second sample of the tau = 2
    # rollout is the tau = 1 rollout's, to the integrator's accuracy
    fine = dmp.rollout(tau=2.0, dt=0.01)
    assert fine.t.size == 201
    assert np.allclose(fine.y[::2], one.y, atol=1e-6)


def test_goal_equal_to_start_is_finite_and_stays_there():
    zero = DMP(3)  # zero forcing: never fitted
    traj = zero.rollout(y0=[0.2, -1.0, 5.0], goal=[0.2, -1.0, 5.0])
    assert np.all(np.isfinite(traj.y))
    assert np.array_equal(traj.y, np.tile([0.2, -1.0, 5.0], (len(traj), 1)))
    # a fitted DMP too: a = g - y0 = 0 switches its forcing off (multiplied, not divided)
    t, y = minimum_jerk()
    fitted = DMP(1).fit(t, y)
    traj = fitted.rollout(y0=[0.3], goal=[0.3])
    assert np.all(np.isfinite(traj.y)) and np.allclose(traj.y, 0.3, atol=0, rtol=0)


def test_a_demonstration_that_returns_to_its_start_is_fitted_and_noted():
    t = np.linspace(0.0, 1.0, 101)
    y = np.column_stack([np.sin(np.pi * t) ** 2, t])
    dmp = DMP(2).fit(t, y)
    assert np.all(np.isfinite(dmp.weights))
    assert dmp.notes and "dimension(s) [0]" in dmp.notes[0]


def test_forcing_target_matches_the_analytic_one():
    # minimum jerk y = s^3 (10 - 15 s + 6 s^2): y'' and y' known, so f_target is too
    t, y = minimum_jerk(n=2001, y0=0.0, g=1.0)
    dmp = DMP(1)
    x, f, a = dmp.forcing_target(t, y)
    s = t
    yd = 30 * s**2 - 60 * s**3 + 30 * s**4
    ydd = 60 * s - 180 * s**2 + 120 * s**3
    expected = ydd - 25.0 * (6.25 * (1.0 - y[:, 0]) - yd)
    assert np.allclose(f[5:-5, 0], expected[5:-5], atol=1e-3)
    assert np.allclose(x, np.exp(-np.log(100) * s))


def test_canonical_phase_and_basis():
    cs = CanonicalSystem()
    assert cs.phase(1.0, 1.0) == pytest.approx(0.01)
    assert cs.phase(3.0, 3.0) == pytest.approx(0.01)
    basis = GaussianBasis(10, cs.alpha_x)
    assert basis.centres[0] == 1.0 and basis.centres[-1] == pytest.approx(0.01)
    x = np.linspace(0.0, 1.0, 50)
    assert np.allclose(basis.normalised(x).sum(axis=1), 1.0)
    # centres equally spaced in time
    assert np.allclose(np.diff(cs.progress_of_phase(basis.centres)), 1 / 9)


def test_more_basis_functions_reproduce_better_or_as_well():
    t = np.linspace(0.0, 1.0, 101)
    y = (np.sin(3 * np.pi * t) * t + t)[:, None]
    errs = [np.sqrt(np.mean((DMP(1, n_basis=n).fit(t, y).rollout().y - y) ** 2))
            for n in (5, 15, 45)]
    assert errs[0] > errs[1] > errs[2]


@pytest.mark.parametrize("kwargs, name, text", [
    ({"n_basis": 0}, "n_basis", r"\[1, 1000\]"),
    ({"n_basis": 2.5}, "n_basis", "integer"),
    ({"alpha_z": -1.0}, "alpha_z", r"\(0, 1000\]"),
    ({"alpha_x": 0.0}, "alpha_x", r"\(0, 100\]"),
])
def test_bad_construction_names_value_and_range(kwargs, name, text):
    with pytest.raises(InputError, match=text) as err:
        DMP(1, **kwargs)
    assert err.value.name == name


def test_bad_rollout_and_fit_input():
    t, y = minimum_jerk()
    dmp = DMP(1).fit(t, y)
    with pytest.raises(InputError, match=r"tau must be in \[0.001, 1e\+06\] s, got -1") as err:
        dmp.rollout(tau=-1.0)
    assert err.value.name == "tau" and err.value.value == -1.0
    with pytest.raises(InputError, match=r"goal must have shape \(1,\)"):
        dmp.rollout(goal=[1.0, 2.0])
    with pytest.raises(InputError, match="dt must be in"):
        dmp.rollout(dt=0.0)
    with pytest.raises(InputError, match="n_steps must be"):
        dmp.rollout(n_steps=1)
    with pytest.raises(InputError, match=r"y must have shape \(101, 2\)"):
        DMP(2).fit(t, y)
    with pytest.raises(InputError, match="t must increase strictly"):
        DMP(1).fit(t[::-1], y)
    with pytest.raises(InputError, match=r"t must have shape \(T,\)"):
        DMP(1).fit(t[:2], y[:2])
    with pytest.raises(InputError, match="non-finite"):
        DMP(1).fit(t, np.full_like(y, np.nan))

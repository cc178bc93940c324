"""Bad input to DMPs (issue 23, items 2 and 10): no silent divergence, bounded memory.

Expectations are independent of the integrator: the closed-form solution of the critically
damped spring with the forcing switched off, and the DMP's own fine-step rollout.
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from graspviz.dmp import (
    DMP,
    MAX_STEP_CELLS,
    MAX_TAU,
    MIN_TAU,
    LatentDMP,
    reach_and_grasp,
    reach_demonstrations,
)
from graspviz.dmp.dmp import substeps
from graspviz.errors import GraspvizError, InputError

SETTINGS = settings(max_examples=60, derandomize=True, deadline=None, database=None)


def spring(alpha_z: float, y0: float, g: float, s: np.ndarray) -> np.ndarray:
    """``y(s)`` of ``y'' = alpha_z (alpha_z / 4 (g - y) - y')`` from rest at ``y0``: the
    critically damped solution ``g + (y0 - g)(1 + w s) exp(-w s)``, ``w = alpha_z / 2``."""
    w = alpha_z / 2.0
    return g + (y0 - g) * (1.0 + w * s) * np.exp(-w * s)


def unforced(alpha_z: float) -> DMP:
    return DMP(1, alpha_z=alpha_z)  # weights zero: the forcing term is off


@pytest.mark.parametrize("alpha_z, n_steps", [(25.0, 2), (25.0, 3), (400.0, 21), (1000.0, 101),
                                              (1000.0, 2)])
def test_coarse_or_stiff_rollouts_follow_the_closed_form(alpha_z, n_steps):
    # before: 2 steps gave 455 for goal 1, alpha_z 400 at 21 steps 1.5e49, 1000 at 101 1e114
    traj = unforced(alpha_z).rollout(y0=[0.0], goal=[1.0], tau=1.0, n_steps=n_steps)
    exact = spring(alpha_z, 0.0, 1.0, traj.t)
    assert np.all(np.isfinite(traj.y))
    # RK4 with h |lambda| <= 1: relative error of the state well under 1 % of the amplitude
    assert np.abs(traj.y[:, 0] - exact).max() < 5e-3


def test_fitted_dmp_with_two_samples_ends_at_the_goal():
    t = np.linspace(0.0, 1.0, 101)
    dmp = DMP(1).fit(t, np.sin(2 * t)[:, None])
    coarse = dmp.rollout(goal=[1.0], n_steps=2)
    fine = dmp.rollout(goal=[1.0], n_steps=1001)
    assert abs(coarse.y[-1, 0] - fine.y[-1, 0]) < 1e-3  # before: 455
    assert np.array_equal(coarse.t, [0.0, 1.0])


def test_substeps_keep_the_step_inside_rk4s_stability_region():
    # |lambda| of s^2 + alpha_z s + alpha_z beta_z, by hand: critically damped alpha_z / 2
    m = substeps(1000.0, 250.0, np.array([1.0, 0.01, 0.001]))
    assert m.tolist() == [500, 5, 1]
    # underdamped: |lambda| = sqrt(alpha_z beta_z) = 1000 for alpha_z = beta_z = 1000
    assert substeps(1000.0, 1000.0, np.array([1.0])).tolist() == [1000]
    # RK4's amplification at h lambda = -1 (the bound) is below one: stable
    z = -1.0
    assert abs(1 + z + z ** 2 / 2 + z ** 3 / 6 + z ** 4 / 24) < 1


def test_tau_and_time_spans_out_of_range_are_refused():
    dmp = DMP(1).fit(np.linspace(0, 1, 11), np.linspace(0, 1, 11))
    with pytest.raises(InputError, match=r"tau must be in \[0.001, 1e\+06\] s, got 1e-300"):
        dmp.rollout(tau=1e-300)
    assert MIN_TAU == 1e-3 and MAX_TAU == 1e6
    with pytest.raises(InputError, match=r"t must span \[0.001, 1e\+06\] s"):
        DMP(1).fit(np.array([-1e308, 0.0, 1e308]), np.zeros(3))
    with pytest.raises(InputError, match=r"t must span .* got t\[-1\] - t\[0\] = 1e-09 s"):
        DMP(1).fit(np.array([0.0, 5e-10, 1e-9]), np.zeros(3))


def test_a_rollout_that_overflows_raises_instead_of_returning_inf():
    dmp = DMP(1).fit(np.linspace(0, 1, 11), np.linspace(0, 1, 11) ** 2)
    with pytest.raises(InputError, match="the rollout is not finite") as err:
        dmp.rollout(y0=[-1e308], goal=[1e308])
    assert err.value.name in ("y", "yd", "ydd")


def test_a_demonstration_whose_forcing_overflows_is_refused():
    t = np.linspace(0, 1e-3, 5)
    with pytest.raises(InputError, match="forcing target overflows"):
        DMP(1).fit(t, np.array([0.0, 1.7e308, -1.7e308, 1.7e308, 0.0]))


def test_n_basis_times_n_steps_is_bounded():
    # before: n_basis 1000 with n_steps 1e6 asked for 7.45 GiB
    dmp = DMP(1, n_basis=1000)
    with pytest.raises(InputError, match=r"MAX_STEP_CELLS = 10000000") as err:
        dmp.rollout(y0=[0.0], goal=[1.0], n_steps=1_000_000)
    assert err.value.name == "n_steps"
    assert MAX_STEP_CELLS == 10_000_000
    # just under the bound it runs: 9990 samples x 1001 cells
    assert dmp.rollout(y0=[0.0], goal=[1.0], n_steps=9990).y.shape == (9990, 1)
    with pytest.raises(InputError, match="T x \\(n_basis \\+ n_dims\\) = 20000 x 1001"):
        dmp.fit(np.linspace(0, 1, 20000), np.zeros(20000))


def test_sub_steps_count_towards_the_bound():
    # 2 samples 1e5 tau apart at alpha_z = 1000: 5e7 sub-steps, refused before allocating
    with pytest.raises(InputError, match="sub-steps each for stability"):
        unforced(1000.0).rollout(y0=[0.0], goal=[1.0], tau=1.0, dt=1.0, n_steps=100_000)


def test_reach_with_two_or_three_steps_tracks_the_wrist_and_flags_a_miss():
    # before: n_steps 2-3 reported a reach with 377 m tracking error (the DMP diverged)
    from graspviz.controller import hand_pose_facing_down
    from graspviz.dmp.reach import POSITION_TOL
    from graspviz.robots import load_robot
    from graspviz.synergies import grasp_space

    robot = load_robot("panda", "allegro")
    space = grasp_space("tripod", "allegro")
    ldmp = LatentDMP(space).fit(reach_demonstrations("tripod"))
    roll, fine = ldmp.rollout(n_steps=2), ldmp.rollout(n_steps=200)
    assert np.abs(roll.wrist_position[-1] - fine.wrist_position[-1]).max() < 1e-3
    T_base = np.eye(4)
    T_base[:3, 3] = [-0.45, 0.0, 0.0]
    T_goal = hand_pose_facing_down(robot.hand, 0.15)
    T_goal[:3, 3] = [0.02, 0.05, 0.14]
    g_goal = np.array([0.8, 0.3, -0.1, 0.0, 0.05])
    for n_steps in (2, 3):
        res = reach_and_grasp(robot, ldmp, T_goal, g_goal, T_base_to_world=T_base,
                              n_steps=n_steps, lift_steps=5)
        assert res.max_tracking_error < 0.05  # measured 10 mm with 2 samples, 0 with 3
        # the flag says what the error says (one jump of the IK may fall short)
        assert res.reached == (res.position_error <= POSITION_TOL and
                               res.rotation_error <= 1e-2)
    assert res.reached  # 3 samples


# -- properties: any finite input in the documented ranges gives a finite rollout or a named
# graspviz error
finite = st.floats(-1e6, 1e6, allow_nan=False)


@SETTINGS
@given(alpha_z=st.floats(1e-3, 1000.0), beta_ratio=st.floats(1e-3, 4.0),
       n_basis=st.integers(1, 50), n_steps=st.integers(2, 400),
       tau=st.floats(MIN_TAU, MAX_TAU), y0=finite, goal=finite,
       weights=st.lists(st.floats(-1e6, 1e6), min_size=1, max_size=50))
def test_rollout_is_finite_or_a_named_error(alpha_z, beta_ratio, n_basis, n_steps, tau, y0,
                                            goal, weights):
    dmp = DMP(1, n_basis=n_basis, alpha_z=alpha_z, beta_z=min(alpha_z * beta_ratio, 1000.0))
    w = np.resize(np.array(weights), n_basis)
    dmp.weights = w[:, None]
    import tracemalloc

    tracemalloc.start()
    try:
        traj = dmp.rollout(y0=[y0], goal=[goal], tau=tau, n_steps=n_steps)
    except GraspvizError:
        return
    finally:
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        # bounded by MAX_STEP_CELLS whatever the stiffness asks of the sub-steps
        assert peak < 1024**3, f"rollout peaked at {peak / 2**20:.0f} MiB"
    for arr in (traj.y, traj.yd, traj.ydd, traj.x):
        assert np.all(np.isfinite(arr))
    assert traj.y.shape == (n_steps, 1)
    # stable: the state stays within a bound set by the start, goal and forcing (the
    # spring-damper's gain on a bounded input is finite; 1e3 is generous)
    scale = max(abs(y0), abs(goal), 1.0) + abs(goal - y0) * np.abs(w).max() / (
        alpha_z * dmp.beta_z)
    assert np.abs(traj.y).max() <= 1e3 * scale


@SETTINGS
@given(n_samples=st.integers(3, 60), span=st.floats(MIN_TAU, MAX_TAU),
       values=st.lists(st.floats(-1e3, 1e3), min_size=3, max_size=60),
       n_steps=st.integers(2, 200))
def test_fit_then_rollout_is_finite_or_a_named_error(n_samples, span, values, n_steps):
    t = np.linspace(0.0, span, n_samples)
    y = np.resize(np.array(values), n_samples)
    try:
        traj = DMP(1).fit(t, y).rollout(n_steps=n_steps)
    except GraspvizError:
        return
    assert np.all(np.isfinite(traj.y)) and np.all(np.isfinite(traj.ydd))


def test_the_rollout_stage_label_says_when_the_goal_was_not_reached():
    from types import SimpleNamespace

    from graspviz.stages.rollout import RolloutStage, RolloutStageResult

    labels = {}

    class Scene:
        def add_label(self, name, text, where=None, corner=False):
            labels[name] = text

        def __getattr__(self, name):
            return lambda *a, **k: None

    for reached in (True, False):
        reach = SimpleNamespace(wrist_path=np.zeros((4, 3)), phase=np.linspace(1, 0, 4),
                                T_wrist_target=np.tile(np.eye(4), (4, 1, 1)), reach_end=3,
                                position_error=0.0101, rotation_error=0.0, reached=reached)
        RolloutStage().draw(None, RolloutStageResult(reach, None, "default", None), Scene())
        assert ("(not reached)" in labels["rollout/label"]) != reached
        assert "10.10 mm" in labels["rollout/label"]


@pytest.mark.parametrize("n_dims, n_basis", [(1, 1000), (1000, 1)])
def test_memory_of_the_largest_rollout_allowed_stays_under_1_gib(n_dims, n_basis):
    import tracemalloc

    dmp = DMP(n_dims, n_basis=n_basis)
    n_steps = MAX_STEP_CELLS // (n_dims + n_basis)
    tracemalloc.start()
    try:
        dmp.rollout(y0=np.zeros(n_dims), goal=np.ones(n_dims), n_steps=n_steps)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 2**30  # measured 229 MB (n_basis 1000) and 543 MB (n_dims 1000)

"""Lesson 05's printed tables (seed 001 C): how well one DMP reproduces and generalises a
demonstration, the basis's size and width, time scaling and convergence, the latent DMPs'
means, the log-map orientation DMP and the reach and grasp.

Each function returns text (lines joined by ``\\n``) that a lesson cell prints; the numbers
come from :mod:`graspviz.dmp`. Times are seconds, lengths metres in and millimetres out,
angles radians in and degrees out.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from graspviz import dmp


def rms(a: np.ndarray, b: np.ndarray) -> float:
    """Root mean square of ``a - b`` (same shapes)."""
    return float(np.sqrt(np.mean((np.asarray(a) - np.asarray(b)) ** 2)))


def reproduction(one: dmp.DMP, y: np.ndarray, goals: Sequence[float] = (2.0, -0.5)) -> str:
    """The RMS error of ``one``'s rollout against the demonstration ``y`` ``(T, 1)`` it was
    fitted on, then for each new goal the final position error and speed (per second)."""
    lines = [f"reproduction RMS error: {rms(one.rollout().y, y):.2e} (amplitude 1)"]
    for goal in goals:
        r = one.rollout(goal=[goal])
        lines.append(f"goal {goal:+.1f}: final error {abs(r.y[-1, 0] - goal):.1e}, "
                     f"final speed {abs(r.yd[-1, 0]):.1e} /s")
    return "\n".join(lines)


def basis_errors(t: np.ndarray, y: np.ndarray, n_basis: Sequence[int] = (5, 10, 30),
                 width_factors: Sequence[float] = (0.25, 1.0, 4.0)) -> np.ndarray:
    """``(len(n_basis), len(width_factors))``: the RMS reproduction error of a DMP fitted
    on ``(t, y)`` with each number of basis functions and width factor."""
    return np.array([[rms(dmp.DMP(y.shape[1], n_basis=n, width_factor=wf).fit(t, y)
                          .rollout().y, y) for wf in width_factors] for n in n_basis])


def basis_table(t: np.ndarray, y: np.ndarray, n_basis: Sequence[int] = (5, 10, 30),
                width_factors: Sequence[float] = (0.25, 1.0, 4.0)) -> str:
    """:func:`basis_errors` as one line per number of basis functions."""
    errors = basis_errors(t, y, n_basis, width_factors)
    head = " / ".join(f"{wf:g}" for wf in width_factors)
    return "\n".join(f"N = {n:2d}: RMS error with width factor {head}:  "
                     + "  ".join(f"{e:.1e}" for e in row)
                     for n, row in zip(n_basis, errors, strict=True))


def time_scaling(one: dmp.DMP, tau: float = 2.0) -> str:
    """Whether the rollout with duration ``tau`` is the ``tau = 1`` one stretched in time."""
    fast, slow = one.rollout(tau=1.0), one.rollout(tau=tau)
    same = np.allclose(slow.y, fast.y) and np.allclose(slow.t, tau * fast.t)
    return f"tau = {tau:g} is tau = 1 stretched: {same}"


def convergence(t: np.ndarray, y: np.ndarray, n_basis: Sequence[int] = (10, 30, 50),
                goal: float = 3.0, dt: float = 0.01, n_steps: int = 301) -> str:
    """For each number of basis functions: the error (fraction of the amplitude ``goal``)
    at ``t = tau`` (sample 100) and at the end of ``n_steps`` steps of ``dt`` s, beside the
    offset ``f(0) / (alpha_z beta_z)`` the forcing term leaves at the end of the phase."""
    lines = []
    for n in n_basis:
        d = dmp.DMP(y.shape[1], n_basis=n).fit(t, y)
        long = d.rollout(goal=[goal], dt=dt, n_steps=n_steps)
        offset = d.forcing(np.zeros(1))[0, 0] / (d.alpha_z * d.beta_z)
        lines.append(f"N = {n}: error at t = tau {abs(long.y[100, 0] - goal) / goal:.1e}, "
                     f"at {n_steps * dt / t[-1]:.0f} tau {abs(long.y[-1, 0] - goal) / goal:.1e}"
                     f" of the amplitude (f(0) / (alpha_z beta_z) = {offset:+.1e})")
    return "\n".join(lines)


def latent_summary(demos, latent) -> str:
    """The reach demonstrations (source, count, samples, durations in s), the fitted latent
    DMPs, and whether they share one canonical system."""
    shared = all(d.canonical is latent.canonical for d in latent.dmps.values())
    return "\n".join([
        str(demos.source),
        f"{len(demos)} demonstrations, {demos.t.shape[1]} samples each, "
        f"{demos.durations.min():.2f}-{demos.durations.max():.2f} s",
        str(latent),
        f"one canonical system for all: {shared}"])


def weighting_table(latent, plain, dims: int = 3) -> str:
    """For each latent dimension: how many demonstrations the plain mean includes, and the
    largest difference between the amplitude-weighted mean shape (``latent``) and the plain
    one (``plain``)."""
    a, p = latent.shapes["latent"], plain.shapes["latent"]
    n = p.included.shape[0]
    return "\n".join(
        f"dimension {k + 1}: {int(p.included[:, k].sum())} of {n} in the plain mean; "
        f"largest difference between the means {np.abs(a.mean[:, k] - p.mean[:, k]).max():.3f}"
        for k in range(dims))


def orientation_turn(latent, t: np.ndarray, y: np.ndarray, start_deg: float = -170.0,
                     goal_deg: float = 170.0) -> str:
    """From yaw ``start_deg`` to ``goal_deg`` about z: how far the log-map orientation DMP
    turns (at most, from the start) against a DMP on the Euler yaw angle, and whether every
    rollout sample is a rotation."""
    import pinocchio as pin

    R0 = pin.exp3(np.array([0.0, 0.0, np.radians(start_deg)]))
    Rg = pin.exp3(np.array([0.0, 0.0, np.radians(goal_deg)]))
    Rs = latent.orientation.rollout(R0=R0, R_goal=Rg).R
    turn = max(np.linalg.norm(pin.log3(R0.T @ R)) for R in Rs)
    yaw = dmp.DMP(1).fit(t, y).rollout(y0=[np.radians(start_deg)], goal=[np.radians(goal_deg)])
    rotations = (np.allclose(np.einsum("tji,tjk->tik", Rs, Rs), np.eye(3))
                 and np.allclose(np.linalg.det(Rs), 1.0))
    return (f"log-map DMP: turns at most {np.degrees(turn):.0f} degrees; "
            f"Euler-yaw DMP: sweeps {np.degrees(np.ptp(yaw.y)):.0f} degrees\n"
            f"all rotations: {rotations}")


def reach_summary(result, model) -> str:
    """The rollout stage's ``result``: where its goal came from, the wrist's error at the
    grasp (mm, degrees) and on the way (mm), and whether every joint of the Pinocchio
    ``model`` stayed within its limits."""
    reach = result.reach
    lo, hi = model.lowerPositionLimit, model.upperPositionLimit
    within = bool(np.all((reach.q >= lo) & (reach.q <= hi)))
    return (f"{result.goal_source}\n"
            f"wrist at the grasp: {1000 * reach.position_error:.3f} mm and "
            f"{np.degrees(reach.rotation_error):.3f} degrees from its goal; largest tracking "
            f"error on the way {1000 * reach.max_tracking_error:.3f} mm\n"
            f"every joint within its limits: {within}")

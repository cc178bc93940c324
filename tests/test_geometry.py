"""Rodrigues' formula (graspviz.geometry) against analytic rotations and Pinocchio's
exponential and logarithm maps."""

import numpy as np
import pinocchio as pin
import pytest

from graspviz.geometry import cross, rodrigues, rotate_about, rotation_matrix

X, Y, Z = np.eye(3)


@pytest.mark.parametrize(("axis", "v", "expected"), [
    (Z, X, Y), (Z, Y, -X), (X, Y, Z), (X, Z, -Y), (Y, Z, X), (Y, X, -Z),
])
def test_a_quarter_turn_takes_one_basis_vector_to_the_next(axis, v, expected):
    # right-handed: a positive quarter turn about z takes x to y, about x y to z, ...
    np.testing.assert_allclose(rodrigues(v[None], axis, 0.0, 1.0)[0], expected, atol=1e-15)
    R = rotation_matrix(axis, np.pi / 2)
    np.testing.assert_allclose(R @ v, expected, atol=1e-15)
    np.testing.assert_allclose(rotation_matrix(axis, np.pi) @ v, -v, atol=1e-15)  # half turn


def test_the_axis_stays_and_lengths_and_angles_are_kept():
    rng = np.random.default_rng(0)
    k = rng.normal(size=(50, 3))
    k /= np.linalg.norm(k, axis=1, keepdims=True)
    t = rng.uniform(-np.pi, np.pi, 50)
    R = rotation_matrix(k, t)
    np.testing.assert_allclose(np.einsum("nij,nj->ni", R, k), k, atol=1e-14)
    np.testing.assert_allclose(R @ np.swapaxes(R, 1, 2), np.broadcast_to(np.eye(3), R.shape),
                               atol=1e-14)
    np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=1e-14)


def test_the_matrix_round_trips_through_the_matrix_log():
    # log3 (Pinocchio) of R(k, t) is k t for |t| < pi; exp3 of it is R again
    rng = np.random.default_rng(1)
    for _ in range(100):
        k = rng.normal(size=3)
        k /= np.linalg.norm(k)
        t = rng.uniform(-3.0, 3.0)
        R = rotation_matrix(k, t)
        np.testing.assert_allclose(pin.log3(R), k * t, atol=1e-12)
        np.testing.assert_allclose(pin.exp3(k * t), R, atol=1e-14)


def test_rotate_about_turns_points_about_a_line_by_each_angle():
    rng = np.random.default_rng(2)
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    pivot, pts, theta = rng.normal(size=3), rng.normal(size=(5, 3)), np.array([0.3, -1.2])
    out = rotate_about(pts, pivot, axis, theta)
    assert out.shape == (2, 5, 3)
    for s, t in enumerate(theta):
        R = pin.exp3(axis * t)
        np.testing.assert_allclose(out[s], (pts - pivot) @ R.T + pivot, atol=1e-14)
    # batched over fingers: (F, P, 3) points, (F, 3) lines, (F, S) angles
    F = 3
    pivots, axes = rng.normal(size=(F, 3)), rng.normal(size=(F, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    P = rng.normal(size=(F, 4, 3))
    th = rng.uniform(-2, 2, (F, 2))
    out = rotate_about(P, pivots, axes, th)
    assert out.shape == (F, 2, 4, 3)
    for f in range(F):
        np.testing.assert_allclose(out[f], rotate_about(P[f], pivots[f], axes[f], th[f]),
                                   atol=1e-15)


def test_cross_is_numpys():
    rng = np.random.default_rng(3)
    a, v = rng.normal(size=(4, 1, 3)), rng.normal(size=(4, 6, 3))
    np.testing.assert_allclose(cross(a, v), np.cross(a, v), atol=1e-15)

"""Rotations about an axis: Rodrigues' formula, written once for the whole package.

A unit axis ``k`` and an angle ``theta`` turn a vector ``v`` to

    ``R v = v cos(theta) + (k × v) sin(theta) + k (k · v) (1 - cos(theta))``

(Rodrigues' rotation formula; as a matrix ``R = I + sin(theta) K + (1 - cos(theta)) K²``
with ``K`` the cross-product matrix of ``k``). :func:`rodrigues` applies it to batches of
vectors, :func:`rotate_about` turns points about a line by several angles, and
:func:`rotation_matrix` gives the matrices. Angles in radians, lengths in the caller's
units (graspviz: metres); every array is broadcast on its leading axes.
"""

from __future__ import annotations

import numpy as np

__all__ = ["cross", "rodrigues", "rotate_about", "rotation_matrix"]


def cross(a: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``a × v`` on the last axis (size 3), broadcast (cheaper than ``np.cross`` on small
    arrays, which it equals)."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    v0, v1, v2 = v[..., 0], v[..., 1], v[..., 2]
    return np.stack([a1 * v2 - a2 * v1, a2 * v0 - a0 * v2, a0 * v1 - a1 * v0], axis=-1)


def rodrigues(v: np.ndarray, axis: np.ndarray, c: np.ndarray | float,
              s: np.ndarray | float) -> np.ndarray:
    """Vectors ``v (..., P, 3)`` turned about the unit ``axis (..., 3)`` by the angle whose
    cosine and sine are ``c (...)`` and ``s (...)``: Rodrigues' formula (module notes).

    The leading axes ``...`` of ``axis``, ``c`` and ``s`` broadcast with those of ``v``;
    returns ``(..., P, 3)``. ``axis`` must have unit length (not checked: callers pass
    joint axes already normalised).
    """
    a = np.asarray(axis, dtype=float)[..., None, :]
    c = np.asarray(c, dtype=float)[..., None, None]
    s = np.asarray(s, dtype=float)[..., None, None]
    return v * c + cross(a, v) * s + a * np.sum(a * v, axis=-1, keepdims=True) * (1.0 - c)


def rotate_about(points: np.ndarray, pivot: np.ndarray, axis: np.ndarray,
                 theta: np.ndarray) -> np.ndarray:
    """Points ``(..., P, 3)`` turned about the line through ``pivot (..., 3)`` along the
    unit ``axis (..., 3)`` by each angle of ``theta (..., S)``, rad: ``(..., S, P, 3)``."""
    pivot = np.asarray(pivot, dtype=float)
    theta = np.asarray(theta, dtype=float)
    v = (np.asarray(points, dtype=float) - pivot[..., None, :])[..., None, :, :]
    turned = rodrigues(v, np.asarray(axis, dtype=float)[..., None, :], np.cos(theta),
                       np.sin(theta))
    return turned + pivot[..., None, None, :]


def rotation_matrix(axis: np.ndarray, angle: np.ndarray | float) -> np.ndarray:
    """Rotation matrices ``(..., 3, 3)`` about the unit ``axis (..., 3)`` by ``angle (...)``
    rad: :func:`rodrigues` applied to the basis vectors (its columns)."""
    axis = np.asarray(axis, dtype=float)
    angle = np.asarray(angle, dtype=float)
    lead = np.broadcast_shapes(axis.shape[:-1], angle.shape)
    basis = np.broadcast_to(np.eye(3), lead + (3, 3))
    return np.swapaxes(rodrigues(basis, axis, np.cos(angle), np.sin(angle)), -1, -2)

"""Shared validation of numbers and arrays (like pytransform3d's ``check_*`` functions).

Every check takes the value's ``name`` and raises :class:`graspviz.errors.InputError`
(a ``ValueError``) whose message names the input, the value and the allowed range, or
returns the value normalised (a Python ``float``/``int``, a float ``ndarray``). Booleans
are never accepted as numbers: ``True`` is not 1 m.
"""

from __future__ import annotations

import math
from numbers import Integral, Real
from typing import Any

import numpy as np

from .errors import InputError

__all__ = ["check_int", "check_points", "check_real", "check_transform"]


def _range_text(low: float | None, high: float | None, low_open: bool) -> str:
    lo = "-inf" if low is None else f"{low:g}"
    hi = "inf" if high is None else f"{high:g}"
    return f"{'(' if low_open or low is None else '['}{lo}, {hi}{')' if high is None else ']'}"


def check_real(name: str, value: Any, low: float | None = None, high: float | None = None,
               unit: str = "", low_open: bool = False) -> float:
    """``value`` as a finite ``float`` in ``[low, high]`` (``(low, high]`` if ``low_open``).

    Rejects booleans, strings, NaN and infinities. ``unit`` (``"m"``, ``"rad"``) goes into
    the message.
    """
    allowed = _range_text(low, high, low_open) + (f" {unit}" if unit else "")
    if isinstance(value, bool | np.bool_) or not isinstance(value, Real):
        raise InputError(f"{name} must be a real number in {allowed}, got {value!r}",
                         name, value)
    v = float(value)
    if (not math.isfinite(v) or (low is not None and (v <= low if low_open else v < low))
            or (high is not None and v > high)):
        raise InputError(f"{name} must be in {allowed}, got {value!r}", name, value)
    return v


def check_int(name: str, value: Any, low: int | None = None, high: int | None = None) -> int:
    """``value`` as an ``int`` in ``[low, high]``; rejects booleans and floats."""
    allowed = _range_text(low, high, False)
    if isinstance(value, bool | np.bool_) or not isinstance(value, Integral):
        raise InputError(f"{name} must be an integer in {allowed}, got {value!r}", name, value)
    v = int(value)
    if (low is not None and v < low) or (high is not None and v > high):
        raise InputError(f"{name} must be an integer in {allowed}, got {value!r}", name, value)
    return v


def check_points(name: str, points: Any, dim: int = 3, min_rows: int = 1) -> np.ndarray:
    """``points`` as a finite float array of shape ``(N, dim)``, ``N >= min_rows``.

    A single point of shape ``(dim,)`` becomes ``(1, dim)``.
    """
    try:
        p = np.array(points, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be an array of shape (N, {dim}), got {points!r}",
                         name, points) from None
    if p.ndim == 1 and p.size == dim:
        p = p.reshape(1, dim)
    if p.ndim != 2 or p.shape[1] != dim or p.shape[0] < min_rows:
        raise InputError(f"{name} must have shape (N, {dim}) with N >= {min_rows}, "
                         f"got {p.shape}", name, points)
    if not np.all(np.isfinite(p)):
        raise InputError(f"{name} contains non-finite values (NaN or inf)", name, points)
    return p


def check_transform(name: str, T: Any) -> np.ndarray:
    """``T`` as a finite ``(4, 4)`` homogeneous transform with a proper rotation."""
    try:
        M = np.array(T, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a (4, 4) transform, got {T!r}", name, T) from None
    if M.shape != (4, 4) or not np.all(np.isfinite(M)):
        raise InputError(f"{name} must be a finite (4, 4) transform, got shape {M.shape}",
                         name, T)
    R = M[:3, :3]
    if not np.allclose(R.T @ R, np.eye(3), atol=1e-6) or np.linalg.det(R) < 0:
        raise InputError(f"{name} must have a proper rotation (orthonormal, det +1)", name, T)
    if not np.allclose(M[3], [0.0, 0.0, 0.0, 1.0]):
        raise InputError(f"{name} must have last row (0, 0, 0, 1), got {M[3].tolist()}",
                         name, T)
    return M

"""Shared validation of numbers and arrays (like pytransform3d's ``check_*`` functions).

Every check takes the value's ``name`` and raises :class:`graspviz.errors.InputError`
(a ``ValueError``) whose message names the input, the value and the allowed range, or
returns the value normalised (a Python ``float``/``int``, a float ``ndarray``). Booleans
are never accepted as numbers (``True`` is not 1 m), nor are strings (``"0.1"``), complex
numbers or ``None``; a seed is always an explicit non-negative integer (graspviz never
draws unseeded random numbers).
"""

from __future__ import annotations

import math
from numbers import Integral, Real
from typing import Any

import numpy as np

from .errors import InputError

__all__ = ["check_array", "check_int", "check_points", "check_real", "check_seed",
           "check_transform", "short_repr"]
__all__ += ["range_text"]


def short_repr(value: Any, limit: int = 80) -> str:
    """``repr(value)`` cut to ``limit`` characters (a message never prints a 300-digit number
    or a whole array)."""
    if isinstance(value, np.ndarray):  # no full repr of a big array first
        with np.printoptions(threshold=8, edgeitems=2, precision=6):
            text = repr(value)
    else:
        text = repr(value)
    return text if len(text) <= limit else text[:limit - 5] + " ...)"


def _range_text(low: float | None, high: float | None, low_open: bool) -> str:
    lo = "-inf" if low is None else _number_text(low)
    hi = "inf" if high is None else _number_text(high)
    return f"{'(' if low_open or low is None else '['}{lo}, {hi}{')' if high is None else ']'}"


def _number_text(v: float) -> str:
    """``v`` in ``%g`` form, unless that would round an integer (4294967295, not 4.29497e+09)."""
    text = f"{v:g}"
    return str(v) if isinstance(v, int) and float(text) != v else text


def range_text(low: float | None, high: float | None, low_open: bool = False) -> str:
    """The interval ``[low, high]`` as messages print it (``(low, high]`` if ``low_open``;
    ``None`` is an open, infinite end)."""
    return _range_text(low, high, low_open)


def check_real(name: str, value: Any, low: float | None = None, high: float | None = None,
               unit: str = "", low_open: bool = False) -> float:
    """``value`` as a finite ``float`` in ``[low, high]`` (``(low, high]`` if ``low_open``).

    Rejects booleans, strings, NaN and infinities. ``unit`` (``"m"``, ``"rad"``) goes into
    the message.
    """
    allowed = _range_text(low, high, low_open) + (f" {unit}" if unit else "")
    if isinstance(value, bool | np.bool_) or not isinstance(value, Real):
        raise InputError(f"{name} must be a real number in {allowed}, got "
                         f"{short_repr(value)}", name, value)
    try:
        v = float(value)
    except OverflowError:  # an int beyond the float range
        v = math.inf
    if (not math.isfinite(v) or (low is not None and (v <= low if low_open else v < low))
            or (high is not None and v > high)):
        raise InputError(f"{name} must be in {allowed}, got {short_repr(value)}", name, value)
    return v


def check_int(name: str, value: Any, low: int | None = None, high: int | None = None) -> int:
    """``value`` as an ``int`` in ``[low, high]``; rejects booleans and floats."""
    allowed = _range_text(low, high, False)
    if isinstance(value, bool | np.bool_) or not isinstance(value, Integral):
        raise InputError(f"{name} must be an integer in {allowed}, got {short_repr(value)}",
                         name, value)
    v = int(value)
    if (low is not None and v < low) or (high is not None and v > high):
        raise InputError(f"{name} must be an integer in {allowed}, got {short_repr(value)}",
                         name, value)
    return v


def check_seed(name: str, seed: Any) -> int:
    """A random seed: an ``int >= 0`` (booleans and ``None`` are refused: graspviz never
    draws unseeded random numbers, so a run always repeats under the same seed)."""
    if seed is None:
        raise InputError(f"{name} must be an integer >= 0, got None: graspviz never draws "
                         f"unseeded random numbers (pass one, e.g. {name}=0)", name, seed)
    return check_int(name, seed, low=0)


def _is_real(v: Any) -> bool:
    return isinstance(v, Real) and not isinstance(v, bool | np.bool_)


def _real_array(name: str, value: Any, what: str) -> np.ndarray:
    """``value`` as a float array if every entry is a real number (not a bool or string).

    A list is inspected element by element (``[True, 0.5]`` would otherwise become
    ``[1.0, 0.5]``); an ``ndarray`` by its dtype.
    """
    if value is None or isinstance(value, str | bytes | dict | set):
        raise InputError(f"{name} must be {what}, got {short_repr(value)}", name, value)

    def refused() -> InputError:  # built only on failure: repr of a big array is slow
        return InputError(f"{name} must be {what} (real numbers, not booleans, strings or "
                          f"complex numbers), got {short_repr(value)}", name, value)

    try:
        if isinstance(value, np.ndarray):
            if value.dtype.kind in "iuf":
                return value.astype(float)
            if value.dtype.kind == "O" and all(_is_real(v) for v in value.ravel()):
                return value.astype(float)
            raise refused()
        items = np.asarray(value, dtype=object)  # keeps Python objects: a bool stays a bool
        if not all(_is_real(v) for v in items.ravel()):
            raise refused()
        return items.astype(float)
    except (TypeError, ValueError, OverflowError) as exc:
        if isinstance(exc, InputError):
            raise
        raise InputError(f"{name} must be {what}, got {short_repr(value)}", name, value) from None


def check_array(name: str, value: Any, shape: tuple[int, ...] | None = None, unit: str = "",
                finite: bool = True) -> np.ndarray:
    """``value`` as a float array of exactly ``shape`` (any shape if ``None``), finite unless
    ``finite=False``.

    Every entry must be a real number: booleans, strings, complex numbers, ``None`` and
    dicts are refused, not converted.
    """
    what = ("an array" + (f" of shape {tuple(shape)}" if shape is not None else "")
            + " of " + ("finite " if finite else "") + "real numbers"
            + (f" ({unit})" if unit else ""))
    a = _real_array(name, value, what)
    if shape is not None and a.shape != tuple(shape):
        raise InputError(f"{name} must have shape {tuple(shape)}, got {a.shape}", name, value)
    if finite and not np.all(np.isfinite(a)):
        bad = [int(i) for i in np.flatnonzero(~np.isfinite(a.ravel()))[:5]]
        raise InputError(f"{name} contains non-finite values (NaN or inf) at flat index "
                         f"{bad}", name, value)
    return a


def check_points(name: str, points: Any, dim: int = 3, min_rows: int = 1) -> np.ndarray:
    """``points`` as a finite float array of shape ``(N, dim)``, ``N >= min_rows``.

    A single point of shape ``(dim,)`` becomes ``(1, dim)``.
    """
    p = _real_array(name, points, f"an array of shape (N, {dim})")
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
    M = _real_array(name, T, "a (4, 4) transform")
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

"""Surflet sets: surface points with unit normals, the data contact warping works on.

A *surflet* is a surface point with its outward unit normal (Wahl, Hillenbrand and
Hirzinger 2003). Seed 001 B warps between "dense sets of range data points"; graspviz
samples them from its objects (:meth:`graspviz.objects.Shape.sample_surface`, area-uniform
and seeded) or takes them as given. :func:`as_surflets` turns either form into checked
arrays and raises :class:`graspviz.errors.WarpError` naming the value otherwise.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._checks import check_array, check_int, short_repr
from ..errors import InputError, WarpError

__all__ = ["MAX_POINTS", "MIN_SURFLETS", "NORMAL_TOLERANCE", "as_surflets", "facing"]

#: The fewest surflets a shape may have: the alignment samples pairs of surflets and needs
#: enough of them to vote (fewer than this is "tiny").
MIN_SURFLETS = 10

#: Most surflets per set (graspviz's bound, for objects' samples and given arrays alike):
#: the assignment's dense ``N_s x N_t`` float64 matrix is then at most 800 MB.
MAX_POINTS = 10_000

#: How far from 1 a normal's length may be (normals must be unit vectors).
NORMAL_TOLERANCE = 1e-3


def _array(name: str, value: Any) -> np.ndarray:
    """``value`` as a float array; strings, booleans, complex numbers and objects that are
    not real numbers are refused (a complex array would lose its imaginary part)."""
    try:
        return np.array(check_array(name, value, finite=False))
    except InputError:
        raise WarpError(f"{name} must be a numeric array of shape (N, 3) (real numbers, not "
                        f"booleans, strings or complex numbers), got {short_repr(value)}",
                        name, value, "(N, 3) real numbers") from None


def as_surflets(name: str, shape: Any, n_points: int = 1000, seed: int = 0,
                min_points: int = MIN_SURFLETS) -> tuple[np.ndarray, np.ndarray]:
    """``(points (N, 3), normals (N, 3))`` from an object or a surflet pair, checked.

    Parameters
    ----------
    name : str
        ``"source"`` or ``"target"``, used in error messages.
    shape : graspviz.objects.Shape or (points, normals)
        An object (``n_points`` surflets are sampled from it, world frame, with ``seed``)
        or a pair of arrays of shape ``(N, 3)``: points in metres and outward unit normals.
    n_points : int
        Samples drawn from an object (``MIN_SURFLETS`` to ``MAX_POINTS``); ignored for
        arrays.
    seed : int
        Sampling seed.
    min_points : int
        The fewest surflets accepted (the assignment alone works on any non-empty set).

    Raises
    ------
    WarpError
        Empty or tiny sets (fewer than ``min_points``, or fewer distinct points),
        strings, booleans or complex numbers, NaN or infinite values,
        normals not of unit length (within :data:`NORMAL_TOLERANCE`), points and normals of
        different shapes, or anything that is neither an object nor a pair of arrays.
    """
    if hasattr(shape, "sample_surface"):
        try:
            n = check_int("n_points", n_points, min_points, MAX_POINTS)
        except InputError as exc:
            raise WarpError(str(exc), "n_points", n_points,
                            f"an integer in [{min_points}, {MAX_POINTS}]") from None
        points, normals = shape.sample_surface(n, seed=seed)
        return np.asarray(points, dtype=float), np.asarray(normals, dtype=float)
    if not isinstance(shape, tuple | list) or len(shape) != 2:
        raise WarpError(f"{name} must be an object (graspviz.objects.Shape) or a pair "
                        f"(points (N, 3), normals (N, 3)), got {type(shape).__name__}",
                        name, shape, "a Shape or (points, normals)")
    points = _array(f"{name} points", shape[0])
    normals = _array(f"{name} normals", shape[1])
    for what, a in (("points", points), ("normals", normals)):
        if a.ndim != 2 or a.shape[1] != 3:
            raise WarpError(f"{name} {what} must have shape (N, 3), got {a.shape}",
                            f"{name} {what}", a.shape, "(N, 3)")
    if points.shape != normals.shape:
        raise WarpError(f"{name} points {points.shape} and normals {normals.shape} must have "
                        f"the same shape", f"{name} normals", normals.shape,
                        f"shape {points.shape}, one normal per point")
    if len(points) > MAX_POINTS:
        raise WarpError(f"{name} surflet set has {len(points)} surflets, at most {MAX_POINTS} "
                        f"(the assignment's matrix would need more than 1 GB)",
                        f"{name} points", len(points), f"N <= {MAX_POINTS} surflets")
    if len(points) < max(min_points, 1):
        what = "empty" if len(points) == 0 else f"too small ({len(points)} surflets)"
        raise WarpError(f"{name} surflet set is {what}", f"{name} points", len(points),
                        f"N >= {max(min_points, 1)} surflets")
    for what, a in (("points", points), ("normals", normals)):
        bad = ~np.all(np.isfinite(a), axis=1)
        if bad.any():
            i = int(np.argmax(bad))
            raise WarpError(f"{name} {what} contain {int(bad.sum())} non-finite row(s) (NaN "
                            f"or inf), first at index {i}: {a[i].tolist()}", f"{name} {what}",
                            a[i], "finite real numbers")
    distinct = len(np.unique(points, axis=0))
    if distinct < max(min_points, 1):
        raise WarpError(f"{name} surflet set has only {distinct} distinct points among its "
                        f"{len(points)} (repeated points give no pairs to vote with)",
                        f"{name} points", distinct,
                        f"at least {max(min_points, 1)} distinct points")
    length = np.linalg.norm(normals, axis=1)
    off = np.abs(length - 1.0) > NORMAL_TOLERANCE
    if off.any():
        i = int(np.argmax(np.abs(length - 1.0)))
        raise WarpError(f"{name} normals must be unit vectors: {int(off.sum())} are not, the "
                        f"worst at index {i} has length {length[i]:.6g}", f"{name} normals",
                        float(length[i]), f"length 1 +- {NORMAL_TOLERANCE:g}")
    return points, normals


def facing(points: np.ndarray, normals: np.ndarray, direction: Any,
           min_cos: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """The surflets whose normals face ``direction (3,)`` (``n . d > min_cos``).

    What a range camera looking along ``-direction`` sees of a convex part (a crude
    single-view scan, ignoring occlusion): the lesson's example of points the dummy of the
    assignment leaves unassigned.
    """
    d = np.asarray(direction, dtype=float).reshape(3)
    d = d / np.linalg.norm(d)
    keep = np.asarray(normals) @ d > min_cos
    return np.asarray(points)[keep], np.asarray(normals)[keep]

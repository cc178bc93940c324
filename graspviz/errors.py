"""One error hierarchy for graspviz: every failure has its own class, carrying its values.

Callers catch :class:`GraspvizError` for "graspviz refused this", or a subclass for one
kind of failure. Classes for bad input also subclass :class:`ValueError`, so code that
caught ``ValueError`` before keeps working. Each class stores the offending values as
attributes (metres, radians, file names, line numbers) beside a message that names them.

=========================  ===============================================================
class                      raised when
=========================  ===============================================================
:class:`InputError`        a value is out of its range or of the wrong type (``ValueError``)
:class:`CannotWrapError`   a cylinder is too large for the hand to wrap (seed 000)
:class:`DemoFileError`     a demonstrations file is malformed (file, line, column)
:class:`StageError`        a pipeline stage cannot run now (``RuntimeError``)
:class:`WarpError`         surflet sets that cannot be warped (seed 001 B): empty or tiny,
                           non-finite, normals not unit length, mismatched shapes
                           (``ValueError``)
=========================  ===============================================================

Later capabilities (contact warping, goal estimation, grasp quality) add their classes
here, so that a lesson can show any of them the same way.
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["CannotWrapError", "DemoFileError", "GraspvizError", "InputError", "StageError",
           "WarpError"]


class GraspvizError(Exception):
    """Base class of every error graspviz raises on purpose."""


class InputError(GraspvizError, ValueError):
    """A value is out of its allowed range or of the wrong type.

    Attributes
    ----------
    name : str or None
        The input's name (``"radius"``, ``"object_x"``), when there is one.
    value : object
        The offending value.
    """

    def __init__(self, message: str, name: str | None = None, value: object = None) -> None:
        self.name = name
        self.value = value
        super().__init__(message)


class CannotWrapError(InputError):
    """The cylinder is too large for the hand to wrap (seed 000).

    Attributes
    ----------
    radius : float
        The requested radius, metres.
    largest_radius : float
        The largest radius this hand wraps
        (see :func:`graspviz.preshape.largest_wrappable_radius`), metres.
    """

    def __init__(self, radius: float, largest_radius: float) -> None:
        self.radius = float(radius)
        self.largest_radius = float(largest_radius)
        super().__init__(
            f"radius = {radius * 1e3:.2f} mm is too large for this hand to wrap: the largest "
            f"radius it wraps (every link touching, fingertips past the cylinder's side) is "
            f"{largest_radius * 1e3:.2f} mm; allowed range 0 < radius <= "
            f"{largest_radius:.5f} m",
            name="radius", value=self.radius,
        )


class DemoFileError(InputError):
    """A malformed demonstrations file; the message names the file, line and column.

    Attributes
    ----------
    path : str
        The file.
    line : int or None
        1-based line number (CSV), or ``None``.
    column : int, str or None
        Column number or name, or ``None``.
    """

    def __init__(self, path: str | Path, message: str, line: int | None = None,
                 column: int | str | None = None) -> None:
        self.path, self.line, self.column = str(path), line, column
        where = str(path)
        if line is not None:
            where += f", line {line}"
        if column is not None:
            where += f", column {column}"
        super().__init__(f"{where}: {message}", name=str(path))


class StageError(GraspvizError, RuntimeError):
    """A stage could not run with the current inputs (the message says why).

    Attributes
    ----------
    stage : str or None
        The stage's name, when the error concerns one stage.
    """

    def __init__(self, message: str, stage: str | None = None) -> None:
        self.stage = stage
        super().__init__(message)


class WarpError(InputError):
    """Surflet sets that contact warping cannot use (seed 001 B); the message names the value.

    Raised for an empty or too small point set, NaN or infinite coordinates, normals that
    are not unit length, points and normals of different shapes, and bad warp settings.

    Attributes
    ----------
    name : str
        What is wrong, e.g. ``"source normals"`` or ``"n_points"``.
    value : object
        The offending value (an array, a number, a shape).
    allowed : str
        The allowed range or form, e.g. ``"(N, 3) with N >= 10"``.
    """

    def __init__(self, message: str, name: str, value: object = None, allowed: str = "") -> None:
        self.allowed = allowed
        super().__init__(message + (f"; allowed: {allowed}" if allowed else ""), name, value)

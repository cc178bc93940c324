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
:class:`DataFileError`     a data file (JSON) is missing, too large or malformed (file, line,
                           column)
:class:`DemoFileError`     a demonstrations file is malformed (file, line, column)
:class:`DemoDataError`     a demonstrations dataset holds a bad value (field, index)
:class:`StageError`        a pipeline stage cannot run now (``RuntimeError``)
``RecordingFileError``     a human recording file is malformed (seed 002)
``SegmentationError``      a recording's movement cannot be segmented (seed 002)
:class:`WarpError`         surflet sets that cannot be warped (seed 001 B): empty or tiny,
                           non-finite, normals not unit length, mismatched shapes
                           (``ValueError``)
=========================  ===============================================================

Later capabilities (contact warping, goal estimation, grasp quality) add their classes
here, so that a lesson can show any of them the same way.
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["CannotWrapError", "DataFileError", "DemoDataError", "DemoFileError", "GraspvizError",
           "InputError", "RecordingFileError", "SegmentationError", "StageError", "WarpError"]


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
            f"radius = {_mm(self.radius)} is too large for this hand to wrap: the largest "
            f"radius it wraps (every finger's tip past the cylinder's side) is "
            f"{_mm(self.largest_radius)}; allowed range 0 < radius <= "
            f"{self.largest_radius:.5g} m",
            name="radius", value=self.radius,
        )


def _mm(metres: float) -> str:
    """A length for a message: millimetres with two decimals, or (huge or tiny, not finite)
    metres in short scientific notation, never hundreds of digits."""
    if 1e-3 <= abs(metres) < 1e3:
        return f"{metres * 1e3:.2f} mm"
    return f"{metres:.3g} m"


class DataFileError(InputError):
    """A file graspviz cannot read: missing, too large, not UTF-8, or malformed; the message
    names the file, line and column.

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


class DemoFileError(DataFileError):
    """A malformed demonstrations file; the message names the file, line and column (as
    :class:`DataFileError`, whose attributes it has)."""


class DemoDataError(InputError):
    """A demonstrations dataset holds a bad value: where it is, as the loaders need it.

    The file readers turn it into a :class:`DemoFileError` naming the file, the line (from
    ``index``) and the column (``column``).

    Attributes
    ----------
    field : str
        The dataset's field (``"q"``, ``"wrist"``, ``"object_size"``, ``"joint_names"``...).
    index : tuple of int
        Where in the field: ``(demo, step, ...)`` for per-sample fields, ``(demo,)`` for
        per-demonstration fields, ``()`` for the whole field.
    column : str or None
        The CSV column the value comes from (a joint name, ``"wrist_qx"``), if one.
    """

    def __init__(self, message: str, field: str, index: tuple[int, ...] = (),
                 column: str | None = None, value: object = None) -> None:
        self.field, self.index, self.column = field, tuple(int(i) for i in index), column
        super().__init__(message, name=field, value=value)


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


class RecordingFileError(DemoFileError):
    """A malformed human reach-to-grasp recording file (seed 002); the message names the
    file, line and column (as :class:`DemoFileError`, whose attributes it has)."""


class SegmentationError(InputError):
    """A recording whose movement cannot be segmented (seed 002, Sec. III-B).

    Attributes
    ----------
    threshold : float
        The wrist speed threshold, m/s.
    peak_speed : float
        The recording's largest filtered wrist speed, m/s.
    """

    def __init__(self, message: str, threshold: float, peak_speed: float) -> None:
        self.threshold = float(threshold)
        self.peak_speed = float(peak_speed)
        super().__init__(message, name="threshold", value=self.threshold)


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

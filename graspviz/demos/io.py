"""File formats of demonstrations datasets: ``.npz`` and CSV (seed 001, Sec. II-A data).

Writers take a dataset's fields by name (the keywords of
:class:`graspviz.demos.Demonstrations`); readers check a file, then build the dataset with
the class they are given, so this module does not depend on the dataset class (which
delegates its ``save_*`` methods and :meth:`~graspviz.demos.Demonstrations.load` here).
Malformed files raise :class:`~graspviz.errors.DemoFileError` (a ``ValueError``) naming
the file, the line and the column.

``.npz`` (:func:`write_npz` / :func:`read_npz`): one array per field, keys as the field
names, strings as unicode arrays, no pickles. The reader opens only the arrays it needs
(:data:`NPZ_KEYS`, ``hand``, ``format``) and refuses, before decompressing it, an array
whose declared size exceeds :data:`MAX_ARRAY_BYTES` (256 MiB; a 1 MB file can declare
gigabytes of zeros), or arrays declaring more than ``graspviz._files.MAX_NPZ_BYTES`` in all:
the file readers of every format are those of :mod:`graspviz._files`.

CSV (:func:`write_csv` / :func:`read_csv`), one row per time step::

    # graspviz demonstrations, format 1
    # hand: humanlike
    # units: radians, metres, seconds; wrist pose = x y z qx qy qz qw (Pinocchio XYZQUAT)
    demo,subject,grasp_type,object,object_size,source,t_preshape,t,wrist_x,wrist_y,\
wrist_z,wrist_qx,wrist_qy,wrist_qz,wrist_qw,<joint 1>,...,<joint n>

The file is UTF-8 text (a byte-order mark is accepted). Lines starting with ``#`` before
the header are comments (``# hand: <name>`` is read: it must be ``humanlike``). Columns are
read **by name**, in any order: the fixed columns above and one column per joint of the
human-like hand, each exactly once (an unknown or missing name is refused). ``demo`` is
an integer; the rows of one demonstration are contiguous, in increasing ``t``, and repeat
its ``subject``, ``grasp_type``, ``object``, ``object_size`` (metres: the radius or
half-width the hand closes on), ``source`` and ``t_preshape`` (seconds, the time the
preshape is reached; ``nan`` if unknown). Every demonstration has the same number of
rows. The values are checked as :class:`graspviz.demos.Demonstrations` checks them (joint
limits, unit quaternions, positive sizes), each error naming the file, line and column.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from typing import Any, TypeVar

import numpy as np

from .. import _files
from .._checks import short_repr
from ..errors import DemoDataError, DemoFileError

#: Fixed leading CSV columns, in order (then one column per joint).
CSV_COLUMNS: tuple[str, ...] = (
    "demo", "subject", "grasp_type", "object", "object_size", "source", "t_preshape", "t",
    "wrist_x", "wrist_y", "wrist_z", "wrist_qx", "wrist_qy", "wrist_qz", "wrist_qw")
CSV_MAGIC = "# graspviz demonstrations, format 1"
#: Arrays every ``.npz`` dataset holds (``hand`` and ``format`` are optional).
NPZ_KEYS: tuple[str, ...] = ("q", "t", "wrist", "subject", "grasp_type", "object_name",
                             "object_size", "t_preshape", "source", "joint_names")

#: Largest array (declared uncompressed size, bytes) the ``.npz`` reader decompresses.
MAX_ARRAY_BYTES = 256 * 2**20
#: Largest CSV field, characters (the ``csv`` module's own default limit).
MAX_FIELD_CHARS = 131072
#: Longest CSV line, characters (a row of 50 joints needs about 2 000).
MAX_LINE_CHARS = 2**20
#: Largest CSV file, bytes (read whole: the text takes about as much memory again).
MAX_CSV_BYTES = 2**30

#: The dataset a reader builds (the class given as ``build``).
D = TypeVar("D")


def write_npz(path: str | Path, fields: Mapping[str, Any]) -> Path:
    """Write a dataset's ``fields`` to ``path`` (``.npz``, no pickles); returns the path.

    ``fields``: the dataset's fields by name, as :class:`graspviz.demos.Demonstrations`
    holds them (``q`` of shape ``(n_demos, n_steps, n_joints)`` radians, ``t`` seconds,
    ``wrist`` XYZQUAT, ...).
    """
    f = fields
    path = Path(path)
    np.savez_compressed(
        path, q=f["q"], t=f["t"], wrist=f["wrist"], subject=f["subject"],
        grasp_type=np.array(f["grasp_type"], dtype=str),
        object_name=np.array(f["object_name"], dtype=str), object_size=f["object_size"],
        t_preshape=f["t_preshape"], source=np.array(f["source"], dtype=str),
        joint_names=np.array(f["joint_names"], dtype=str), hand=np.array(f["hand"]),
        format=np.array(1))
    return path if path.suffix == ".npz" else path.with_name(path.name + ".npz")


def write_csv(path: str | Path, fields: Mapping[str, Any]) -> Path:
    """Write a dataset's ``fields`` as CSV, one row per time step (layout above)."""
    f = fields
    path = Path(path)
    n_demos, n_steps = np.shape(f["q"])[:2]
    with path.open("w", newline="") as fh:
        fh.write(CSV_MAGIC + "\n")
        fh.write(f"# hand: {f['hand']}\n")
        fh.write("# units: radians, metres, seconds; wrist pose = x y z qx qy qz qw "
                 "(Pinocchio XYZQUAT)\n")
        writer = csv.writer(fh, lineterminator="\n")
        writer.writerow(list(CSV_COLUMNS) + list(f["joint_names"]))
        for d in range(n_demos):
            head = [d, int(f["subject"][d]), f["grasp_type"][d], f["object_name"][d],
                    repr(float(f["object_size"][d])), f["source"][d],
                    repr(float(f["t_preshape"][d]))]
            for k in range(n_steps):
                nums = [f["t"][d, k], *f["wrist"][d, k], *f["q"][d, k]]
                writer.writerow(head + [repr(float(v)) for v in nums])
    return path


def _check_path(path: Path) -> None:
    _files.check_file(path, DemoFileError)


def _read_bytes(path: Path, limit: int) -> bytes:
    return _files.read_bytes(path, limit, DemoFileError, "graspviz.demos.io.MAX_CSV_BYTES")


def _npz_arrays(path: Path, limit: int) -> dict[str, np.ndarray]:
    return _files.read_npz(path, (*NPZ_KEYS, "hand", "format"), DemoFileError,
                           max_array_bytes=limit, limit_name="graspviz.demos.io.MAX_ARRAY_BYTES")


def _kind(arr: np.ndarray, kinds: str) -> bool:
    return arr.dtype.kind in kinds


def read_npz(path: str | Path, build: Callable[..., D],
             max_array_bytes: int = MAX_ARRAY_BYTES) -> D:
    """Read a dataset written by :func:`write_npz`: ``build(**fields)``.

    ``build`` is the dataset class (:class:`graspviz.demos.Demonstrations`); a
    ``ValueError`` it raises becomes a :class:`DemoFileError` naming the array. Only the
    arrays of :data:`NPZ_KEYS` (and ``hand``, ``format``) are read; an array whose
    declared size exceeds ``max_array_bytes`` is refused before it is decompressed.

    Raises
    ------
    DemoFileError
        If the file is missing, not an ``.npz`` (a directory, a renamed ``.npy``, damaged),
        lacks a key, holds an array too large, of the wrong type (numbers for names,
        booleans or strings for numbers, pickles) or shape, or values the dataset refuses;
        the message names the file and the array (as column).
    """
    path = Path(path)
    arrays = _npz_arrays(path, max_array_bytes)
    missing = [k for k in NPZ_KEYS if k not in arrays]
    if missing:
        raise DemoFileError(path, f"missing array(s) {missing}; expected {list(NPZ_KEYS)}")
    kw: dict[str, Any] = {}
    for k in ("grasp_type", "object_name", "source", "joint_names"):
        arr = arrays[k]
        if not _kind(arr, "U") or arr.ndim != 1:
            raise DemoFileError(path, f"array must be a 1-D array of strings, got dtype "
                                f"{arr.dtype}, shape {arr.shape}", column=k)
        kw[k] = [str(x) for x in arr]
    for k in ("q", "t", "wrist", "subject", "object_size", "t_preshape"):
        arr = arrays[k]
        if not _kind(arr, "iuf"):
            raise DemoFileError(path, f"array must hold real numbers, got dtype {arr.dtype}",
                                column=k)
        kw[k] = arr
    if "format" in arrays:
        fmt = arrays["format"]
        if fmt.shape != () or not _kind(fmt, "iu") or int(fmt) != 1:
            raise DemoFileError(path, f"unknown format {short_repr(fmt)}; this reader knows "
                                "format 1", column="format")
    if "hand" in arrays:  # else the dataset's default hand
        hand = arrays["hand"]
        if hand.shape != () or not _kind(hand, "U"):
            raise DemoFileError(path, f"array must be one string, got dtype {hand.dtype}, "
                                f"shape {hand.shape}", column="hand")
        kw["hand"] = str(hand)
    try:
        return build(**kw)
    except DemoDataError as exc:
        raise DemoFileError(path, str(exc), column=exc.field) from exc
    except ValueError as exc:
        name = str(exc).split()[0]
        raise DemoFileError(path, str(exc), column=name if name in NPZ_KEYS else None) from exc


def _csv_text(path: Path) -> str:
    """The file's text: UTF-8 (a byte-order mark is dropped), else a clear DemoFileError."""
    return _files.read_text(path, MAX_CSV_BYTES, DemoFileError, "graspviz.demos.io.MAX_CSV_BYTES")


def read_csv(path: str | Path, build: Callable[..., D]) -> D:
    """Read a dataset in the CSV layout above: ``build(**fields)``.

    ``build`` is the dataset class (:class:`graspviz.demos.Demonstrations`); the values
    it refuses (:class:`~graspviz.errors.DemoDataError`) become a :class:`DemoFileError`
    naming the line and column they came from.

    Raises
    ------
    DemoFileError
        For a missing file or a directory, a file over :data:`MAX_CSV_BYTES`, text that is
        not UTF-8, a bad header (missing,
        repeated or unknown columns), a line over :data:`MAX_LINE_CHARS` or a field over
        :data:`MAX_FIELD_CHARS` characters, a
        row with the wrong number of fields, a value that is not a finite number
        (``t_preshape`` and ``object_size`` may be ``nan``), metadata that changes within
        a demonstration, non-contiguous demonstrations, time stamps that do not increase,
        demonstrations of different lengths, or a value the dataset refuses (joint limits,
        unit quaternions, sizes, subjects). The message names the file, the line (1-based)
        and the column (1-based, with its name).
    """
    path = Path(path)
    text = _csv_text(path)
    lines = io.StringIO(text, newline="")
    hand: dict[str, str] = {}  # {"hand": name} from a "# hand:" comment; else the default
    hand_line = None
    lineno = 0
    first = ""
    for raw in lines:
        lineno += 1
        if len(raw) > MAX_LINE_CHARS:
            raise DemoFileError(path, f"line is longer than {MAX_LINE_CHARS} characters",
                                line=lineno)
        if raw.startswith("#"):
            comment = raw[1:].strip()
            if comment.startswith("hand:"):
                hand, hand_line = {"hand": comment.split(":", 1)[1].strip()}, lineno
            continue
        if raw.strip():
            first = raw
            break
    if not first:
        raise DemoFileError(path, "no header row (expected columns "
                            f"{','.join(CSV_COLUMNS)},<joint names>)", line=lineno + 1)
    header_line = lineno
    rows = csv.reader(_checked_lines(path, first, lines, header_line))

    def where(col: int) -> str:
        return f"{col + 1} ({header[col]})"

    try:
        header = [h.strip() for h in next(rows)]
    except csv.Error as exc:
        raise DemoFileError(path, f"unreadable header ({exc})", line=header_line) from None
    index: dict[str, int] = {}
    for i, name in enumerate(header):
        if name in index:
            raise DemoFileError(path, f"column {name!r} appears twice (columns "
                                f"{index[name] + 1} and {i + 1})", line=header_line,
                                column=f"{i + 1} ({name})")
        index[name] = i
    missing = [c for c in CSV_COLUMNS if c not in index]
    if missing:
        i = CSV_COLUMNS.index(missing[0])  # point at what stands where the layout has it
        instead = header[i] if i < len(header) and header[i] not in CSV_COLUMNS else None
        raise DemoFileError(path, f"header lacks column(s) {missing}: the columns are "
                            f"{','.join(CSV_COLUMNS)},<joint names>, in any order"
                            + (f"; column {i + 1} is {short_repr(instead)}" if instead is not
                               None else ""), line=header_line,
                            column=None if instead is None else f"{i + 1} ({instead})")
    joints = [h for h in header if h not in CSV_COLUMNS]
    if not joints:
        raise DemoFileError(path, "no joint columns after the fixed columns",
                            line=header_line, column=len(header) + 1)
    for name in joints:
        if not name:
            raise DemoFileError(path, "a column has an empty name", line=header_line,
                                column=index[name] + 1)
    c = {name: index[name] for name in CSV_COLUMNS}
    value_cols = [c["t"]] + [c[w] for w in CSV_COLUMNS[8:]] + [index[j] for j in joints]
    nan_ok = {c["object_size"], c["t_preshape"]}

    def number(value: str, line: int, col: int, kind: type = float) -> float:
        try:
            v = int(value) if kind is int else float(value)
        except ValueError:
            what = "an integer" if kind is int else "a number"
            raise DemoFileError(path, f"{short_repr(value)} is not {what}", line=line,
                                column=where(col)) from None
        if kind is float and not math.isfinite(v) and not (col in nan_ok and math.isnan(v)):
            raise DemoFileError(path, f"{value!r} is not a finite number", line=line,
                                column=where(col))
        return v

    meta_cols = [c[k] for k in ("subject", "grasp_type", "object", "object_size", "source",
                                "t_preshape")]
    demos: list[dict] = []
    ids: list[int] = []
    line = header_line
    while True:
        try:
            row = next(rows)
        except StopIteration:
            break
        except csv.Error as exc:
            raise DemoFileError(path, f"unreadable CSV ({exc}; the limit is "
                                f"{MAX_FIELD_CHARS} characters per field)",
                                line=header_line + rows.line_num - 1) from None
        line = header_line + rows.line_num - 1  # the line the row ends on
        if not row or all(not f.strip() for f in row):
            continue
        if len(row) != len(header):
            raise DemoFileError(path, f"row has {len(row)} fields, the header has {len(header)}",
                                line=line, column=min(len(row), len(header)) + 1)
        demo = int(number(row[c["demo"]], line, c["demo"], int))
        meta = (int(number(row[c["subject"]], line, c["subject"], int)), row[c["grasp_type"]],
                row[c["object"]], number(row[c["object_size"]], line, c["object_size"]),
                row[c["source"]], number(row[c["t_preshape"]], line, c["t_preshape"]))
        values = [number(row[k], line, k) for k in value_cols]
        if not ids or ids[-1] != demo:
            if demo in ids:
                raise DemoFileError(path, f"rows of demo {demo} are not contiguous", line=line,
                                    column=where(c["demo"]))
            ids.append(demo)
            demos.append({"meta": meta, "meta_line": line, "rows": [], "lines": []})
        current = demos[-1]
        for col, a, b in zip(meta_cols, meta, current["meta"], strict=True):
            same = (a == b) or (isinstance(a, float) and math.isnan(a) and math.isnan(b))
            if not same:
                raise DemoFileError(path, f"{header[col]} changes within demo {demo} "
                                    f"({b!r} on line {current['meta_line']}, {a!r} here)",
                                    line=line, column=where(col))
        if current["rows"] and values[0] <= current["rows"][-1][0]:
            raise DemoFileError(path, f"t must increase within demo {demo}", line=line,
                                column=where(c["t"]))
        current["rows"].append(values)
        current["lines"].append(line)
    if not demos:
        raise DemoFileError(path, "no data rows after the header", line=header_line + 1)
    n_steps = len(demos[0]["rows"])
    for d, demo in zip(ids, demos, strict=True):
        if len(demo["rows"]) != n_steps:
            raise DemoFileError(path, f"demo {d} has {len(demo['rows'])} rows, demo {ids[0]} "
                                f"has {n_steps}; all demonstrations need the same number",
                                line=demo["meta_line"], column=where(c["demo"]))
    data = np.array([demo["rows"] for demo in demos], dtype=float)
    try:
        return build(
            q=data[:, :, 8:], t=data[:, :, 0], wrist=data[:, :, 1:8],
            subject=[m["meta"][0] for m in demos], grasp_type=[m["meta"][1] for m in demos],
            object_name=[m["meta"][2] for m in demos],
            object_size=[m["meta"][3] for m in demos], source=[m["meta"][4] for m in demos],
            t_preshape=[m["meta"][5] for m in demos], joint_names=joints, **hand)
    except DemoDataError as exc:
        if exc.field == "hand":
            raise DemoFileError(path, str(exc), line=hand_line) from exc
        if exc.field == "joint_names":
            col = index.get(exc.column) if exc.column is not None else None
            raise DemoFileError(path, str(exc), line=header_line,
                                column=None if col is None else where(col)) from exc
        at = None
        if exc.index:
            d = exc.index[0]
            at = demos[d]["lines"][exc.index[1]] if len(exc.index) > 1 else demos[d]["meta_line"]
        col = index.get(exc.column) if exc.column is not None else None
        raise DemoFileError(path, str(exc), line=at,
                            column=None if col is None else where(col)) from exc
    except ValueError as exc:
        raise DemoFileError(path, str(exc)) from exc


def _checked_lines(path: Path, first: str, rest: Iterator[str], first_line: int
                   ) -> Iterator[str]:
    """``first`` then ``rest``, refusing a line over :data:`MAX_LINE_CHARS` characters
    before the ``csv`` module splits it (a 50 MB line of commas is 25 million fields)."""
    yield first
    for lineno, line in enumerate(rest, start=first_line + 1):
        if len(line) > MAX_LINE_CHARS:
            raise DemoFileError(path, f"line is longer than {MAX_LINE_CHARS} characters",
                                line=lineno)
        yield line


def read(path: str | Path, build: Callable[..., D]) -> D:
    """Read a ``.npz`` or ``.csv`` dataset, chosen by the file's suffix."""
    path = Path(path)
    if path.suffix.lower() == ".npz":
        return read_npz(path, build)
    if path.suffix.lower() == ".csv":
        return read_csv(path, build)
    raise DemoFileError(path, f"unknown suffix {path.suffix!r}; use .npz or .csv")

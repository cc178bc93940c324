"""File formats of demonstrations datasets: ``.npz`` and CSV (seed 001, Sec. II-A data).

Writers take a dataset's fields by name (the keywords of
:class:`graspviz.demos.Demonstrations`); readers check a file, then build the dataset with
the class they are given, so this module does not depend on the dataset class (which
delegates its ``save_*`` methods and :meth:`~graspviz.demos.Demonstrations.load` here).
Malformed files raise :class:`~graspviz.errors.DemoFileError` (a ``ValueError``) naming
the file, the line and the column.

``.npz`` (:func:`write_npz` / :func:`read_npz`): one array per field, keys as the field
names, strings as unicode arrays, no pickles.

CSV (:func:`write_csv` / :func:`read_csv`), one row per time step::

    # graspviz demonstrations, format 1
    # hand: humanlike
    # units: radians, metres, seconds; wrist pose = x y z qx qy qz qw (Pinocchio XYZQUAT)
    demo,subject,grasp_type,object,object_size,source,t_preshape,t,wrist_x,wrist_y,\
wrist_z,wrist_qx,wrist_qy,wrist_qz,wrist_qw,<joint 1>,...,<joint n>

Lines starting with ``#`` before the header are comments (``# hand: <name>`` is read).
``demo`` is an integer; the rows of one demonstration are contiguous, in increasing ``t``,
and repeat its ``subject``, ``grasp_type``, ``object``, ``object_size`` (metres: the
radius or half-width the hand closes on), ``source`` and ``t_preshape`` (seconds, the time
the preshape is reached; ``nan`` if unknown). Every demonstration has the same number of
rows. The joint columns are the hand's joint names.
"""

from __future__ import annotations

import csv
import math
import zipfile
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any, TypeVar

import numpy as np

from ..errors import DemoFileError

#: Fixed leading CSV columns, in order (then one column per joint).
CSV_COLUMNS: tuple[str, ...] = (
    "demo", "subject", "grasp_type", "object", "object_size", "source", "t_preshape", "t",
    "wrist_x", "wrist_y", "wrist_z", "wrist_qx", "wrist_qy", "wrist_qz", "wrist_qw")
CSV_MAGIC = "# graspviz demonstrations, format 1"
#: Arrays every ``.npz`` dataset holds (``hand`` and ``format`` are optional).
NPZ_KEYS: tuple[str, ...] = ("q", "t", "wrist", "subject", "grasp_type", "object_name",
                             "object_size", "t_preshape", "source", "joint_names")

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


def read_npz(path: str | Path, build: Callable[..., D]) -> D:
    """Read a dataset written by :func:`write_npz`: ``build(**fields)``.

    ``build`` is the dataset class (:class:`graspviz.demos.Demonstrations`); a
    ``ValueError`` it raises becomes a :class:`DemoFileError` naming the array.

    Raises
    ------
    DemoFileError
        If the file is missing, not an ``.npz``, lacks a key or holds arrays of the wrong
        shape or non-finite values; the message names the file and the array (as column).
    """
    path = Path(path)
    if not path.exists():
        raise DemoFileError(path, "no such file")
    try:
        with np.load(path, allow_pickle=False) as npz:
            arrays = {k: npz[k] for k in npz.files}
    except (zipfile.BadZipFile, OSError, ValueError, EOFError) as exc:
        raise DemoFileError(path, f"not a readable .npz file ({exc})") from exc
    missing = [k for k in NPZ_KEYS if k not in arrays]
    if missing:
        raise DemoFileError(path, f"missing array(s) {missing}; expected {list(NPZ_KEYS)}")
    kw = {k: arrays[k] for k in NPZ_KEYS}
    for k in ("grasp_type", "object_name", "source", "joint_names"):
        kw[k] = [str(x) for x in np.atleast_1d(kw[k])]
    for k in ("q", "t", "wrist", "object_size", "t_preshape"):
        if not np.issubdtype(kw[k].dtype, np.number):
            raise DemoFileError(path, f"array must be numeric, got dtype {kw[k].dtype}",
                                column=k)
    if "hand" in arrays:  # else the dataset's default hand
        kw["hand"] = str(arrays["hand"])
    try:
        return build(**kw)
    except ValueError as exc:
        name = str(exc).split()[0]
        raise DemoFileError(path, str(exc), column=name if name in NPZ_KEYS else None) from exc


def read_csv(path: str | Path, build: Callable[..., D]) -> D:
    """Read a dataset in the CSV layout above: ``build(**fields)``.

    ``build`` is the dataset class (:class:`graspviz.demos.Demonstrations`); a
    ``ValueError`` it raises becomes a :class:`DemoFileError` naming the file.

    Raises
    ------
    DemoFileError
        For a missing file, a bad header (wrong or missing columns), a row with the wrong
        number of fields, a value that is not a finite number (``t_preshape`` and
        ``object_size`` may be ``nan``), metadata that changes within a demonstration,
        non-contiguous demonstrations, time stamps that do not increase, or demonstrations
        of different lengths. The message names the file, the line (1-based) and the
        column (1-based, with its name).
    """
    path = Path(path)
    if not path.exists():
        raise DemoFileError(path, "no such file")
    hand: dict[str, str] = {}  # {"hand": name} from a "# hand:" comment; else the default
    with path.open(newline="") as fh:
        lines = fh.read().splitlines()
    lineno = 0
    while lineno < len(lines) and lines[lineno].startswith("#"):
        text = lines[lineno][1:].strip()
        if text.startswith("hand:"):
            hand = {"hand": text.split(":", 1)[1].strip()}
        lineno += 1
    if lineno >= len(lines):
        raise DemoFileError(path, "no header row (expected columns "
                            f"{','.join(CSV_COLUMNS)},<joint names>)", line=lineno + 1)
    header_line = lineno + 1
    rows = list(csv.reader(lines[lineno:]))
    header = [h.strip() for h in rows[0]]
    for i, name in enumerate(CSV_COLUMNS):
        if i >= len(header) or header[i] != name:
            got = header[i] if i < len(header) else "nothing"
            raise DemoFileError(path, f"header must start with {','.join(CSV_COLUMNS)}; "
                                f"expected {name!r}, got {got!r}", line=header_line,
                                column=f"{i + 1} ({name})")
    joints = header[len(CSV_COLUMNS):]
    if not joints:
        raise DemoFileError(path, "no joint columns after the fixed columns",
                            line=header_line, column=len(header) + 1)
    for i, name in enumerate(joints):
        if not name or name in joints[:i]:
            raise DemoFileError(path, f"joint column name {name!r} is empty or repeated",
                                line=header_line, column=len(CSV_COLUMNS) + i + 1)
    nan_ok = {"object_size", "t_preshape"}

    def number(value: str, line: int, col: int, kind: type = float) -> float:
        name = header[col]
        try:
            v = kind(value) if kind is int else float(value)
        except ValueError:
            what = "an integer" if kind is int else "a number"
            raise DemoFileError(path, f"{value!r} is not {what}", line=line,
                                column=f"{col + 1} ({name})") from None
        if kind is float and not math.isfinite(v) and not (name in nan_ok and math.isnan(v)):
            raise DemoFileError(path, f"{value!r} is not a finite number", line=line,
                                column=f"{col + 1} ({name})")
        return v

    demos: list[dict] = []
    ids: list[int] = []
    for k, row in enumerate(rows[1:]):
        line = header_line + 1 + k
        if not row or all(not c.strip() for c in row):
            continue
        if len(row) != len(header):
            raise DemoFileError(path, f"row has {len(row)} fields, the header has {len(header)}",
                                line=line, column=min(len(row), len(header)) + 1)
        demo = int(number(row[0], line, 0, int))
        meta = (int(number(row[1], line, 1, int)), row[2], row[3], number(row[4], line, 4),
                row[5], number(row[6], line, 6))
        values = [number(v, line, 7 + i) for i, v in enumerate(row[7:])]
        if not ids or ids[-1] != demo:
            if demo in ids:
                raise DemoFileError(path, f"rows of demo {demo} are not contiguous", line=line,
                                    column="1 (demo)")
            ids.append(demo)
            demos.append({"meta": meta, "meta_line": line, "rows": []})
        current = demos[-1]
        for j, (a, b) in enumerate(zip(meta, current["meta"], strict=True)):
            same = (a == b) or (isinstance(a, float) and math.isnan(a) and math.isnan(b))
            if not same:
                col = [1, 2, 3, 4, 5, 6][j]
                raise DemoFileError(path, f"{header[col]} changes within demo {demo} "
                                    f"({b!r} on line {current['meta_line']}, {a!r} here)",
                                    line=line, column=f"{col + 1} ({header[col]})")
        if current["rows"] and values[0] <= current["rows"][-1][0]:
            raise DemoFileError(path, f"t must increase within demo {demo}", line=line,
                                column="8 (t)")
        current["rows"].append(values)
    if not demos:
        raise DemoFileError(path, "no data rows after the header", line=header_line + 1)
    n_steps = len(demos[0]["rows"])
    for d, demo in zip(ids, demos, strict=True):
        if len(demo["rows"]) != n_steps:
            raise DemoFileError(path, f"demo {d} has {len(demo['rows'])} rows, demo {ids[0]} "
                                f"has {n_steps}; all demonstrations need the same number",
                                line=demo["meta_line"], column="1 (demo)")
    data = np.array([demo["rows"] for demo in demos], dtype=float)
    try:
        return build(
            q=data[:, :, 8:], t=data[:, :, 0], wrist=data[:, :, 1:8],
            subject=[m["meta"][0] for m in demos], grasp_type=[m["meta"][1] for m in demos],
            object_name=[m["meta"][2] for m in demos],
            object_size=[m["meta"][3] for m in demos], source=[m["meta"][4] for m in demos],
            t_preshape=[m["meta"][5] for m in demos], joint_names=joints, **hand)
    except ValueError as exc:
        raise DemoFileError(path, str(exc)) from exc


def read(path: str | Path, build: Callable[..., D]) -> D:
    """Read a ``.npz`` or ``.csv`` dataset, chosen by the file's suffix."""
    path = Path(path)
    if path.suffix.lower() == ".npz":
        return read_npz(path, build)
    if path.suffix.lower() == ".csv":
        return read_csv(path, build)
    raise DemoFileError(path, f"unknown suffix {path.suffix!r}; use .npz or .csv")

"""Files of human reach-to-grasp recordings: CSV and ``.npz`` (seed 002, Sec. III-B data).

Malformed files raise :class:`graspviz.errors.RecordingFileError` (a ``ValueError``) naming
the file, the line and the column.

CSV (:func:`save_recording` / :func:`load_recording` with a ``.csv`` path), one row per
sample, positions in metres::

    # graspviz human recording, format 1
    # rate: 240
    # object: box size_x=0.084 size_y=0.052 size_z=0.154
    # T_object_to_world: 1 0 0 0  0 1 0 0.3  0 0 1 0.077  0 0 0 1
    # marker_offsets: 0.010 0.009 0.009 0.008 0.007
    # source: recorded: lab session 3
    # participant: 0
    # trial: 4
    frame,wrist_x,wrist_y,wrist_z,thumb_x,thumb_y,thumb_z,...,little_z

``rate`` (Hz), ``object`` (a :data:`graspviz.objects.OBJECT_TYPES` name and its sizes in
metres) and ``T_object_to_world`` (16 numbers, row-major) are required; the others default
to zero offsets, ``"recorded: <file name>"``, and -1. ``frame`` counts from 0 without
gaps.

``.npz``: arrays ``wrist (T, 3)``, ``fingertips (T, 5, 3)``, ``rate``, ``object_kind``,
``object_sizes`` (JSON), ``T_object_to_world``, ``marker_offsets``, ``source``,
``participant``, ``trial``, and for synthetic recordings the ground truth (``truth_*``);
no pickles.

Both formats are read through :mod:`graspviz._files` (the one hardened reader: size caps,
including the declared decompressed size of every ``.npz`` member, UTF-8 text, no pickles,
the file named in every error); a renamed ``.npy``, an array of the wrong type (strings
for numbers, a float participant, numbers for the object's kind) or shape is refused with
the file and the array named, and positions or speeds no hand reaches (a recording in
millimetres) with a message asking "units?" (see :class:`graspviz.human.Recording`).
"""

from __future__ import annotations

import csv
import dataclasses
import json
import math
from pathlib import Path

import numpy as np

from .. import _files
from ..errors import InputError, RecordingFileError
from ..objects import OBJECT_TYPES, make_object
from .recording import FINGERS, ContactTruth, Recording

__all__ = ["CSV_COLUMNS", "CSV_MAGIC", "load_recording", "object_sizes", "save_recording"]

CSV_MAGIC = "# graspviz human recording, format 1"
#: The CSV columns, in order.
CSV_COLUMNS: tuple[str, ...] = ("frame", "wrist_x", "wrist_y", "wrist_z", *(
    f"{f}_{c}" for f in FINGERS for c in "xyz"))
_NPZ_KEYS = ("wrist", "fingertips", "rate", "object_kind", "object_sizes", "T_object_to_world",
             "marker_offsets", "source", "participant", "trial")
_TRUTH_KEYS = ("truth_contact_frames", "truth_contacts", "truth_touching",
               "truth_transport_end_frame")
#: Largest CSV recording, bytes, and longest line, characters.
MAX_CSV_BYTES = 2**30
MAX_LINE_CHARS = 2**20
#: Largest array of an ``.npz`` recording (declared uncompressed size), bytes.
MAX_ARRAY_BYTES = 256 * 2**20
#: The kind of every ``.npz`` array: ``"f"`` real numbers (array), ``"r"`` one real number,
#: ``"i"`` one integer, ``"I"`` integers (array), ``"b"`` booleans (array), ``"s"`` one
#: string.
_NPZ_KINDS = {"wrist": "f", "fingertips": "f", "rate": "r", "object_kind": "s",
              "object_sizes": "s", "T_object_to_world": "f", "marker_offsets": "f",
              "source": "s", "participant": "i", "trial": "i", "truth_contact_frames": "I",
              "truth_contacts": "f", "truth_touching": "b", "truth_transport_end_frame": "i"}
_KIND_TEXT = {"f": "an array of real numbers", "r": "one real number", "i": "one integer",
              "I": "an array of integers", "b": "an array of booleans", "s": "one string"}


def object_sizes(obj) -> dict[str, float]:
    """An object's sizes by name (metres), as :func:`graspviz.objects.make_object` takes them."""
    return {f.name: float(getattr(obj, f.name)) for f in dataclasses.fields(obj)
            if f.name != "T_object_to_world"}


def _make_object(path, kind: str, sizes: dict, line: int | None = None):
    if kind not in OBJECT_TYPES:
        raise RecordingFileError(path, f"unknown object type {kind!r}; types are "
                                 f"{list(OBJECT_TYPES)}", line, "object")
    try:
        return make_object(kind, **sizes)
    except (TypeError, ValueError) as exc:
        raise RecordingFileError(path, f"bad sizes for a {kind}: {exc}", line,
                                 "object") from None


def save_recording(recording: Recording, path: str | Path) -> Path:
    """Write ``recording`` to ``path`` (``.csv`` or ``.npz``); returns the path."""
    path = Path(path)
    sizes = object_sizes(recording.obj)
    if path.suffix.lower() == ".npz":
        arrays = dict(wrist=recording.wrist, fingertips=recording.fingertips,
                      rate=np.float64(recording.rate), object_kind=np.str_(recording.obj.kind),
                      object_sizes=np.str_(json.dumps(sizes)),
                      T_object_to_world=recording.T_object_to_world,
                      marker_offsets=recording.marker_offsets, source=np.str_(recording.source),
                      participant=np.int64(recording.participant),
                      trial=np.int64(recording.trial))
        truth = recording.truth
        if truth is not None:
            arrays.update(truth_contact_frames=truth.contact_frames,
                          truth_contacts=truth.contacts, truth_touching=truth.touching,
                          truth_transport_end_frame=np.int64(truth.transport_end_frame))
        np.savez(path, **arrays)
        return path
    if path.suffix.lower() != ".csv":
        raise InputError(f"a recording file must end in .csv or .npz, got {path.name!r}",
                         "path", str(path))
    with path.open("w", newline="") as fh:
        fh.write(CSV_MAGIC + "\n")
        fh.write(f"# rate: {recording.rate!r}\n")
        fh.write(f"# object: {recording.obj.kind} "
                 + " ".join(f"{k}={v!r}" for k, v in sizes.items()) + "\n")
        fh.write("# T_object_to_world: " + " ".join(
            repr(float(v)) for v in recording.T_object_to_world.ravel()) + "\n")
        fh.write("# marker_offsets: " + " ".join(
            repr(float(v)) for v in recording.marker_offsets) + "\n")
        fh.write(f"# source: {recording.source}\n")
        fh.write(f"# participant: {recording.participant}\n# trial: {recording.trial}\n")
        writer = csv.writer(fh)
        writer.writerow(CSV_COLUMNS)
        flat = recording.fingertips.reshape(recording.n_frames, -1)
        for k in range(recording.n_frames):
            writer.writerow([k, *map(repr, map(float, recording.wrist[k])),
                             *map(repr, map(float, flat[k]))])
    return path


def _numbers(path, text: str, count: int, line: int, what: str) -> list[float]:
    parts = text.split()
    try:
        values = [float(p) for p in parts]
    except ValueError:
        raise RecordingFileError(path, f"{what} must be {count} numbers, got {text!r}", line,
                                 what) from None
    if len(values) != count or not all(math.isfinite(v) for v in values):
        raise RecordingFileError(path, f"{what} must be {count} finite numbers, got "
                                 f"{len(values)}: {text!r}", line, what)
    return values


def _load_csv(path: Path) -> Recording:
    lines = _files.read_text(path, MAX_CSV_BYTES, RecordingFileError,
                             "graspviz.human.io.MAX_CSV_BYTES").splitlines()
    long = next((i for i, line in enumerate(lines) if len(line) > MAX_LINE_CHARS), None)
    if long is not None:
        raise RecordingFileError(path, f"line is longer than {MAX_LINE_CHARS} characters",
                                 long + 1)
    if not lines or lines[0].strip() != CSV_MAGIC:
        raise RecordingFileError(path, f"not a graspviz recording: the first line must be "
                                 f"{CSV_MAGIC!r}", 1)
    meta: dict[str, tuple[str, int]] = {}
    k = 1
    while k < len(lines) and lines[k].startswith("#"):
        key, sep, value = lines[k][1:].partition(":")
        if sep:
            meta[key.strip()] = (value.strip(), k + 1)
        k += 1
    for required in ("rate", "object", "T_object_to_world"):
        if required not in meta:
            raise RecordingFileError(path, f"missing the header line '# {required}: ...'", k)
    rate_text, rate_line = meta["rate"]
    rate = _numbers(path, rate_text, 1, rate_line, "rate")[0]
    obj_text, obj_line = meta["object"]
    kind, *size_parts = obj_text.split()
    sizes = {}
    for part in size_parts:
        name, eq, value = part.partition("=")
        try:
            sizes[name] = float(value)
        except ValueError:
            raise RecordingFileError(path, f"object size {part!r} must be name=metres",
                                     obj_line, "object") from None
        if not eq:
            raise RecordingFileError(path, f"object size {part!r} must be name=metres",
                                     obj_line, "object")
    obj = _make_object(path, kind, sizes, obj_line)
    pose_text, pose_line = meta["T_object_to_world"]
    T = np.array(_numbers(path, pose_text, 16, pose_line, "T_object_to_world")).reshape(4, 4)
    offsets = np.zeros(5)
    if "marker_offsets" in meta:
        text, line = meta["marker_offsets"]
        offsets = np.array(_numbers(path, text, 5, line, "marker_offsets"))
    source = meta.get("source", (f"recorded: {path.name}", 0))[0]
    ints = {}
    for key in ("participant", "trial"):
        text, line = meta.get(key, ("-1", 0))
        try:
            ints[key] = int(text)
        except ValueError:
            raise RecordingFileError(path, f"{key} must be an integer, got {text!r}", line,
                                     key) from None
    if k >= len(lines):
        raise RecordingFileError(path, "no column header and no samples", k + 1)
    header = [h.strip() for h in lines[k].split(",")]
    if tuple(header) != CSV_COLUMNS:
        bad = next((i for i, (a, b) in enumerate(zip(header, CSV_COLUMNS, strict=False))
                    if a != b),
                   min(len(header), len(CSV_COLUMNS)))
        raise RecordingFileError(path, f"the columns must be {','.join(CSV_COLUMNS)}; column "
                                 f"{bad + 1} is {header[bad] if bad < len(header) else None!r}",
                                 k + 1, bad + 1)
    rows = []
    for j, row in enumerate(csv.reader(lines[k + 1:]), start=k + 2):
        if not row:
            continue
        if len(row) != len(CSV_COLUMNS):
            raise RecordingFileError(path, f"expected {len(CSV_COLUMNS)} values, got "
                                     f"{len(row)}", j)
        values = []
        for c, text in enumerate(row):
            try:
                v = float(text)
            except ValueError:
                raise RecordingFileError(path, f"{CSV_COLUMNS[c]} must be a number, got "
                                         f"{text!r}", j, CSV_COLUMNS[c]) from None
            if not math.isfinite(v):
                raise RecordingFileError(path, f"{CSV_COLUMNS[c]} must be finite, got "
                                         f"{text!r}", j, CSV_COLUMNS[c])
            values.append(v)
        if values[0] != len(rows):
            raise RecordingFileError(path, f"frame must count 0, 1, 2, ... without gaps; "
                                     f"expected {len(rows)}, got {row[0]!r}", j, "frame")
        rows.append(values)
    if len(rows) < 2:
        raise RecordingFileError(path, f"a recording needs at least 2 samples, got {len(rows)}")
    data = np.array(rows)
    return _build(path, dict(wrist=data[:, 1:4], fingertips=data[:, 4:].reshape(-1, 5, 3),
                             obj=obj, T_object_to_world=T, rate=rate, marker_offsets=offsets,
                             source=source, **ints))


def _build(path, fields: dict) -> Recording:
    try:
        return Recording(**fields)
    except InputError as exc:
        raise RecordingFileError(path, str(exc), column=exc.name) from None


def _typed(path: Path, key: str, arr: np.ndarray):
    """``arr`` checked against its kind in :data:`_NPZ_KINDS`: a Python value for a scalar
    kind, the array otherwise."""
    kind = _NPZ_KINDS[key]
    dk = arr.dtype.kind
    ok = {"f": dk in "iuf", "r": dk in "iuf" and arr.shape == (),
          "i": dk in "iu" and arr.shape == (), "I": dk in "iu", "b": dk == "b",
          "s": dk == "U" and arr.shape == ()}[kind]
    if not ok:
        raise RecordingFileError(path, f"array must be {_KIND_TEXT[kind]}, got dtype "
                                 f"{arr.dtype}, shape {arr.shape}", column=key)
    if kind == "r":
        return float(arr)
    if kind == "i":
        return int(arr)
    if kind == "s":
        return str(arr)
    return arr


def _load_npz(path: Path) -> Recording:
    arrays = _files.read_npz(path, (*_NPZ_KEYS, *_TRUTH_KEYS), RecordingFileError,
                             max_array_bytes=MAX_ARRAY_BYTES,
                             limit_name="graspviz.human.io.MAX_ARRAY_BYTES")
    missing = [k for k in _NPZ_KEYS if k not in arrays]
    if missing:
        raise RecordingFileError(path, f"missing arrays {missing}; a recording holds "
                                 f"{list(_NPZ_KEYS)}")
    truth_keys = [k for k in _TRUTH_KEYS if k in arrays]
    if truth_keys and len(truth_keys) != len(_TRUTH_KEYS):
        raise RecordingFileError(path, f"the ground truth needs all of {list(_TRUTH_KEYS)}, "
                                 f"got only {truth_keys}")
    v = {k: _typed(path, k, a) for k, a in arrays.items()}
    try:
        sizes = json.loads(v["object_sizes"])
    except json.JSONDecodeError:
        raise RecordingFileError(path, "object_sizes must be a JSON object of sizes in "
                                 "metres", column="object_sizes") from None
    if not isinstance(sizes, dict):
        raise RecordingFileError(path, "object_sizes must be a JSON object", column=
                                 "object_sizes")
    obj = _make_object(path, v["object_kind"], sizes)
    truth = None
    if truth_keys:
        try:
            truth = ContactTruth(v["truth_contact_frames"], v["truth_contacts"],
                                 v["truth_touching"], v["truth_transport_end_frame"])
        except InputError as exc:
            raise RecordingFileError(path, str(exc), column=f"truth_{exc.name}") from None
    fields = dict(wrist=v["wrist"], fingertips=v["fingertips"], obj=obj,
                  T_object_to_world=v["T_object_to_world"], rate=v["rate"],
                  marker_offsets=v["marker_offsets"], source=v["source"],
                  participant=v["participant"], trial=v["trial"], truth=truth)
    return _build(path, fields)


def load_recording(path: str | Path) -> Recording:
    """Read a recording from ``path`` (``.csv`` or ``.npz``; see the module docstring)."""
    path = Path(path)
    _files.check_file(path, RecordingFileError)
    suffix = path.suffix.lower()
    if suffix == ".csv":
        return _load_csv(path)
    if suffix == ".npz":
        return _load_npz(path)
    raise RecordingFileError(path, f"a recording file must end in .csv or .npz, got "
                             f"{path.suffix!r}")

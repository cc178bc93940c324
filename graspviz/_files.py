"""One hardened reader of the files graspviz reads: text (CSV), JSON and ``.npz`` archives.

Every loader (demonstrations, :mod:`graspviz.demos.io`; human recordings,
:mod:`graspviz.human.io`; the hand parameter file, :func:`graspviz.humanlike.load_params`;
the shipped data tables of :mod:`graspviz.robots`, :mod:`graspviz.synergies` and
:mod:`graspviz.experiments`) reads its files through these functions, so that every format
has the same limits and every failure names the file:

* a missing path or a directory is refused; a file is read only up to a byte limit
  (:data:`MAX_TEXT_BYTES` for text), checked on its size before it is read;
* text must be UTF-8 (a byte-order mark is dropped); UTF-16 and NUL bytes (a binary file)
  are refused with the line, other bytes with their line and column;
* JSON (:func:`read_json`, at most :data:`MAX_JSON_BYTES`) is that text parsed; a syntax
  error is named with its line and column;
* an ``.npz`` is opened as a zip archive only (a ``.npy`` renamed ``.npz`` is named as such);
  only the members asked for are read; each member's declared uncompressed size must be at
  most ``max_array_bytes`` (:data:`MAX_ARRAY_BYTES`) and all of them together at most
  ``max_total_bytes`` (:data:`MAX_NPZ_BYTES`) **before** anything is decompressed (a 1 MB
  file can declare gigabytes of zeros); each ``.npy`` header is checked (its shape times
  the item size must fit the member's declared size) and arrays of Python objects are
  refused: nothing is ever unpickled.

Errors are built by the caller's error class, called as ``error(path, message, line=...,
column=...)`` (:class:`graspviz.errors.DataFileError` and its subclasses
:class:`graspviz.errors.DemoFileError` and :class:`graspviz.errors.RecordingFileError` take
exactly that).
"""

from __future__ import annotations

import json
import math
import struct
import zipfile
import zlib
from collections.abc import Callable, Iterable
from pathlib import Path

import numpy as np

from ._checks import short_repr

__all__ = ["MAX_ARRAY_BYTES", "MAX_JSON_BYTES", "MAX_NPZ_BYTES", "MAX_TEXT_BYTES",
           "check_file", "read_bytes", "read_json", "read_npz", "read_text"]

#: Largest text file, bytes (read whole: the text takes about as much memory again).
MAX_TEXT_BYTES = 2**30
#: Largest JSON file, bytes (graspviz's own tables are a few kB).
MAX_JSON_BYTES = 16 * 2**20
#: Largest single ``.npz`` member (declared uncompressed size), bytes.
MAX_ARRAY_BYTES = 256 * 2**20
#: Largest sum of the declared uncompressed sizes of the members read, bytes.
MAX_NPZ_BYTES = 512 * 2**20

#: ``error(path, message, line=None, column=None) -> Exception``.
ErrorClass = Callable[..., Exception]

#: What a damaged ``.npz`` can raise while it is read (zip, deflate, .npy header).
NPZ_ERRORS = (zipfile.BadZipFile, zipfile.LargeZipFile, zlib.error, EOFError, OSError,
              ValueError, NotImplementedError, RuntimeError, struct.error, KeyError,
              OverflowError, SyntaxError)


def check_file(path: Path, error: ErrorClass) -> None:
    """Refuse a missing path or a directory."""
    if not path.exists():
        raise error(path, "no such file")
    if path.is_dir():
        raise error(path, "is a directory, not a file")


def read_bytes(path: Path, limit: int, error: ErrorClass, limit_name: str = "") -> bytes:
    """The file's bytes, refused (before reading) if it has more than ``limit`` bytes;
    ``limit_name`` names the limit in the message (e.g. ``graspviz.demos.io.MAX_CSV_BYTES``)."""
    check_file(path, error)
    try:
        size = path.stat().st_size
        if size > limit:
            raise error(path, f"file has {size} bytes, more than the limit of {limit} bytes"
                        + (f" ({limit_name})" if limit_name else ""))
        return path.read_bytes()
    except OSError as exc:
        raise error(path, f"cannot be read ({exc.strerror or exc})") from None


def read_text(path: Path, limit: int, error: ErrorClass, limit_name: str = "") -> str:
    """The file's text: UTF-8 (a byte-order mark is dropped), else a clear error with the
    line (and the byte's column) of the first bad byte."""
    data = read_bytes(path, limit, error, limit_name)
    if data.startswith((b"\xff\xfe", b"\xfe\xff")):
        raise error(path, "is UTF-16 text; save it as UTF-8", line=1)
    if b"\x00" in data:
        line = data.count(b"\n", 0, data.index(b"\x00")) + 1
        raise error(path, "holds NUL bytes: a binary file (or UTF-16 text), not UTF-8 text",
                    line=line)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        col = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        raise error(path, f"is not UTF-8 text (byte {data[exc.start]:#04x}; latin-1 or another "
                    "encoding? save it as UTF-8)", line=line, column=f"byte {col}") from None


def read_json(path: Path, error: ErrorClass, limit: int = MAX_JSON_BYTES,
              limit_name: str = "graspviz._files.MAX_JSON_BYTES") -> object:
    """The JSON value in the file at ``path`` (UTF-8 text of at most ``limit`` bytes, as
    :func:`read_text`); a syntax error is raised as ``error`` with its line and column."""
    path = Path(path)
    text = read_text(path, limit, error, limit_name)
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise error(path, f"is not valid JSON: {exc.msg}", line=exc.lineno,
                    column=exc.colno) from None
    except RecursionError:
        raise error(path, "is not valid JSON: nested too deeply") from None


def _member(path: Path, zf: zipfile.ZipFile, key: str, limit: int, error: ErrorClass,
            limit_name: str) -> np.ndarray:
    """One array of an ``.npz``, its declared sizes checked before it is decompressed."""
    info = zf.getinfo(key + ".npy")
    if info.file_size > limit:
        raise error(path, f"array declares {info.file_size} bytes uncompressed, more than the "
                    f"limit of {limit} bytes" + (f" ({limit_name})" if limit_name else "")
                    + "; not decompressed", column=key)
    with zf.open(info) as fh:
        version = np.lib.format.read_magic(fh)
        if version == (1, 0):
            shape, _fortran, dtype = np.lib.format.read_array_header_1_0(fh)
        elif version == (2, 0):
            shape, _fortran, dtype = np.lib.format.read_array_header_2_0(fh)
        else:
            raise error(path, f"unsupported .npy format version {version}", column=key)
    if any(n < 0 for n in shape):
        raise error(path, f"array header declares a negative shape {shape}", column=key)
    if dtype.hasobject:
        raise error(path, "array holds Python objects (a pickle); graspviz never unpickles",
                    column=key)
    declared = math.prod(shape) * dtype.itemsize
    if declared > limit or declared > info.file_size:
        raise error(path, f"array header declares shape {shape} of {dtype} ({declared} bytes) "
                    f"for {info.file_size} bytes of data (limit {limit} bytes); not "
                    "decompressed", column=key)
    with zf.open(info) as fh:
        return np.lib.format.read_array(fh, allow_pickle=False)


def read_npz(path: Path, keys: Iterable[str], error: ErrorClass,
             max_array_bytes: int = MAX_ARRAY_BYTES, max_total_bytes: int = MAX_NPZ_BYTES,
             limit_name: str = "graspviz._files.MAX_ARRAY_BYTES") -> dict[str, np.ndarray]:
    """The arrays ``keys`` that the ``.npz`` at ``path`` holds (absent keys are left out:
    the caller says which are required), read under the limits of the module docstring."""
    check_file(path, error)
    keys = tuple(keys)
    try:
        with path.open("rb") as fh:
            magic = fh.read(6)
        if magic == b"\x93NUMPY":
            raise error(path, "is a single .npy array, not an .npz archive (a renamed .npy?)")
        with zipfile.ZipFile(path) as zf:
            names = set(zf.namelist())
            present = [k for k in keys if k + ".npy" in names]
            for k in present:  # each member's own limit first: the message names it
                size = zf.getinfo(k + ".npy").file_size
                if size > max_array_bytes:
                    raise error(path, f"array declares {size} bytes uncompressed, more than "
                                f"the limit of {max_array_bytes} bytes ({limit_name}); not "
                                "decompressed", column=k)
            total = sum(zf.getinfo(k + ".npy").file_size for k in present)
            if total > max_total_bytes:
                raise error(path, f"arrays declare {total} bytes uncompressed in all, more "
                            f"than the limit of {max_total_bytes} bytes "
                            "(graspviz._files.MAX_NPZ_BYTES); not decompressed")
            return {k: _member(path, zf, k, max_array_bytes, error, limit_name)
                    for k in present}
    except error:
        raise
    except NPZ_ERRORS as exc:
        raise error(path, f"not a readable .npz file ({type(exc).__name__}: "
                    f"{short_repr(str(exc), 200)})") from None

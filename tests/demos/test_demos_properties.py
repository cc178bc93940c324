"""Property-based tests (issue 11) of the CSV and ``.npz`` loaders on mutated files.

Hypothesis mutates a valid file: lines deleted, duplicated or swapped, fields replaced by
any text or number, characters inserted, bytes flipped, the file cut short (CSV); bytes
flipped, inserted or cut, arrays replaced by random arrays of any dtype and shape,
dropped or added (``.npz``). Every load either returns a valid dataset or raises a
:class:`~graspviz.errors.DemoFileError` naming the file; any other exception fails the
test. Runs are derandomized and bounded (a few seconds each).
"""

import csv
import io

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from graspviz import demos
from graspviz.demos import DemoFileError, Demonstrations

SETTINGS = settings(max_examples=150, derandomize=True, deadline=None, database=None,
                    suppress_health_check=[HealthCheck.too_slow])


@pytest.fixture(scope="module")
def valid(tmp_path_factory):
    d = demos.synthetic_demonstrations("tripod", n_subjects=2, n_per_subject=1, n_steps=4)
    root = tmp_path_factory.mktemp("mutations")
    csv_text = d.save_csv(root / "valid.csv").read_text()
    npz_path = d.save_npz(root / "valid.npz")
    with np.load(npz_path) as f:
        arrays = dict(f)
    return {"root": root, "csv": csv_text, "npz": npz_path.read_bytes(), "arrays": arrays}


def _assert_valid_dataset(d):
    assert isinstance(d, Demonstrations)
    names, lower, upper = demos.human_joints()
    assert d.joint_names == names and d.hand == "humanlike"
    n, s, j = d.q.shape
    assert j == len(names) and d.t.shape == (n, s) and d.wrist.shape == (n, s, 7)
    assert np.isfinite(d.q).all() and np.isfinite(d.t).all() and np.isfinite(d.wrist).all()
    assert np.all(d.q >= lower - 1e-9) and np.all(d.q <= upper + 1e-9)
    assert np.allclose(np.linalg.norm(d.wrist[..., 3:], axis=-1), 1.0, atol=1e-3)
    assert np.all(np.diff(d.t, axis=1) > 0)
    sizes = d.object_size[~np.isnan(d.object_size)]
    assert np.all((sizes >= 1e-4) & (sizes <= 1.0))
    assert all(isinstance(g, str) and g.strip() for g in d.grasp_type)


def _load_checked(path, loader):
    try:
        d = loader(path)
    except DemoFileError as exc:
        assert exc.path == str(path) and str(exc).startswith(str(path)), exc
        event(f"refused: {str(exc)[len(str(path)):].split(':')[0][:30]}")
        return
    event("loaded")
    _assert_valid_dataset(d)


# -- CSV ------------------------------------------------------------------------------------
field_values = st.one_of(
    st.text(max_size=12), st.sampled_from(["", "nan", "inf", "-inf", "1e300", "-1", "0",
                                           "True", '"', "\r", "\n", "\ufeff", "1_0", "٣"]),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-10**40, 10**40).map(str), st.floats(-3, 3).map(repr))


@st.composite
def csv_mutation(draw, n_lines):
    kind = draw(st.sampled_from(["delete", "duplicate", "swap", "field", "insert", "cut",
                                 "truncate"]))
    a, b = draw(st.integers(0, n_lines - 1)), draw(st.integers(0, n_lines - 1))
    return kind, a, b, draw(field_values), draw(st.integers(0, 40)), draw(st.integers(0, 35))


def _mutate_csv(text, mutations):
    lines = text.split("\n")[:-1]
    for kind, a, b, value, k, col in mutations:
        if not lines:
            break
        a, b = a % len(lines), b % len(lines)
        if kind == "delete":
            del lines[a]
        elif kind == "duplicate":
            lines.insert(b, lines[a])
        elif kind == "swap":
            lines[a], lines[b] = lines[b], lines[a]
        elif kind == "field":
            fields = next(csv.reader([lines[a]]), [""])
            fields[col % len(fields)] = value
            out = io.StringIO()
            csv.writer(out, lineterminator="").writerow(fields)
            lines[a] = out.getvalue()
        elif kind == "insert":
            pos = k % (len(lines[a]) + 1)
            lines[a] = lines[a][:pos] + value + lines[a][pos:]
        elif kind == "cut":
            pos = k % (len(lines[a]) + 1)
            lines[a] = lines[a][:pos] + lines[a][pos + col:]
        elif kind == "truncate":
            lines = lines[:a]
    return "\n".join(lines) + "\n"


@SETTINGS
@given(data=st.data())
def test_mutated_csv_loads_validly_or_raises_demo_file_error(valid, data):
    n_lines = valid["csv"].count("\n")
    mutations = data.draw(st.lists(csv_mutation(n_lines), min_size=1, max_size=3))
    text = _mutate_csv(valid["csv"], mutations)
    raw = text.encode("utf-8", "surrogatepass")
    if data.draw(st.integers(0, 9)) == 0:  # now and then bytes that are not UTF-8 text
        pos = data.draw(st.integers(0, len(raw)))
        raw = raw[:pos] + data.draw(st.binary(min_size=1, max_size=4)) + raw[pos:]
    if data.draw(st.integers(0, 9)) == 0:
        raw = b"\xef\xbb\xbf" + raw
    path = valid["root"] / "mutated.csv"
    path.write_bytes(raw)
    _load_checked(path, demos.load_csv)


# -- .npz -----------------------------------------------------------------------------------
KEYS = (*demos.NPZ_KEYS, "hand", "format")
random_arrays = hnp.arrays(
    dtype=st.sampled_from([np.float64, np.int64, np.int8, np.bool_, np.complex128,
                           np.dtype("<U6"), np.dtype("S3"), np.float16, np.uint64]),
    shape=hnp.array_shapes(min_dims=0, max_dims=3, max_side=4))


@st.composite
def npz_arrays(draw, arrays):
    out = dict(arrays)
    for _ in range(draw(st.integers(1, 3))):
        key = draw(st.sampled_from(KEYS))
        action = draw(st.sampled_from(["replace", "drop", "reshape", "nan", "scale", "extra",
                                       "object"]))
        if action == "replace":
            out[key] = draw(random_arrays)
        elif action == "drop":
            out.pop(key, None)
        elif action == "reshape" and key in out and out[key].size > 1:
            out[key] = out[key].reshape(-1)[: out[key].size - 1]
        elif action == "nan" and key in out and out[key].dtype.kind == "f":
            a = out[key].copy()
            a.reshape(-1)[draw(st.integers(0, a.size - 1))] = draw(
                st.sampled_from([np.nan, np.inf, 1e300, -5.0, 100.0]))
            out[key] = a
        elif action == "scale" and key in out and out[key].dtype.kind == "f":
            out[key] = out[key] * draw(st.sampled_from([-1.0, 0.0, 1.5, 1e6]))
        elif action == "extra":
            out["junk_" + key] = draw(random_arrays)
        elif action == "object":
            out[key] = np.array([{"x": 1}], dtype=object)
    return out


@SETTINGS
@given(data=st.data())
def test_mutated_npz_arrays_load_validly_or_raise_demo_file_error(valid, data):
    arrays = data.draw(npz_arrays(valid["arrays"]))
    path = valid["root"] / "mutated_arrays.npz"
    np.savez(path, **arrays)  # allows pickles: the loader must refuse them
    _load_checked(path, demos.load_npz)


@SETTINGS
@given(data=st.data())
def test_mutated_npz_bytes_load_validly_or_raise_demo_file_error(valid, data):
    raw = bytearray(valid["npz"])
    for _ in range(data.draw(st.integers(1, 4))):
        kind = data.draw(st.sampled_from(["flip", "insert", "truncate", "zero"]))
        pos = data.draw(st.integers(0, len(raw) - 1))
        if kind == "flip":
            raw[pos] ^= data.draw(st.integers(1, 255))
        elif kind == "insert":
            raw[pos:pos] = data.draw(st.binary(min_size=1, max_size=8))
        elif kind == "truncate":
            del raw[pos:]
            if not raw:
                break
        else:
            raw[pos:pos + 4] = bytes(4)
    path = valid["root"] / "mutated_bytes.npz"
    path.write_bytes(bytes(raw))
    _load_checked(path, demos.load_npz)

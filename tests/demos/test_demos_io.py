"""Demonstrations files (graspviz.demos.io): exact round trips, errors naming line and column."""

import csv
import io

import numpy as np
import pytest

from graspviz import demos
from graspviz.demos import DemoFileError, Demonstrations


@pytest.fixture(scope="module")
def tripod():
    return demos.synthetic_demonstrations("tripod", n_subjects=3, n_per_subject=2, n_steps=20)


def _same(a: Demonstrations, b: Demonstrations) -> None:
    assert np.array_equal(a.q, b.q) and np.array_equal(a.t, b.t)
    assert np.array_equal(a.wrist, b.wrist) and np.array_equal(a.subject, b.subject)
    assert a.grasp_type == b.grasp_type and a.object_name == b.object_name
    assert a.source == b.source and a.joint_names == b.joint_names and a.hand == b.hand
    assert np.array_equal(a.object_size, b.object_size, equal_nan=True)
    assert np.array_equal(a.t_preshape, b.t_preshape, equal_nan=True)


def test_npz_round_trip(tmp_path, tripod):
    _same(tripod, demos.load_npz(tripod.save_npz(tmp_path / "d.npz")))


def test_csv_round_trip_is_exact(tmp_path, tripod):
    rec = demos.record_posture(tripod.final_postures()[0], "mine", n_steps=tripod.n_steps,
                               object_name='a "quoted", name')
    both = tripod.add(rec)
    path = both.save_csv(tmp_path / "d.csv")
    _same(both, demos.load_csv(path))
    _same(both, demos.load(path))
    header = path.read_text().splitlines()[3].split(",")
    assert tuple(header[:15]) == demos.CSV_COLUMNS and tuple(header[15:]) == both.joint_names


def test_demonstrations_load_reads_npz_and_csv_by_suffix(tmp_path, tripod):
    _same(tripod, Demonstrations.load(tripod.save_npz(tmp_path / "d.npz")))
    _same(tripod, Demonstrations.load(tripod.save_csv(tmp_path / "d.csv")))
    with pytest.raises(DemoFileError, match=r"d.txt: unknown suffix '.txt'"):
        Demonstrations.load(tmp_path / "d.txt")


def _write_bad(tmp_path, tripod, edit) -> str:
    path = tripod.save_csv(tmp_path / "bad.csv")
    lines = path.read_text().splitlines()
    edit(lines)
    path.write_text("\n".join(lines) + "\n")
    return path


def _set_field(lines, line_no, col, value):
    fields = next(csv.reader([lines[line_no - 1]]))
    fields[col - 1] = value
    out = io.StringIO()
    csv.writer(out, lineterminator="").writerow(fields)
    lines[line_no - 1] = out.getvalue()


@pytest.mark.parametrize("edit, match", [
    (lambda ls: _set_field(ls, 4, 2, "subj"),
     r"line 4, column 2 \(subj\): header lacks column\(s\) \['subject'\]"),
    (lambda ls: _set_field(ls, 7, 20, "abc"),
     r"line 7, column 20 \(little_mcp_abd\): 'abc' is not a number"),
    (lambda ls: _set_field(ls, 7, 17, "inf"),
     r"line 7, column 17 \(index_mcp\): 'inf' is not a finite"),
    (lambda ls: ls.__setitem__(8, ls[8] + ",0.1"),
     r"line 9, column 36: row has 36 fields, the header has 35"),
    (lambda ls: _set_field(ls, 9, 8, "0.0"), r"line 9, column 8 \(t\): t must increase"),
    (lambda ls: _set_field(ls, 9, 3, "lateral"), r"line 9, column 3 \(grasp_type\)"),
    (lambda ls: ls.pop(10), r"line 24, column 1 \(demo\): demo 1 has 20 rows, demo 0 has 19"),
    (lambda ls: ls.insert(20, ls.pop(30)),
     r"line 22, column 1 \(demo\): rows of demo 0 are not contiguous"),
    (lambda ls: ls.__delitem__(slice(4, None)), r"line 5: no data rows"),
])
def test_csv_loader_names_file_line_and_column(tmp_path, tripod, edit, match):
    path = _write_bad(tmp_path, tripod, edit)
    with pytest.raises(DemoFileError, match="bad.csv, " + match) as info:
        demos.load_csv(path)
    assert isinstance(info.value, ValueError) and info.value.path.endswith("bad.csv")


def test_csv_loader_rejects_wrong_header(tmp_path, tripod):
    path = _write_bad(tmp_path, tripod,
                      lambda ls: ls.__setitem__(3, ls[3].replace(",t,", ",time,")))
    with pytest.raises(DemoFileError,
                       match=r"line 4, column 8 \(time\): header lacks column\(s\) \['t'\]"):
        demos.load_csv(path)
    with pytest.raises(DemoFileError, match="no such file"):
        demos.load_csv(tmp_path / "missing.csv")


def test_npz_loader_rejects_malformed_files(tmp_path, tripod):
    junk = tmp_path / "junk.npz"
    junk.write_bytes(b"not a zip")
    with pytest.raises(DemoFileError, match="junk.npz: not a readable .npz"):
        demos.load_npz(junk)
    arrays = {"q": tripod.q, "t": tripod.t}
    np.savez(tmp_path / "part.npz", **arrays)
    with pytest.raises(DemoFileError, match=r"part.npz: missing array\(s\) \['wrist'"):
        demos.load_npz(tmp_path / "part.npz")
    path = tripod.save_npz(tmp_path / "shape.npz")
    with np.load(path) as f:
        full = dict(f)
    full["wrist"] = full["wrist"][..., :6]
    np.savez(path, **full)
    with pytest.raises(DemoFileError, match=r"shape.npz, column wrist: wrist must have shape"):
        demos.load_npz(path)


# -- issue 11, item 1: columns read by name; every value checked, naming file/line/column --
def _rewrite_columns(path, order):
    """Rewrite a CSV with its columns in ``order`` (a permutation of the header's names)."""
    lines = path.read_text().splitlines()
    rows = list(csv.reader(lines[3:]))
    pick = [rows[0].index(name) for name in order]
    out = io.StringIO()
    out.write("\n".join(lines[:3]) + "\n")
    csv.writer(out, lineterminator="\n").writerows([[r[i] for i in pick] for r in rows])
    path.write_text(out.getvalue())


def test_csv_columns_are_matched_by_name_not_position(tmp_path, tripod):
    from graspviz.synergies import fit_space

    path = tripod.save_csv(tmp_path / "d.csv")
    rng = np.random.default_rng(3)
    joints = list(tripod.joint_names)
    fixed = list(demos.CSV_COLUMNS)
    order = [fixed[i] for i in rng.permutation(len(fixed))] + [
        joints[i] for i in rng.permutation(len(joints))]
    _rewrite_columns(path, order)
    assert path.read_text().splitlines()[3].split(",") == order  # really reordered
    back = demos.load_csv(path)
    _same(tripod, back)  # the same dataset, joints in the hand's order
    a, b = fit_space(tripod, "allegro"), fit_space(back, "allegro")
    assert np.array_equal(a.mean, b.mean) and np.array_equal(a.basis, b.basis)


def test_npz_and_dataset_match_joints_by_name(tmp_path, tripod):
    perm = np.random.default_rng(4).permutation(tripod.n_joints)
    names = [tripod.joint_names[i] for i in perm]
    moved = Demonstrations(tripod.q[:, :, perm], tripod.t, tripod.wrist, tripod.subject,
                           tripod.grasp_type, tripod.object_name, tripod.object_size,
                           tripod.t_preshape, tripod.source, names)
    _same(tripod, moved)
    path = tripod.save_npz(tmp_path / "d.npz")
    with np.load(path) as f:
        full = dict(f)
    full["q"], full["joint_names"] = full["q"][:, :, perm], np.array(names)
    np.savez(path, **full)
    _same(tripod, demos.load_npz(path))


def _edit_csv(tmp_path, tripod, edit, name="bad.csv"):
    path = tripod.save_csv(tmp_path / name)
    lines = path.read_text().splitlines()
    edit(lines)
    path.write_text("\n".join(lines) + "\n")
    return path


def _set_column(lines, lines_no, col, value):
    for n in lines_no:
        _set_field(lines, n, col, value)


@pytest.mark.parametrize("edit, line, column, match", [
    # unknown joint names (j0...): the first one is named
    (lambda ls: ls.__setitem__(3, ",".join(ls[3].split(",")[:15]
                                             + [f"j{i}" for i in range(20)])),
     4, "16 (j0)", "'j0' is not a joint of the human-like hand"),
    # a missing joint
    (lambda ls: ls.__setitem__(3, ls[3].replace("index_dip", "index_tip")), 4,
     "19 (index_tip)", "'index_tip' is not a joint"),
    # a hand header on human data
    (lambda ls: ls.__setitem__(1, "# hand: allegro"), 2, None,
     "hand must be 'humanlike'.*got 'allegro'"),
    # joint values of 100 rad
    (lambda ls: _set_field(ls, 7, 17, "100"), 7, "17 (index_mcp)",
     r"q\[0, 2, 1\] = 100 rad: joint index_mcp must be in \[0, 1.571\] rad"),
    # a zero quaternion
    (lambda ls: [_set_field(ls, 9, c, "0") for c in (12, 13, 14, 15)], 9, "12 (wrist_qx)",
     r"wrist\[0, 4\] quaternion .* = \(0, 0, 0, 0\) has norm 0; it must be a unit quaternion"),
    # a negative object size (on every row of demo 1)
    (lambda ls: _set_column(ls, range(25, 45), 5, "-0.02"), 25, "5 (object_size)",
     r"object_size\[1\] must be a positive size in \[0.0001, 1\] m or nan \(unknown\), got -0.02"),
    # a subject of 10^30 (issue 11, item 10: was OverflowError)
    (lambda ls: _set_column(ls, range(5, 25), 2, str(10**30)), 5, "2 (subject)",
     r"subject\[0\] must be an integer in \[-1, 2147483647\]"),
])
def test_csv_values_are_checked_and_named_by_line_and_column(tmp_path, tripod, edit, line,
                                                            column, match):
    path = _edit_csv(tmp_path, tripod, edit)
    with pytest.raises(DemoFileError, match=match) as info:
        demos.load_csv(path)
    err = info.value
    assert err.path == str(path) and err.line == line and err.column == column
    assert str(err).startswith(f"{path}, line {line}" + (f", column {column}" if column else ""))


def test_csv_missing_joint_column_is_refused(tmp_path, tripod):
    path = tripod.save_csv(tmp_path / "d.csv")
    header = path.read_text().splitlines()[3].split(",")
    _rewrite_columns(path, [h for h in header if h != "ring_pip"])
    with pytest.raises(DemoFileError, match=r"d.csv, line 4: missing joint\(s\) \['ring_pip'\]"):
        demos.load_csv(path)


@pytest.mark.parametrize("field, change, match", [
    ("q", lambda a: a.__setitem__((0, 0, 3), 100.0),
     r"column q: q\[0, 0, 3\] = 100 rad: joint index_dip"),
    ("wrist", lambda a: a.__setitem__((1, 2, slice(3, 7)), 0.0),
     r"column wrist: wrist\[1, 2\] quaternion"),
    ("object_size", lambda a: a.__setitem__(0, -1.0), r"column object_size: object_size\[0\]"),
    ("subject", lambda a: a.__setitem__(2, 2**40), r"column subject: subject\[2\] must be"),
])
def test_npz_values_are_checked_and_named_by_array(tmp_path, tripod, field, change, match):
    path = tripod.save_npz(tmp_path / "d.npz")
    with np.load(path) as f:
        full = {k: v.copy() for k, v in f.items()}
    change(full[field])
    np.savez(path, **full)
    with pytest.raises(DemoFileError, match=match) as info:
        demos.load_npz(path)
    assert info.value.path == str(path) and info.value.column == field


def test_npz_hand_other_than_humanlike_is_refused(tmp_path, tripod):
    path = tripod.save_npz(tmp_path / "d.npz")
    with np.load(path) as f:
        full = dict(f)
    full["hand"] = np.array("allegro")
    np.savez(path, **full)
    with pytest.raises(DemoFileError, match="column hand: hand must be 'humanlike'"):
        demos.load_npz(path)


# -- issue 11, item 8: an .npz decompression bomb ------------------------------------------
def _npy_bytes(shape, dtype="<f8", data=b""):
    out = io.BytesIO()
    np.lib.format.write_array_header_1_0(
        out, {"descr": dtype, "fortran_order": False, "shape": tuple(shape)})
    return out.getvalue() + data


def _declare_size(path, member, size):
    """Patch ``member``'s uncompressed size in the zip's central directory to ``size``: what a
    bomb declares (its data would inflate to that), without spending seconds deflating it."""
    data = bytearray(path.read_bytes())
    name = member.encode()
    i = data.find(b"PK\x01\x02")
    while i >= 0:
        n = int.from_bytes(data[i + 28:i + 30], "little")
        if data[i + 46:i + 46 + n] == name:
            data[i + 24:i + 28] = size.to_bytes(4, "little")
            path.write_bytes(bytes(data))
            return
        i = data.find(b"PK\x01\x02", i + 4)
    raise AssertionError(f"{member} not in {path}")


def test_npz_reads_only_the_needed_arrays(tmp_path, tripod):
    import zipfile

    path = tripod.save_npz(tmp_path / "d.npz")
    with zipfile.ZipFile(path, "a", compression=zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("junk.npy", _npy_bytes((2**27,), data=bytes(4096)))
    _declare_size(path, "junk.npy", 2**30 + 128)  # one unused "1 GB" key
    assert path.stat().st_size < 2**20
    with zipfile.ZipFile(path) as zf:
        assert zf.getinfo("junk.npy").file_size > 2**30
    with np.load(path) as npz, pytest.raises(ValueError, match="reading array data"):
        npz["junk"]  # reading it allocates 1 GB, then finds 4 kB of data
    _same(tripod, demos.load_npz(path))  # never opened


def test_npz_refuses_a_needed_array_declaring_too_many_bytes(tmp_path, tripod):
    import zipfile

    path = tripod.save_npz(tmp_path / "d.npz")
    with np.load(path) as f:
        full = dict(f)
    del full["q"]
    np.savez_compressed(path, **full)
    with zipfile.ZipFile(path, "a", compression=zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("q.npy", _npy_bytes((2**24, 4, 20), data=bytes(4096)))
    # the zip entry declares 4 GB...
    _declare_size(path, "q.npy", 2**32 - 1)
    with pytest.raises(DemoFileError, match=r"column q: array declares \d+ bytes uncompressed, "
                       r"more than the limit of 268435456 bytes .*not decompressed"):
        demos.load_npz(path)
    # ... or only the .npy header does (the zip entry is honest: 4 kB)
    np.savez_compressed(path, **full)
    with zipfile.ZipFile(path, "a", compression=zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("q.npy", _npy_bytes((2**24, 4, 20), data=bytes(4096)))
    with pytest.raises(DemoFileError, match=r"column q: array header declares shape "
                       r"\(16777216, 4, 20\).*not decompressed"):
        demos.load_npz(path)
    # the limit is a parameter: a real array over it is refused before it is read
    good = tripod.save_npz(tmp_path / "good.npz")
    with pytest.raises(DemoFileError, match="column q: array declares"):
        demos.io.read_npz(good, Demonstrations, max_array_bytes=tripod.q.nbytes - 1)
    assert demos.io.MAX_ARRAY_BYTES == 256 * 2**20


# -- issue 11, item 10: every loader failure is a DemoFileError naming the file ------------
def _write_text(tmp_path, tripod, encoding, name="enc.csv", edit=None):
    text = tripod.save_csv(tmp_path / name).read_text()
    if edit is not None:
        text = edit(text)
    path = tmp_path / name
    path.write_bytes(text.encode(encoding))
    return path


@pytest.mark.parametrize("make, match", [
    (lambda p, d: _write_text(p, d, "utf-16"), r"enc.csv, line 1: is UTF-16 text"),
    (lambda p, d: _write_text(p, d, "utf-16-le"), r"enc.csv, line 1: holds NUL bytes"),
    (lambda p, d: _write_text(p, d, "latin-1", edit=lambda t: t.replace(",tripod,", ",trépied,")),
     r"enc.csv, line 5, column byte 7: is not UTF-8 text \(byte 0xe9"),
    (lambda p, d: (p / "bin.csv").write_bytes(bytes(range(256)) * 8) and p / "bin.csv",
     r"bin.csv, line 1: holds NUL bytes: a binary file"),
    (lambda p, d: (p / "bin.csv").write_bytes(bytes(range(1, 256)) * 8) and p / "bin.csv",
     r"bin.csv, line 2, column byte 118: is not UTF-8 text \(byte 0x80"),
    (lambda p, d: (p / "dir.csv").mkdir() or p / "dir.csv", r"dir.csv: is a directory"),
    (lambda p, d: _edit_csv(p, d, lambda ls: _set_field(ls, 6, 4, "x" * 200_000)),
     r"bad.csv, line 6: unreadable CSV \(field larger than field limit"),
    (lambda p, d: _edit_csv(p, d, lambda ls: ls.__setitem__(7, ls[7] + "," * 50_000_000)),
     r"bad.csv, line 8: line is longer than 1048576 characters"),
    (lambda p, d: _edit_csv(p, d, lambda ls: ls.__setitem__(0, "#" * 2_000_000)),
     r"bad.csv, line 1: line is longer than"),
])
def test_csv_loader_failures_are_demo_file_errors(tmp_path, tripod, make, match):
    path = make(tmp_path, tripod)
    with pytest.raises(DemoFileError, match=match) as info:
        demos.load(path)
    assert info.value.path == str(path)


def test_csv_with_a_utf8_byte_order_mark_loads(tmp_path, tripod):
    path = _write_text(tmp_path, tripod, "utf-8-sig", name="bom.csv")
    assert path.read_bytes().startswith(b"\xef\xbb\xbf# graspviz")
    _same(tripod, demos.load_csv(path))


@pytest.mark.parametrize("make, match", [
    (lambda p: np.save(p / "arr.npy", np.zeros(3)) or (p / "arr.npy").rename(p / "arr.npz"),
     r"arr.npz: is a single .npy array, not an .npz archive"),
    (lambda p: (p / "dir.npz").mkdir() or p / "dir.npz", r"dir.npz: is a directory"),
    (lambda p: np.savez(p / "obj.npz", q=np.array([{"a": 1}], dtype=object)) or p / "obj.npz",
     r"obj.npz, column q: array holds Python objects \(a pickle\)"),
])
def test_npz_loader_failures_are_demo_file_errors(tmp_path, make, match):
    path = make(tmp_path)
    with pytest.raises(DemoFileError, match=match) as info:
        demos.load(path)
    assert info.value.path == str(path)


@pytest.mark.parametrize("field, value, match", [
    ("grasp_type", np.array([1.5] * 6), r"column grasp_type: array must be a 1-D array of str"),
    ("q", None, r"column q: array must hold real numbers, got dtype bool"),
    ("hand", np.array(["humanlike", "x"]), r"column hand: array must be one string"),
    ("format", np.array(2), r"column format: unknown format"),
])
def test_npz_arrays_of_the_wrong_kind_are_refused(tmp_path, tripod, field, value, match):
    path = tripod.save_npz(tmp_path / "d.npz")
    with np.load(path) as f:
        full = dict(f)
    full[field] = full["q"] > 0.5 if value is None else value
    np.savez(path, **full)
    with pytest.raises(DemoFileError, match=match):
        demos.load_npz(path)


def test_csv_larger_than_the_limit_is_refused_before_it_is_read(tmp_path, tripod, monkeypatch):
    path = tripod.save_csv(tmp_path / "big.csv")
    assert demos.io.MAX_CSV_BYTES == 2**30
    monkeypatch.setattr(demos.io, "MAX_CSV_BYTES", path.stat().st_size - 1)
    with pytest.raises(DemoFileError, match=r"big.csv: file has \d+ bytes, more than the limit"):
        demos.load_csv(path)


def test_npz_with_a_negative_declared_shape_is_refused(tmp_path, tripod):
    import zipfile

    path = tripod.save_npz(tmp_path / "d.npz")
    with np.load(path) as f:
        full = dict(f)
    del full["t"]
    np.savez(path, **full)
    with zipfile.ZipFile(path, "a") as zf:
        zf.writestr("t.npy", _npy_bytes((-6, 20)) + bytes(64))
    with pytest.raises(DemoFileError, match=r"column t: array header declares a negative shape"):
        demos.load_npz(path)

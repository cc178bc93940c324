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
    (lambda ls: _set_field(ls, 4, 2, "subj"), r"line 4, column 2 \(subject\)"),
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
    with pytest.raises(DemoFileError, match=r"line 4, column 8 \(t\): header must start"):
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

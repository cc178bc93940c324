"""Demonstrations: the synthetic generator's physiology, files and their errors."""

import csv
import io

import numpy as np
import pytest

from graspviz import demos
from graspviz.demos import DemoFileError, Demonstrations


@pytest.fixture(scope="module")
def tripod():
    return demos.synthetic_demonstrations("tripod", n_subjects=3, n_per_subject=2, n_steps=20)


def _col(d: Demonstrations, name: str) -> int:
    return d.joint_names.index(name)


def test_synthetic_shapes_labels_and_joint_order():
    d = demos.synthetic_demonstrations("surrounding")
    names, lower, upper = demos.human_joints()
    assert d.q.shape == (9 * 8, 50, 20)
    assert d.t.shape == (72, 50) and d.wrist.shape == (72, 50, 7)
    assert d.joint_names == names
    assert d.is_synthetic and all("synthetic" in s and "not human" in s for s in d.source)
    assert set(d.subject.tolist()) == set(range(9))
    assert np.all(d.q >= lower - 1e-12) and np.all(d.q <= upper + 1e-12)
    assert np.allclose(np.linalg.norm(d.wrist[..., 3:], axis=-1), 1.0)


def test_synthetic_is_seeded():
    a = demos.synthetic_demonstrations("lateral", seed=3)
    b = demos.synthetic_demonstrations("lateral", seed=3)
    c = demos.synthetic_demonstrations("lateral", seed=4)
    assert np.array_equal(a.q, b.q) and np.array_equal(a.wrist, b.wrist)
    assert not np.allclose(a.q, c.q)


def test_multi_pools_every_type_exactly():
    multi = demos.synthetic_demonstrations("multi", n_subjects=2, n_per_subject=2)
    assert sorted(set(multi.grasp_type)) == sorted(demos.SYNTHETIC_TYPES)
    alone = demos.synthetic_demonstrations("hook", n_subjects=2, n_per_subject=2)
    assert np.array_equal(multi.select("hook").q, alone.q)


def test_surrounding_wrap_follows_object_radius():
    d = demos.synthetic_demonstrations("surrounding", n_per_subject=20)
    flex = [_col(d, f"{f}_{j}") for f in demos.FINGERS for j in ("mcp", "pip")]
    total = d.final_postures()[:, flex].sum(axis=1)
    r = np.corrcoef(d.object_size, total)[0, 1]
    assert r < -0.8  # smaller cylinders, tighter wrap


def test_dip_follows_pip_and_neighbouring_fingers_move_together():
    d = demos.synthetic_demonstrations("surrounding", n_per_subject=20)
    f = np.degrees(d.final_postures())
    pip, dip = f[:, _col(d, "middle_pip")], f[:, _col(d, "middle_dip")]
    ratio = dip / pip
    assert 0.5 < ratio.mean() < 0.85 and np.corrcoef(pip, dip)[0, 1] > 0.8
    mcp = {g: f[:, _col(d, f"{g}_mcp")] for g in demos.FINGERS}
    resid = {g: mcp[g] - np.polyval(np.polyfit(d.object_size, mcp[g], 2), d.object_size)
             for g in demos.FINGERS}
    near = np.corrcoef(resid["index"], resid["middle"])[0, 1]
    far = np.corrcoef(resid["index"], resid["little"])[0, 1]
    assert near > far and near > 0.5


def test_preshape_reached_at_about_75_percent_then_minimum_jerk_closing():
    d = demos.synthetic_demonstrations("tripod")
    frac = d.t_preshape / d.t[:, -1]
    assert abs(frac.mean() - 0.75) < 0.03 and frac.min() > 0.6 and frac.max() < 0.9
    # aperture (mean finger flexion) is smallest (hand most open) near the preshape time
    flex = [_col(d, f"{f}_mcp") for f in demos.FINGERS]
    aperture_time = d.t[np.arange(d.n_demos), d.q[:, :, flex].mean(axis=2).argmin(axis=1)]
    assert np.median(aperture_time / d.t[:, -1]) == pytest.approx(0.75, abs=0.08)
    assert np.allclose(d.q[:, -1], d.final_postures())


def test_wrist_speed_is_bell_shaped_minimum_jerk():
    d = demos.synthetic_demonstrations("sphere", n_subjects=1, n_per_subject=1, n_steps=201)
    p, t = d.wrist[0, :, :3], d.t[0]
    speed = np.linalg.norm(np.gradient(p, t, axis=0), axis=1)
    D, T = np.linalg.norm(p[-1] - p[0]), t[-1]
    assert t[speed.argmax()] == pytest.approx(T / 2, abs=T / 100)
    assert speed.max() == pytest.approx(1.875 * D / T, rel=1e-3)
    assert max(speed[0], speed[-1]) < 1e-3 * speed.max()


def test_minimum_jerk_profile_values():
    s = demos.minimum_jerk(np.array([0.0, 0.5, 1.0, 2.0]))
    assert np.allclose(s, [0.0, 0.5, 1.0, 1.0])


@pytest.mark.parametrize("kwargs, match", [
    ({"grasp_type": "karate"}, "unknown grasp type 'karate'"),
    ({"grasp_type": "tripod", "n_subjects": 0}, r"n_subjects must be an integer in \[1, 100\]"),
    ({"grasp_type": "tripod", "n_per_subject": 2.5}, "n_per_subject"),
    ({"grasp_type": "tripod", "n_steps": 2}, r"n_steps must be an integer in \[3, 10000\]"),
])
def test_synthetic_rejects_bad_arguments(kwargs, match):
    with pytest.raises(ValueError, match=match):
        demos.synthetic_demonstrations(**kwargs)


def test_dataset_rejects_bad_shapes_and_non_finite(tripod):
    with pytest.raises(ValueError, match="t must have shape"):
        Demonstrations(tripod.q, tripod.t[:, :-1], tripod.wrist, tripod.subject,
                       tripod.grasp_type, tripod.object_name, tripod.object_size,
                       tripod.t_preshape, tripod.source, tripod.joint_names)
    q = tripod.q.copy()
    q[1, 2, 3] = np.nan
    with pytest.raises(ValueError, match=r"non-finite value at index \(1, 2, 3\)"):
        Demonstrations(q, tripod.t, tripod.wrist, tripod.subject, tripod.grasp_type,
                       tripod.object_name, tripod.object_size, tripod.t_preshape,
                       tripod.source, tripod.joint_names)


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


def test_record_posture_builds_a_labelled_reach(tripod):
    q = tripod.final_postures()[0]
    rec = demos.record_posture(q, "my_grip", object_size=0.02)
    assert rec.n_demos == 1 and rec.source[0].startswith("recorded")
    assert np.allclose(rec.q[0, -1], q) and np.allclose(rec.q[0, 0], demos.rest_posture())
    assert rec.t_preshape[0] == pytest.approx(0.75)
    bad = q.copy()
    bad[_col(tripod, "index_mcp")] = np.radians(120)
    with pytest.raises(ValueError, match="outside the human-like hand's joint limits"):
        demos.record_posture(bad, "x")
    with pytest.raises(ValueError, match=r"q_human must have shape \(20,\)"):
        demos.record_posture(q[:5], "x")


def test_structured_jitter_is_seeded_small_and_keeps_limits(tripod):
    q = tripod.final_postures()[0]
    a = demos.structured_jitter(q, 6, seed=1)
    assert a.shape == (6, 20) and np.array_equal(a, demos.structured_jitter(q, 6, seed=1))
    dev = np.degrees(np.abs(a - q))
    assert 0.5 < dev.mean() < 8.0
    _, lower, upper = demos.human_joints()
    assert np.all(a >= lower) and np.all(a <= upper)

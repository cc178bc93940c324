"""Recording files: round trips and clear errors for malformed files."""

import numpy as np
import pytest

from graspviz.errors import RecordingFileError
from graspviz.human import Recording, load_recording, save_recording, synthetic_recordings


@pytest.fixture(scope="module")
def recording():
    return synthetic_recordings("box", n_participants=1, n_trials=1, seed=3)[0]


@pytest.mark.parametrize("suffix", [".csv", ".npz"])
def test_round_trip(recording, tmp_path, suffix):
    path = save_recording(recording, tmp_path / f"rec{suffix}")
    back = load_recording(path)
    assert np.array_equal(back.wrist, recording.wrist)
    assert np.array_equal(back.fingertips, recording.fingertips)
    assert np.array_equal(back.T_object_to_world, recording.T_object_to_world)
    assert back.obj.kind == "box" and back.obj.size_z == recording.obj.size_z
    assert back.source == recording.source and back.source.startswith("synthetic")
    assert back.participant == 0 and back.trial == 0 and back.rate == 240.0
    if suffix == ".npz":
        assert np.array_equal(back.truth.contacts, recording.truth.contacts)


def _csv(tmp_path, recording):
    return save_recording(recording, tmp_path / "rec.csv").read_text().splitlines()


@pytest.mark.parametrize("edit, match, line", [
    (lambda L: ["# something else"] + L[1:], "not a graspviz recording", 1),
    (lambda L: [x for x in L if not x.startswith("# rate")], "missing the header line", None),
    (lambda L: [x if not x.startswith("# object") else "# object: teapot radius=1"
                for x in L], "unknown object type 'teapot'", 3),
    (lambda L: [x if not x.startswith("# object") else "# object: box size_x=-1 size_y=0.1 "
                "size_z=0.1" for x in L], "bad sizes for a box", 3),
    (lambda L: [x if not x.startswith("# T_object") else "# T_object_to_world: 1 2 3" for x in L],
     "16 finite numbers", 4),
    (lambda L: L[:10] + [L[10].replace(L[10].split(",")[2], "abc", 1)] + L[11:],
     "must be a number", 11),
    (lambda L: L[:10] + [L[10] + ",1.0"] + L[11:], "expected 19 values", 11),
    (lambda L: L[:10] + L[11:], "without gaps", 11),
])
def test_malformed_csv_names_file_line_and_problem(recording, tmp_path, edit, match, line):
    lines = edit(_csv(tmp_path, recording))
    path = tmp_path / "bad.csv"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(RecordingFileError, match=match) as info:
        load_recording(path)
    assert info.value.path.endswith("bad.csv")
    if line is not None:
        assert info.value.line == line
    assert isinstance(info.value, ValueError)


def test_malformed_npz_and_missing_files(recording, tmp_path):
    np.savez(tmp_path / "x.npz", wrist=recording.wrist)
    with pytest.raises(RecordingFileError, match="missing arrays"):
        load_recording(tmp_path / "x.npz")
    (tmp_path / "y.npz").write_text("not a zip")
    with pytest.raises(RecordingFileError, match="not a readable"):
        load_recording(tmp_path / "y.npz")
    with pytest.raises(RecordingFileError, match="no such file"):
        load_recording(tmp_path / "absent.csv")
    with pytest.raises(RecordingFileError, match=r"\.csv or \.npz"):
        (tmp_path / "r.txt").write_text("")
        load_recording(tmp_path / "r.txt")


def test_bad_recordings_are_refused(recording):
    with pytest.raises(ValueError, match=r"fingertips must have shape \(\d+, 5, 3\)"):
        Recording(recording.wrist, recording.fingertips[:, :4], recording.obj)
    with pytest.raises(ValueError, match="marker_offsets"):
        Recording(recording.wrist, recording.fingertips, recording.obj, marker_offsets=[1] * 5)
    with pytest.raises(ValueError, match="signed distance"):
        Recording(recording.wrist, recording.fingertips, "box")

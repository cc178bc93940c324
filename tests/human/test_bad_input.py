"""Bad recordings (issue 23, items 6, 12 and 14's recordings): refused, the file named.

Files are made here from a synthetic recording (the seeded generator, seed 0) and then
damaged on purpose.
"""

import json
import zipfile

import numpy as np
import pytest

from graspviz import _files
from graspviz.errors import InputError, RecordingFileError
from graspviz.human import Recording, human_reference, load_recording, process, save_recording
from graspviz.human.recording import MAX_POSITION, MAX_SPEED, ContactTruth
from graspviz.human.reference import SURFACE_TOL
from graspviz.human.synthetic import synthetic_recordings
from graspviz.stages.rate import paper_object


@pytest.fixture(scope="module")
def recording():
    return synthetic_recordings("box", n_participants=1, n_trials=1, seed=0)[0]


def npz_fields(recording, tmp_path):
    path = save_recording(recording, tmp_path / "ok.npz")
    with np.load(path, allow_pickle=False) as data:
        return {k: data[k] for k in data.files}


def write_npz(tmp_path, fields, name="bad.npz"):
    path = tmp_path / name
    np.savez(path, **fields)
    return path


# -- item 6: ground truth, frames, participant, the wrong object ---------------------------
@pytest.mark.parametrize("field, value, words", [
    ("truth_contacts", np.zeros((4, 3)), "contacts must have shape (5, 3)"),
    ("truth_contact_frames", np.zeros((5, 2), dtype=int), "contact_frames must be 5 integers"),
    ("truth_touching", np.ones(5), "array must be an array of booleans"),
    ("truth_contact_frames", np.full(5, 10**12), "truth frames must be in [0,"),
    ("truth_transport_end_frame", np.int64(10**12), "truth frames must be in [0,"),
    ("participant", np.float64(1.7), "array must be one integer, got dtype float64"),
    ("trial", np.array("3"), "array must be one integer"),
])
def test_npz_ground_truth_and_indices_are_checked(recording, tmp_path, field, value, words):
    fields = npz_fields(recording, tmp_path)
    fields[field] = value
    path = write_npz(tmp_path, fields)
    with pytest.raises(RecordingFileError) as info:  # before: accepted, 1.7 became 1
        load_recording(path)
    assert words in str(info.value) and str(path) in str(info.value)


def test_a_partial_ground_truth_is_refused(recording, tmp_path):
    fields = npz_fields(recording, tmp_path)
    del fields["truth_touching"]
    with pytest.raises(RecordingFileError, match="the ground truth needs all of"):
        load_recording(write_npz(tmp_path, fields))


def test_recording_itself_checks_participant_and_truth(recording):
    with pytest.raises(InputError, match=r"participant must be an integer in \[-1, 1e\+06\]"):
        Recording(recording.wrist, recording.fingertips, recording.obj, participant=1.7)
    truth = recording.truth
    late = ContactTruth(truth.contact_frames, truth.contacts, truth.touching, 10**12)
    with pytest.raises(InputError, match="truth frames must be in"):
        Recording(recording.wrist, recording.fingertips, recording.obj, truth=late)
    with pytest.raises(InputError, match="contacts must have shape"):
        ContactTruth(truth.contact_frames, np.zeros((5, 2)), truth.touching, 3)


def test_human_reference_refuses_grasps_of_another_object():
    box = [process(r) for r in synthetic_recordings("box", n_participants=1, n_trials=3,
                                                     seed=0)]
    ref = human_reference(box, paper_object("box"))  # their own object: accepted
    assert ref.kind == "box"
    # before: a reference "of the cylinder" built from box grasps
    with pytest.raises(InputError, match=r"off the surface of this cylinder, more than 1 mm"):
        human_reference(box, paper_object("cylinder"))
    assert SURFACE_TOL == 1e-3


# -- item 14: encodings, renamed files, wrong types, millimetres --------------------------
def test_csv_that_is_not_utf8_names_the_file_and_line(recording, tmp_path):
    path = save_recording(recording, tmp_path / "r.csv")
    text = path.read_text().replace("# source: ", "# source: caf\u00e9 ")
    path.write_bytes(text.encode("latin-1"))
    with pytest.raises(RecordingFileError, match=r"r\.csv, line 6, column byte 14: is not "
                                                 r"UTF-8 text \(byte 0xe9"):
        load_recording(path)
    path.write_bytes(text.encode("utf-16"))
    with pytest.raises(RecordingFileError, match="is UTF-16 text"):
        load_recording(path)
    # UTF-8 with a byte-order mark is fine
    path.write_bytes(b"\xef\xbb\xbf" + text.encode("utf-8"))
    assert load_recording(path).source.startswith("caf\u00e9")


def test_npy_renamed_npz(tmp_path):
    path = tmp_path / "x.npz"
    with path.open("wb") as fh:
        np.save(fh, np.zeros(3))
    with pytest.raises(RecordingFileError, match=r"x\.npz: is a single \.npy array"):
        load_recording(path)


@pytest.mark.parametrize("field, value, words", [
    ("wrist", np.array(["a", "b"]), "wrist: array must be an array of real numbers"),
    ("rate", np.array("240"), "rate: array must be one real number"),
    ("rate", np.ones(3), "rate: array must be one real number"),
    ("object_kind", np.int64(3), "object_kind: array must be one string"),
    ("source", np.array(["a", "b"]), "source: array must be one string"),
    ("fingertips", np.ones((3, 5, 3), dtype=complex), "fingertips: array must be an array of"),
])
def test_npz_fields_of_the_wrong_type(recording, tmp_path, field, value, words):
    fields = npz_fields(recording, tmp_path)
    fields[field] = value
    path = write_npz(tmp_path, fields)
    with pytest.raises(RecordingFileError) as info:  # before: raw numpy/Python errors
        load_recording(path)
    assert words in str(info.value) and str(path) in str(info.value)


@pytest.mark.parametrize("suffix", [".csv", ".npz"])
def test_a_recording_in_millimetres_asks_for_units(recording, tmp_path, suffix):
    mm = Recording(recording.wrist, recording.fingertips, recording.obj,
                   recording.T_object_to_world, recording.rate, source="recorded: x")
    path = save_recording(mm, tmp_path / f"mm{suffix}")
    if suffix == ".npz":
        fields = npz_fields(mm, tmp_path)
        fields["wrist"] = fields["wrist"] * 1000.0
        fields["fingertips"] = fields["fingertips"] * 1000.0
        path = write_npz(tmp_path, fields, "mm.npz")
    else:
        lines = path.read_text().splitlines()
        header = next(i for i, line in enumerate(lines) if line.startswith("frame,"))
        for i in range(header + 1, len(lines)):
            frame, *values = lines[i].split(",")
            lines[i] = ",".join([frame, *(repr(float(v) * 1000.0) for v in values)])
        path.write_text("\n".join(lines) + "\n")
    with pytest.raises(RecordingFileError, match="units\\?") as info:
        load_recording(path)
    assert str(path) in str(info.value)


def test_speed_bound_alone_catches_millimetres_near_the_origin(recording):
    # positions small enough for the position bound (a few mm of travel, in mm) but moving
    # 1000 times too fast: the speed bound asks for units too
    wrist = (recording.wrist - recording.wrist[0]) * 20.0
    tips = (recording.fingertips - recording.wrist[0]) * 20.0
    assert np.abs(wrist).max() < MAX_POSITION
    with pytest.raises(InputError, match=r"moves at .* m/s .* more than 20 m/s.*units\?"):
        Recording(wrist, tips, recording.obj, rate=recording.rate)
    assert MAX_SPEED == 20.0


# -- item 12: one hardened reader: decompression bombs ------------------------------------
def test_npz_bomb_is_refused_before_decompressing(recording, tmp_path):
    fields = npz_fields(recording, tmp_path)
    path = tmp_path / "bomb.npz"
    np.savez_compressed(path, **fields)
    # 300 MB of zeros compress to about 300 kB; the member declares its real size
    big = np.zeros((300 * 2**20) // 8)
    with zipfile.ZipFile(path, "a", compression=zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("wrist.npy", _npy(big), compress_type=zipfile.ZIP_DEFLATED)
    assert path.stat().st_size < 2 * 2**20
    with pytest.raises(RecordingFileError, match=r"bomb\.npz, column wrist: array declares "
                                                 r"\d+ bytes uncompressed, more than the limit"):
        load_recording(path)


def test_npz_members_count_together_towards_a_total(recording, tmp_path, monkeypatch):
    fields = npz_fields(recording, tmp_path)
    path = write_npz(tmp_path, fields)
    monkeypatch.setattr(_files, "MAX_NPZ_BYTES", 1000)
    # the default of read_npz was bound at import: pass the small total explicitly
    with pytest.raises(RecordingFileError, match="in all, more than the limit of 1000"):
        _files.read_npz(path, ("wrist", "fingertips"), RecordingFileError, max_total_bytes=1000)


def test_pickled_arrays_are_never_loaded(recording, tmp_path):
    fields = npz_fields(recording, tmp_path)
    fields["source"] = np.array([{"x": 1}], dtype=object)
    path = tmp_path / "pickle.npz"
    np.savez(path, **fields)
    with pytest.raises(RecordingFileError, match="Python objects \\(a pickle\\)"):
        load_recording(path)


def test_object_sizes_must_be_json(recording, tmp_path):
    fields = npz_fields(recording, tmp_path)
    fields["object_sizes"] = np.array(json.dumps([1, 2]))
    with pytest.raises(RecordingFileError, match="object_sizes must be a JSON object"):
        load_recording(write_npz(tmp_path, fields))


def _npy(arr: np.ndarray) -> bytes:
    import io
    buf = io.BytesIO()
    np.save(buf, arr)
    return buf.getvalue()


def test_csv_size_and_line_limits_name_the_file(recording, tmp_path, monkeypatch):
    from graspviz.human import io as human_io

    path = save_recording(recording, tmp_path / "r.csv")
    monkeypatch.setattr(human_io, "MAX_LINE_CHARS", 100)
    with pytest.raises(RecordingFileError, match=r"r\.csv, line \d+: line is longer than 100"):
        load_recording(path)
    monkeypatch.setattr(human_io, "MAX_CSV_BYTES", path.stat().st_size - 1)
    with pytest.raises(RecordingFileError, match=r"more than the limit of \d+ bytes "
                                                 r"\(graspviz\.human\.io\.MAX_CSV_BYTES\)"):
        load_recording(path)

"""The hardened JSON reader (graspviz._files.read_json) and the loaders that use it: size
cap, UTF-8, the file, line and column named in every error."""

import json

import pytest

from graspviz import _files, humanlike
from graspviz.errors import DataFileError


def test_the_hand_parameter_file_reads_as_before(tmp_path):
    shipped = humanlike.load_params()
    assert json.loads(humanlike.PARAMS_FILE.read_text()) == shipped
    copy = tmp_path / "hand.json"
    copy.write_text(json.dumps(shipped))
    assert humanlike.load_params(copy) == shipped


def test_a_syntax_error_names_the_file_line_and_column(tmp_path):
    bad = tmp_path / "hand.json"
    bad.write_text('{\n  "fingers": {\n    "index": [1, 2,,]\n  }\n}\n')
    with pytest.raises(DataFileError) as info:
        humanlike.load_params(bad)
    err = info.value
    assert err.path == str(bad) and err.line == 3 and err.column == 20
    assert str(bad) in str(err) and "line 3, column 20" in str(err)
    assert isinstance(err, ValueError)          # bad input, as every InputError


@pytest.mark.parametrize(("content", "match"), [
    (None, "no such file"),
    (b"\xff\xfe{\x00}\x00", "UTF-16"),
    (b'{"a": "caf\xe9"}', "not UTF-8"),
    (b"[1, 2, 3]", "must hold a JSON object"),
])
def test_missing_or_malformed_files_are_named(tmp_path, content, match):
    path = tmp_path / "p.json"
    if content is not None:
        path.write_bytes(content)
    with pytest.raises(DataFileError, match=match) as info:
        humanlike.load_params(path)
    assert str(path) in str(info.value)


def test_a_file_over_the_cap_is_refused_before_it_is_read(tmp_path):
    path = tmp_path / "big.json"
    path.write_text("[" + "0," * 600 + "0]")
    assert _files.read_json(path, DataFileError, limit=2000) == [0] * 601
    with pytest.raises(DataFileError, match=r"more than the limit of 1000 bytes \(L\)"):
        _files.read_json(path, DataFileError, limit=1000, limit_name="L")
    with pytest.raises(DataFileError, match="is a directory"):
        _files.read_json(tmp_path, DataFileError)


def test_deep_nesting_is_a_named_error_not_a_crash(tmp_path):
    path = tmp_path / "deep.json"
    path.write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(DataFileError, match="nested too deeply"):
        _files.read_json(path, DataFileError)

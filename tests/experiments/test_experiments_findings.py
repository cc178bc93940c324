"""table1_findings: lesson 06's sentences about Table I are built from the table's figures."""

from pathlib import Path

import pytest

from graspviz.errors import InputError
from graspviz.experiments import shipped_table1, table1_findings


def _row(t, mean, paper, pen=0.0005):
    return {"grasp_type": t, "mean_m": mean, "paper_m": paper, "max_penetration_m": pen,
            "at_or_below_paper": mean <= paper}


def _data():
    rows = [_row("multi", 0.0125, 0.007), _row("tripod", 0.009, 0.013, 0.00123)]
    return {"rows": rows, "controls": {
        "no warp": [_row("multi", 0.004, 0.007), _row("tripod", 0.002, 0.013)],
        "all joints": [_row("multi", 0.0081, 0.007, 0.0018), _row("tripod", 0.001, 0.013)]}}


def test_the_sentences_carry_the_rows_figures():
    first, multi = table1_findings(_data())
    assert first == ("At or below the paper's value: Tripod; the deepest penetration of any "
                     "row is 1.23 mm.")
    assert "Multi stays above the paper's (12.5 mm against 7.0)" in multi
    assert "already leaves 4.0 mm: the warp adds 8.5 mm." in multi
    assert "gets to 8.1 mm of the same contacts (its deepest penetration there 1.8 mm)" in multi
    assert "even with every joint free the hand stays above the paper's value" in multi
    data = _data()
    data["controls"]["no warp"][0]["mean_m"] = 0.011          # most of it without the warp
    data["controls"]["all joints"][0]["mean_m"] = 0.003       # and the hand can reach
    multi = table1_findings(data)[1]
    assert "11.0 mm: the error is not made by the warp" in multi
    assert "the hand's size is not the limit, the grasp space is" in multi
    data["rows"] = data["rows"][:1]
    assert table1_findings(data)[0].startswith("No row is at or below the paper's value")


def test_bad_input_is_named():
    with pytest.raises(InputError, match="Table I run"):
        table1_findings({})
    with pytest.raises(InputError, match=r"lacks the controls \['all joints'\]"):
        table1_findings({"rows": [_row("multi", 0.01, 0.007)], "controls": {"no warp": []}})


def test_lesson_06_prints_the_findings_of_the_shipped_table_and_types_none():
    text = (Path(__file__).resolve().parents[2] / "lessons" / "06_goal_estimation.md").read_text()
    assert "table1_findings(data)" in text and "data = shipped_table1()" in text
    for finding in table1_findings(shipped_table1()):
        assert finding not in text
    assert "stays above the paper's (" not in text

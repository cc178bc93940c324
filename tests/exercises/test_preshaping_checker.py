"""Lesson 02's checker: friendly messages, hints about the answer given, no exception."""

from __future__ import annotations

import numpy as np
import pytest

from graspviz.exercises import check_preshape_trend
from graspviz.exercises.preshaping import PRESHAPE_TREND_SOLUTION, preshape_trend


@pytest.mark.parametrize("answer", ["shrinks", " Shrinks ", "shrink", "SHRINKING"])
def test_spellings_of_the_right_answer_pass(answer):
    assert check_preshape_trend(answer).passed


def test_each_wrong_answer_gets_its_own_hint():
    truth, tilts = preshape_trend()
    assert truth == "shrinks" and tilts[0] > tilts[-1] + np.radians(1.0)
    grows = check_preshape_trend("grows")
    assert not grows and "not the trend the optimiser finds" in grows.summary
    assert "shrink" not in grows.summary  # the hint does not give the answer away
    stays = check_preshape_trend("stays")
    change = abs(np.degrees(tilts[-1] - tilts[0]))
    assert not stays and f"changes by {change:.1f} degrees" in stays.summary
    assert "more than the 1 degree" in stays.summary


@pytest.mark.parametrize("answer", [3, 0.5, ["grows"], "sideways", ""])
def test_odd_answers_get_a_message_not_an_exception(answer):
    result = check_preshape_trend(answer)
    assert not result and "answer one of" in result.summary and result.answered


def test_voila_wording(monkeypatch):
    monkeypatch.setenv("VOILA_KERNEL_ID", "x")
    result = check_preshape_trend(None)
    assert not result.answered and "Voila" in result.summary and "Correct" not in str(result)


def test_the_solution_runs_and_passes(capsys):
    exec(PRESHAPE_TREND_SOLUTION, {"check_preshape_trend": check_preshape_trend})
    out = capsys.readouterr().out
    assert out.strip().splitlines()[-1].startswith("Correct")

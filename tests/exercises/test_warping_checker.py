"""Lesson 04's checker says what is wrong with a count, without giving the count away.

The reference counts are stubbed (``_counts``: 200 of 500 pairs above 90° without the
constraint, 0 with it, 260 above 60°) so that each message is checked against a known
truth; ``tests/warping/test_warping_lesson.py`` checks the real counts."""

from __future__ import annotations

import pytest

from graspviz.exercises import warping as ex


@pytest.fixture(autouse=True)
def counts(monkeypatch):
    monkeypatch.setattr(ex, "_counts", lambda target, n_points, seed: (200, 0, 500, 260))


@pytest.mark.parametrize("count, words", [
    (50, "too few"), (150, "too few"), (320, "too many"), (199, "close"), (201, "close"),
    (0, "with* the constraint"), (500, "every pair"), (260, "60 degrees"),
    (-3, "between 0 and 500"), (900, "between 0 and 500"),
])
def test_a_wrong_count_gets_what_is_wrong_with_it(count, words):
    result = ex.check_normal_constraint_exercise(count)
    assert not result.passed and result.answered
    assert words in result.summary, result.summary
    assert "200" not in result.summary  # the answer is never in a hint


def test_the_right_count_passes():
    result = ex.check_normal_constraint_exercise(200)
    assert result.passed and "200 of 500" in result.summary

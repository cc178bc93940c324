"""Lesson 01's exercise: the checker names each mistake, never raises, says so in Voila;
the solution is right and not run by Run All; the answer boxes work without code; the
lesson ends with a link to the next one."""

from __future__ import annotations

import itertools
import json
import math
from pathlib import Path

import numpy as np
import pytest

from graspviz import robots
from graspviz.exercises import check_meet_the_hands
from graspviz.exercises.meet_the_hands import (
    MEET_THE_HANDS_SOLUTION,
    index_fingertip,
    mistaken_answers,
)
from graspviz.viz.lessons import AnswerBox

NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"
A0, LINKS, Y0 = 0.075, np.array([0.045, 0.025, 0.023]), 0.025  # seed 000, Table 1


def truth() -> np.ndarray:
    """The planar chain by hand (independent of the checker and of Pinocchio)."""
    c = np.cumsum(np.radians([30.0, 45.0, 20.0]))
    return np.array([A0 + LINKS @ np.cos(c), Y0, -(LINKS @ np.sin(c))])


def test_pinocchio_agrees_with_the_planar_chain():
    np.testing.assert_allclose(index_fingertip(), truth(), atol=1e-9)
    hand = robots.load_hand("humanlike")
    assert hand.q_index("index_mcp") >= 0


@pytest.mark.parametrize("name", list(mistaken_answers()))
def test_each_single_mistake_gets_its_own_hint(name):
    answer = mistaken_answers()[name]
    result = check_meet_the_hands(answer)
    assert not result.passed and result.summary.startswith("Not yet")
    expected = {"mm": "millimetres", "degrees": "radians", "not summed": "add up",
                "no a0": "add a0", "no y": "towards the thumb", "z sign": "sign of z",
                "swap": "swapped", "two links": "distal one is missing"}[name]
    assert expected in result.summary, result.summary
    assert result.summary.count("The likely mistake:") == 1


def test_the_issue_case_sign_of_z_only_and_pairs_of_mistakes():
    t = truth()
    only_z = check_meet_the_hands([t[0], t[1], -t[2]])
    assert "sign of z" in only_z.summary and "metres" not in only_z.summary
    both = check_meet_the_hands([t[0] - A0, t[1], -t[2]])
    assert "add a0" in both.summary and "sign of z" in both.summary
    # rounded to the millimetre: still right (0.5 mm per coordinate)
    assert check_meet_the_hands(np.round(t, 3)).passed
    assert not check_meet_the_hands(t + [0.0, 0.0006, 0.0]).passed
    # an unknown mistake: which components are right, by how much the others are off
    odd = check_meet_the_hands(t + [0.0, 0.0, 0.004])
    assert "x and y are right" in odd.summary and "z is off by 4.0 mm" in odd.summary


@pytest.mark.parametrize("answer", ["somewhere", [1, 2], {"x": 1}, [1, 2, np.nan], 3 + 4j,
                                    [[0.1, 0.0], [0.0, 0.1]], object(), ["a", "b", "c"]])
def test_odd_answers_get_a_friendly_message_not_a_traceback(answer):
    result = check_meet_the_hands(answer)
    assert not result.passed and "three finite numbers" in result.summary
    assert "<div" in result._repr_html_()  # shown as a box, not as an error


def test_voila_says_that_no_code_can_be_typed(monkeypatch):
    for key in ("SERVER_SOFTWARE", "VOILA_KERNEL_ID", "VOILA_REQUEST_URL", "VOILA_BASE_URL"):
        monkeypatch.delenv(key, raising=False)
    assert "Not answered yet" in check_meet_the_hands(None).summary
    monkeypatch.setenv("SERVER_SOFTWARE", "voila/0.5.13")
    message = check_meet_the_hands(None).summary
    assert "Voila" in message and "cannot be typed" in message and "answer boxes" in message


def test_the_solution_is_right():
    scope: dict = {"check_meet_the_hands": check_meet_the_hands}
    exec(MEET_THE_HANDS_SOLUTION.replace("print(", "_ = ("), scope)  # noqa: S102
    np.testing.assert_allclose(scope["solution"], truth(), atol=1e-12)
    assert check_meet_the_hands(scope["solution"]).passed


def test_answer_boxes_check_and_show_the_solution_on_request():
    box = AnswerBox(check_meet_the_hands, ["x (m)", "y (m)", "z (m)"],
                    solution=MEET_THE_HANDS_SOLUTION)
    assert box.solution.layout.display == "none"
    for widget, value in zip(box.boxes, (truth()[0], truth()[1], -truth()[2]), strict=True):
        widget.value = float(value)
    box.check_button.click()
    assert "Not yet" in box.result.value and "sign of z" in box.result.value
    box.boxes[2].value = float(truth()[2])
    box.check_button.click()
    assert "Correct" in box.result.value
    box.solution_button.value = True
    assert box.solution.layout.display == "block" and "np.cumsum" in box.solution.value
    assert box.solution_button.description == "Hide solution"


def test_run_all_does_not_run_the_solution_and_the_lesson_links_the_next():
    nb = json.loads((NOTEBOOKS / "01_meet_the_hands.ipynb").read_text())
    code = ["".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code"]
    assert not any("np.cumsum" in c for c in code), "a code cell runs the solution"
    # the answer boxes go into the panel's exercise slot
    assert any("exercises.meet_the_hands(app)" in c for c in code)
    assert any("LESSON_01" in c for c in code)
    last = "".join(nb["cells"][-1]["source"])
    assert "(02_preshaping.ipynb)" in last and "Next" in last


def test_the_tour_links_every_lesson_and_shows_the_pipeline():
    nb = json.loads((NOTEBOOKS / "00_tour.ipynb").read_text())
    text = "".join("".join(c["source"]) for c in nb["cells"])
    for lesson in sorted(p.name for p in NOTEBOOKS.glob("0[1-9]_*.ipynb")):
        assert f"({lesson})" in text, lesson
    assert "controller.run()" in text and "App(controller)" in text


def test_degree_exercise_angles_are_on_the_slider_grid():
    """A student can set 30, 45 and 20 degrees exactly with the joint sliders."""
    from graspviz.viz.joints import STEP

    for deg in (30, 45, 20):
        k = math.radians(deg) / STEP
        assert abs(k - round(k)) < 1e-9
    assert list(itertools.islice(iter([STEP]), 1))[0] == pytest.approx(math.radians(0.5))

"""Lesson 03's record checker: it fails when the app failed, and says what to do first."""

from __future__ import annotations

from graspviz.controller import Controller
from graspviz.exercises import check_record_exercise
from graspviz.exercises.synergies import RECORD_SOLUTION


class _App:
    """What the checker reads from an app: its controller and the Record errors."""

    def __init__(self, controller, errors):
        self.controller, self.record_errors = controller, errors


def test_nothing_recorded_is_not_answered_yet():
    result = check_record_exercise(Controller(hand="humanlike", object="box"), "my_grasp")
    assert not result and not result.answered and "press Record" in result.summary


def test_the_solution_passes_and_a_failing_app_fails(capsys):
    scope = {"check_record_exercise": check_record_exercise}
    exec(RECORD_SOLUTION, scope)
    assert capsys.readouterr().out.startswith("PASSED")
    ctrl = scope["ctrl"]
    assert check_record_exercise(_App(ctrl, []), "my_hook").passed
    failed = check_record_exercise(_App(ctrl, ["TypeError: boom"]), "my_hook")
    assert not failed and any("failed to record 1 time" in m for m in failed.details)
    # a failed recording with nothing in the library is a failure, not "not answered"
    empty = check_record_exercise(_App(Controller(hand="humanlike", object="box"),
                                       ["TypeError: boom"]), "my_hook")
    assert not empty and empty.answered

"""The lesson panels' shared guard: an engine error goes to the panel's error area (the
red box the browser tests look for), a success clears it, and every panel uses it."""

from __future__ import annotations

import inspect

import ipywidgets as W

from graspviz.errors import InputError
from graspviz.viz import lesson_panel
from graspviz.viz.lesson_panel import EXPLORER_ERROR, LessonPanel, guarded
from graspviz.viz.lessons import (
    DMPExplorer,
    GoalExplorer,
    MedialExplorer,
    PreshapeExplorer,
    ReachExplorer,
    SelectionExplorer,
    SynergyComparison,
    WarpExplorer,
)
from graspviz.viz.sections import error_box

PANELS = (DMPExplorer, GoalExplorer, MedialExplorer, PreshapeExplorer, ReachExplorer,
          SelectionExplorer, SynergyComparison, WarpExplorer)


def test_an_error_is_shown_escaped_in_a_red_box_and_a_success_clears_it():
    area = W.HTML()

    def bad():
        raise InputError("radius must be < 0.05 m, got <0.1>", "radius", 0.1)

    ok, result = guarded(area, bad)
    assert (ok, result) == (False, None)
    assert area.value.startswith(f'<div class="{EXPLORER_ERROR}" style="color:#a00;')
    assert ("<b>InputError:</b> radius must be &lt; 0.05 m, got &lt;0.1&gt;</div>"
            in area.value)
    assert "<0.1>" not in area.value  # escaped
    assert area.value == error_box(InputError("radius must be < 0.05 m, got <0.1>"),
                                   css_class=EXPLORER_ERROR)
    ok, result = guarded(area, lambda: 42)
    assert (ok, result) == (True, 42) and area.value == ""


def test_a_note_goes_under_the_message():
    area = W.HTML()
    guarded(area, lambda: 1 / 0, note="move the slider back")
    assert "ZeroDivisionError:</b> division by zero<br><i>move the slider back</i>" in (
        area.value)


def test_a_result_of_none_is_still_a_success():
    area = W.HTML(value="old message")
    assert guarded(area, lambda: None) == (True, None) and area.value == ""


def test_every_lesson_panel_is_a_lesson_panel_and_none_has_a_guard_of_its_own():
    for cls in PANELS:
        assert issubclass(cls, LessonPanel), cls.__name__
        source = inspect.getsource(inspect.getmodule(cls))
        assert "except Exception" not in source, cls.__name__  # errors go through the base
        assert "def _repr_mimebundle_" not in source, cls.__name__
    assert lesson_panel.guarded is guarded

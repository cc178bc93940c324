"""The lesson panels' shared guard: an engine error goes to the panel's error area (the
red box the browser tests look for), a success clears it, and every panel uses it."""

from __future__ import annotations

import ipywidgets as W

from graspviz.errors import InputError
from graspviz.viz.lessons import _guard, dmp, goal, medial, selection, synergies, warping
from graspviz.viz.lessons._guard import error_html, guarded


def test_an_error_is_shown_escaped_and_a_success_clears_it():
    area = W.HTML()

    def bad():
        raise InputError("radius must be < 0.05 m, got <0.1>", "radius", 0.1)

    ok, result = guarded(area, bad)
    assert (ok, result) == (False, None)
    assert area.value == ('<div style="color:#a00"><b>InputError:</b> radius must be &lt; '
                          "0.05 m, got &lt;0.1&gt;</div>")
    assert area.value == error_html(InputError("radius must be < 0.05 m, got <0.1>"))
    ok, result = guarded(area, lambda: 42)
    assert (ok, result) == (True, 42) and area.value == ""


def test_a_result_of_none_is_still_a_success():
    area = W.HTML(value="old message")
    assert guarded(area, lambda: None) == (True, None) and area.value == ""


def test_every_lesson_panel_uses_the_one_guard():
    for module in (dmp, goal, medial, selection, synergies, warping):
        assert module.guarded is _guard.guarded, module.__name__

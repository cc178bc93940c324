"""A slider's new range reaches the browser before its new value, whatever the hash seed.

``hold_sync()`` gathers the names it will send in a ``set``; ipywidgets' slider view
handles the names of a message in their order (Backbone's ``change:<name>`` events): a
``value`` handled before the new ``min``/``max``/``step`` is set into the old range,
clamped or snapped there, and sent back. In CI this moved the hand after a change of
grasp type (a synergy value clamped to the previous space's range, taken for a student's
move) and drew it two or three times, on most kernel hash seeds. The tests make the set's
order the worst one (the value first) and check the message and the App's behaviour.
"""

from __future__ import annotations

import ipywidgets as W
import numpy as np
import pytest

from graspviz.controller import Controller
from graspviz.synergies import GRASP_TYPES
from graspviz.viz import App, Viewer
from graspviz.viz.sections import RangeFirstSlider

RANGE = {"min", "max", "step"}


@pytest.fixture
def value_first(monkeypatch):
    """Make every set of names that ``hold_sync`` sends iterate with ``value`` first (one
    order a ``set`` may have), and record the state messages sent: ``[(widget, keys)]``."""
    send_state = W.Widget.send_state

    def worst_order(self, key=None):
        if key is not None and not isinstance(key, (str, list, tuple)):
            key = sorted(key, key=lambda name: (name != "value", name))
        return send_state(self, key)

    sent: list[tuple[W.Widget, list[str], dict]] = []

    def record(self, msg, buffers=None):
        if msg.get("method") == "update":
            sent.append((self, list(msg["state"]), dict(msg["state"])))

    monkeypatch.setattr(W.Widget, "send_state", worst_order)
    monkeypatch.setattr(W.Widget, "_send", record)
    return sent


def test_the_range_goes_before_the_value_in_one_message(value_first):
    s = RangeFirstSlider(value=0.0, min=-1.0, max=1.0, step=0.01)
    value_first.clear()
    with s.hold_sync():
        s.min, s.max = -1e9, 1e9
        s.min, s.max, s.step = 0.5, 3.0, 0.0125
        s.value = 2.7
    (widget, keys, state), = [m for m in value_first if m[0] is s]
    assert set(keys) == {"min", "max", "step", "value"}
    assert keys.index("value") > max(keys.index(k) for k in RANGE), keys
    assert state == {"min": 0.5, "max": 3.0, "step": 0.0125, "value": 2.7}
    # a single name, and names without a value, are sent as before
    value_first.clear()
    s.value = 1.0
    assert [k for _, k, _ in value_first] == [["value"]]


def snap(value: float, lo: float, hi: float, step: float) -> float:
    """noUiSlider's handle for ``value`` on the range ``[lo, hi]`` with ``step``."""
    v = min(max(value, lo), hi)
    return hi if v >= hi else min(hi, lo + round((v - lo) / step) * step)


class SliderView:
    """ipywidgets 8's FloatSlider view on noUiSlider, as far as echoes go: a message's
    names are set on the model, then handled in the message's order; ``value`` sets the
    handle within the range noUiSlider has *now*, ``min``/``max``/``step`` give it the
    model's range and value; a handle that differs from the model's value is sent back."""

    def __init__(self, widget: W.FloatSlider) -> None:
        self.w = widget
        self.model = {k: getattr(widget, k) for k in ("value", "min", "max", "step")}
        self.ui = (widget.min, widget.max, widget.step)          # noUiSlider's options

    def receive(self, keys: list[str], state: dict) -> list[float]:
        self.model.update({k: state[k] for k in keys if k in self.model})
        echoes = []
        for k in keys:
            if k in RANGE:
                self.ui = (self.model["min"], self.model["max"], self.model["step"])
            elif k != "value":
                continue
            handle = snap(self.model["value"], *self.ui)
            if handle != self.model["value"]:
                self.model["value"] = handle
                echoes.append(handle)
        return echoes


def test_a_change_of_grasp_type_draws_once_and_keeps_the_synergy(value_first, tmp_path):
    app = App(Controller(), Viewer(), html_dir=tmp_path)
    app.sections["stages"].step_button.click()
    app.sections["stages"].step_button.click()  # preshape, then the grasp space: sliders live
    c, grasp = app.controller, app.sections["grasp"]
    views = {id(s): SliderView(s) for s in grasp.synergy}
    draws = []
    redraw = app.redraw
    app.redraw = lambda: (draws.append(1), redraw())[1]

    def browser_round() -> int:
        """The browser handles what the kernel sent, in order; its echoes come back."""
        messages = [m for m in value_first if id(m[0]) in views]
        value_first.clear()
        echoes = [(s, v) for s, keys, state in messages
                  for v in views[id(s)].receive(keys, state)]
        for s, v in echoes:
            s.set_state({"value": v})   # as ipywidgets applies a message from the browser
        return len(echoes)

    browser_round()
    for kind in [*GRASP_TYPES[1:], GRASP_TYPES[0]]:
        draws.clear()
        grasp.grasp_type.value = kind
        after_change = np.array(c.synergy, dtype=float)
        for _ in range(5):
            if not browser_round():
                break
        assert len(draws) == 1, f"{kind}: drawn {len(draws)} times"
        np.testing.assert_array_equal(c.synergy, after_change, err_msg=kind)
        for s in grasp.synergy:  # the browser shows the app's value, within half a step
            view = views[id(s)]
            assert view.ui == (s.min, s.max, s.step)
            assert abs(view.model["value"] - s.value) <= s.step / 2 + 1e-12, kind

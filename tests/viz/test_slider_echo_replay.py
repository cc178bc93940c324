"""The tour's synergy-1 key presses replayed against the real App with a model of the
browser and of message delays: every press moves the hand, and no echo of a value the app
wrote is taken for a student's move.

The browser model follows ipywidgets 8's slider view on noUiSlider: a value the kernel
writes is snapped to the grid ``min + n * step`` (the ends exact) and sent back if that
changed it; a range change re-snaps the value; ArrowRight moves the handle one step; each
widget has one message in flight (the next waits for the kernel to have handled it). The
kernel handles one message at a time and ``refresh_later`` fires after
:data:`graspviz.viz.panel.SYNC_INTERVAL`. Delays are seeded random numbers (a few ms,
sometimes a few hundred). The app reads no clock to tell echoes from moves (no timing
window), so the kernel's clock here only orders the events.
"""

from __future__ import annotations

import heapq
import itertools
import random
import types

import ipywidgets as W
import numpy as np
import pytest

from graspviz.controller import Controller
from graspviz.viz import App, Viewer
from graspviz.viz import panel as panel_module
from graspviz.viz import sections as sections_module


class Clock:
    def __init__(self) -> None:
        self.now = 1000.0

    def monotonic(self) -> float:
        return self.now


class Events:
    """A time-ordered queue; kernel events wait while the kernel is busy."""

    def __init__(self, clock: Clock, seed: int) -> None:
        self.clock, self.rng = clock, random.Random(seed)
        self.queue: list = []
        self.order = itertools.count()
        self.kernel_free = clock.now

    def delay(self) -> float:
        d = self.rng.uniform(0.001, 0.02)
        return d + (self.rng.uniform(0.05, 0.3) if self.rng.random() < 0.15 else 0.0)

    def at(self, t: float, fn, kernel: bool = False) -> None:
        heapq.heappush(self.queue, (t, next(self.order), kernel, fn))

    def run_until(self, t_end: float, stop=lambda: False) -> None:
        """Handle the events up to ``t_end``, or until ``stop()`` is true after one."""
        while self.queue and self.queue[0][0] <= t_end:
            t, _, kernel, fn = heapq.heappop(self.queue)
            if kernel and t < self.kernel_free:
                self.at(self.kernel_free, fn, kernel=True)
                continue
            self.clock.now = max(self.clock.now, t)
            fn()
            if kernel:
                self.kernel_free = self.clock.now + self.rng.uniform(0.002, 0.02)
            if stop():
                return
        self.clock.now = max(self.clock.now, t_end)

    def settle(self) -> None:
        while self.queue:
            self.run_until(self.queue[0][0])


def snap(value: float, lo: float, hi: float, step: float) -> float:
    """noUiSlider's value for ``value``: to percent, nearest step, back (ends exact)."""
    pct = 100.0 if value >= hi else (value - lo) * 100 / (hi - lo)
    if pct != 100.0:
        pstep = step * 100 / (hi - lo)
        pct = min(max(round(pct / pstep) * pstep, 0.0), 100.0)
    return hi if pct >= 100 else pct * (hi - lo) / 100 + lo


class Browser:
    """The browser's model and view of one FloatSlider."""

    def __init__(self, events: Events, widget: W.FloatSlider) -> None:
        self.events, self.w = events, widget
        self.value, self.min, self.max, self.step = (widget.value, widget.min, widget.max,
                                                     widget.step)
        self.handle = snap(self.value, self.min, self.max, self.step)
        self.in_flight, self.queued = False, None
        widget.send_state = self.from_kernel_later  # what the kernel sends comes here

    def send(self, value: float) -> None:
        if self.in_flight:
            self.queued = value
            return
        self.in_flight = True
        ev = self.events

        def handled() -> None:
            self.w.set_state({"value": value})  # as ipywidgets applies a browser message
            ev.at(ev.clock.now + ev.delay(), self.idle)

        ev.at(ev.clock.now + ev.delay(), handled, kernel=True)

    def idle(self) -> None:
        self.in_flight = False
        if self.queued is not None:
            value, self.queued = self.queued, None
            self.send(value)

    def slider_moved(self) -> None:
        if float(self.value) != self.handle:
            self.value = self.handle
            self.send(self.handle)

    def from_kernel_later(self, key=None) -> None:
        keys = list(self.w.keys) if key is None else [key] if isinstance(key, str) else key
        state = {k: getattr(self.w, k) for k in keys if k in ("value", "min", "max", "step")}
        if state:
            self.events.at(self.events.clock.now + self.events.delay(),
                           lambda: self.from_kernel(state))

    def from_kernel(self, state: dict) -> None:
        self.min = state.get("min", self.min)
        self.max = state.get("max", self.max)
        self.step = state.get("step", self.step)
        if "value" in state:
            self.value = state["value"]
        if "value" in state or {"min", "max", "step"} & set(state):
            self.handle = snap(self.value, self.min, self.max, self.step)
            self.slider_moved()

    def arrow_right(self) -> None:
        self.handle = snap(min(self.handle + self.step, self.max), self.min, self.max,
                           self.step)
        self.slider_moved()

    def type(self, value: float) -> None:
        self.handle = snap(min(max(value, self.min), self.max), self.min, self.max, self.step)
        self.slider_moved()


def _sliders(widget):
    if isinstance(widget, W.FloatSlider):
        yield widget
    for child in getattr(widget, "children", ()):
        yield from _sliders(child)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_every_synergy_key_press_moves_the_hand_and_no_echo_moves_a_joint(seed, monkeypatch,
                                                                           tmp_path):
    clock = Clock()
    assert not hasattr(sections_module, "time")  # no timing window: values compared only
    events = Events(clock, seed)
    c = Controller()
    c.run()
    app = App(c, Viewer(), html_dir=tmp_path)

    def refresh_later(*names: str) -> None:  # the kernel's timer
        app._later_sections.update(n for n in names if n in app.sections)
        if app._later_handle is None:
            handle = types.SimpleNamespace(cancelled=False)
            handle.cancel = lambda: setattr(handle, "cancelled", True)
            app._later_handle = handle
            events.at(clock.now + panel_module.SYNC_INTERVAL,
                      lambda: None if handle.cancelled else app._run_later(), kernel=True)

    app.refresh_later = refresh_later
    browsers = {id(w): Browser(events, w) for s in app.sections.values()
                for w in _sliders(s.widget)}
    joint_moves = []
    set_joint = c.set_joint
    monkeypatch.setattr(c, "set_joint", lambda *a: joint_moves.append(a) or set_joint(*a))

    s1 = browsers[id(app.sections["grasp"].synergy[0])]
    s1.type(s1.min + (s1.max - s1.min) / 3)
    events.settle()
    for press in range(15):  # as the tour: a press, its frame, 0.35 s, the next press
        s1.arrow_right()
        sent = s1.handle
        events.run_until(clock.now + 10.0, stop=lambda: c.synergy[0] == sent)  # noqa: B023
        assert c.synergy[0] == sent, f"press {press}: {sent} never reached the controller"
        events.run_until(clock.now + 0.35)
    assert joint_moves == []  # the student never touched a joint slider
    expected, _ = c.hand.clip(c.grasp_space.to_joints(np.asarray(c.synergy)))
    np.testing.assert_allclose(c.hand_q, expected)  # the hand is where synergy 1 put it

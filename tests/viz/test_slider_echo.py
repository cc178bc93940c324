"""What the browser's slider view sends back, replayed headless: echoes of the app's own
writes never move the controller, and a student's move is never taken for one.

The browser side follows ipywidgets 8's slider view (noUiSlider): a value the kernel
writes is snapped to the slider's grid ``min + n * step`` and, if that changed it, sent
back; the browser sends one message per widget at a time, so an echo can arrive after the
student's next move on another slider has been handled. ``widget.set_state`` is how
ipywidgets applies a message from the browser (it holds the property lock, as then).
"""

from __future__ import annotations

import numpy as np
import pytest

from graspviz.controller import Controller
from graspviz.viz import App, Viewer


def grid(slider, value: float) -> float:
    """The value the browser shows for ``value``: snapped to the slider's step grid."""
    lo, hi, step = slider.min, slider.max, slider.step
    return float(min(hi, max(lo, lo + round((value - lo) / step) * step)))


def defer_syncs(app: App) -> None:
    """Make ``refresh_later`` wait for :func:`fire`, as the kernel's timer does
    (:data:`graspviz.viz.panel.SYNC_INTERVAL`; headless, without an event loop, it syncs
    at once)."""

    def later(*sections: str) -> None:
        app._later_sections.update(n for n in sections if n in app.sections)

    app.refresh_later = later


def fire(app: App) -> None:
    """The timer of ``refresh_later`` fires: the sections it named show the state."""
    app._run_later()


@pytest.fixture
def app(tmp_path):
    app = App(Controller(), Viewer(), html_dir=tmp_path)
    defer_syncs(app)
    app.sections["stages"].step_button.click()
    # preshape, then the grasp space: the synergy sliders live
    app.sections["stages"].step_button.click()
    assert app.controller.grasp_space is not None
    return app


def test_a_late_echo_of_a_joint_the_app_wrote_does_not_pull_the_hand_back(app):
    c, s1 = app.controller, app.sections["grasp"].synergy[0]
    joint = app.joint_sliders["index_pip"]
    i = c.hand.q_index("index_pip")
    # the student moves synergy 1 by one step; the app shows the new posture on the joints
    s1.set_state({"value": grid(s1, s1.value + s1.step)})
    fire(app)
    written = joint.value
    echo = grid(joint, written)
    assert abs(echo - written) > 1e-9  # off the grid: the browser will send it back
    # before that echo arrives, the student's next move on synergy 1 is handled (the
    # joints' sync waits for its timer)
    s1.set_state({"value": grid(s1, s1.value + s1.step)})
    q_now = c.hand_q.copy()
    assert abs(q_now[i] - written) > joint.step / 2  # the joint moved on by > half a step
    joint.set_state({"value": echo})  # the late echo of the app's own write
    np.testing.assert_array_equal(c.hand_q, q_now)  # the hand stays where synergy 1 put it
    assert c.synergy[0] == pytest.approx(s1.value)
    fire(app)  # and the joints' sync shows it
    assert joint.value == pytest.approx(q_now[i])


def test_a_students_move_back_to_the_value_before_the_apps_write_is_a_move(app):
    """The tour's missed key press: the app writes synergy 1 (here a cell sets the
    synergy; in the tour a late joint echo taken for a move did), the browser echoes the
    written value on its grid, then the student presses ArrowLeft, back onto the value the
    slider had before the write, within the stale window: that press must move the hand."""
    c, s1 = app.controller, app.sections["grasp"].synergy[0]
    a = grid(s1, s1.min + (s1.max - s1.min) / 3)
    s1.set_state({"value": a})  # the student's value, on the grid
    assert c.synergy[0] == a
    g = np.array(c.synergy, dtype=float)
    g[0] = a + 1.2 * s1.step  # off the grid, 1.2 steps up
    c.set(synergy=g)
    app.refresh()
    assert s1.value == pytest.approx(g[0])
    echo = grid(s1, g[0])
    assert echo == pytest.approx(a + s1.step)
    s1.set_state({"value": echo})  # the browser's echo: no move
    assert c.synergy[0] == pytest.approx(g[0])
    q_written = c.hand_q.copy()
    s1.set_state({"value": a})  # ArrowLeft: one step down from what the browser shows
    assert c.synergy[0] == a
    assert np.abs(c.hand_q - q_written).max() > 1e-6  # the hand moved (a new frame)


def test_a_stale_value_queued_before_two_writes_is_still_ignored(app):
    """The browser's values from before the app wrote twice (no echo between) arrive
    late: neither moves the controller, and the slider shows the controller's value."""
    c = app.controller
    joint = app.joint_sliders["index_pip"]
    i = c.hand.q_index("index_pip")
    c.set_joint("index_pip", 0.5)
    app.refresh()
    joint.set_state({"value": grid(joint, 0.5)})  # echo of 0.5
    before = joint.value
    c.set_joint("index_pip", 0.7003)
    app.refresh()  # first write
    c.set_joint("index_pip", 0.9003)
    app.refresh()  # second write, before the browser answered the first
    joint.set_state({"value": before})  # queued before the first write
    joint.set_state({"value": grid(joint, 0.7003)})  # the first write's echo, late
    assert c.hand_q[i] == pytest.approx(0.9003)
    joint.set_state({"value": grid(joint, 0.9003)})  # the second write's echo
    assert c.hand_q[i] == pytest.approx(0.9003)
    # now the browser has caught up: the student's next value is a move
    joint.set_state({"value": grid(joint, 0.9003) - joint.step})
    assert c.hand_q[i] == pytest.approx(grid(joint, 0.9003) - joint.step)


def test_echo_handling_reads_no_ipywidgets_internals_and_no_clock(app):
    """A stale value is told from a move by the values the app sent alone: delivered by a
    plain assignment (no ipywidgets property lock held), it still does not move the hand."""
    import inspect

    from graspviz.viz import sections

    source = inspect.getsource(sections)
    assert "_property_lock" not in source and "monotonic" not in source
    c = app.controller
    joint = app.joint_sliders["index_pip"]
    i = c.hand.q_index("index_pip")
    c.set_joint("index_pip", 0.5)
    app.refresh()
    joint.value = grid(joint, 0.5)  # the browser's echo of 0.5
    before = joint.value
    c.set_joint("index_pip", 0.9003)
    app.refresh()  # the app writes 0.9003
    joint.value = before  # a value the browser had queued before the write, late
    assert c.hand_q[i] == pytest.approx(0.9003)  # the hand stays
    assert joint.value == pytest.approx(0.9003)  # and the slider shows the controller's
    joint.value = grid(joint, 0.9003)  # the echo of the write: caught up
    joint.value = grid(joint, 0.9003) - 3 * joint.step  # the student's move
    assert c.hand_q[i] == pytest.approx(grid(joint, 0.9003) - 3 * joint.step)

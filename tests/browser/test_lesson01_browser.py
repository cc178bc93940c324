"""Lesson 01 in a real page (Voila + headless Chromium), driven the way a student does.

Every control of the lesson's panel is used: every choice of every menu, every button, each
slider to both ends and back (every model's joints, switching models in one page: each to
both ends; typed back on every arm and thumb joint and one index joint per model, since
the readout is one widget for every joint). After
each action the student checks the page (no error, no traceback), the canvas (it changed
if the scene did) and the viewer's scene tree as the widget reports it back to Python
(exactly the current Scene's paths); see ``student.py``.
"""

from __future__ import annotations

import os
import re
import time
from pathlib import Path

import pytest
from harness import AREA, REPO
from student import Student

from graspviz.viz.sections import PALM_FRAME_STATUS

#: The palm frame's scene items (its three axes and its status line).
PALM_FRAME = ["palm_frame/label", "palm_frame/x", "palm_frame/y", "palm_frame/z"]

pytestmark = pytest.mark.browser

MODELS = ["human-like hand", "Allegro hand", "Panda + Allegro", "UR5 + Allegro",
          "Alex (Psyonic hands)"]


def shots_dir(tmp_path: Path) -> Path:
    """Where screenshots of the view go (``GRASPVIZ_SHOTS`` to keep them)."""
    out = Path(os.environ.get("GRASPVIZ_SHOTS", tmp_path))
    out.mkdir(parents=True, exist_ok=True)
    return out


@pytest.fixture(scope="module")
def lesson01_page(lesson01_server, browser):
    """One page of lesson 01 for this module's tests, which run in file order: a page load
    starts a kernel and runs the whole notebook, so the tests share one (the panel's test
    first, on the fresh page; then every model's joints; then the model switching). A test
    run alone gets a fresh page."""
    st = Student.open(browser, lesson01_server.url)
    yield st
    st.page.close()


def axis_pixels(st: Student) -> dict[str, int]:
    """Pixels of the 3-D view in the axes' red, green and blue, by hue (shading changes
    their brightness; the skin, the objects' orange, the floor and the sky have none)."""
    import io

    import numpy as np
    from PIL import Image

    rgb = np.asarray(Image.open(io.BytesIO(st.view.screenshot())).convert("RGB")).astype(int)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    return {"red": int(np.sum((r > g + 80) & (r > b + 80))),
            "green": int(np.sum((g > r + 50) & (g > b + 50))),
            "blue": int(np.sum((b > r + 80) & (b > g + 80)))}


def test_lesson01_panel_every_control(lesson01_page, tmp_path):
    t0 = time.monotonic()
    st = lesson01_page
    report = st.report()
    # the served notebook runs this checkout's graspviz
    assert report["source"] == str(REPO / "graspviz"), report["source"]
    assert report["matches"] and report["items"] == sorted(["hand", "object", *PALM_FRAME])
    # the view is framed on the hand, the object and the palm frame, its status line above
    st.assert_framed(["/hand", "/object", "/palm_frame"], "lesson 01 at load")
    page = st.page
    # the palm frame the fingertip table is in: its three axes, drawn over the palm
    axes = axis_pixels(st)
    assert min(axes.values()) >= 30 * AREA, axes
    assert PALM_FRAME_STATUS in st.view.locator(".graspviz-status").inner_text()
    # one lesson, one panel: no synergy, Record or Stages controls; the shared toolbar
    body = page.locator("body").inner_text()
    for absent in ("synergy 1", "grasp type", "Record", "Stages"):
        assert absent not in body, f"lesson 01's panel shows {absent!r}"
    for button in ("Reset view", "Save HTML", "Check", "Show solution"):
        assert st.button(button).count() == 1, button
    # in Voila the code cell says that no code can be typed, and nothing says "Correct"
    assert "where code cannot be typed" in body
    assert "Correct" not in body
    st.screenshot(str(shots_dir(tmp_path) / "lesson01_start.png"))

    # every object, each of its sizes to both ends and back
    assert st.options("object") == ["cylinder", "box", "sphere", "mug"]
    for kind in ["box", "sphere", "mug", "cylinder"]:
        st.select("object", kind)
        st.check(f"object {kind}", scene_changes=True)
        sizes = [s for s in st.slider_labels() if s.endswith("(m)") and not
                 s.startswith("object")]
        assert sizes, kind
        for label in sizes:
            st.drive_slider(label)
        if kind == "mug":  # the size labels are readable, not cut to "handle_radi..."
            labels = page.locator(".widget-slider .widget-label").all_inner_texts()
            assert "handle radius (m)" in labels and "handle thickness (m)" in labels
            widths = page.evaluate("""() => Array.from(document.querySelectorAll(
                '.widget-slider .widget-label')).filter(l => l.textContent.startsWith('handle'))
                .map(l => l.scrollWidth - l.clientWidth)""")
            assert max(widths) <= 0, f"a mug size label is cut off ({widths})"
    for label in ("object x (m)", "object y (m)", "object z (m)", "object yaw (rad)"):
        st.drive_slider(label, min_changed=0 if label.endswith("yaw (rad)") else 1)

    # toolbar: Reset view frames the scene; orbit with the mouse; Reset view frames it again
    st.button("Reset view").click()
    st.check("Reset view")
    page.wait_for_timeout(300)
    framed = st.changed_pixels(reset=False)
    box = st.view.bounding_box()
    cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.evaluate("() => { const el = document.querySelector('.graspviz-viewer');"
                  " el.graspvizCapture(); window.__gvFramed = el.graspvizThumb; }")
    page.mouse.move(cx, cy)
    page.mouse.down()
    page.mouse.move(cx + 180, cy + 40, steps=6)
    page.mouse.up()
    page.wait_for_timeout(300)
    orbited = st.changed_pixels(reset=False)
    assert orbited > framed + 2000 * AREA, f"orbiting did not move the view ({orbited} px)"
    seq = st.view.get_attribute("data-graspviz-camera") or ""
    st.button("Reset view").click()
    # the framing comes from the kernel (the camera property): wait until the page applied it
    page.wait_for_function("s => (document.querySelector('.graspviz-viewer')"
                           ".dataset.graspvizCamera || '') !== s", arg=seq, timeout=20_000)
    st.check("Reset view")
    back = page.evaluate("""() => { const el = document.querySelector('.graspviz-viewer');
        el.graspvizCapture(); const now = el.graspvizThumb, was = window.__gvFramed; let n = 0;
        for (let i = 0; i < now.length; i += 4) if (Math.abs(now[i] - was[i])
          + Math.abs(now[i + 1] - was[i + 1]) + Math.abs(now[i + 2] - was[i + 2]) > 30) n++;
        return n; }""")
    assert back < 0.002 * len_px(page), f"Reset view did not frame the scene again ({back} px)"
    # Save HTML under Voila: a download in the browser, no file on the server
    saved = REPO / "notebooks" / "lesson01_browser_test.html"
    downloaded = st.save_html(saved.name)
    st.check("Save HTML")
    assert "<html" in downloaded[:2000].lower() and len(downloaded) > 10_000
    assert not saved.exists(), saved

    # the exercise, answered in the boxes (z with the wrong sign), then right
    tip = (0.11843704, 0.025, -0.06956062)
    for label, value in zip(("x (m)", "y (m)", "z (m)"), (tip[0], tip[1], -tip[2]),
                            strict=True):
        text_box(page, label).fill(f"{value}")
        text_box(page, label).press("Enter")
    st.button("Check").click()
    message = page.wait_for_selector("text=Not yet", timeout=10_000).inner_text()
    assert "sign of z" in message, message
    text_box(page, "z (m)").fill(f"{tip[2]}")
    text_box(page, "z (m)").press("Enter")
    st.button("Check").click()
    page.wait_for_selector("text=Correct", timeout=10_000)
    assert "np.cumsum" not in page.locator("body").inner_text()  # hidden until asked
    st.button("Show solution").click()
    page.wait_for_selector("text=np.cumsum", timeout=10_000)
    st.button("Hide solution").click()
    st.check("the exercise")
    print(f"\nlesson 01 panel: {st.actions} actions checked in {time.monotonic() - t0:.1f} s "
          f"(page ready {st.timings['page ready (s)']:.1f} s; checks: {st.phase_summary()})")


def len_px(page) -> int:
    """Pixels in the view's half-resolution copy."""
    return int(page.evaluate("() => document.querySelector('.graspviz-viewer')"
                             ".graspvizThumb.length / 4"))


def text_box(page, label: str):
    exact = re.compile(rf"^\s*{re.escape(label)}\s*$")
    return page.locator(".widget-text, .widget-hbox .widget-inline-hbox").filter(
        has=page.locator(".widget-label", has_text=exact)).locator("input").first


def test_lesson01_joints_of_every_model(lesson01_page, tmp_path):
    """Every model of the menu, switched to in one page: every joint slider (arm and hand)
    to both ends, and back (typed) on the arm's, the thumb's and one index joint (a hand
    already driven in full on an earlier model: its thumb's joints and each other finger's
    first); the joints in anatomical order, named by finger and role, degrees beside
    radians. (Slider -> redraw
    latency: ``benchmarks/bench_latency.py``.)"""
    t0 = time.monotonic()
    st = lesson01_page
    assert st.options("model") == MODELS
    hands_driven: set[str] = set()  # the hands whose every joint went to both ends already
    for model in MODELS:
        if selected(st, "model") != model:
            st.select("model", model)
            st.check(f"model {model}", scene_changes=True)
        st.screenshot(str(shots_dir(tmp_path) / f"lesson01_{model.split()[0]}.png"))
        joints = [s for s in st.slider_labels() if " · " in s]
        arm = [j for j in joints if j.startswith("arm ")]
        hand = [j for j in joints if not j.startswith("arm ")]
        assert hand and hand[0].startswith("thumb"), f"{model}: joints start with {hand[:1]}"
        fingers = [j.split(" · ")[0] for j in hand]
        order = [f for f in ("thumb", "index", "middle", "ring", "little") if f in fingers]
        assert sorted(set(fingers), key=fingers.index) == order, f"{model}: {fingers}"
        assert not any(re.search(r"joint_\d", j) for j in joints), "raw Allegro names shown"
        assert bool(arm) == ("+" in model or "Alex" in model), (model, arm)
        # each joint to both ends; typed back on every arm joint (an arm left at a joint's
        # limit can carry the hand out of the view: the next moves would show nothing),
        # every thumb joint (a thumb left at its limits hid its distal joint's moves behind
        # the palm) and the first index joint; the other fingers' joints stay at their left
        # ends (typing into a readout is one widget for every joint)
        index = [j for j in hand if j.startswith("index")]
        typed = set(arm + [j for j in hand if j.startswith("thumb")] + index[:1])
        # a hand driven in full on an earlier model (the Allegro hand, then on the Panda
        # and the UR5): its sliders are the same controls, built by the same code for that
        # hand; on the arm, every thumb joint and each other finger's first one
        hand_name = "Allegro" if "Allegro" in model else model
        if hand_name in hands_driven:
            firsts = {j.split(" · ")[0]: j for j in reversed(hand)}
            hand = [j for j in hand if j.startswith("thumb") or j in firsts.values()]
        hands_driven.add(hand_name)
        for label in arm + hand:
            st.drive_slider(label, back=label in typed)
        row = st.slider(hand[1]).locator("xpath=..").inner_text()
        assert "°" in row, f"no degrees beside {hand[1]}: {row!r}"
    print(f"\nlesson 01 joints of every model: {st.actions} actions checked in "
          f"{time.monotonic() - t0:.1f} s (checks: {st.phase_summary()})")


def selected(st: Student, menu: str) -> str:
    """The choice dropdown ``menu`` shows."""
    return st.dropdown(menu).evaluate("s => s.selectedOptions[0].textContent").replace(
        "\xa0", " ")


def test_model_switching_leaves_no_stale_geometry(lesson01_page):
    """Issue 10's sequence, at a student's pace and then as fast as the menu goes: the
    viewer's tree holds exactly the current Scene's paths after every switch."""
    st = lesson01_page
    if selected(st, "model") == "Allegro hand":  # the sequence must start with a switch
        st.select("model", "human-like hand")
        st.check("model human-like hand", scene_changes=True)
    sequence = ["Allegro hand", "UR5 + Allegro", "Alex (Psyonic hands)", "human-like hand",
                "Panda + Allegro", "Alex (Psyonic hands)", "Allegro hand"]
    for model in sequence:
        st.select("model", model)
        report = st.check(f"model {model}", scene_changes=True)
        robot = "robot" if ("+" in model or "Alex" in model) else "hand"
        assert report["items"] == sorted(["object", robot, *PALM_FRAME]), report["items"]
    for model in sequence[::-1] + sequence[1:] + ["human-like hand"]:  # no waiting
        st.select("model", model)
    # the kernel works through the queued switches (slow on a loaded machine), passing through
    # hand-only models on the way: wait until the view has held a hand and an object, with no
    # new report, for 3 s; then the last switch must be the one shown, nothing stale left
    st.wait_for_items(sorted(["hand", "object", *PALM_FRAME]), stable_s=3.0)
    report = st.check("fast switching", scene_changes=True)
    assert report["items"] == sorted(["hand", "object", *PALM_FRAME])
    assert selected(st, "model") == "human-like hand"
    print(f"\nmodel switching: {st.actions} checks, {report['n_objects']} objects at the end")


def test_lesson01_exercise_is_answered_in_the_panels_slot(lesson01_page, tmp_path):
    """The answer boxes are in the panel's exercise slot (one on the page, inside the
    panel, under its view), and answering there gets the checker's message."""
    page = lesson01_page.page
    slot = page.locator(".graspviz-lesson-panel .graspviz-exercise")
    slot.wait_for(timeout=180_000)
    assert page.locator(".graspviz-exercise:visible").count() == 1
    assert slot.locator("input").count() == 3  # x, y, z
    view = page.locator(".graspviz-lesson-panel .graspviz-viewer").first.bounding_box()
    assert slot.bounding_box()["y"] >= view["y"] + view["height"] - 1  # under the view
    tip = (0.11843704, 0.025, 0.06956062)  # z with the wrong sign
    for field, value in zip(slot.locator("input").all(), tip, strict=True):
        field.fill(f"{value}")
        field.press("Enter")
    slot.locator("button", has_text="Check").click()
    slot.locator("text=Not yet").first.wait_for(timeout=20_000)
    assert "sign of z" in slot.inner_text()
    last = slot.locator("input").nth(2)
    last.fill(f"{-tip[2]}")
    last.press("Enter")
    slot.locator("button", has_text="Check").click()
    slot.locator("text=Correct").first.wait_for(timeout=20_000)
    assert "np.cumsum" not in slot.inner_text()  # the solution waits to be asked for
    slot.scroll_into_view_if_needed()
    slot.screenshot(path=str(shots_dir(tmp_path) / "lesson01_exercise_slot.png"))

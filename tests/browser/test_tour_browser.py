"""The course overview (lesson 00) in a real page: the full App, driven like a student.

Every control of the full App is used (every choice of every menu, every button, each slider
to both ends and back; the joints of the human-like hand to both ends, typed back on the
thumb's and one index joint, as lesson 01's tests drive them), with the three checks of
``student.py`` after each action; the Record sequence of issue 10 as a test of its own;
Step times; and a page where a headless cell runs the pipeline after the panel is shown
(the panel must show it).
"""

from __future__ import annotations

import re
import time

import pytest
from harness import HERE, REPO, VoilaServer
from student import Student, boxes_once_drawn, slider_latency
from test_lesson01_browser import shots_dir

from graspviz import synergies
from graspviz.viz.sections import PALM_FRAME_STATUS

pytestmark = pytest.mark.browser

GRASP_TYPES = list(synergies.GRASP_TYPES)


@pytest.fixture(scope="module")
def headless_server():
    """``headless_demo.ipynb``: an App, then a cell that runs the pipeline headless."""
    server = VoilaServer(HERE / "headless_demo.ipynb").start()
    try:
        yield server
    finally:
        server.stop()


def step(st: Student, name: str) -> float:
    """Press Step; return the time the App reports (s), checking it is the real one."""
    t0 = time.monotonic()
    st.button("Step").click()
    status = st.page.wait_for_selector(f"text=/step: {name}: done in/", timeout=30_000)
    wall = time.monotonic() - t0
    st.check(f"Step ({name})", scene_changes=True)
    reported = float(re.search(r"done in ([0-9.]+) s", status.inner_text()).group(1))
    assert reported <= wall + 0.05, (reported, wall)
    return reported


@pytest.fixture(scope="module")
def tour_page(tour_server, browser):
    """One page of the tour for the two tests that follow (a page load starts a kernel and
    runs the whole notebook): the first only reads the fresh page, the second starts with
    Reset. The Record sequence gets a page of its own."""
    st = Student.open(browser, tour_server.url)
    yield st
    st.page.close()


def test_tour_links_every_lesson_and_shows_the_whole_pipeline(tour_page, tmp_path):
    st = tour_page
    report = st.report()
    assert report["source"] == str(REPO / "graspviz"), report["source"]
    assert {"preshape/joints", "preshape/label", "grasp_space/label"} <= set(report["items"])
    page = st.page
    for lesson in ("01_meet_the_hands.ipynb", "02_preshaping.ipynb", "03_synergies.ipynb"):
        assert page.locator(f"a[href$='{lesson}']").count() >= 1, lesson
    stages = st.stage_text()
    assert "✓ preshape" in stages and "✓ grasp_space" in stages and "next" not in stages
    st.screenshot(str(shots_dir(tmp_path) / "tour_start.png"))
    # the preshape's summary, the finger that does not wrap (the thumb here), the grasp
    # space's summary and the palm frame's key: status lines in the view's corner, in
    # pipeline order, at least 12 px high; no text over the geometry
    status = st.view.locator(".graspviz-status div")
    lines = status.all_inner_texts()
    assert len(lines) == 4 and lines[0].startswith("objective"), lines
    assert lines[1].startswith("thumb does not wrap") and "PC1" in lines[2], lines
    assert lines[3] == PALM_FRAME_STATUS, lines
    assert min(status.nth(k).bounding_box()["height"] for k in range(4)) >= 12
    layout = st.assert_framed(["/hand", "/object", "/preshape", "/palm_frame"],
                              "the tour at load")
    assert not layout["labels"], layout["labels"]


def test_tour_full_app_every_control(tour_page, tmp_path):
    t0 = time.monotonic()
    st = tour_page
    steps: dict[str, float] = {}
    # Stages: Reset, then Step by Step (each well under a second), Run, Reset
    st.button("Reset").click()
    st.check("Reset", scene_changes=True)
    text = st.stage_text()
    assert "○ preshape" in text and "✓" not in text, text
    st.page.wait_for_selector(".widget-slider:has-text('synergy 1') .noUi-target[disabled]",
                              state="attached", timeout=5_000)  # Reset locks them again
    progress = st.page.locator(".widget-hprogress .progress-bar").first
    assert float(progress.evaluate("b => parseFloat(b.style.width) || 0")) == 0.0
    steps["preshape"] = step(st, "preshape")
    assert float(progress.evaluate("b => parseFloat(b.style.width) || 0")) == 100.0
    steps["grasp_space"] = step(st, "grasp_space")
    assert st.button("Step").is_disabled() and st.button("Run").is_disabled()
    st.button("Reset").click()
    st.check("Reset", scene_changes=True)
    t_run = time.monotonic()
    st.button("Run").click()
    status = st.page.wait_for_selector("text=/run: done in/", timeout=30_000).inner_text()
    wall = {"run (click to done shown)": time.monotonic() - t_run}
    steps["run"] = float(re.search(r"done in ([0-9.]+) s", status).group(1))
    st.check("Run", scene_changes=True)
    print("\ntour, Step/Run times the App reports (s): "
          + ", ".join(f"{k} {v:.2f}" for k, v in steps.items())
          + "; " + ", ".join(f"{k} {v:.2f} s" for k, v in wall.items()))

    # grasp types and the five synergy sliders, each to both ends and back
    assert st.options("grasp type") == GRASP_TYPES
    for kind in GRASP_TYPES[1:] + GRASP_TYPES[:1]:
        before = st.update_id()
        st.select("grasp type", kind)
        st.check(f"grasp type {kind}", scene_changes=True)
        # drawn once: an echo of the synergy sliders' new range taken for a student's move
        # drew the hand again at a clamped synergy (tests/viz/test_slider_order.py)
        st.page.wait_for_timeout(400)
        assert st.update_id() == before + 1, (kind, before, st.update_id())
    st.select("grasp type", "surrounding")
    st.check("grasp type surrounding", scene_changes=True)
    for k in range(1, 6):
        st.drive_slider(f"synergy {k}")
    # every press must bring a frame: the one press of fifteen that once brought none in
    # CI was a student's move taken for a stale echo (see tests/viz/test_slider_echo.py);
    # slider_latency fails on a press that brings no frame; how fast the frames come is
    # benchmarks/bench_latency.py's business
    slider_latency(st, "synergy 1", moves=8, pause_s=0.2)

    # every model (the joints are lesson 01's), every object with its sizes, the pose
    # the model menu shows its longest entry whole: its text, in the menu's own font, fits
    # between the menu's paddings (the right one holds the arrow)
    room = st.dropdown("model").evaluate("""s => {
        const c = document.createElement('canvas').getContext('2d');
        const style = getComputedStyle(s);
        c.font = style.font;
        const widest = Math.max(...Array.from(s.options).map(o => c.measureText(o.text).width));
        return s.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight)
               - widest; }""")
    assert room >= 0, f"the model menu cuts its longest entry by {-room:.0f} px"
    for model in ["Allegro hand", "Panda + Allegro", "UR5 + Allegro", "Alex (Psyonic hands)",
                  "human-like hand"]:
        st.select("model", model)
        st.check(f"model {model}", scene_changes=True)
    for kind in ["box", "sphere", "mug", "cylinder"]:
        st.select("object", kind)
        st.check(f"object {kind}", scene_changes=True)
        for label in [s for s in st.slider_labels() if s.endswith("(m)")
                      and not s.startswith("object")]:
            st.drive_slider(label)
    for label in ("object x (m)", "object y (m)", "object z (m)", "object yaw (rad)"):
        st.drive_slider(label, min_changed=0 if "yaw" in label else 1)
    # the joints to both ends; typed back on the thumb's and the first index joint (a
    # thumb left at its limits can hide the next thumb joint's moves; lesson 01 types into
    # these readouts for every model: one widget for every joint)
    joints = [s for s in st.slider_labels() if " · " in s]
    typed = [j for j in joints if j.startswith("thumb")] + [
        j for j in joints if j.startswith("index")][:1]
    for label in joints:
        st.drive_slider(label, back=label in typed)
    st.button("Reset view").click()
    st.check("Reset view")
    # Save HTML under Voila: a download in the browser, no file on the server
    saved = REPO / "notebooks" / "tour_browser_test.html"
    downloaded = st.save_html(saved.name)
    st.check("Save HTML")
    assert "<html" in downloaded[:2000].lower() and len(downloaded) > 10_000
    assert not saved.exists(), saved

    # on Panda + Allegro: Step to the grasp space, then one press on synergy 1 moves
    # synergy 1 only (the others keep what they showed)
    st.select("model", "Panda + Allegro")
    st.check("model Panda + Allegro", scene_changes=True)  # a new model: nothing run yet
    step(st, "preshape")
    step(st, "grasp_space")
    others = [f"synergy {k}" for k in range(2, 6)]
    before = {label: st.readout(label) for label in ["synergy 1", *others]}
    st.slider("synergy 1").locator(".noUi-handle").focus()
    st.page.keyboard.press("ArrowRight")
    st.check("synergy 1, one step", scene_changes=True)
    assert st.readout("synergy 1") != before["synergy 1"]
    after = {label: st.readout(label) for label in others}
    assert after == {label: before[label] for label in others}, (before, after)
    print(f"tour, full App: {st.actions} actions checked in {time.monotonic() - t0:.1f} s "
          f"(checks: {st.phase_summary()})")


def test_record_sequence_in_the_full_app(tour_server, browser):
    """Issue 10, item 1: pose a hook with the joint sliders, name it, Record, change the
    pose, four times; then the synergy sliders of the new space (item 2)."""
    st = Student.open(browser, tour_server.url)
    page = st.page
    st.select("object", "box")  # as in lesson 03: no preshape, the hand above a box
    st.check("object box", scene_changes=True)
    hook = {"MCP flexion": 0.30, "PIP flexion": 1.30, "DIP flexion": 0.90}
    # a finger may hide behind another or the box: the canvas need not change (min 0)
    for finger in ("index", "middle", "ring", "little"):
        for role, value in hook.items():
            st.type_value(f"{finger} · {role}", f"{value:.3f}")
            st.check(f"{finger} {role}", scene_changes=True, min_changed=0)
    name = page.locator(".widget-text", has_text="new type").locator("input")
    name.fill("my_hook")  # "hook" is a built-in type: the exercise wants a new one
    name.press("Enter")
    for n in range(1, 5):
        st.button("Record").click()
        page.wait_for_selector(f".graspviz-recorded >> text=/{n} (of 3 )?recorded for my_hook/",
                               timeout=20_000)
        st.check(f"Record {n}")
        # the message's widget may be drawn again meanwhile: its box is read once it shows
        message = page.locator(".graspviz-recorded:visible").first
        button, note = boxes_once_drawn(page, st.button("Record"), message)
        assert abs(note["y"] - (button["y"] + button["height"])) < 60, (button, note)
        assert st.options("grasp type") == GRASP_TYPES + ["my_hook"]
        selected = st.dropdown("grasp type").evaluate("s => s.selectedOptions[0].textContent")
        assert selected == "my_hook", selected
        for finger, role in (("index", "MCP flexion"), ("middle", "PIP flexion"),
                             ("ring", "DIP flexion")):  # a slightly different hook next
            value = hook[role] + 0.04 * n * (1 if finger != "middle" else -1)
            st.type_value(f"{finger} · {role}", f"{value:.3f}")
            st.check(f"{finger} {role} for posture {n + 1}", scene_changes=True,
                     min_changed=0)
    assert "enough for the exercise" in message.inner_text()

    # the synergy sliders of the recorded space: ends stay ends, typed values clamp
    for kind in ("tripod", "my_hook"):
        st.select("grasp type", kind)
        st.check(f"grasp type {kind}", scene_changes=True)
        handle = st.slider("synergy 1").locator(".noUi-handle")
        aria = [float(handle.get_attribute(a)) for a in ("aria-valuemin", "aria-valuemax")]
        ends = {}
        for key in ("Home", "End"):  # each end of the space's latent range...
            before = st.readout("synergy 1")
            handle.focus()
            page.keyboard.press(key)
            page.wait_for_timeout(30)
            st.check(f"{kind}: synergy 1 -> {key}", st.readout("synergy 1") != before)
            ends[key] = float(st.readout("synergy 1"))
            page.wait_for_timeout(500)  # ...stays where it was put: no snap back
            st.check(f"{kind}: synergy 1 at {key}, later")
            assert float(st.readout("synergy 1")) == ends[key], (kind, key)
        low, high = ends["Home"], ends["End"]
        assert high > low and low == pytest.approx(aria[0], abs=0.051) and \
            high == pytest.approx(aria[1], abs=0.051), (ends, aria)  # aria: 1 decimal
        for typed, end in (("-1", max(-1.0, low)), ("1", min(1.0, high))):
            before = st.readout("synergy 1")
            st.type_value("synergy 1", typed)
            page.wait_for_timeout(30)
            st.check(f"{kind}: synergy 1 typed {typed}", st.readout("synergy 1") != before)
            page.wait_for_timeout(500)
            assert float(st.readout("synergy 1")) == pytest.approx(
                end, abs=(high - low) / 200 + 1e-3), (kind, typed, low, high)
    print(f"\nrecord sequence: {st.actions} actions checked")
    page.close()


def test_headless_cell_shows_in_the_panel(headless_server, browser):
    """Issue 10, item 4: a cell runs the pipeline after the panel is shown, touching no
    widget; the panel shows the controller's state (stages done, the hand at the optimum,
    its markers), not the state from before that cell."""
    st = Student.open(browser, headless_server.url)
    report = st.report()
    assert report["matches"]
    assert {"preshape/joints", "grasp_space/label"} <= set(report["items"]), report["items"]
    text = st.stage_text()
    assert "✓ preshape" in text and "✓ grasp_space" in text and "next" not in text, text
    assert st.button("Step").is_disabled(), "Step enabled with every stage run"
    synergy = st.page.locator(".widget-slider", has_text="synergy 1")
    assert synergy.locator(".noUi-target[disabled]").count() == 0, "synergy sliders locked"
    st.page.close()

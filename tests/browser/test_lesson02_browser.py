"""Lesson 02 in a real page (Voila + headless Chromium), driven the way a student does.

Every control of the lesson's two panels is used: the preshape explorer (each slider to
both ends and back, the printed-t3 box; at 60 mm the error shows and nothing of the old
result stays) and the lesson's App (every model, every object, each size slider to both
ends and back, Step, Run, Reset, Reset view, Save HTML), then the exercise's menu. After
each action the student checks the page (no error box, no traceback), the canvas (it
changed if the scene did) and the viewer's scene tree as the widget reports it back to
Python (exactly the current Scene's paths); see ``student.py``. The explorer's drawing is
SVG drawn in the browser (``graspviz.viz.preshape_view``): a few arrow-key moves of each
slider must each bring exactly one consistent drawing (how fast: ``explorer_latency`` in
``benchmarks/bench_latency.py``). With ``GRASPVIZ_EXPLORER_SHOTS=<folder>`` the test saves
screenshots of the explorer there.
"""

from __future__ import annotations

import os
import re
import time

import pytest
from harness import AREA, LESSON02, REPO
from student import Student, done_seconds

pytestmark = pytest.mark.browser

MODELS = ["human-like hand", "Allegro hand", "Panda + Allegro", "UR5 + Allegro",
          "Alex (Psyonic hands)"]
EXPLORER_SLIDERS = ("radius (mm)", "index inclination (°)", "palm thickness (mm)")


# -- the explorer (an SVG drawing in the browser, not the 3-D view) ------------------------
DRAWING = ".graspviz-preshape-view"
_DRAWING_STATE = """([sel]) => {
  const el = document.querySelector(sel);
  const err = document.querySelector('.graspviz-explorer-error');
  const body = document.body.innerText;
  const svgs = el ? el.querySelectorAll('svg') : [];
  return {drawn: el ? el.getAttribute('data-graspviz-drawn') : null,
          radius: el ? el.getAttribute('data-graspviz-radius') : null,
          shown: svgs.length === 2,
          titles: Array.from(svgs).map(s => s.querySelector('text').textContent),
          failed: !!document.querySelector('.graspviz-preshape-view-error'),
          error: err ? err.innerText : '',
          summary: (body.match(/optimum \\(the lower minimum, drawn\\)[^\\n]*/) || [''])[0]};
}"""


def drawing_state(st: Student) -> dict:
    return st.page.evaluate(_DRAWING_STATE, [DRAWING])


def x_alpha(text: str) -> str:
    """``x = ... mm, α = ...°`` of a title or of the summary line."""
    m = re.search(r"x = [-0-9.]+ mm, α = [-0-9.]+°", text)
    assert m, text
    return m.group(0)


def wait_explorer(st: Student, before: dict, timeout_ms: float = 20_000) -> dict:
    """Wait until the explorer redrew (a new update id drawn, or the error changed) after a
    move, in one consistent state: an error and no drawing, or a drawing and no error."""
    st.page.wait_for_function(
        """([sel, drawn, error]) => {
          const el = document.querySelector(sel);
          const err = document.querySelector('.graspviz-explorer-error');
          if (!el || el.getAttribute('data-graspviz-drawn') === drawn) return false;
          const svgs = el.querySelectorAll('svg').length;
          return (err && svgs === 0 && err.innerText !== error) || (!err && svgs === 2);
        }""", arg=[DRAWING, before["drawn"], before["error"]], timeout=timeout_ms)
    st.page.wait_for_timeout(100)
    state = drawing_state(st)
    assert not state["failed"], state
    if state["shown"]:  # the drawing and the summary beside it show the same result
        assert x_alpha(state["titles"][0]) == x_alpha(state["summary"]), state
        assert f"r = {float(state['radius']):.1f} mm" in state["titles"][1], state
    return state


def drive_explorer_slider(st: Student, label: str) -> list[dict]:
    """Right end, left end, back (typed); after each, the explorer's state and the checks."""
    start = st.readout(label)
    handle = st.slider(label).locator(".noUi-handle")
    handle.scroll_into_view_if_needed()
    states = []
    for key in ("End", "Home", None):
        before = drawing_state(st)
        if key is None:
            st.type_value(label, start)
        else:
            handle.focus()
            st.page.keyboard.press(key)
        state = wait_explorer(st, before)
        st.check(f"explorer {label} -> {key or 'back'}")
        shoot(st, f"browser_{label.split()[0]}_{key or 'back'}.png")
        if label.startswith("radius") and state["shown"]:
            assert float(state["radius"]) == pytest.approx(float(st.readout(label))), state
        states.append(state)
    return states


_PROBE = """([sel]) => {
  const el = document.querySelector(sel);
  if (!window.__gvDraw) {  // once per page: a second listener would count twice
    window.__gvDraw = {keys: [], drawn: [], ids: [], timing: []};
    document.addEventListener('keydown', () => window.__gvDraw.keys.push(performance.now()),
                              true);
    new MutationObserver(() => {
      window.__gvDraw.drawn.push(performance.now());
      window.__gvDraw.ids.push(el.getAttribute('data-graspviz-drawn'));
      window.__gvDraw.timing.push(el.getAttribute('data-graspviz-timing').split(',').map(Number));
    }).observe(el, {attributes: true, attributeFilter: ['data-graspviz-drawn']});
  }
  window.__gvDraw.keys.length = 0; window.__gvDraw.drawn.length = 0;
  window.__gvDraw.ids.length = 0; window.__gvDraw.timing.length = 0; }"""


def explorer_latency(st: Student, label: str, moves: int = 16,
                     parts: dict | None = None) -> list[float]:
    """Key press on an explorer slider -> the drawing of the new result marked drawn (in the
    animation frame that paints it), ms. Each move is checked: the drawing shows the
    slider's new radius, and the x, α of the summary beside it. ``parts`` (if given) gets
    the split of each move: key -> data in the browser (the kernel's round trip, and the
    optimisation's share of it), data -> SVG built, built -> the frame that paints it (ms)."""
    handle = st.slider(label).locator(".noUi-handle")
    handle.scroll_into_view_if_needed()
    st.page.evaluate(_PROBE, [DRAWING])
    handle.focus()
    out = []
    for k in range(moves):
        n = st.page.evaluate("window.__gvDraw.drawn.length")
        st.page.keyboard.press("ArrowRight" if k % 2 == 0 else "ArrowLeft")
        st.page.wait_for_function(f"window.__gvDraw.drawn.length > {n}", timeout=20_000)
        key = st.page.evaluate("window.__gvDraw.keys[window.__gvDraw.keys.length - 1]")
        shown = st.page.evaluate(f"window.__gvDraw.drawn[{n}]")
        out.append(float(shown - key))
        if parts is not None:
            arrived, built, frame, kernel = st.page.evaluate(f"window.__gvDraw.timing[{n}]")
            for name, ms in (("key -> data", arrived - key), ("of which kernel compute", kernel),
                             ("data -> SVG", built - arrived), ("SVG -> frame", frame - built)):
                parts.setdefault(name, []).append(float(ms))
        st.page.wait_for_timeout(150)
        assert st.page.evaluate("window.__gvDraw.drawn.length") == n + 1  # one per key
        state = drawing_state(st)
        assert state["shown"] and not state["error"] and not state["failed"], state
        assert x_alpha(state["titles"][0]) == x_alpha(state["summary"]), state
        if label.startswith("radius"):
            assert float(state["radius"]) == pytest.approx(float(st.readout(label))), state
    return out


def figure4_pixels(st: Student) -> dict[str, int]:
    """Pixels of the 3-D view in Figure 4's index green and ring magenta (by hue: the
    shading changes their brightness; skin, cylinder, floor and sky have neither)."""
    import io

    import numpy as np
    from PIL import Image

    rgb = np.asarray(Image.open(io.BytesIO(st.view.screenshot())).convert("RGB")).astype(int)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    return {"green": int(np.sum((g > r + 50) & (g > b + 50))),
            "magenta": int(np.sum((r > g + 80) & (b > g + 80)))}


def shoot(st: Student, name: str) -> None:
    """With GRASPVIZ_EXPLORER_SHOTS set to a folder, a screenshot of the explorer there."""
    folder = os.environ.get("GRASPVIZ_EXPLORER_SHOTS")
    if folder:
        os.makedirs(folder, exist_ok=True)
        panel = st.page.locator(".widget-vbox", has=st.page.locator(DRAWING)).last
        panel.screenshot(path=os.path.join(folder, name))


# -- the App -------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def lesson02_student(lesson02_server, browser):
    """One page of lesson 02 for this module's tests, in file order (a page load starts a
    kernel and runs the whole notebook); a test run alone gets a fresh page."""
    st = Student.open(browser, lesson02_server.url)
    yield st
    st.page.close()


def test_lesson02_every_control(lesson02_student):
    t0 = time.monotonic()
    st = lesson02_student
    page = st.page
    report = st.report()
    assert report["source"] == str(REPO / "graspviz"), report["source"]
    st.assert_framed(["/hand", "/object", "/palm_frame"], "lesson 02 at load")
    body = page.locator("body").inner_text()
    # one lesson, one panel: no synergy, Record or joint controls; the shared toolbar
    for absent in ("synergy 1", "Record", "index · MCP"):
        assert absent not in body, f"lesson 02's panel shows {absent!r}"
    assert "where code cannot be typed" in body and "Correct" not in body
    assert "lesson 05" not in body and "Lesson 03" in body  # the link to the next lesson
    # the headless cell ran on a controller of its own: the panel waits for the student's
    # Step, as the lesson tells them (pressed below)
    stages = st.stage_text()
    assert "○ preshape ← next" in stages and "✓" not in stages, stages
    assert not any(i.startswith("preshape") for i in report["items"]), report["items"]

    # the explorer: each slider to both ends and back
    shoot(st, "browser_r25.5.png")
    figures = {}
    for label in EXPLORER_SLIDERS:
        figures[label] = drive_explorer_slider(st, label)
    at_60, at_10, back = figures["radius (mm)"]
    assert "CannotWrapError" in at_60["error"] and "60.00 mm" in at_60["error"]
    assert not at_60["shown"] and at_60["summary"] == ""  # nothing of 45 or 25.5 mm stays
    assert at_60["radius"] is None and at_60["titles"] == []
    assert at_10["shown"] and not at_10["error"] and at_10["summary"], at_10
    assert at_10["titles"][0].startswith("r = 10.0 mm"), at_10
    assert back["shown"] and back["summary"] and back["titles"][0].startswith("r = 25.5 mm")
    for label in EXPLORER_SLIDERS[1:]:
        assert all(s["shown"] and not s["error"] for s in figures[label]), label
    box = page.locator(".widget-checkbox", has_text="printed t3").locator("input").first
    for k in range(2):
        before = drawing_state(st)
        box.click()
        state = wait_explorer(st, before)
        st.check("explorer printed t3")
        if k == 0:  # the printed t3 leaves the little finger short: the drawing says so
            assert "does not wrap" in state["summary"], state
            assert "does not wrap" in page.locator(DRAWING).inner_text()
            shoot(st, "browser_printed_t3.png")
    for label in EXPLORER_SLIDERS:  # arrow keys: one consistent drawing per key
        explorer_latency(st, label, moves=4)

    # the App, as the lesson leaves it: nothing run yet, Step ready ("Press Step"); Step,
    # Reset, then every object and its sizes (no result to invalidate)
    assert "○ preshape" in st.stage_text() and not st.button("Step").is_disabled()
    st.view.scroll_into_view_if_needed()
    before = figure4_pixels(st)
    st.press("Step", "Step at load")
    assert "✓ preshape" in st.stage_text()
    # the joint centres show in Figure 4's colours (index green, ring magenta), as promised
    after = figure4_pixels(st)
    print(f"\nlesson 02, Figure-4 coloured pixels before and after Step: {before} -> {after}")
    # (before: the palm frame's green y axis, and a world axis one pixel wide)
    for colour, n in after.items():
        assert n - before[colour] > 30 * AREA and n > 3 * max(before[colour], 1), (before, after)
    st.press("Reset")
    assert "○ preshape" in st.stage_text()
    assert st.options("object") == ["cylinder", "box", "sphere", "mug"]
    for kind in ["box", "sphere", "mug", "cylinder"]:
        st.select("object", kind)
        st.check(f"object {kind}", scene_changes=True)
        if kind != "cylinder":
            assert "no stage applies" in st.stage_text(), kind
        for label in [s for s in st.slider_labels() if s.endswith("(m)")]:
            st.drive_slider(label)
    # every model, each with Step (the hand jumps to the optimum) and Reset
    step_times = {}
    assert st.options("model") == MODELS
    for model in MODELS[1:] + MODELS[:1]:
        st.select("model", model)
        st.check(f"model {model}", scene_changes=True)
        if model.startswith("Alex"):  # the Psyonic hand wraps no cylinder: no Step
            assert "no stage applies" in st.stage_text() and st.button("Step").is_disabled()
            continue
        status = st.press("Step", f"Step ({model})")
        step_times[model] = done_seconds(status)
        assert "✓ preshape" in st.stage_text(), model
        st.press("Reset", f"Reset ({model})")
    st.press("Run")
    assert "✓ preshape" in st.stage_text()
    st.press("Reset view")
    # Save HTML under Voila: the browser gets the page as a download, the server no file
    saved = LESSON02.parent / f"lesson02_browser_test_{os.getpid()}.html"
    downloaded = st.save_html(saved.name)
    assert "<html" in downloaded[:2000].lower() and not saved.exists()
    st.check("Save HTML")

    # the exercise: every choice, Check, the solution on request
    menu = st.dropdown("your answer")
    menu.scroll_into_view_if_needed()
    for choice, expect in (("grows", "not the trend"), ("stays", "changes by"),
                           ("shrinks", "Correct")):
        menu.select_option(choice)
        st.button("Check").click()
        page.wait_for_selector(f"text={expect}", timeout=30_000)
        st.check(f"exercise: {choice}")
    assert "optimize_power_grasp(r)" not in page.locator("body").inner_text()
    st.button("Show solution").click()
    page.wait_for_selector("text=optimize_power_grasp(r)", timeout=10_000)
    st.button("Hide solution").click()
    st.check("the exercise")

    print("\nlesson 02, Step (preshape) as the panel reports it: "
          + ", ".join(f"{m} {t:.2f} s" for m, t in step_times.items()))
    print(f"lesson 02: {st.actions} actions checked in {time.monotonic() - t0:.1f} s "
          f"(page ready {st.timings['page ready (s)']:.1f} s; checks: {st.phase_summary()})")


def test_lesson02_explorer_toolbar_and_exercise_slot(lesson02_student, browser, tmp_path):
    """The 2-D explorer has the panels' toolbar: Save HTML downloads the drawn figure as a
    page that draws it again without a kernel, Reset view redraws it; its exercise slot
    takes the answer."""
    page = lesson02_student.page
    panel = page.locator(".graspviz-lesson-panel", has=page.locator(DRAWING))
    drawing = panel.locator(DRAWING)
    page.wait_for_selector(f"{DRAWING}[data-graspviz-radius]", timeout=240_000)
    drawn = int(drawing.get_attribute("data-graspviz-drawn"))
    radius = drawing.get_attribute("data-graspviz-radius")
    toolbar = panel.locator(".graspviz-toolbar")
    assert toolbar.count() == 1 and panel.locator(".graspviz-exercise").count() == 1
    toolbar.scroll_into_view_if_needed()
    toolbar.locator("button", has_text="Reset view").click()
    page.wait_for_function(f"Number(document.querySelector('{DRAWING}')"
                           f".getAttribute('data-graspviz-drawn')) > {drawn}", timeout=30_000)
    assert drawing.get_attribute("data-graspviz-radius") == radius  # no slider moved
    toolbar.locator(".graspviz-save-name input").fill("preshape_figure.html")
    with page.expect_download(timeout=30_000) as info:
        toolbar.locator("button", has_text="Save HTML").click()
    assert info.value.suggested_filename == "preshape_figure.html"
    saved = tmp_path / "preshape_figure.html"
    info.value.save_as(saved)
    assert not (LESSON02.parent / "preshape_figure.html").exists()  # nothing on the server
    figure = browser.new_page(viewport={"width": 1100, "height": 650})
    figure.goto(saved.as_uri())
    figure.wait_for_selector(f"#graspviz-figure[data-graspviz-radius='{radius}']",
                             timeout=10_000)
    assert figure.locator("#graspviz-figure svg").count() == 2
    figure.screenshot(path=str(tmp_path / "lesson02_saved_figure.png"))
    figure.close()
    # the exercise, answered in the explorer's slot
    slot = panel.locator(".graspviz-exercise")
    slot.scroll_into_view_if_needed()
    for choice, expect in (("(choose)", "choose an answer"), ("grows", "not the trend"),
                           ("shrinks", "Correct")):
        slot.locator("select").select_option(choice)
        slot.locator("button", has_text="Check").click()
        slot.locator(f"text={expect}").first.wait_for(timeout=30_000)
    assert "optimize_power_grasp(r)" not in slot.inner_text()  # solution hidden
    slot.screenshot(path=str(tmp_path / "lesson02_exercise_slot.png"))

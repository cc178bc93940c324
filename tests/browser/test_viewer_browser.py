"""The viewer in a real page: Voila + headless Chromium + the Allegro hand on a slider."""

from __future__ import annotations

import numpy as np
import pytest
from harness import (
    DEVICE_SCALE,
    changed_pixels,
    hand_pixel_count,
    measure_slider_latency,
    open_demo,
    summary,
    viewer_pixels,
)
from PIL import Image

pytestmark = pytest.mark.browser


def test_hand_renders_and_follows_the_slider(voila_server, browser):
    demo = open_demo(browser, voila_server.url)
    page = demo.page
    print(f"\ncold start: cell -> first frame {demo.cell_to_first_render_ms:.0f} ms, "
          f"page.goto -> first frame {demo.goto_ms:.0f} ms")
    page.wait_for_timeout(300)
    before = viewer_pixels(page)
    h, w, _ = before.shape
    assert min(h, w) > 300 * DEVICE_SCALE, "viewer should take the widget's size (height 420px)"
    hand = hand_pixel_count(before)
    assert hand > 0.01 * h * w, f"canvas does not show the hand ({hand} grey pixels)"
    # SwiftShader is a software renderer: the view draws it without multisampling, on the
    # one canvas of its pane (meshcat's multisampled one replaced, its context released)
    drawn = page.evaluate("""() => { const el = document.querySelector('.graspviz-viewer');
      const canvases = el.querySelectorAll('canvas');
      const gl = canvases[0].getContext('webgl2') || canvases[0].getContext('webgl');
      return [el.dataset.graspvizRenderer, el.dataset.graspvizAntialias || '',
              gl.getContextAttributes().antialias, canvases.length]; }""")
    assert "SwiftShader" in drawn[0] and drawn[1].startswith("off"), drawn
    assert drawn[2:] == [False, 1], drawn

    # each press must bring a frame within 10 s (how fast: benchmarks/bench_viewer.py)
    latencies = measure_slider_latency(page, moves=20)
    print(f"slider -> redraw over {len(latencies)} moves: {summary(latencies)}")
    page.wait_for_timeout(300)
    after = viewer_pixels(page)
    changed = changed_pixels(after, before)
    assert changed > 0.002 * h * w, f"the finger did not move on screen ({changed} px changed)"
    value = float(page.locator(".widget-slider .widget-readout").inner_text())
    assert value == pytest.approx(1.0, abs=1e-6)
    page.close()


def test_second_page_gets_the_scene_replayed(voila_server, browser):
    """A fresh page (new kernel, notebook already run when it connects) shows the hand."""
    demo = open_demo(browser, voila_server.url)
    demo.page.wait_for_timeout(300)
    rgb = viewer_pixels(demo.page)
    assert hand_pixel_count(rgb) > 0.01 * rgb.shape[0] * rgb.shape[1]
    demo.page.close()


def test_slider_burst_coalesces_and_ends_in_final_state(voila_server, browser):
    """200 slider events in 2 s: far fewer messages, responsive kernel, right final frame."""
    from harness import HANDLE, slider_burst

    demo = open_demo(browser, voila_server.url)
    page = demo.page
    page.focus(HANDLE)
    measure_slider_latency(page, moves=2)  # two steps up: the state the burst ends in
    page.wait_for_timeout(300)
    reference = viewer_pixels(page)
    measure_slider_latency(page, moves=2, key="ArrowLeft")
    result = slider_burst(page, events=200, duration_s=2.0)
    print(f"\nburst: {result}")
    readout = float(page.locator(".widget-slider .widget-readout").inner_text())
    assert readout == pytest.approx(0.10, abs=1e-6)
    assert result.messages <= 60 * result.seconds * 1.2 + 5, "more than ~60 messages/s"
    assert result.messages < result.events
    page.wait_for_timeout(300)
    final = viewer_pixels(page)
    diff = changed_pixels(final, reference)
    assert diff < 0.001 * final.shape[0] * final.shape[1], f"final frame differs ({diff} px)"
    # the kernel is still responsive: each of three more moves brings a frame (in 10 s)
    measure_slider_latency(page, moves=3)
    page.close()


def test_an_idle_view_draws_no_frames(voila_server, browser):
    """Frames on demand: once the view has drawn, an idle page requests no animation frame
    (a continuous loop cost an open view a few per cent of a core); a slider key brings
    frames again, and the view is idle after them."""
    from harness import HANDLE

    page = browser.new_page(viewport={"width": 900, "height": 700})
    page.goto(voila_server.url + "?graspviz-test=1", timeout=90_000)
    view = page.locator(".graspviz-viewer[data-graspviz-update]")
    view.wait_for(timeout=90_000)

    def ticks_over(ms: float) -> tuple[int, int]:
        first = view.evaluate("e => e.graspvizTicks")
        page.wait_for_timeout(ms)
        return first, view.evaluate("e => e.graspvizTicks")

    page.wait_for_timeout(500)  # late frames of the first draw (textures, resize)
    first, later = ticks_over(1000)
    assert first > 0 and later == first, f"idle: {first} -> {later} frames in 1 s"
    update = int(view.get_attribute("data-graspviz-update"))
    page.focus(HANDLE)
    page.keyboard.press("ArrowRight")
    page.wait_for_function(
        f"() => +document.querySelector('.graspviz-viewer').dataset.graspvizUpdate > {update}",
        timeout=10_000)
    moved = view.evaluate("e => e.graspvizTicks")
    assert moved > later, "the key's batch drew without a frame"
    page.wait_for_timeout(300)
    first, later = ticks_over(1000)
    assert later == first, f"idle after the key: {first} -> {later} frames in 1 s"
    page.close()


def test_static_html_renders_from_file(browser, tmp_path):
    """``Viewer.save_html`` opens from file:// with no kernel; every item type draws."""
    import example_robot_data as erd

    from graspviz.scene import Scene
    from graspviz.viz import Viewer

    robot = erd.load("allegro_right_hand")
    viewer = Viewer(resolve_robot=lambda name: robot)
    scene = Scene()
    scene.add_robot("hand", "allegro", np.zeros(robot.model.nq))
    rng = np.random.default_rng(0)
    scene.add_points("points", rng.uniform(-0.1, 0.1, (30, 3)) + [0.1, 0, 0.1], "red", 0.01)
    scene.add_lines("lines", np.zeros((3, 3)), rng.uniform(-0.1, 0.1, (3, 3)), "green")
    scene.add_trajectory("traj", np.c_[np.linspace(0, 0.2, 20), np.zeros(20), np.zeros(20)])
    scene.add_label("label", "Allegro", np.array([0.0, 0.0, 0.25]))
    verts = np.array([[0, 0, 0], [0.05, 0, 0], [0, 0.05, 0], [0, 0, 0.05]], dtype=float) + 0.1
    scene.add_mesh("object", verts, np.array([[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]))
    viewer.draw(scene)
    path = viewer.save_html(tmp_path / "scene.html")
    page = browser.new_page(viewport={"width": 800, "height": 600})
    errors: list[str] = []
    page.on("console", lambda m: m.type == "error" and errors.append(m.text))
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(path.as_uri())
    page.wait_for_timeout(1500)
    page.screenshot(path=str(tmp_path / "static.png"))
    rgb = np.asarray(Image.open(tmp_path / "static.png").convert("RGB"))
    assert not errors, errors
    assert hand_pixel_count(rgb) > 0.01 * rgb.shape[0] * rgb.shape[1]
    red = (rgb[..., 0] > 150) & (rgb[..., 1] < 80) & (rgb[..., 2] < 80)
    assert red.sum() > 50, "the red points are not drawn"
    page.close()
    viewer.close()

"""Lesson 01 in a real page: Voila + headless Chromium, the app's joint slider moves a hand."""

from __future__ import annotations

import statistics
import time

import pytest
from harness import (
    VIEWER,
    changed_pixels,
    measure_slider_latency,
    non_background_pixels,
    summary,
    viewer_pixels,
)

pytestmark = pytest.mark.browser


def _open_lesson(browser, url):
    page = browser.new_page(viewport={"width": 1300, "height": 1000})
    page.on("console", lambda m: m.type == "error" and print("[browser]", m.text))
    t0 = time.monotonic()
    page.goto(url, timeout=120_000)
    page.wait_for_selector(f"{VIEWER}[data-graspviz-first-render]", timeout=120_000)
    goto_to_render = time.monotonic() - t0
    viewer = page.locator(VIEWER).first
    created = float(viewer.get_attribute("data-graspviz-created"))
    first = float(viewer.get_attribute("data-graspviz-first-render"))
    page.wait_for_selector(".widget-slider .noUi-handle", timeout=60_000)
    page.wait_for_timeout(500)
    return page, goto_to_render, (first - created) / 1000.0


def _joint_handle(page, joint):
    return page.locator(".widget-slider", has_text=joint).locator(".noUi-handle").first


def test_lesson01_shows_hand_and_joint_slider_redraws_allegro(lesson01_server, browser):
    page, cold, from_widget = _open_lesson(browser, lesson01_server.url)
    print(f"\nlesson 01: page.goto -> first drawn hand {cold:.2f} s (kernel start included); "
          f"viewer created in the kernel -> first drawn hand {from_widget:.2f} s")
    assert 0 < from_widget < cold
    human = viewer_pixels(page)
    h, w, _ = human.shape
    assert non_background_pixels(human) > 0.01 * h * w, "the canvas does not show the hand"

    # pick the Allegro hand in the model dropdown: the scene changes
    page.locator(".widget-dropdown select").first.select_option("Allegro hand")
    page.wait_for_selector(".widget-slider:has-text('joint_1.0')", timeout=30_000)
    page.wait_for_timeout(800)
    allegro = viewer_pixels(page)
    changed = changed_pixels(allegro, human)
    assert changed > 0.005 * h * w, "switching to the Allegro hand did not change the view"

    # move the index finger's proximal flexion joint with the keyboard, 20 steps
    handle = _joint_handle(page, "joint_1.0")
    handle.scroll_into_view_if_needed()
    latencies = measure_slider_latency(page, moves=20, handle=handle)
    print(f"lesson 01, Allegro joint slider -> redraw: {summary(latencies)}")
    page.wait_for_timeout(400)
    moved = viewer_pixels(page)
    changed = changed_pixels(moved, allegro)
    assert changed > 0.001 * h * w, f"the finger did not move on screen ({changed} px)"
    assert statistics.median(latencies) < 500
    # no engine error reached the panel
    assert page.locator("text=Traceback").count() == 0
    page.close()

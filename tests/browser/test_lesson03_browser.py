"""Lesson 03 in a real page: a synergy slider moves both hands; slider -> redraw latency."""

from __future__ import annotations

import statistics
import time

import numpy as np
import pytest
from harness import VIEWER, changed_pixels, measure_slider_latency, non_background_pixels, summary

pytestmark = pytest.mark.browser


def synergy_slider_latency(browser, url: str, moves: int = 20) -> tuple[list[float], int, int]:
    """Open lesson 03, move *synergy 1* of the two-hand view ``moves`` times.

    Returns the latencies (ms), and the changed / non-background pixel counts of the view.
    """
    import io

    from PIL import Image

    page = browser.new_page(viewport={"width": 1300, "height": 1000})
    page.goto(url, timeout=180_000)
    page.wait_for_selector(f"{VIEWER}[data-graspviz-first-render]", timeout=180_000)
    view = page.locator(VIEWER).first
    view.scroll_into_view_if_needed()
    page.wait_for_timeout(1500)

    def pixels():
        return np.asarray(Image.open(io.BytesIO(view.screenshot())).convert("RGB"))

    before = pixels()
    handle = page.locator(".widget-slider", has_text="synergy 1").first.locator(".noUi-handle")
    # measure_slider_latency watches the first viewer, which is this one
    latencies = measure_slider_latency(page, moves=moves, handle=handle)
    page.wait_for_timeout(400)
    after = pixels()
    changed = changed_pixels(after, before)
    page.close()
    return latencies, changed, non_background_pixels(before)


def test_synergy_slider_moves_both_hands(lesson03_server, browser):
    t0 = time.monotonic()
    latencies, changed, drawn = synergy_slider_latency(browser, lesson03_server.url)
    print(f"\nlesson 03 synergy slider -> redraw: {summary(latencies)} "
          f"(page ready + 20 moves in {time.monotonic() - t0:.1f} s)")
    assert drawn > 5000, "the view shows no hands"
    assert changed > 500, f"moving synergy 1 did not change the view ({changed} px)"
    assert statistics.median(latencies) < 500

"""Lesson 04 in a real page: a target-mug slider reruns the warp and redraws the
correspondences in the 3-D view, without an error in the panel."""

from __future__ import annotations

import io
import statistics

import numpy as np
import pytest
from harness import AREA, VIEWER, assert_page_cells_ran, changed_pixels, non_background_pixels
from student import Student

pytestmark = pytest.mark.browser


def test_target_mug_slider_redraws_the_correspondences(lesson04_server, browser):
    from PIL import Image

    page = browser.new_page(viewport={"width": 1300, "height": 1000})
    page.goto(lesson04_server.url + "?graspviz-test=1", timeout=180_000)
    assert_page_cells_ran(page)
    page.wait_for_selector(f"{VIEWER}[data-graspviz-first-render]", timeout=180_000)
    slider = page.locator(".widget-slider", has_text="radius (mm)").first
    slider.scroll_into_view_if_needed()
    # the explorer's own view is the viewer just above its sliders
    view = page.locator(VIEWER).last
    view.scroll_into_view_if_needed()
    page.wait_for_timeout(1500)

    def pixels():
        return np.asarray(Image.open(io.BytesIO(view.screenshot())).convert("RGB"))

    def update_id() -> int:
        return int(view.get_attribute("data-graspviz-update") or -1)

    before, first_update = pixels(), update_id()
    assert non_background_pixels(before) > 5000 * AREA, "the view shows no mugs"
    # framed on both mugs and their correspondences, the status line above them
    Student(page).assert_framed(["/object", "/warp"], "lesson 04 at load",
                                index=page.locator(VIEWER).count() - 1)
    readout = slider.locator(".widget-readout")
    start = float(readout.inner_text())
    handle = slider.locator(".noUi-handle")
    handle.focus()
    times = []
    for _ in range(4):  # four 0.5 mm steps of the target mug's radius, each a new warp
        n = update_id()
        t0 = page.evaluate("performance.now()")
        page.keyboard.press("ArrowRight")
        page.wait_for_function(
            f"Number(document.querySelectorAll('{VIEWER}')[document.querySelectorAll("
            f"'{VIEWER}').length - 1].getAttribute('data-graspviz-update')) > {n}",
            timeout=60_000)
        times.append(page.evaluate("performance.now()") - t0)
    page.wait_for_timeout(500)
    after = pixels()
    assert float(readout.inner_text()) == pytest.approx(start + 2.0)
    assert update_id() > first_update
    changed = changed_pixels(after, before)
    print(f"\nlesson 04 radius slider -> warp redrawn: median {statistics.median(times):.0f} ms "
          f"over {len(times)} moves; {changed} px changed")
    assert changed > 300 * AREA, f"the correspondences were not redrawn ({changed} px changed)"
    assert page.locator("text=Traceback").count() == 0
    assert page.locator("text=WarpError").count() == 0

    # the exercise in the explorer's slot: a count far off (named as too few), the count
    # of the warp with the constraint (named), then the answer; the page shows it nowhere
    # before it is found (the histogram under the exercise leaves it out)
    from student import answer_exercise

    from graspviz.exercises.warping import NORMAL_EXERCISE, _counts

    free, kept, _, _ = _counts(NORMAL_EXERCISE["target"], NORMAL_EXERCISE["n_points"],
                               NORMAL_EXERCISE["seed"])
    assert f"{free} pairs above 90" not in page.locator("body").inner_text()
    messages = answer_exercise(page, [("50", "too few"), (str(kept), "with* the constraint"),
                                      (str(free), "Correct")], solution_text="pair_angles")
    assert "Correct" not in messages[0] + messages[1]
    page.close()

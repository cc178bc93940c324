"""Lesson 05 in a real page: the Run reach and grasp button moves the arm in the 3-D view,
without an error box on the page."""

from __future__ import annotations

import io

import numpy as np
import pytest
from harness import AREA, VIEWER, assert_page_cells_ran, changed_pixels, non_background_pixels
from student import Student

pytestmark = pytest.mark.browser


def arm_left_home(before: np.ndarray, after: np.ndarray) -> int:
    """Pixels of the white robot in ``before`` that show the blue sky in ``after``: the arm
    has left where it was (labels and lines drawn later never turn a pixel into sky)."""
    b, a = before.astype(int), after.astype(int)
    white = (b.min(axis=-1) > 190) & (np.ptp(b, axis=-1) < 25)
    sky = a[..., 2] > a[..., 0] + 60
    return int(np.sum(white & sky))


@pytest.fixture(scope="module")
def lesson05_page(lesson05_server, browser):
    """One page of lesson 05 for this module's tests (a page load starts a kernel and runs
    the whole notebook); a test run alone gets a fresh page."""
    page = browser.new_page(viewport={"width": 1300, "height": 1000})
    page.goto(lesson05_server.url + "?graspviz-test=1", timeout=300_000)
    assert_page_cells_ran(page)
    yield page
    page.close()


def test_run_button_moves_the_arm_in_the_3d_view(lesson05_page):
    from PIL import Image

    page = lesson05_page
    page.wait_for_selector(f"{VIEWER}[data-graspviz-first-render]", timeout=300_000)
    button = page.locator("button", has_text="Run reach and grasp")
    button.scroll_into_view_if_needed()
    view = page.locator(VIEWER).last
    view.scroll_into_view_if_needed()
    page.wait_for_timeout(1500)
    # framed on the arm, its hand and the object it reaches for
    Student(page).assert_framed(["/robot", "/object"], "lesson 05's reach at load",
                                index=page.locator(VIEWER).count() - 1)

    def pixels():
        return np.asarray(Image.open(io.BytesIO(view.screenshot())).convert("RGB"))

    def update_id() -> int:
        return int(view.get_attribute("data-graspviz-update") or -1)

    before, n = pixels(), update_id()
    assert non_background_pixels(before) > 5000 * AREA, "the view shows no robot"
    assert arm_left_home(before, before) == 0
    button.click()
    page.wait_for_function(
        f"Number(document.querySelectorAll('{VIEWER}')[document.querySelectorAll("
        f"'{VIEWER}').length - 1].getAttribute('data-graspviz-update')) > {n}",
        timeout=120_000)
    page.wait_for_selector("text=wrist at the grasp", timeout=120_000)
    page.wait_for_timeout(4000)  # the reach (about 1.1 s) and the lift (1 s) have played
    after = pixels()
    changed, left = changed_pixels(after, before), arm_left_home(before, after)
    print(f"\nlesson 05 Run reach and grasp: {changed} px changed; {left} px of the arm's "
          f"home pose now show the sky")
    assert changed > 1000 * AREA, f"the view did not change ({changed} px)"
    # the wrist's path shows its phase: red beads where it has decayed (none before)
    red = [int(np.sum((im[..., 0] > im[..., 1] + 80) & (im[..., 0] > im[..., 2] + 80)))
           for im in (before.astype(int), after.astype(int))]
    assert red[0] < 20 * AREA and red[1] > 100 * AREA, red
    assert left > 500 * AREA, f"the arm did not leave its home pose ({left} px)"
    assert page.locator("text=Traceback").count() == 0
    assert page.locator("div[style*='color:#a00']").count() == 0  # the panels' error box


def test_lesson05_dmp_plots_have_the_panels_toolbar(lesson05_page, browser, tmp_path):
    """The DMP explorer's 2-D plots have the toolbar of every panel: Save HTML downloads
    both plots and the summary as a page, Reset view redraws them with no error."""
    page = lesson05_page
    panel = page.locator(".graspviz-lesson-panel", has=page.locator(
        ".widget-label", has_text="basis functions N"))
    panel.locator("img").first.wait_for(timeout=300_000)
    toolbar = panel.locator(".graspviz-toolbar")
    assert toolbar.count() == 1
    toolbar.scroll_into_view_if_needed()
    toolbar.locator("button", has_text="Reset view").click()
    toolbar.locator(".graspviz-save-name input").fill("dmp_plots.html")
    with page.expect_download(timeout=30_000) as info:
        toolbar.locator("button", has_text="Save HTML").click()
    assert info.value.suggested_filename == "dmp_plots.html"
    saved = tmp_path / "dmp_plots.html"
    info.value.save_as(saved)
    page.wait_for_selector("text=to your browser", timeout=20_000)
    assert page.locator("div[style*='color:#a00']").count() == 0  # no error box
    figure = browser.new_page(viewport={"width": 1000, "height": 900})
    figure.goto(saved.as_uri())
    sizes = figure.evaluate("() => Array.from(document.images).map(i => i.naturalWidth)")
    assert len(sizes) == 2 and min(sizes) > 300, sizes  # both plots decode
    assert "RMS error" in figure.locator("body").inner_text()
    figure.screenshot(path=str(tmp_path / "lesson05_saved_plots.png"), full_page=True)
    figure.close()


def test_lesson05_exercise_is_answered_by_hand_in_the_explorers_slot(lesson05_page):
    """The forcing target at t = 1 s, typed in the DMP explorer's exercise box: the amplitude
    forgotten (-15.625) is named, the value worked out by hand (-31.25) is correct, and
    the worked solution shows only when asked for."""
    from student import answer_exercise

    page = lesson05_page
    page.locator(".graspviz-exercise:visible").wait_for(timeout=300_000)
    wrong, right = answer_exercise(page, [("-15.625", "Not yet"), ("-31.25", "Correct")],
                                   solution_text="half-way")
    assert "amplitude" in wrong and "Correct" not in wrong
    assert "-31.25" in right
    assert page.locator("text=Traceback").count() == 0

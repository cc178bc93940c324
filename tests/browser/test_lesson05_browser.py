"""Lesson 05 in a real page: the Run reach and grasp button moves the arm in the 3-D view,
without an error box on the page."""

from __future__ import annotations

import io

import numpy as np
import pytest
from harness import REPO, VIEWER, VoilaServer, changed_pixels, non_background_pixels

pytestmark = pytest.mark.browser

LESSON05 = REPO / "notebooks" / "05_dmps.ipynb"


@pytest.fixture(scope="module")
def lesson05_server():
    """Lesson 05, ``notebooks/05_dmps.ipynb``, in Voila (stopped with its kernels)."""
    server = VoilaServer(LESSON05).start()
    try:
        yield server
    finally:
        server.stop()


def test_run_button_moves_the_arm_in_the_3d_view(lesson05_server, browser):
    from PIL import Image

    page = browser.new_page(viewport={"width": 1300, "height": 1000})
    page.goto(lesson05_server.url, timeout=300_000)
    page.wait_for_selector(f"{VIEWER}[data-graspviz-first-render]", timeout=300_000)
    button = page.locator("button", has_text="Run reach and grasp")
    button.scroll_into_view_if_needed()
    view = page.locator(VIEWER).last
    view.scroll_into_view_if_needed()
    page.wait_for_timeout(1500)

    def pixels():
        return np.asarray(Image.open(io.BytesIO(view.screenshot())).convert("RGB"))

    def update_id() -> int:
        return int(view.get_attribute("data-graspviz-update") or -1)

    before, n = pixels(), update_id()
    assert non_background_pixels(before) > 5000, "the view shows no robot"
    button.click()
    page.wait_for_function(
        f"Number(document.querySelectorAll('{VIEWER}')[document.querySelectorAll("
        f"'{VIEWER}').length - 1].getAttribute('data-graspviz-update')) > {n}",
        timeout=120_000)
    page.wait_for_selector("text=wrist at the grasp", timeout=120_000)
    # mid-animation and after it: the arm has moved and the phase-coloured path is drawn
    page.wait_for_timeout(1000)
    during = pixels()
    page.wait_for_timeout(3500)
    after = pixels()
    moved_during = changed_pixels(during, before)
    moved_after = changed_pixels(after, before)
    print(f"\nlesson 05 Run reach and grasp: {moved_during} px changed after 1 s, "
          f"{moved_after} px after 4.5 s")
    assert moved_after > 1000, f"the arm did not move ({moved_after} px changed)"
    assert changed_pixels(after, during) > 100, "nothing moved between 1 s and 4.5 s"
    assert page.locator("text=Traceback").count() == 0
    assert page.locator("div[style*='color:#a00']").count() == 0  # the panels' error box
    page.close()

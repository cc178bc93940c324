"""No request leaves the machine (issue 15): the class server's page works offline.

Every request the page makes goes through ``page.route("**/*")``: those to 127.0.0.1 /
localhost go on, any other is aborted and recorded, and the test fails on any. The page is
the tour as ``bash scripts/class`` serves it; it must render its viewer, take a button
press (its kernel answers), and draw the buttons' Font Awesome icons from the local copy.
A control run with Voila's stock template shows the same check does catch a CDN request.
"""

from __future__ import annotations

import re
from pathlib import Path
from urllib.parse import urlsplit

import pytest
from harness import TOUR, VIEWER, VoilaServer, class_fixture

from graspviz import classroom

pytestmark = pytest.mark.browser

LOCAL_HOSTS = {"127.0.0.1", "localhost"}
#: A page with one widget and nothing else (the class tests' light page).
LIGHT_PAGE = Path(__file__).parent / "light_page.ipynb"
LIGHT_WIDGET = "button:has-text('a light page')"


def guarded_page(browser):
    """A page whose requests to anywhere but this machine are aborted and listed (a route
    on the page's own browser context: tabs the page opens are guarded too)."""
    page = browser.new_page(viewport={"width": 1200, "height": 900})
    outside: list[str] = []

    def route(r):
        url = r.request.url
        if url.startswith(("data:", "blob:")) or urlsplit(url).hostname in LOCAL_HOSTS:
            r.continue_()
        else:
            outside.append(url)
            r.abort()

    page.context.route("**/*", route)
    return page, outside


def button(page, text: str):
    return page.locator("button.jupyter-button",
                        has_text=re.compile(rf"^\s*{re.escape(text)}\s*$")).first


#: The tour, served as ``bash scripts/class`` serves it (one warm kernel). The test takes
#: that kernel only, so its refill waits past the module's end (the longest delay allowed)
#: rather than run the tour again for nobody.
class_tour = class_fixture(TOUR, pool=1, refill_delay=classroom.REFILL_RANGE[1])


ICONS = """async () => {
  await document.fonts.ready;
  const loaded = new Set(Array.from(document.fonts).filter(f => f.status === 'loaded')
                         .map(f => f.family.replace(/["']/g, '')));
  return Array.from(document.querySelectorAll('.jupyter-button i.fa')).map(i => {
    const family = getComputedStyle(i).fontFamily.split(',')[0].replace(/["']/g, '').trim();
    const glyph = getComputedStyle(i, '::before').content;
    return {cls: i.className, family, loaded: loaded.has(family), glyph,
            width: i.getBoundingClientRect().width};
  });
}"""


def test_the_class_page_makes_no_request_off_the_machine(class_tour, browser):
    page, outside = guarded_page(browser)
    requests: list[str] = []
    page.on("request", lambda r: requests.append(r.url))
    page.goto(class_tour.url, timeout=120_000)
    page.wait_for_selector(f"{VIEWER}[data-graspviz-first-render]", timeout=120_000)
    assert "Using pre-heated kernel" in class_tour.log_text()  # the warm pool served it
    # the buttons' icons: Font Awesome from this server, loaded, drawn with a width
    icons = page.evaluate(ICONS)
    assert len(icons) >= 4, icons
    for icon in icons:
        assert icon["family"].startswith("Font Awesome") and icon["loaded"], icon
        assert icon["glyph"] not in ("none", "normal", '""') and icon["width"] > 4, icon
    local_css = f"voila/templates/{classroom.TEMPLATE_NAME}/static/fontawesome/css/"
    assert any(local_css in u for u in requests) and any(".woff2" in u for u in requests)
    # a button press reaches the kernel and comes back (Step runs the first stage)
    button(page, "Reset").click()
    button(page, "Step").click()
    page.wait_for_selector("text=/step: .*: done in/", timeout=60_000)
    page.wait_for_load_state("networkidle")  # whatever the press triggers has loaded
    assert outside == [], outside
    assert len(requests) > 20  # the page did load its scripts (through the route)
    page.close()


def test_the_check_catches_voila_s_stock_cdn_link(browser):
    """Control: the same guard on Voila's stock template records its Font Awesome CDN
    request (so an empty list above means no request, not a blind guard). The template
    links Font Awesome in every page's head, so the page is the light one (one widget)."""
    with VoilaServer(LIGHT_PAGE) as server:
        page, outside = guarded_page(browser)
        page.goto(server.url, timeout=120_000)
        page.wait_for_selector(LIGHT_WIDGET, timeout=120_000)
        page.wait_for_load_state("networkidle")  # the page's requests have all been made
        page.close()
    cdn = urlsplit(classroom.FONT_AWESOME_CDN).hostname
    assert any(urlsplit(u).hostname == cdn and "fontawesome" in u for u in outside), outside

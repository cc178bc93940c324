"""No request leaves the machine (issue 15): the guard, and its control.

:func:`guarded_page` sends every request a page (and the tabs it opens) makes through a
route: those to 127.0.0.1 / localhost go on, any other is aborted and recorded, and a
test fails on any. ``test_class_course.py``'s walk opens the class server's tour in such
a page (it renders its viewer, takes a button press, and draws the buttons' Font Awesome
icons, :data:`ICONS`, from the server's local copy), so the class page works offline.
Here a control run with Voila's stock template shows the same guard does catch a CDN
request.
"""

from __future__ import annotations

import re
from pathlib import Path
from urllib.parse import urlsplit

import pytest
from harness import VoilaServer

from graspviz import classroom

pytestmark = pytest.mark.browser

LOCAL_HOSTS = {"127.0.0.1", "localhost"}
#: A page with one widget and nothing else (the class tests' light page).
LIGHT_PAGE = Path(__file__).parent / "light_page.ipynb"
LIGHT_WIDGET = "button:has-text('a light page')"


def guarded_page(browser, **options):
    """A page whose requests to anywhere but this machine are aborted and listed (a route
    on the page's own browser context: tabs the page opens are guarded too); ``options``
    go to ``browser.new_page``."""
    page = browser.new_page(viewport={"width": 1200, "height": 900}, **options)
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

"""The links between lessons under plain Voila serving the notebooks folder
(``voila notebooks/``, Voila's own settings, not ``graspviz class``): a student on the tour
clicks each lesson's link and gets the lesson, and each lesson's link back gets the tour.

The served folder is a copy of the course in which every notebook, the tour too, is its
Markdown cells only (``test_class_course.markdown_only``): Voila renders each page, its
text and links as written, and runs no lesson code."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import nbformat
import pytest
from harness import VoilaServer, serving
from test_class_course import LESSONS, markdown_only


@pytest.fixture(scope="module")
def plain_voila():
    top = Path(tempfile.mkdtemp(prefix="graspviz-plain-voila-"))
    try:
        for lesson in LESSONS:
            nbformat.write(markdown_only(lesson), top / lesson)
        server = VoilaServer(top).start()
        with serving(server, "plain voila on a copy of the notebooks") as running:
            yield running
    finally:
        shutil.rmtree(top, ignore_errors=True)


def test_every_link_between_lessons_works_under_plain_voila(plain_voila, browser):
    page = browser.new_page()
    failed: list[str] = []
    # stock Voila refuses its own kernel shutdown as a page closes (403 "_xsrf argument
    # missing", voila-dashboards/voila#1458; ``graspviz class`` fixes it): not a link
    page.on("response", lambda r: r.status >= 400 and "/voila/api/shutdown/" not in r.url
            and failed.append(f"{r.status} {r.url}"))
    tour = plain_voila.url + "voila/render/" + LESSONS[0]
    page.goto(tour, timeout=60_000)
    hrefs = page.eval_on_selector_all(
        "a[href$='.ipynb']", "els => [...new Set(els.map(e => e.getAttribute('href')))]")
    assert [h for h in hrefs if h != LESSONS[0]] == LESSONS[1:], hrefs
    context = page.context
    for lesson in LESSONS[1:]:
        with context.expect_page() as opened:  # the student's click opens a tab
            page.click(f"a[href='{lesson}'] >> nth=0", modifiers=["Control"])
        tab = opened.value
        tab.on("response", lambda r: r.status >= 400 and "/voila/api/shutdown/" not in r.url
               and failed.append(f"{r.status} {r.url}"))
        tab.wait_for_url(plain_voila.url + "voila/render/" + lesson, timeout=60_000)
        back = tab.locator(f"a[href='{LESSONS[0]}']").last
        back.wait_for(state="attached", timeout=60_000)
        title = tab.locator("h1").first.inner_text()
        assert title.startswith(f"Lesson {lesson[:2]} ·"), (lesson, title)
        # the link back, as the browser resolves it: the tour the student came from
        assert back.evaluate("a => a.href") == tour, lesson
        if lesson != LESSONS[-1]:
            tab.close()
    back.click()  # and back to the tour once, by the last lesson's own link
    tab.wait_for_url(tour, timeout=60_000)
    tab.locator(f"a[href='{LESSONS[1]}']").first.wait_for(state="attached", timeout=60_000)
    assert not failed, failed
    page.close()

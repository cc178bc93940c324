"""The links between lessons under plain Voila serving the notebooks folder
(``voila notebooks/``, Voila's own settings, not ``graspviz class``): every link on the
tour resolves to the render address of a served notebook, a student's click on one gets
the lesson, and its link back gets the tour (``test_class_course`` clicks every link under
``graspviz class``; each Voila page starts a kernel, so here one click stands for all).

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
    # every link resolves, as the browser resolves it, to the render address of a notebook
    # of the served folder (Voila serves each such address: the click below shows one)
    resolved = page.eval_on_selector_all(
        "a[href$='.ipynb']", "els => [...new Set(els.map(e => e.href))]")
    assert resolved == [plain_voila.url + "voila/render/" + h for h in hrefs], resolved
    assert all((plain_voila.notebook / h).is_file() for h in hrefs), hrefs
    # the student's click on the first lesson opens it in a tab; its link back (each
    # lesson's is the same, ``test_class_course.test_every_lesson_links_back_to_the_tour``)
    # resolves to the tour, and a click on it gets the tour
    lesson = LESSONS[1]
    with page.context.expect_page() as opened:
        page.click(f"a[href='{lesson}'] >> nth=0", modifiers=["Control"])
    tab = opened.value
    tab.on("response", lambda r: r.status >= 400 and "/voila/api/shutdown/" not in r.url
           and failed.append(f"{r.status} {r.url}"))
    tab.wait_for_url(plain_voila.url + "voila/render/" + lesson, timeout=60_000)
    back = tab.locator(f"a[href='{LESSONS[0]}']").last
    back.wait_for(state="attached", timeout=60_000)
    title = tab.locator("h1").first.inner_text()
    assert title.startswith(f"Lesson {lesson[:2]} ·"), (lesson, title)
    assert back.evaluate("a => a.href") == tour
    back.click()
    tab.wait_for_url(tour, timeout=60_000)
    tab.locator(f"a[href='{LESSONS[-1]}']").first.wait_for(state="attached", timeout=60_000)
    assert not failed, failed
    page.close()

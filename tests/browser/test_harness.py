"""The harness's notebook checks catch a failing cell (they replace the nbclient run of
every notebook a browser test serves, so they must not pass a broken one)."""

from __future__ import annotations

import nbformat
import pytest
from harness import VoilaServer, assert_page_cells_ran, cell_errors


def test_a_raising_cell_fails_the_page_check_and_the_server_check(browser, tmp_path):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell("x = 1"),
                nbformat.v4.new_code_cell("raise ValueError('planted failure')"),
                nbformat.v4.new_code_cell("print('after')")]
    path = tmp_path / "broken.ipynb"
    nbformat.write(nb, path)
    with VoilaServer(path) as server:
        page = browser.new_page()
        page.goto(server.url, timeout=120_000)
        with pytest.raises(AssertionError, match="a cell raised"):
            assert_page_cells_ran(page)
        page.close()
    assert server.cell_errors, "the Voila log's cell error was not found"
    assert cell_errors("INFO ok\nWARNING 403 POST /voila/api/shutdown/ (_xsrf)") == []


def test_a_raising_cell_fails_the_course_lesson_check_of_its_module_only(tmp_path):
    """A lesson served by the session's course server (``voila_fixture(on_course=True)``):
    the cell error of one lesson's page is in that lesson's part of the shared log, not in
    the next lesson's, and in the server's whole log at its end."""
    import urllib.request

    from harness import ClassServerProcess, CourseLesson

    for name, cells in [("00_tour.ipynb", ["x = 1"]),
                        ("01_broken.ipynb", ["x = 1", "raise ValueError('planted failure')"]),
                        ("02_fine.ipynb", ["print('fine')"])]:
        nb = nbformat.v4.new_notebook()
        nb.cells = [nbformat.v4.new_code_cell(c) for c in cells]
        nbformat.write(nb, tmp_path / name)
    course = ClassServerProcess(None, pool=0, root=tmp_path, max_kernels=4).start()
    try:
        lessons = []
        for name in ("01_broken.ipynb", "02_fine.ipynb"):
            lesson = CourseLesson(course, tmp_path / name).start()
            assert lesson.url == f"{course.url}voila/render/{name}"
            with urllib.request.urlopen(lesson.url, timeout=120) as r:  # the whole page
                assert r.status == 200 and b"jupyter-config-data" in r.read()
            lesson.stop()
            lessons.append(lesson)
    finally:
        course.stop()
    assert lessons[0].cell_errors, "the broken lesson's cell error was not found"
    assert lessons[1].cell_errors == []
    assert course.cell_errors  # the session's check sees it too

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

"""Every lesson notebook runs top to bottom in a fresh kernel, with no error.

A notebook that a browser test of the same run serves is executed there instead
(``tests/conftest.py`` deselects its execution here): each notebook runs once per run.
"""

from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOKS = sorted((Path(__file__).resolve().parent.parent / "notebooks").glob("*.ipynb"))


@pytest.mark.notebook
@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_runs_without_error(path):
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=600, kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}})
    client.execute()  # raises CellExecutionError on the first failing cell
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    assert not [o for o in outputs if o.get("output_type") == "error"]
    # a figure left as a cell's value must be drawn, not printed as "<Figure size ...>"
    undrawn = [o for o in outputs if o.get("output_type") == "execute_result"
               and str(o["data"].get("text/plain", "")).startswith("<Figure")
               and "image/png" not in o["data"]]
    assert not undrawn, f"{len(undrawn)} figure(s) shown as text only"


def test_there_are_lessons():
    assert any(p.name == "01_meet_the_hands.ipynb" for p in NOTEBOOKS)


def test_every_served_lesson_is_a_notebook_with_a_browser_fixture():
    """The notebooks whose execution is left to the browser tests exist, and each has its
    fixture declared in ``tests/browser/conftest.py``, used by a browser test."""
    import re
    import sys

    browser = Path(__file__).resolve().parent / "browser"
    sys.path.insert(0, str(browser))
    try:
        from harness import SERVED_LESSONS
    finally:
        sys.path.remove(str(browser))
    conftest = (browser / "conftest.py").read_text()
    tests = "".join(p.read_text() for p in browser.glob("test_*.py"))
    assert {p.name for p in SERVED_LESSONS.values()} <= {p.name for p in NOTEBOOKS}
    for name in SERVED_LESSONS:
        assert f"{name} = voila_fixture(" in conftest, name
        # a test, or a module fixture its tests share (one page per lesson module)
        assert re.search(rf"def \w+\([^)]*\b{name}\b", tests), f"no test uses {name}"


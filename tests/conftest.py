"""Suite-wide helpers, and two collection rules: each lesson notebook is executed once, and
the longest files come first (:data:`LONGEST_FIRST`).

:func:`recording_viewer` gives the stand-in for the 3-D viewer that headless panel tests
draw into.

A notebook that a collected browser test serves (its fixture in
``harness.SERVED_LESSONS``) is executed there: Voila runs every cell of each page it
serves, the page is checked for tracebacks and undrawn figures, and the server fixture
fails on a cell error. Its ``tests/test_notebooks.py`` execution is then deselected. It is
kept when Chromium is missing or ``-m`` leaves out browser tests (then nothing else would
run the notebook).
"""

from __future__ import annotations

import os

import pytest

CHROMIUM = "/usr/bin/chromium"
EXECUTION = "test_notebooks.py::test_notebook_runs_without_error["


def _browser_tests_run(config: pytest.Config) -> bool:
    return os.path.exists(CHROMIUM) and "browser" not in (config.option.markexpr or "")


@pytest.hookimpl(tryfirst=True)  # before -m: both CI passes deselect the same executions
def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    _drop_executions_served(config, items)
    _longest_first(items)


def _drop_executions_served(config: pytest.Config, items: list[pytest.Item]) -> None:
    executions = [i for i in items if EXECUTION in i.nodeid]
    browser = [i for i in items if "/browser/" in i.nodeid.replace("\\", "/")]
    if not executions or not browser or not _browser_tests_run(config):
        return
    from harness import SERVED_LESSONS  # tests/browser is on sys.path once its conftest loaded

    served = {SERVED_LESSONS[name].name for i in browser
              for name in set(getattr(i, "fixturenames", ())) & SERVED_LESSONS.keys()}
    drop = [i for i in executions if i.nodeid.split("[", 1)[1].rstrip("]") in served]
    if drop:
        config.hook.pytest_deselected(items=drop)
        items[:] = [i for i in items if i not in drop]


class RecordingViewer:
    """Stands in for the 3-D viewer: keeps every scene it is asked to draw."""

    def __init__(self) -> None:
        import ipywidgets as W

        self.widget = W.HTML()
        self.scenes: list = []

    def draw(self, scene) -> None:
        self.scenes.append(scene)


@pytest.fixture(scope="session")
def recording_viewer() -> type[RecordingViewer]:
    """The :class:`RecordingViewer` class (``recording_viewer()`` makes a fresh one)."""
    return RecordingViewer


#: The suite's longest files, longest first (``.ci/durations.py`` prints what each took). The
#: parallel pass hands out whole files (``--dist loadfile --no-loadscope-reorder``) in
#: collection order: with these first, the many short files fill the end, and neither core
#: waits long for the other's last file. A file not listed keeps its place after them.
LONGEST_FIRST = (
    "browser/test_lesson01_browser.py", "browser/test_tour_browser.py",
    "browser/test_class_course.py", "hub/test_hub.py", "browser/test_lesson02_browser.py",
    "browser/test_lesson03_browser.py", "browser/test_lesson08_browser.py",
    "browser/test_viewer_browser.py", "browser/test_lesson06_browser.py",
    "browser/test_lesson05_browser.py", "browser/test_lesson04_browser.py",
    "browser/test_class_kernels.py", "experiments/test_experiments_table1.py",
    "viz/test_selection_panel.py", "browser/test_lesson07_browser.py",
    "browser/test_harness.py", "hub/test_hub_login.py", "quality/test_polar.py",
    "stages/test_stages_bad_input.py", "warping/test_warping_reference_shipped.py",
)


def _longest_first(items: list[pytest.Item]) -> None:
    rank = {name: k for k, name in enumerate(LONGEST_FIRST)}

    def key(item: pytest.Item) -> int:
        path = item.nodeid.split("::", 1)[0].replace("\\", "/").removeprefix("tests/")
        return rank.get(path, len(rank))

    items.sort(key=key)  # stable: a file's tests keep their order

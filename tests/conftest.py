"""Suite-wide helpers, and two collection rules: each lesson notebook is executed once, and
the longest files come first (``file_order.LONGEST_FIRST``).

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
from file_order import longest_first

CHROMIUM = "/usr/bin/chromium"
EXECUTION = "test_notebooks.py::test_notebook_runs_without_error["


def _browser_tests_run(config: pytest.Config) -> bool:
    return os.path.exists(CHROMIUM) and "browser" not in (config.option.markexpr or "")


@pytest.hookimpl(tryfirst=True)  # before -m: both CI passes deselect the same executions
def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    _drop_executions_served(config, items)
    longest_first(items)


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

    @property
    def last_scene(self):
        return self.scenes[-1] if self.scenes else None

    def frame(self, scene=None, direction=None) -> dict:
        self.framed = (scene, direction)  # what the panel asked to frame
        return {}

    def frames(self, scene=None) -> bool:
        return hasattr(self, "framed")


@pytest.fixture(scope="session")
def recording_viewer() -> type[RecordingViewer]:
    """The :class:`RecordingViewer` class (``recording_viewer()`` makes a fresh one)."""
    return RecordingViewer

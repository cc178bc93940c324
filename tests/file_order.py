"""The order in which the parallel pass hands out test files (``tests/conftest.py`` sorts
the collection with :func:`longest_first`)."""

from __future__ import annotations

import pytest

#: The suite's longest files, longest first (the JUnit files that ``GRASPVIZ_JUNIT_DIR``
#: collects give what each took). The parallel pass hands out whole files (``--dist
#: loadfile --no-loadscope-reorder``) in collection order: with these first, the many short
#: files fill the end, and neither core waits long for the other's last file. A file not
#: listed keeps its place after them.
LONGEST_FIRST = (
    "browser/test_lesson01_browser.py", "browser/test_tour_browser.py",
    "browser/test_class_course.py", "hub/test_hub.py", "browser/test_lesson02_browser.py",
    "browser/test_lesson03_browser.py", "browser/test_lesson08_browser.py",
    "browser/test_viewer_browser.py", "browser/test_lesson06_browser.py",
    "browser/test_lesson05_browser.py", "browser/test_lesson04_browser.py",
    "browser/test_class_kernels.py", "experiments/test_experiments_table1.py",
    "viz/test_selection_panel.py", "browser/test_plain_voila_links.py",
    "browser/test_lesson07_browser.py",
    "browser/test_harness.py", "quality/test_polar.py",
    "stages/test_stages_bad_input.py", "warping/test_warping_reference_shipped.py",
)


def longest_first(items: list[pytest.Item]) -> None:
    """Sort ``items`` in place: the files of :data:`LONGEST_FIRST` first, in its order."""
    rank = {name: k for k, name in enumerate(LONGEST_FIRST)}

    def key(item: pytest.Item) -> int:
        path = item.nodeid.split("::", 1)[0].replace("\\", "/").removeprefix("tests/")
        return rank.get(path, len(rank))

    items.sort(key=key)  # stable: a file's tests keep their order

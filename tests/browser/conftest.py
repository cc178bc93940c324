"""Fixtures for real-browser tests: Voila serving a notebook, headless Chromium.

Tests here are marked ``browser`` and skip only when ``/usr/bin/chromium`` is missing
(CI installs it with ``apt-get install -y chromium``). Every server fixture is declared
with :func:`harness.voila_fixture`: the lessons' here (names in
:data:`harness.SERVED_LESSONS`), a test module's own in that module.

The tour and the lessons are served as a class gets them: by ``course_server``, one
``graspviz class`` server per pytest session (per xdist worker) serving the whole course,
with no warm kernel; ``lessonNN_server.url`` is that server's
``voila/render/NN_name.ipynb``, the address the tour's link to the lesson resolves to
(``test_class_course.py`` checks the links against it). Each page a test opens runs its
notebook once; a cell that fails fails the lesson module's fixture (the server's log
written meanwhile) and the session's.
"""

from __future__ import annotations

import os

import pytest
from harness import (
    CHROMIUM,
    DEMO_NOTEBOOK,
    LESSON01,
    LESSON02,
    LESSON03,
    LESSON04,
    LESSON05,
    LESSON06,
    LESSON07,
    LESSON08,
    TOUR,
    course_server,
    launch_chromium,
    voila_fixture,
)

NO_CHROMIUM = not os.path.exists(CHROMIUM)


def pytest_collection_modifyitems(config, items):
    here = os.path.dirname(__file__)
    skip = pytest.mark.skip(reason=f"{CHROMIUM} not found (apt-get install -y chromium)")
    required = os.environ.get("GRASPVIZ_REQUIRE_BROWSER") == "1"
    if NO_CHROMIUM and required:  # CI must run these, never skip them
        raise pytest.UsageError(f"GRASPVIZ_REQUIRE_BROWSER=1 but {CHROMIUM} is missing")
    for item in items:
        if str(item.fspath).startswith(here):
            item.add_marker(pytest.mark.browser)
            if NO_CHROMIUM:
                item.add_marker(skip)


#: ``viewer_demo.ipynb`` (the viewer alone, one slider).
voila_server = voila_fixture(DEMO_NOTEBOOK)
#: The whole course, ``graspviz class`` as a class gets it, once per session (worker).
course_server = pytest.fixture(scope="session")(course_server)
#: The course overview and the lessons, as :data:`harness.SERVED_LESSONS` lists them,
#: each at its address on ``course_server``.
tour_server = voila_fixture(TOUR, on_course=True)
lesson01_server = voila_fixture(LESSON01, on_course=True)
lesson02_server = voila_fixture(LESSON02, on_course=True)
lesson03_server = voila_fixture(LESSON03, on_course=True)
lesson04_server = voila_fixture(LESSON04, on_course=True)
lesson05_server = voila_fixture(LESSON05, on_course=True)
lesson06_server = voila_fixture(LESSON06, on_course=True)
lesson07_server = voila_fixture(LESSON07, on_course=True)
lesson08_server = voila_fixture(LESSON08, on_course=True)


@pytest.fixture(scope="module")
def browser():
    """Debian Chromium through Playwright (SwiftShader WebGL)."""
    sync_api = pytest.importorskip("playwright.sync_api")
    with sync_api.sync_playwright() as p:
        b = launch_chromium(p)
        try:
            yield b
        finally:
            b.close()

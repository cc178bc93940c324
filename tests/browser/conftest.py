"""Fixtures for real-browser tests: Voila serving the demo notebook, headless Chromium.

Tests here are marked ``browser`` and skip only when ``/usr/bin/chromium`` is missing
(CI installs it with ``apt-get install -y chromium``).
"""

from __future__ import annotations

import os

import pytest
from harness import (
    CHROMIUM,
    DEMO_NOTEBOOK,
    LESSON01,
    LESSON03,
    LESSON04,
    TOUR,
    VoilaServer,
    launch_chromium,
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


def _serve(notebook):
    """Voila on 127.0.0.1:<free port> serving ``notebook``; stopped (with its kernels) by PID."""
    server = VoilaServer(notebook).start()
    try:
        yield server
    finally:
        server.stop()


@pytest.fixture(scope="module")
def voila_server():
    """``viewer_demo.ipynb`` (the viewer alone, one slider)."""
    yield from _serve(DEMO_NOTEBOOK)


@pytest.fixture(scope="module")
def tour_server():
    """The course overview, ``notebooks/00_tour.ipynb`` (the full App)."""
    yield from _serve(TOUR)


@pytest.fixture(scope="module")
def lesson01_server():
    """Lesson 01, ``notebooks/01_meet_the_hands.ipynb``."""
    yield from _serve(LESSON01)


@pytest.fixture(scope="module")
def lesson03_server():
    """Lesson 03, ``notebooks/03_synergies.ipynb``."""
    yield from _serve(LESSON03)


@pytest.fixture(scope="module")
def lesson04_server():
    """Lesson 04, ``notebooks/04_contact_warping.ipynb``."""
    yield from _serve(LESSON04)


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

"""Kernel hygiene of ``graspviz class`` (issue 15): closed pages leave no kernel behind.

Three students, one more than the warm pool holds, open a page, then close it. Voila's own
shutdown on close fails (``403 '_xsrf' argument missing``, voila#1458); Jupyter Server's
idle culling, as ``graspviz class`` configures it, must end those kernels, while it spares
the open pages and the warm pool. Checked two independent ways: Jupyter Server's REST API
(``GET /api/kernels/<id>``: Voila serves no kernel list) and the server's kernel processes
in ``/proc``.

:class:`harness.ClassServerProcess` (the class server started exactly as ``graspviz class``
starts it, stopped with its kernels by PID) is also imported from here by
``benchmarks/bench_class.py``.

The page is :data:`LIGHT_PAGE` (one widget): culling counts kernels and connections,
whatever notebook a kernel ran, so a kernel here costs its start only. A student's page
has connected to its kernel once the widget is drawn (its state comes over the kernel's
websocket).
"""

from __future__ import annotations

import re

import pytest
from harness import (  # noqa: F401  ClassServerProcess, page_kernel_id: benchmarks/bench_class.py
    ClassServerProcess,
    class_fixture,
    holds_for,
    page_kernel_id,
    wait_until,
)
from test_class_offline import LIGHT_PAGE, LIGHT_WIDGET

from graspviz import classroom

# not serial: every wait polls with a deadline and every check counts kernels, so a busy
# machine makes it slower, never wrong
pytestmark = pytest.mark.browser


POOL = 2
STUDENTS = POOL + 1  # more than the pool holds
CULL_IDLE = 2  # s; the culler then looks every second


class_server = class_fixture(LIGHT_PAGE, pool=POOL, cull_idle=CULL_IDLE, refill_delay=0)


def test_closed_pages_leave_no_kernel_beyond_the_warm_pool(class_server, browser):
    assert len(class_server.kernel_pids()) == POOL
    context = browser.new_context(viewport={"width": 900, "height": 700})
    pages = [context.new_page() for _ in range(STUDENTS)]
    for page in pages:
        page.goto(class_server.url, wait_until="commit", timeout=90_000)
    ids = []
    for page in pages:
        page.wait_for_selector(LIGHT_WIDGET, timeout=120_000)
        ids.append(page_kernel_id(page))
    assert len(set(ids)) == STUDENTS, ids  # one kernel per student
    assert "Using pre-heated kernel" in class_server.log_text()
    # open pages are never culled, however long the students read (here: 3 idle timeouts,
    # 6 cull ticks)
    holds_for(lambda: all(class_server.kernel_exists(k) for k in ids)
              and set(ids) <= set(class_server.kernel_pids()), 3 * CULL_IDLE,
              "an open page's kernel was culled")
    for page in pages:  # the students close their tabs (Voila's beforeunload beacon runs)
        page.close(run_before_unload=True)
    context.close()
    # culled once idle for CULL_IDLE s with no page: within CULL_IDLE + 3 intervals + slack
    took = wait_until(lambda: not any(class_server.kernel_exists(k) for k in ids),
                      timeout=CULL_IDLE + 3 * classroom.cull_interval(CULL_IDLE) + 20,
                      what="the closed pages' kernels are still running")
    beacons = re.findall(r"(\d{3}) POST /voila/api/shutdown/", class_server.log_text())
    print(f"closed pages' kernels culled {took:.1f} s after the pages closed; Voila's own "
          f"shutdown beacons answered {beacons or 'nothing'}")
    # their processes are gone too, and what is left is the refilled warm pool
    wait_until(lambda: not set(ids) & set(class_server.kernel_pids()), 15,
               "a culled kernel's process is still alive")
    wait_until(lambda: len(class_server.kernel_pids()) == POOL, 60,
               f"the server does not settle on its {POOL} warm kernels")
    left = class_server.kernel_pids()
    assert len(left) == POOL and not set(left) & set(ids), (left, ids)
    assert all(class_server.kernel_exists(k) for k in left)
    assert "Culling 'idle' kernel" in class_server.log_text()

"""Kernel hygiene of ``graspviz class`` (issue 15): closed pages leave no kernel behind.

Five students open a page, then close it. Voila's own shutdown on close fails
(``403 '_xsrf' argument missing``, voila#1458); Jupyter Server's idle culling, as
``graspviz class`` configures it, must end those kernels, while it spares the open pages
and the warm pool. Checked two independent ways: Jupyter Server's REST API
(``GET /api/kernels/<id>``: Voila serves no kernel list) and the server's kernel processes
in ``/proc``.

:class:`ClassServerProcess` (the class server started exactly as ``graspviz class`` starts
it, stopped with its kernels by PID) is shared with ``test_class_offline.py`` and
``benchmarks/bench_class.py``.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest
from harness import DEMO_NOTEBOOK, REPO, VIEWER, VoilaServer, _descendants, free_port

from graspviz import classroom

pytestmark = pytest.mark.browser


class ClassServerProcess(VoilaServer):
    """``graspviz class [NOTEBOOK] --pool POOL --cull-idle CULL ...`` on 127.0.0.1, a free
    port; ``notebook=None`` serves the whole course (the lessons' folder).

    The command and environment are :func:`graspviz.classroom.build`'s, run as a child
    (instead of ``exec``) so that the test can stop it and its kernels by PID. A notebook
    outside the lessons is served with its folder as ``--root``. The log is kept outside
    the served folder.
    """

    def __init__(self, notebook: Path | None, pool: int, cull_idle: int = classroom.CULL_IDLE,
                 port: int | None = None, extra: tuple[str, ...] = (),
                 refill_delay: float = classroom.REFILL_DELAY, *,
                 max_kernels: int | None = None,
                 connect_grace: int = classroom.CONNECT_GRACE,
                 lesson_pool: int = 0) -> None:
        super().__init__(notebook or classroom.LESSONS_DIR / "00_tour.ipynb", port or free_port())
        self.course = notebook is None
        lessons = classroom.LESSONS_DIR.resolve()
        self.root = None if self.notebook.parent.resolve() == lessons else self.notebook.parent
        self.pool, self.cull_idle, self.refill_delay = pool, cull_idle, refill_delay
        self.max_kernels, self.connect_grace = max_kernels, connect_grace
        self.lesson_pool = lesson_pool
        self.extra = list(extra)  # more Voila options (benchmark experiments)
        self.log = Path(tempfile.gettempdir()) / f"graspviz-class-{self.port}.log"
        self.server: classroom.ClassServer | None = None

    def start(self, timeout: float = 60.0) -> ClassServerProcess:
        # kernels import graspviz from this checkout, as in harness.VoilaServer
        path = os.pathsep.join(p for p in (str(REPO), os.environ.get("PYTHONPATH", "")) if p)
        env = dict(os.environ, PYTHONUNBUFFERED="1", PYTHONPATH=path)
        server = classroom.build(None if self.course else str(self.notebook), self.port,
                                 "127.0.0.1", self.pool, self.cull_idle,
                                 python=sys.executable, env=env,
                                 refill_delay=self.refill_delay, root=self.root,
                                 max_kernels=self.max_kernels,
                                 connect_grace=self.connect_grace,
                                 lesson_pool=self.lesson_pool)
        self.server = server
        self.warm = sum(server.pools.values())  # warm kernels of every pool
        with open(self.log, "wb") as log:
            self.proc = subprocess.Popen(server.argv + self.extra, env=server.env, stdout=log,
                                         stderr=subprocess.STDOUT, cwd=self.notebook.parent)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"graspviz class exited early:\n{self.log_text()[-3000:]}")
            if "Voil" in self.log_text() and self.reachable():
                return self
            time.sleep(0.2)
        self.stop()
        raise TimeoutError(f"graspviz class did not start in {timeout} s")

    def log_text(self) -> str:
        return self.log.read_text(errors="replace") if self.log.exists() else ""

    def reachable(self) -> bool:
        try:
            urllib.request.urlopen(self.url + "voila/static/voila.js", timeout=2).close()
        except (OSError, urllib.error.HTTPError):
            return False
        return True

    def kernel_pids(self) -> dict[str, int]:
        """Kernel id -> PID of every kernel process the server runs (from /proc)."""
        out = {}
        for pid in _descendants(self.proc.pid):
            try:
                with open(f"/proc/{pid}/cmdline", "rb") as f:
                    cmd = f.read().decode(errors="replace")
            except OSError:
                continue
            m = re.search(r"kernel-([0-9a-f-]{36})\.json", cmd)
            if m:
                out[m.group(1)] = pid
        return out

    def kernel_exists(self, kernel_id: str) -> bool:
        """Jupyter Server's REST answer for one kernel (200: running, 404: gone)."""
        try:
            with urllib.request.urlopen(f"{self.url}api/kernels/{kernel_id}", timeout=5) as r:
                return json.load(r)["id"] == kernel_id
        except urllib.error.HTTPError as exc:
            if exc.code == 404:
                return False
            raise

    def wait_pool(self, timeout: float = 180.0) -> None:
        """Wait until the warm pool holds ``pool`` kernels that have run the notebook.

        Voila logs "is filled" once the kernels are *started*; the notebook then runs in
        them. So wait for ``pool`` kernel processes whose CPU time, and the server's, has
        stopped growing (under 0.05 s in each of 3 consecutive seconds).
        """
        deadline = time.monotonic() + timeout
        steady, last = 0, None
        while time.monotonic() < deadline:
            pids = self.kernel_pids()
            if not self.warm or (len(pids) >= self.warm and "is filled with" in self.log_text()):
                now = {k: _cpu_seconds(pid) for k, pid in pids.items()}
                now["server"] = _cpu_seconds(self.proc.pid)
                if last is not None and now.keys() == last.keys() and all(
                        now[k] - last[k] < 0.05 for k in now):
                    steady += 1
                    if steady >= 3:
                        return
                else:
                    steady = 0
                last = now
            time.sleep(1.0)
        raise TimeoutError(f"the warm pool did not fill in {timeout} s:\n"
                           f"{self.log_text()[-2000:]}")


def _cpu_seconds(pid: int) -> float:
    """User + system CPU time of a process (s), from /proc."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
    except OSError:
        return float("nan")
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def page_kernel_id(page) -> str:
    """The kernel a Voila page runs on (its page config)."""
    return json.loads(page.locator("#jupyter-config-data").text_content())["kernelId"]


POOL = 2
CULL_IDLE = 4  # s; the culler then looks every 2 s


@pytest.fixture(scope="module")
def class_server():
    server = ClassServerProcess(DEMO_NOTEBOOK, pool=POOL, cull_idle=CULL_IDLE).start()
    try:
        server.wait_pool()
        yield server
    finally:
        print(server.log_text()[-6000:])  # shown by pytest if a test failed
        server.stop()


def wait_until(condition, timeout: float, what: str, step: float = 0.5) -> float:
    """Poll ``condition`` until true; return the seconds it took."""
    t0 = time.monotonic()
    while not condition():
        if time.monotonic() - t0 > timeout:
            raise AssertionError(f"{what}: not after {timeout} s")
        time.sleep(step)
    return time.monotonic() - t0


def test_closed_pages_leave_no_kernel_beyond_the_warm_pool(class_server, browser):
    assert len(class_server.kernel_pids()) == POOL
    context = browser.new_context(viewport={"width": 900, "height": 700})
    pages = [context.new_page() for _ in range(5)]
    for page in pages:
        page.goto(class_server.url, wait_until="commit", timeout=90_000)
    ids = []
    for page in pages:
        page.wait_for_selector(f"{VIEWER}[data-graspviz-first-render]", timeout=120_000)
        ids.append(page_kernel_id(page))
    assert len(set(ids)) == 5, ids  # one kernel per student
    assert "Using pre-heated kernel" in class_server.log_text()
    # open pages are never culled, however long the students read (here: 3 cull periods)
    time.sleep(3 * CULL_IDLE)
    assert all(class_server.kernel_exists(k) for k in ids)
    assert set(ids) <= set(class_server.kernel_pids())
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

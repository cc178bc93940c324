"""Browser harness shared by the browser tests and ``benchmarks/bench_viewer.py``.

* :class:`VoilaServer` serves one notebook with Voila on ``127.0.0.1`` and a free port,
  and stops it *and its kernels* by PID; :class:`ClassServerProcess` starts
  ``graspviz class`` the same way.
* :func:`voila_fixture` (and :func:`class_fixture`) is the one way a test declares a
  server fixture; with ``on_course=True`` the notebook is served by the session's one
  course server (:func:`course_server`, a :class:`CourseLesson` view of it);
  :func:`wait_until` and :func:`holds_for` poll with a deadline.
* :func:`launch_chromium` starts Debian's Chromium through Playwright (SwiftShader GL).
* :func:`open_demo`, :func:`viewer_pixels`, :func:`measure_slider_latency` do the
  measuring on the ``viewer_demo.ipynb`` page.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import re
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from graspviz import classroom

HERE = Path(__file__).parent
DEMO_NOTEBOOK = HERE / "viewer_demo.ipynb"
REPO = HERE.parent.parent
NOTEBOOKS = REPO / "notebooks"
TOUR = NOTEBOOKS / "00_tour.ipynb"
LESSON01 = NOTEBOOKS / "01_meet_the_hands.ipynb"
LESSON02 = NOTEBOOKS / "02_preshaping.ipynb"
LESSON03 = NOTEBOOKS / "03_synergies.ipynb"
LESSON04 = NOTEBOOKS / "04_contact_warping.ipynb"
LESSON05 = NOTEBOOKS / "05_dmps.ipynb"
LESSON06 = NOTEBOOKS / "06_goal_estimation.ipynb"
LESSON07 = NOTEBOOKS / "07_medial_spheres.ipynb"
LESSON08 = NOTEBOOKS / "08_human_like_selection.ipynb"
#: Lesson notebooks a browser test serves (fixture name -> notebook). These are executed
#: by their browser tests (Voila runs every cell of the page it serves and the fixture
#: fails on a cell's error), so ``tests/test_notebooks.py`` does not run them a second time.
SERVED_LESSONS = {
    "tour_server": TOUR, "lesson01_server": LESSON01, "lesson02_server": LESSON02,
    "lesson03_server": LESSON03, "lesson04_server": LESSON04, "lesson05_server": LESSON05,
    "lesson06_server": LESSON06, "lesson07_server": LESSON07, "lesson08_server": LESSON08,
}
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--use-gl=swiftshader",
    "--enable-unsafe-swiftshader",
    "--ignore-gpu-blocklist",
    "--disable-background-networking",
    "--disable-component-update",
    "--no-first-run",
    # the page composited in software: SwiftShader draws the WebGL views alone
    "--disable-gpu-compositing",
]
VIEWER = ".graspviz-viewer"
HANDLE = ".widget-slider .noUi-handle"


def free_port() -> int:
    """A TCP port free on 127.0.0.1 right now."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _descendants(pid: int) -> list[int]:
    """PIDs of all descendants of ``pid`` (kernels included), via /proc."""
    children: dict[int, list[int]] = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
        except (OSError, IndexError, ValueError):
            continue
        children.setdefault(ppid, []).append(int(entry))
    out: list[int] = []
    stack = [pid]
    while stack:
        for child in children.get(stack.pop(), []):
            out.append(child)
            stack.append(child)
    return out


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except OSError:
        return False
    try:  # a zombie is as good as dead
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


class VoilaServer:
    """Voila serving ``notebook`` on 127.0.0.1 (no browser, no token)."""

    def __init__(self, notebook: Path = DEMO_NOTEBOOK, port: int | None = None) -> None:
        self.notebook = Path(notebook)
        self.port = port or free_port()
        self.url = f"http://127.0.0.1:{self.port}/"
        self.proc: subprocess.Popen | None = None
        # outside the served folder: parallel tests compare that folder's files
        self.log = Path(tempfile.gettempdir()) / f"graspviz-voila-{self.port}.log"
        self.cell_errors: list[str] = []  # filled by stop(): cells Voila failed to run

    def start(self, timeout: float = 60.0) -> VoilaServer:
        """Start Voila and wait until it accepts connections (seconds)."""
        cmd = [
            sys.executable, "-m", "voila", str(self.notebook),
            "--no-browser", f"--port={self.port}", "--Voila.ip=127.0.0.1",
            "--show_tracebacks=True",
            # each page load keeps a kernel; tests stop the server, so no culling needed
        ]
        # the kernels import graspviz from this checkout (not an installed copy elsewhere)
        path = os.pathsep.join(p for p in (str(REPO), os.environ.get("PYTHONPATH", "")) if p)
        env = dict(os.environ, PYTHONUNBUFFERED="1", PYTHONPATH=path)
        with open(self.log, "wb") as log:
            self.proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env,
                                         cwd=self.notebook.parent)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"voila exited early:\n{self.log.read_text()[-3000:]}")
            try:
                with socket.create_connection(("127.0.0.1", self.port), timeout=0.5):
                    return self
            except OSError:
                time.sleep(0.2)
        self.stop()
        raise TimeoutError(f"voila did not start in {timeout} s")

    def log_text(self) -> str:
        return self.log.read_text(errors="replace") if self.log.exists() else ""

    def stop(self) -> None:
        """Stop Voila and every process it started (kernels), by PID; keep in
        :attr:`cell_errors` the log's reports of a notebook cell that failed or timed out."""
        if self.proc is None:
            return
        pids = _descendants(self.proc.pid)
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
        for pid in pids:
            try:
                os.kill(pid, signal.SIGTERM)
            except OSError:
                pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        deadline = time.monotonic() + 5
        for pid in pids:
            while _alive(pid) and time.monotonic() < deadline:
                time.sleep(0.05)
            if _alive(pid):
                try:
                    os.kill(pid, signal.SIGKILL)
                except OSError:
                    pass
        self.proc = None
        self.cell_errors = cell_errors(self.log_text())
        self.log.unlink(missing_ok=True)

    def __enter__(self) -> VoilaServer:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()


_CELL_ERROR = re.compile(r"Error at server while executing cell|Cell execution timed out|"
                         r"An error occurred while executing the following cell")


def cell_errors(log: str) -> list[str]:
    """Lines of a Voila log that report a notebook cell which raised or timed out."""
    return [line for line in log.splitlines() if _CELL_ERROR.search(line)]


def voila_fixture(notebook: Path, start: Any = None, *, on_course: bool = False,
                  **kwargs: Any) -> Any:
    """The one way to declare a server fixture: module-scoped, Voila serving ``notebook``
    (``start(notebook, **kwargs)`` builds the server, :class:`VoilaServer` by default),
    stopped with its kernels. Its log is printed at teardown (pytest shows it if a test
    failed), and the teardown fails if a notebook cell raised in any page it served
    (``lesson05_server = voila_fixture(LESSON05)``).

    ``on_course=True``: the notebook is a lesson of the course, served by the session's
    one course server (the ``course_server`` fixture, ``graspviz class`` serving the
    whole course, :func:`course_server`); the fixture is a :class:`CourseLesson`, whose
    ``url`` is the address the tour's link opens, and whose log is the course server's
    log written while the module ran."""
    import pytest

    @pytest.fixture(scope="module")
    def server(request):
        if on_course:
            running = CourseLesson(request.getfixturevalue("course_server"), notebook).start()
        else:
            running = (start or VoilaServer)(notebook, **kwargs).start()
        with serving(running, Path(notebook).name):
            if isinstance(running, ClassServerProcess):
                running.wait_pool()
            yield running

    return server


@contextlib.contextmanager
def serving(running: Any, name: str) -> Any:
    """Run the body, then print the server's log and stop it; fail if a notebook cell
    raised or timed out in a page it served (its ``cell_errors`` after ``stop``)."""
    try:
        yield running
    finally:
        log = running.log_text()
        print(log[-6000:])
        # every kernel a Voila server starts runs one notebook (a page's, or a warm one)
        print(f"{name}: {len(re.findall(r'Kernel started: ', log))} kernel(s) started, each "
              f"running its notebook once")
        running.stop()
    assert not running.cell_errors, f"{name}: a cell failed in a served page:\n" + log[-6000:]


class CourseLesson:
    """One notebook of the course as the course server serves it (a module's view of the
    session's :class:`ClassServerProcess`): ``url`` is the server's
    ``voila/render/<notebook>``, the address the tour's link to it resolves to.
    :meth:`log_text` is the part of the server's log written since :meth:`start` (with
    ``pytest --dist loadfile`` a worker runs one module at a time, so that part is this
    module's pages); :meth:`stop` keeps its cell errors in :attr:`cell_errors` and leaves
    the server running."""

    def __init__(self, course: ClassServerProcess, notebook: Path) -> None:
        self.course, self.notebook = course, Path(notebook)
        self.url = f"{course.url}voila/render/{self.notebook.name}"
        self.cell_errors: list[str] = []
        self._offset = 0

    def start(self) -> CourseLesson:
        self._offset = len(self.course.log_text())
        return self

    def log_text(self) -> str:
        return self.course.log_text()[self._offset:]

    def stop(self) -> None:
        self.cell_errors = cell_errors(self.log_text())


#: The session's course server (one per pytest worker) that serves the lessons' browser
#: tests: no warm kernel (each page runs its lesson once, for its test), room for
#: :data:`COURSE_CAP` kernels (the most pages a lesson module holds at once, and the
#: closed pages' kernels until the culler ends them :data:`COURSE_CULL` s later), and a
#: connect grace longer than the slowest lesson's run on a loaded machine (a page connects
#: to its kernel after every cell ran).
COURSE_CAP = 12
COURSE_CULL = 5  # s
COURSE_GRACE = 900  # s


def course_server() -> Any:
    """The generator behind the session-scoped ``course_server`` fixture
    (``tests/browser/conftest.py``): ``graspviz class`` serving the whole course
    (``notebooks/``), stopped with its kernels at the session's end; the teardown fails
    if a cell failed in any page it served."""
    running = ClassServerProcess(None, pool=0, lesson_pool=0, cull_idle=COURSE_CULL,
                                 max_kernels=COURSE_CAP, connect_grace=COURSE_GRACE).start()
    with serving(running, "the course server"):
        yield running


#: What a page's HTML holds when a cell raised, or left a figure as its value undrawn.
_TRACEBACK = "Traceback (most recent call last)"
_UNDRAWN = "&lt;Figure size"


def assert_page_cells_ran(page: Any) -> None:
    """After ``page.goto`` (its load event: Voila has sent every cell's output), the page's
    HTML holds no traceback and no figure printed as ``<Figure size ...>`` text rather than
    drawn: the checks ``tests/test_notebooks.py`` makes on the notebooks it executes."""
    html = page.content()
    at = html.find(_TRACEBACK)
    assert at < 0, f"a cell raised: ...{html[max(0, at - 300):at + 1200]}"
    assert _UNDRAWN not in html, "a figure is shown as text only"


def class_fixture(notebook: Path | None, **kwargs: Any) -> Any:
    """A module-scoped fixture: ``graspviz class`` (:class:`ClassServerProcess`) serving
    ``notebook`` (``None``: the whole course), its warm pool filled before the tests."""
    return voila_fixture(notebook, ClassServerProcess, **kwargs)


def wait_until(condition: Any, timeout: float, what: str, step: float = 0.5) -> float:
    """Poll ``condition`` until true; return the seconds it took (fail after ``timeout``)."""
    t0 = time.monotonic()
    while not condition():
        if time.monotonic() - t0 > timeout:
            raise AssertionError(f"{what}: not after {timeout} s")
        time.sleep(step)
    return time.monotonic() - t0


def holds_for(condition: Any, seconds: float, what: str, step: float = 0.5) -> None:
    """Check ``condition`` every ``step`` s for ``seconds`` s; fail the first time it is
    false (a property that must hold over a window: no fixed sleep, an early failure)."""
    end = time.monotonic() + seconds
    while True:
        if not condition():
            raise AssertionError(f"{what}: stopped holding "
                                 f"{seconds - (end - time.monotonic()):.1f} s into {seconds} s")
        if time.monotonic() >= end:
            return
        time.sleep(step)


class ClassServerProcess(VoilaServer):
    """``graspviz class [NOTEBOOK] --pool POOL --cull-idle CULL ...`` on 127.0.0.1, a free
    port; ``notebook=None`` serves the whole course (the lessons' folder, or ``root``: a
    folder of notebooks such as a copy of the lessons).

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
                 lesson_pool: int = 0, root: Path | None = None) -> None:
        folder = Path(root) if root is not None else classroom.LESSONS_DIR
        super().__init__(notebook or folder / "00_tour.ipynb", port or free_port())
        self.course = notebook is None
        lessons = classroom.LESSONS_DIR.resolve()
        self.root = (Path(root) if root is not None else None if
                     self.notebook.parent.resolve() == lessons else self.notebook.parent)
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


def page_kernel_id(page: Any) -> str:
    """The kernel a Voila page runs on (its page config)."""
    return json.loads(page.locator("#jupyter-config-data").text_content())["kernelId"]



#: The device pixel ratio of the browser tests' pages. SwiftShader (WebGL on the CPU)
#: spends its time per pixel drawn, so at 0.5 (a quarter of the pixels) a frame costs far
#: less CPU; the layout, in CSS pixels, is the same at any ratio (a student's browser
#: zoomed out to 50 % draws like this). ``GRASPVIZ_DEVICE_SCALE`` sets it; with
#: ``GRASPVIZ_SHOTS`` (screenshots kept for a person to look at) it is 1. The benchmarks
#: draw at 1, as a student's screen does.
DEVICE_SCALE = float(os.environ.get("GRASPVIZ_DEVICE_SCALE")
                     or ("1" if os.environ.get("GRASPVIZ_SHOTS") else "0.5"))
#: Pixel counts of a view (changed pixels, coloured pixels) scale with its area.
AREA = DEVICE_SCALE ** 2


class ScaledBrowser:
    """A Playwright ``Browser`` whose new pages and contexts draw at ``device_scale``
    device pixels per CSS pixel unless told otherwise (everything else is the browser's)."""

    def __init__(self, browser: Any, device_scale: float) -> None:
        self._browser, self.device_scale = browser, device_scale

    def new_page(self, **options: Any) -> Any:
        options.setdefault("device_scale_factor", self.device_scale)
        return self._browser.new_page(**options)

    def new_context(self, **options: Any) -> Any:
        options.setdefault("device_scale_factor", self.device_scale)
        return self._browser.new_context(**options)

    def __getattr__(self, name: str) -> Any:
        return getattr(self._browser, name)


def lesson_benchmark_args(doc: str, choices: list[str], default: list[str],
                          moves: int, moves_help: str) -> Any:
    """The command line of a per-lesson browser benchmark: ``--lessons`` (of ``choices``)
    and ``--moves`` (at least 2)."""
    import argparse

    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--lessons", nargs="+", choices=choices, default=default,
                        help="lessons to measure")
    parser.add_argument("--moves", type=int, default=moves, help=moves_help)
    args = parser.parse_args()
    if args.moves < 2:
        parser.error(f"--moves must be at least 2, got {args.moves}")
    return args


def measure_each_lesson(names: list[str], measure: Any) -> None:
    """A per-lesson browser benchmark's run: one headless Chromium at device scale 1,
    ``measure(browser, name)`` for each lesson in turn, each followed by its wall time and
    the load average (printed)."""
    from playwright.sync_api import sync_playwright

    print(f"load average at start: {os.getloadavg()[0]:.2f} ({os.cpu_count()} cores)")
    with sync_playwright() as p:
        browser = launch_chromium(p, device_scale=1.0)
        try:
            for name in names:
                t0 = time.monotonic()
                measure(browser, name)
                print(f"  (lesson {name}: {time.monotonic() - t0:.0f} s, load average "
                      f"{os.getloadavg()[0]:.2f})", flush=True)
        finally:
            browser.close()


def launch_chromium(playwright: Any, headless: bool = True,
                    device_scale: float = DEVICE_SCALE) -> ScaledBrowser:
    """Debian Chromium via Playwright (never ``playwright install``), its pages at
    ``device_scale`` (:data:`DEVICE_SCALE`)."""
    return ScaledBrowser(playwright.chromium.launch(executable_path=CHROMIUM,
                                                    headless=headless, args=CHROMIUM_ARGS),
                         device_scale)


@dataclass
class DemoPage:
    page: Any
    goto_ms: float  # page.goto -> first frame with the hand (ms)
    cell_to_first_render_ms: float  # cell started in the kernel -> first frame (ms)


def open_demo(browser: Any, url: str, timeout_ms: float = 90_000) -> DemoPage:
    """Open the demo page and wait until the viewer has rendered the scene."""
    page = browser.new_page(viewport={"width": 1000, "height": 800})
    page.on("console", lambda m: m.type == "error" and print("[browser]", m.text))
    t0 = time.time() * 1000.0
    page.goto(url, timeout=timeout_ms)
    page.wait_for_selector(f"{VIEWER}[data-graspviz-first-render]", timeout=timeout_ms)
    first = float(page.get_attribute(VIEWER, "data-graspviz-first-render"))
    t_cell = float(page.get_attribute("#graspviz-t-cell", "data-t"))
    page.wait_for_selector(HANDLE, timeout=timeout_ms)
    return DemoPage(page, first - t0, first - t_cell)


def viewer_pixels(page: Any) -> Any:
    """Screenshot of the viewer element as an ``(H, W, 3)`` uint8 array."""
    import numpy as np
    from PIL import Image

    png = page.locator(VIEWER).screenshot()
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


def changed_pixels(a: Any, b: Any, threshold: int = 30) -> int:
    """Pixels whose summed RGB difference between two ``(H, W, 3)`` screenshots exceeds
    ``threshold`` (ignores antialiasing noise)."""
    import numpy as np

    # The viewer's box can be one pixel wider or narrower after its labels change (sub-pixel
    # layout rounding): compare the common top-left region rather than fail on the shape.
    h, w = min(a.shape[0], b.shape[0]), min(a.shape[1], b.shape[1])
    if h < 0.95 * max(a.shape[0], b.shape[0]) or w < 0.95 * max(a.shape[1], b.shape[1]):
        raise AssertionError(f"the viewer changed size between screenshots: {a.shape} vs {b.shape}")
    a, b = a[:h, :w], b[:h, :w]
    return int((np.abs(a.astype(int) - b.astype(int)).sum(axis=2) > threshold).sum())


def non_background_pixels(rgb: Any) -> int:
    """Pixels that are not meshcat's blue backdrop (whatever colour the hand has).

    The backdrop is a sky-blue to midnight-blue gradient whose blue channel is well above
    its red one; skin, grey metal and the orange object are not.
    """
    r, b = rgb[..., 0].astype(int), rgb[..., 2].astype(int)
    return int((r + 25 >= b).sum())


def hand_pixel_count(rgb: Any) -> int:
    """Pixels that look like the (grey) Allegro hand rather than meshcat's blue backdrop.

    The background is a sky-blue to midnight-blue gradient (blue channel well above red);
    the hand is dark and light grey. Grid lines are thin, so they count little.
    """
    import numpy as np

    r, g, b = (rgb[..., i].astype(int) for i in range(3))
    grey = (np.abs(r - g) < 18) & (np.abs(g - b) < 18) & (np.abs(r - b) < 18)
    return int(grey.sum())


_INSTALL_PROBES = """
() => {
  if (window.__gv) return;
  const el = document.querySelector('.graspviz-viewer');
  window.__gv = {keys: [], updates: []};
  document.addEventListener('keydown', () => window.__gv.keys.push(performance.now()), true);
  new MutationObserver(() => window.__gv.updates.push(
      [performance.now(), Number(el.dataset.graspvizUpdate)]))
    .observe(el, {attributes: true, attributeFilter: ['data-graspviz-update']});
}
"""


def measure_slider_latency(page: Any, moves: int = 20, key: str = "ArrowRight",
                           settle_s: float = 0.15, timeout_ms: float = 10_000,
                           handle: Any = HANDLE, allowed_misses: int = 0,
                           misses: list[int] | None = None) -> list[float]:
    """Slider key press -> frame rendered with the resulting batch, ``moves`` times (ms).

    Both ends are timed in the page (``performance.now()``): a capture-phase keydown
    listener and a MutationObserver on ``data-graspviz-update``. A press that brings no
    frame within ``timeout_ms`` fails, unless ``allowed_misses`` are left: then its number
    goes into ``misses`` (for the caller to report) and the next press is timed.
    """
    page.evaluate(_INSTALL_PROBES)
    if isinstance(handle, str):
        page.focus(handle)
    else:  # a Playwright locator
        handle.focus()
    latencies: list[float] = []
    missed: list[int] = [] if misses is None else misses
    for i in range(moves):
        before = page.evaluate("window.__gv.updates.length")
        page.keyboard.press(key)
        try:
            page.wait_for_function(f"window.__gv.updates.length > {before}",
                                   timeout=timeout_ms)
        except Exception:
            if len(missed) >= allowed_misses:
                raise
            missed.append(i)
            continue
        k = page.evaluate("window.__gv.keys[window.__gv.keys.length - 1]")
        t = page.evaluate(f"window.__gv.updates[{before}][0]")
        latencies.append(float(t - k))
        time.sleep(settle_s)
    return latencies


def summary(latencies: list[float]) -> str:
    """``median / p90 / max`` of a list of milliseconds."""
    xs = sorted(latencies)
    p90 = xs[min(len(xs) - 1, int(round(0.9 * (len(xs) - 1))))]
    return f"median {statistics.median(xs):.1f} ms, p90 {p90:.1f} ms, max {xs[-1]:.1f} ms"


@dataclass
class BurstResult:
    events: int  # key presses sent
    seconds: float  # how long sending them took (s)
    messages: int  # batch messages the kernel sent meanwhile (update ids consumed)
    frames: int  # frames rendered with a new batch
    settle_ms: float  # last key press -> last batch rendered (ms)


def slider_burst(page: Any, events: int = 200, duration_s: float = 2.0,
                 quiet_ms: float = 800) -> BurstResult:
    """Press Right/Left alternately ``events`` times over ``duration_s``, then once Right.

    The last press is always Right, so the slider ends 2 steps above where it started
    for an even ``events`` (1 step for odd). The batch ids seen by the page tell how many
    messages the kernel sent. Note that ipywidgets' front end itself keeps only one
    state update in flight, so the kernel sees fewer than ``events`` value changes.
    """
    page.evaluate(_INSTALL_PROBES)
    page.focus(HANDLE)
    first_id = int(page.get_attribute(VIEWER, "data-graspviz-update") or 0)
    n_updates = page.evaluate("window.__gv.updates.length")
    keys = ["ArrowRight" if i % 2 == 0 else "ArrowLeft" for i in range(events - 1)]
    keys.append("ArrowRight")
    t0 = time.monotonic()
    for i, key in enumerate(keys):
        page.keyboard.press(key)
        delay = t0 + (i + 1) * duration_s / events - time.monotonic()
        if delay > 0:
            time.sleep(delay)
    sent_s = time.monotonic() - t0
    last_key = page.evaluate("window.__gv.keys[window.__gv.keys.length - 1]")
    # wait until no new batch has been rendered for quiet_ms
    while True:
        count = page.evaluate("window.__gv.updates.length")
        page.wait_for_timeout(quiet_ms)
        if page.evaluate("window.__gv.updates.length") == count:
            break
    updates = page.evaluate(f"window.__gv.updates.slice({n_updates})")
    last_id = updates[-1][1] if updates else first_id
    settle = (updates[-1][0] - last_key) if updates else float("nan")
    return BurstResult(len(keys), sent_s, int(last_id - first_id), len(updates), float(settle))

"""Browser harness shared by the browser tests and ``benchmarks/bench_viewer.py``.

* :class:`VoilaServer` serves one notebook with Voila on ``127.0.0.1`` and a free port,
  and stops it *and its kernels* by PID.
* :func:`launch_chromium` starts Debian's Chromium through Playwright (SwiftShader GL).
* :func:`open_demo`, :func:`viewer_pixels`, :func:`measure_slider_latency` do the
  measuring on the ``viewer_demo.ipynb`` page.
"""

from __future__ import annotations

import io
import os
import signal
import socket
import statistics
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

HERE = Path(__file__).parent
DEMO_NOTEBOOK = HERE / "viewer_demo.ipynb"
REPO = HERE.parent.parent
TOUR = REPO / "notebooks" / "00_tour.ipynb"
LESSON01 = HERE.parent.parent / "notebooks" / "01_meet_the_hands.ipynb"
LESSON03 = HERE.parent.parent / "notebooks" / "03_synergies.ipynb"
LESSON04 = HERE.parent.parent / "notebooks" / "04_contact_warping.ipynb"
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--use-gl=swiftshader",
    "--enable-unsafe-swiftshader",
    "--ignore-gpu-blocklist",
    "--disable-background-networking",
    "--disable-component-update",
    "--no-first-run",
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
        self.log = self.notebook.parent / f".voila-{self.port}.log"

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

    def stop(self) -> None:
        """Stop Voila and every process it started (kernels), by PID."""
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
        self.log.unlink(missing_ok=True)

    def __enter__(self) -> VoilaServer:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()


def voila_fixture(notebook: Path) -> Any:
    """A module-scoped pytest fixture: Voila serving ``notebook``, stopped with its kernels
    (``lesson05_server = voila_fixture(LESSON05)`` in a test module)."""
    import pytest

    @pytest.fixture(scope="module")
    def server():
        running = VoilaServer(notebook).start()
        try:
            yield running
        finally:
            running.stop()

    return server


def launch_chromium(playwright: Any, headless: bool = True) -> Any:
    """Debian Chromium via Playwright (never ``playwright install``)."""
    return playwright.chromium.launch(executable_path=CHROMIUM, headless=headless,
                                      args=CHROMIUM_ARGS)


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

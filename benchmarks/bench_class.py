"""A class on one server: N students open lesson 01 at once (issue 15).

Run ``python benchmarks/bench_class.py`` (``--sizes 1 5 10 20``, ``--pool N`` to fix the
warm pool, default: one warm kernel per student; ``--pool 0`` measures without it).

For each N, a fresh ``graspviz class`` server (exactly the command ``graspviz class``
runs, on 127.0.0.1) fills its warm pool (its kernels have run the notebook); then N
headless Chromium pages (Debian ``/usr/bin/chromium``, ``harness.CHROMIUM_ARGS``; a
browser context per student, a browser per 8 students) open the lesson at the same
moment. Printed per N:

* page ready, median / max (s): ``goto`` -> the viewer's first frame with the hand;
* slider latency, median / p90 (ms): key press -> frame drawn with the resulting batch
  (``harness.measure_slider_latency`` on lesson 01's "object x (m)" slider), on up to 5 of
  the open pages, one after another;
* kernel memory: resident memory (RSS, /proc) of the N students' kernels, their mean, and
  of the warm kernels the server keeps beside them (the pool refilled);
* errors: pages not ready in time, uncaught page errors;
* CPU seconds spent from the first ``goto`` until the last page was ready, by the
  browsers (every Chromium process), the server and the kernels (``/proc``): on a
  machine with C cores, N pages cannot all be ready before ``total CPU / C``.

``--floor`` opens, the same way, a notebook holding one markdown cell and one ipywidgets
slider (written to a temporary folder) instead of the lesson: what the browsers alone cost
for the smallest Voila page, so that ``N * browser CPU per page / cores`` is a floor under
any lesson's page-ready time when the N browsers share the server's cores.

Targets (this 2-core machine): with the warm pool, page ready under 5 s at N = 10 and
slider p90 under 100 ms. Note that the browsers run on the same two cores as the server
here; in a classroom each student's browser has its own machine.
"""

from __future__ import annotations

import argparse
import os
import re
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "browser"))

from graspviz.classroom import REFILL_DELAY  # noqa: E402 - after the path set-up

# issue 15's measurement: stock Voila, no warm pool, lesson 01, N pages at once
ISSUE_TABLE = [
    (1, "3.7 / 3.7 s", "28 / 35 ms", "276 MB"),
    (3, "8.8 / 8.9 s", "30 / 37 ms", "827 MB"),
    (6, "19.9 / 20.7 s", "33 / 38 ms", "1.7 GB"),
    (10, "41.3 / 42.6 s", "35 / 68 ms", "2.8 GB"),
]
SLIDER = "object x (m)"  # lesson 01's object pose: every move redraws the object
PAGES_PER_BROWSER = 8
FLOOR_SELECTOR = ".widget-slider"  # the minimal notebook's one widget, drawn
TARGET_READY_S = 5.0  # at N = 10, with the warm pool
TARGET_P90_MS = 100.0


def rss_mb(pid: int) -> float:
    """Resident memory of one process (MB), from /proc."""
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return 0.0


def _cpu_s(pid: int) -> float:
    """User + system CPU seconds of one process, from /proc."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return 0.0


def _kind(pid: int) -> str:
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            cmd = f.read().decode(errors="replace")
    except OSError:
        return "other"
    if "chrom" in cmd.split("\0")[0]:
        return "browsers"
    if re.search(r"kernel-[0-9a-f-]{36}\.json", cmd):
        return "kernels"
    if "voila" in cmd:
        return "server"
    return "other"  # this script, Playwright's driver


def cpu_by_kind() -> dict[str, float]:
    """CPU seconds so far of this script's descendants, summed by kind: ``browsers``
    (Chromium), ``server`` (Voila), ``kernels`` and ``other`` (Playwright's driver)."""
    from harness import _descendants

    out = {"browsers": 0.0, "server": 0.0, "kernels": 0.0, "other": 0.0}
    for pid in _descendants(os.getpid()):
        out[_kind(pid)] += _cpu_s(pid)
    return out


def minimal_notebook(folder: Path) -> Path:
    """Write the floor's notebook (a title and one IntSlider) into ``folder``."""
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("# The smallest Voila page"),
                nbformat.v4.new_code_cell("import ipywidgets as W\nW.IntSlider(description='x')")]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    path = folder / "floor.ipynb"
    nbformat.write(nb, path)
    return path


def slider_handle(page):
    """The handle of lesson 01's :data:`SLIDER` on ``page``."""
    exact = re.compile(rf"^\s*{re.escape(SLIDER)}\s*$")
    return page.locator(".widget-slider").filter(
        has=page.locator(".widget-label", has_text=exact)).first.locator(".noUi-handle")


def p90(xs: list[float]) -> float:
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(0.9 * (len(xs) - 1))))]


def run(n: int, pool: int, notebook: Path, moves: int, timeout_s: float,
        extra: tuple[str, ...] = (), floor: bool = False,
        refill_delay: float = REFILL_DELAY) -> dict:
    from harness import VIEWER, launch_chromium, measure_slider_latency
    from playwright.sync_api import sync_playwright
    from test_class_kernels import ClassServerProcess, page_kernel_id

    server = ClassServerProcess(notebook, pool=pool, extra=extra,
                                refill_delay=refill_delay).start()
    out: dict = {"n": n, "pool": pool, "refill_delay": refill_delay, "errors": []}
    try:
        t0 = time.monotonic()
        server.wait_pool(timeout=60 + 30 * pool)
        out["pool_fill_s"] = time.monotonic() - t0
        time.sleep(3)  # let the machine settle after the pool's notebook runs
        with sync_playwright() as p:
            # a browser per 8 students: Chromium keeps at most 16 WebGL contexts alive per
            # browser and drops the oldest (students have a browser each)
            browsers = [launch_chromium(p, device_scale=1.0)
                        for _ in range(-(-n // PAGES_PER_BROWSER))]
            pages, starts, page_errors = [], [], []
            for i in range(n):
                ctx = browsers[i // PAGES_PER_BROWSER].new_context(
                    viewport={"width": 1150, "height": 900})
                page = ctx.new_page()
                page.on("pageerror", lambda e: page_errors.append(str(e)))
                pages.append(page)
            cpu0 = cpu_by_kind()
            for page in pages:  # all at once: send every request, then wait
                starts.append(time.time() * 1000.0)
                page.goto(server.url, wait_until="commit", timeout=timeout_s * 1000)
            deadline = time.monotonic() + timeout_s
            ready, kernels = [], []
            for page, start in zip(pages, starts, strict=True):
                try:
                    left = max(1.0, deadline - time.monotonic())
                    if floor:  # drawn when Playwright sees it (polling: a few ms late)
                        page.wait_for_selector(FLOOR_SELECTOR, timeout=left * 1000)
                        ready.append(time.time() - start / 1000.0)
                    else:
                        page.wait_for_selector(f"{VIEWER}[data-graspviz-first-render]",
                                               timeout=left * 1000)
                        first = float(page.get_attribute(VIEWER, "data-graspviz-first-render"))
                        ready.append((first - start) / 1000.0)
                except Exception as exc:  # noqa: BLE001 - a page that never draws is an error
                    out["errors"].append(f"page not ready: {type(exc).__name__}")
                    continue
                kernels.append(page_kernel_id(page))
            cpu1 = cpu_by_kind()
            out["cpu"] = {k: cpu1[k] - cpu0[k] for k in cpu0}
            out["ready"] = ready
            latencies: list[float] = []
            ok = [] if floor else [
                pg for pg in pages if pg.locator(f"{VIEWER}[data-graspviz-first-render]").count()]
            for page in ok[:: max(1, len(ok) // 5)][:5]:
                page.bring_to_front()
                page.wait_for_timeout(500)
                handle = slider_handle(page)
                try:
                    handle.scroll_into_view_if_needed()
                    latencies += measure_slider_latency(page, moves=moves, settle_s=0.35,
                                                        handle=handle)
                except Exception as exc:  # noqa: BLE001
                    out["errors"].append(f"slider: {type(exc).__name__}: {str(exc)[:80]}")
            out["latency"] = latencies
            pids = server.kernel_pids()
            out["student_mb"] = [rss_mb(pids[k]) for k in kernels if k in pids]
            out["warm_mb"] = [rss_mb(pid) for k, pid in pids.items() if k not in kernels]
            out["errors"] += [f"page error: {e[:80]}" for e in page_errors]
            out["preheated"] = server.log_text().count("Using pre-heated kernel")
            for browser in browsers:
                browser.close()
    finally:
        server.stop()
    return out


def record_paths(notebook: Path, timeout_s: float) -> list[str]:
    """The static paths a real Chromium page of ``notebook`` fetches (a server of its own)."""
    from class_clients import record_static_paths
    from harness import VIEWER, launch_chromium
    from playwright.sync_api import sync_playwright
    from test_class_kernels import ClassServerProcess, page_kernel_id

    server = ClassServerProcess(notebook, pool=1).start()
    try:
        server.wait_pool(timeout=90)
        with sync_playwright() as p:
            browser = launch_chromium(p, device_scale=1.0)
            page = browser.new_page()
            requests: list[tuple[str, str]] = []
            page.on("request", lambda r: requests.append((r.method, r.url)))
            page.goto(server.url, timeout=timeout_s * 1000)
            page.wait_for_selector(f"{VIEWER}[data-graspviz-first-render]",
                                   timeout=timeout_s * 1000)
            paths = record_static_paths(requests, server.url, page_kernel_id(page))
            browser.close()
    finally:
        server.stop()
    return paths


def run_one_browser(n: int, pool: int, notebook: Path, moves: int, timeout_s: float,
                    paths: list[str], refill_delay: float = REFILL_DELAY) -> dict:
    """N students at once: one real Chromium page (timed) and N - 1 browserless students
    (:mod:`class_clients`) whose browsers would run on their own machines."""
    import asyncio
    import threading

    from class_clients import student
    from harness import VIEWER, launch_chromium, measure_slider_latency
    from playwright.sync_api import sync_playwright
    from test_class_kernels import ClassServerProcess

    server = ClassServerProcess(notebook, pool=pool, refill_delay=refill_delay).start()
    out: dict = {"n": n, "pool": pool, "refill_delay": refill_delay, "errors": [],
                 "others": []}
    try:
        server.wait_pool(timeout=60 + 30 * pool)
        time.sleep(3)
        with sync_playwright() as p:
            browser = launch_chromium(p, device_scale=1.0)
            page = browser.new_page(viewport={"width": 1150, "height": 900})
            go = threading.Event()

            def others() -> None:
                async def all_of_them() -> list:
                    go.wait()
                    return await asyncio.gather(
                        *(student(server.url, paths, timeout_s) for _ in range(n - 1)),
                        return_exceptions=True)
                for r in asyncio.run(all_of_them()):
                    if isinstance(r, BaseException):
                        out["errors"].append(f"student: {type(r).__name__}: {str(r)[:80]}")
                    else:
                        out["others"].append(r["ready_s"])

            thread = threading.Thread(target=others)
            thread.start()
            cpu0 = cpu_by_kind()
            go.set()
            start = time.time() * 1000.0
            page.goto(server.url, wait_until="commit", timeout=timeout_s * 1000)
            try:
                page.wait_for_selector(f"{VIEWER}[data-graspviz-first-render]",
                                       timeout=timeout_s * 1000)
                first = float(page.get_attribute(VIEWER, "data-graspviz-first-render"))
                out["ready"] = [(first - start) / 1000.0]
            except Exception as exc:  # noqa: BLE001 - a page that never draws is an error
                out["errors"].append(f"page not ready: {type(exc).__name__}")
            thread.join(timeout_s)
            cpu1 = cpu_by_kind()
            out["cpu"] = {k: cpu1[k] - cpu0[k] for k in cpu0}
            if out.get("ready"):
                handle = slider_handle(page)
                handle.scroll_into_view_if_needed()
                out["latency"] = measure_slider_latency(page, moves=moves, settle_s=0.35,
                                                        handle=handle)
            browser.close()
    finally:
        server.stop()
    return out


def html_only(n: int, pool: int, notebook: Path) -> list[float]:
    """Seconds for the server alone to return N pages requested at once (no browser)."""
    import threading
    import urllib.request

    from test_class_kernels import ClassServerProcess

    server = ClassServerProcess(notebook, pool=pool).start()
    times: list[float] = []
    try:
        server.wait_pool(timeout=60 + 30 * pool)
        time.sleep(3)

        def get() -> None:
            t0 = time.monotonic()
            urllib.request.urlopen(server.url, timeout=600).read()
            times.append(time.monotonic() - t0)

        threads = [threading.Thread(target=get) for _ in range(n)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    finally:
        server.stop()
    return sorted(times)


def fmt_gb(mb: float) -> str:
    return f"{mb / 1024:.1f} GB" if mb >= 1000 else f"{mb:.0f} MB"


def one_browser(args: argparse.Namespace, notebook: Path) -> None:
    paths = record_paths(notebook, args.timeout)
    print(f"a real page of {notebook.name} fetched {len(paths)} static files", flush=True)
    rows = []
    for n in args.sizes:
        pool = n if args.pool is None else args.pool
        print(f"N = {n} (pool {pool}) ...", flush=True)
        r = run_one_browser(n, pool, notebook, args.moves, args.timeout, paths,
                            args.refill_delay)
        rows.append(r)
        print(f"  {r}", flush=True)
    cores = len(os.sched_getaffinity(0))
    print(f"\ngraspviz class, {notebook.name}: N students at once, one real Chromium page "
          f"timed, N - 1 browserless (their browsers elsewhere); {cores} cores; refill delay "
          f"{rows[0]['refill_delay']:g} s")
    print("| students | the real page ready | the others' scene, median / max | slider, "
          "median / p90 | CPU: browser / server / kernels / students' emulation | errors |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        ready = r.get("ready") or [float("nan")]
        others = r["others"] or [float("nan")]
        lat = r.get("latency") or [float("nan")]
        c = r["cpu"]
        print(f"| {r['n']} | {ready[0]:.1f} s | {statistics.median(others):.1f} / "
              f"{max(others):.1f} s | {statistics.median(lat):.0f} / {p90(lat):.0f} ms | "
              f"{c['browsers']:.1f} / {c['server']:.1f} / {c['kernels']:.1f} / "
              f"{c['other']:.1f} s | {len(r['errors'])}"
              f"{': ' + '; '.join(r['errors'][:3]) if r['errors'] else ''} |")
        if r["n"] == 10 and r.get("ready"):
            print(f"N = 10: the real page ready in {ready[0]:.1f} s, target < "
                  f"{TARGET_READY_S} s (ratio {ready[0] / TARGET_READY_S:.2f})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1, 5, 10, 20])
    parser.add_argument("--pool", type=int, default=None,
                        help="warm kernels (default: N, one per student; 0: none)")
    parser.add_argument("--notebook", default="01", help="lesson (default 01)")
    parser.add_argument("--moves", type=int, default=10, help="slider moves per page")
    parser.add_argument("--timeout", type=float, default=180.0, help="page timeout, s")
    parser.add_argument("--html-only", action="store_true",
                        help="no browser: time the server returning N pages at once")
    parser.add_argument("--refill-delay", type=float, default=REFILL_DELAY,
                        help=f"graspviz class --refill-delay (default {REFILL_DELAY:g} s, "
                        "its default)")
    parser.add_argument("--one-browser", action="store_true",
                        help="one real browser, N - 1 browserless students (their browsers "
                        "on their own machines)")
    parser.add_argument("--floor", action="store_true",
                        help="the smallest Voila page (one slider) instead of the lesson")
    parser.add_argument("--voila", nargs="*", default=[],
                        help="more Voila options, e.g. --VoilaKernelManager.fill_delay=60")
    args = parser.parse_args()
    from graspviz import classroom

    notebook = classroom.find_notebook(args.notebook)
    if args.floor:
        notebook = minimal_notebook(Path(tempfile.mkdtemp(prefix="bench-class-floor-")))
    if args.html_only:
        for n in args.sizes:
            pool = n if args.pool is None else args.pool
            t = html_only(n, pool, notebook)
            print(f"N = {n}, pool {pool}: the server returned {n} pages in "
                  f"{max(t):.2f} s (median {statistics.median(t):.2f} s); issue 15 without "
                  "pool: 10 / 20 / 30 pages in 9.5 / 22 / 35 s")
        return
    if args.one_browser:
        one_browser(args, notebook)
        return
    rows = []
    for n in args.sizes:
        pool = n if args.pool is None else args.pool
        print(f"N = {n} (pool {pool}) ...", flush=True)
        r = run(n, pool, notebook, args.moves, args.timeout, tuple(args.voila), args.floor,
                args.refill_delay)
        rows.append(r)
        print(f"  {r}", flush=True)

    cores = len(os.sched_getaffinity(0))
    print(f"\ngraspviz class, {notebook.name}, N pages at once (this machine: {cores} cores, "
          f"browsers on the same cores)")
    print(f"refill delay {rows[0]['refill_delay']:g} s" if rows else "")
    print("| students | warm pool | pool filled | page ready, median / max | slider latency, "
          "median / p90 | students' kernel memory (per kernel) | warm kernels beside | "
          "errors |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        ready, lat = r.get("ready") or [float("nan")], r.get("latency") or [float("nan")]
        student, warm = r.get("student_mb", []), r.get("warm_mb", [])
        per = statistics.mean(student) if student else float("nan")
        print(f"| {r['n']} | {r['pool']} | {r.get('pool_fill_s', float('nan')):.0f} s | "
              f"{statistics.median(ready):.1f} / {max(ready):.1f} s | "
              f"{statistics.median(lat):.0f} / {p90(lat):.0f} ms | "
              f"{fmt_gb(sum(student))} ({per:.0f} MB) | {len(warm)}: {fmt_gb(sum(warm))} | "
              f"{len(r['errors'])}{': ' + '; '.join(r['errors'][:3]) if r['errors'] else ''} |")
    print("\nCPU from the first request until the last page was ready (s): browsers / server "
          "/ kernels / Playwright's driver; total / cores = the least time all N pages can "
          "take here")
    print("| students | browsers (per page) | server | kernels | driver | total / cores |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        c = r.get("cpu")
        if c:
            total = sum(c.values())
            print(f"| {r['n']} | {c['browsers']:.1f} ({c['browsers'] / r['n']:.2f}) | "
                  f"{c['server']:.1f} | {c['kernels']:.1f} | {c['other']:.1f} | "
                  f"{total / cores:.1f} s |")
    if args.floor:
        return
    print("\nissue 15 (stock Voila, no warm pool, same lesson):")
    print("| students | page ready, median / max | slider latency, median / p90 | "
          "kernel memory |")
    print("|---|---|---|---|")
    for row in ISSUE_TABLE:
        print("| " + " | ".join(str(c) for c in row) + " |")
    for r in rows:
        if r["n"] == 10 and r.get("ready"):
            worst = max(r["ready"])
            print(f"\nN = 10: page ready max {worst:.1f} s, target < {TARGET_READY_S} s "
                  f"(ratio {worst / TARGET_READY_S:.2f})")
        if r.get("latency"):
            print(f"N = {r['n']}: slider p90 {p90(r['latency']):.0f} ms, target < "
                  f"{TARGET_P90_MS:.0f} ms (ratio {p90(r['latency']) / TARGET_P90_MS:.2f})")


if __name__ == "__main__":
    main()

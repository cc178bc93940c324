"""A class on graspviz's JupyterHub: N students log in at once (issue 27).

Run ``python benchmarks/bench_hub.py`` (``--sizes 1 3 5``). For each N, a fresh hub
(``graspviz hub`` with the dummy authenticator on 127.0.0.1: ``tests/hub/hubharness``,
exactly the command line ``graspviz hub`` runs, SimpleLocalProcessSpawner) starts; N
students log in over HTTP at the same moment and their servers start (one thread each);
each student's headless Chromium (Debian ``/usr/bin/chromium``, one browser context per
student, ``--browsers B`` Chromium processes) opens the landing page, the tour as a Voila
app. Printed per N:

* login -> tour drawn, median / max (s): from the login request to the tour's 3-D view
  drawing its first frame, per student (server start, Voila's render of the tour, the
  page's first frame);
* memory per student (GB, resident, /proc): the single-user server alone, and the server
  with its kernel (the tour's), mean over the N students;
* the hub's own memory (GB, resident): the hub process, and the hub with the proxy and the
  idle culler.

``--notebook 01_meet_the_hands.ipynb`` opens lesson 01 instead of the tour (the kernel
size ``graspviz.classroom.GB_PER_KERNEL`` is lesson 01's).

Note that the browsers run on the same cores as the servers here.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE.parent / "tests" / "hub"), str(HERE.parent / "tests" / "browser")]

from harness import launch_chromium  # noqa: E402
from hubharness import HubProcess, descendants, rss_bytes  # noqa: E402

VIEW = ".graspviz-viewer[data-graspviz-first-render]"  # its first frame drawn


def one_class(n: int, notebook: str | None = None, timeout_s: float = 600.0,
              browsers: int = 1) -> dict:
    """N students at once; each opens the landing page (the tour) or ``notebook``; the
    students' contexts spread over ``browsers`` Chromium processes."""
    from playwright.sync_api import sync_playwright

    names = [f"student{i:02d}" for i in range(n)]
    with tempfile.TemporaryDirectory(prefix="bench-hub-") as tmp:
        h = HubProcess(Path(tmp)).start()
        try:
            with sync_playwright() as p:
                pool = [launch_chromium(p, device_scale=1.0) for _ in range(browsers)]
                started: dict[str, float] = {}
                lock = threading.Lock()

                def login(name: str) -> None:
                    with lock:
                        started[name] = time.monotonic()
                    h.login(name)
                    h.spawn(name)

                threads = [threading.Thread(target=login, args=(m,)) for m in names]
                for t in threads:
                    t.start()
                for t in threads:
                    t.join()
                h.wait_ready(names, timeout=timeout_s)
                pages = {}
                for i, name in enumerate(names):
                    ctx = pool[i % browsers].new_context(viewport={"width": 1150, "height": 900})
                    ctx.add_cookies([{"name": c.name, "value": c.value,
                                      "domain": "127.0.0.1", "path": c.path or "/"}
                                     for c in h.sessions[name].cookies])
                    page = ctx.new_page()
                    page.evaluate("url => { window.location.href = url; }",
                                  f"{h.url}/user/{name}/" + (f"voila/render/{notebook}"
                                                             if notebook else ""))
                    pages[name] = page
                drawn = {}
                for name, page in pages.items():
                    page.wait_for_selector(VIEW, timeout=timeout_s * 1000)
                    drawn[name] = time.monotonic() - started[name]
                    assert f"/voila/render/{notebook or '00_tour.ipynb'}" in page.url
                owners = h.server_pids()
                server = [rss_bytes(owners[m]) for m in names]
                with_kernel = [rss_bytes(owners[m]) + sum(rss_bytes(k) for k in
                               descendants(owners[m])) for m in names]
                hub_pid = h.proc.pid
                others = [pid for pid, cmd in descendants(hub_pid).items()
                          if "configurable-http-proxy" in cmd or "idle_culler" in cmd]
                hub_rss = rss_bytes(hub_pid)
                hub_all = hub_rss + sum(rss_bytes(q) for q in others)
                for browser in pool:
                    browser.close()
        finally:
            h.stop()
    times = sorted(drawn.values())
    return {"n": n, "median_s": statistics.median(times), "max_s": times[-1],
            "server_gb": statistics.mean(server) / 1e9,
            "student_gb": statistics.mean(with_kernel) / 1e9,
            "hub_gb": hub_rss / 1e9, "hub_all_gb": hub_all / 1e9}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1, 3, 5])
    parser.add_argument("--browsers", type=int, default=1, help="Chromium processes the "
                        "students' contexts are spread over (default 1)")
    parser.add_argument("--notebook", default=None, help="open this lesson (a file name of "
                        "notebooks/) instead of the landing page, the tour")
    args = parser.parse_args(argv)
    print(f"opening: {args.notebook or 'the landing page, 00_tour.ipynb'}")
    print("| N | login -> tour drawn, median / max (s) | server per student (GB) | "
          "server + kernel per student (GB) | hub (GB) | hub + proxy + culler (GB) |")
    print("|---|---|---|---|---|---|")
    for n in args.sizes:
        r = one_class(n, args.notebook, browsers=args.browsers)
        print(f"| {r['n']} | {r['median_s']:.1f} / {r['max_s']:.1f} | {r['server_gb']:.2f} | "
              f"{r['student_gb']:.2f} | {r['hub_gb']:.2f} | {r['hub_all_gb']:.2f} |",
              flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

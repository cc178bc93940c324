"""Viewer speed figures: Python draw cost, coalescing, and real-browser latency.

Run ``python benchmarks/bench_viewer.py`` (add ``--no-browser`` to skip Voila/Chromium).

Prints
* Python-side cost of one ``Viewer.draw`` of the Allegro hand: first draw (geometry) and
  a redraw with a new ``q`` (FK + serialisation of the transforms), in ms;
* messages sent for a 200-draw burst (as fast as possible, and spread over 2 s);
* in the browser (Voila + headless Chromium): cold start (cell executed -> first frame
  with the hand), median slider -> redraw latency over 20 moves, and a 200-key burst.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "browser"))


def _scene(q: np.ndarray):
    from graspviz.scene import Scene

    scene = Scene()
    scene.add_robot("hand", "allegro", q)
    return scene


def bench_python() -> None:
    import example_robot_data as erd
    import umsgpack

    from graspviz.viz import Viewer

    robot = erd.load("allegro_right_hand")
    nq = robot.model.nq

    firsts = []
    for _ in range(5):
        v = Viewer(resolve_robot=lambda name: robot)
        v.flush()
        t = time.perf_counter()
        v.draw(_scene(np.zeros(nq)))
        v.flush()
        firsts.append((time.perf_counter() - t) * 1e3)
        v.close()
    print(f"first draw (21 set_object + transforms): median {statistics.median(firsts):.2f} ms")

    v = Viewer(resolve_robot=lambda name: robot)
    sizes: list[int] = []
    v.widget.on_batch(lambda c, b: sizes.append(sum(len(x) for x in b)))
    v.draw(_scene(np.zeros(nq)))
    v.flush()
    rng = np.random.default_rng(0)
    times = []
    for _ in range(300):
        q = rng.uniform(robot.model.lowerPositionLimit, robot.model.upperPositionLimit)
        t = time.perf_counter()
        v.draw(_scene(q))
        v.flush()
        times.append((time.perf_counter() - t) * 1e3)
    print(f"redraw with new q (FK + 21 set_transform, one message): median "
          f"{statistics.median(times):.3f} ms, {sizes[-1] / 1e3:.1f} kB")

    cmd = {"type": "set_transform", "path": "/meshcat/hand/x", "matrix": [0.0] * 16}
    t = time.perf_counter()
    for _ in range(10000):
        umsgpack.packb(cmd)
    per_us = (time.perf_counter() - t) / 10000 * 1e6
    print(f"u-msgpack of one set_transform: {per_us:.1f} us")

    t = time.perf_counter()
    html = v.static_html()
    print(f"static_html: {len(html) / 1e6:.2f} MB in {(time.perf_counter() - t) * 1e3:.0f} ms")
    v.close()

    for label, spacing in (("as fast as possible", 0.0), ("spread over 2 s", 0.01)):
        v = Viewer(resolve_robot=lambda name: robot)
        v.draw(_scene(np.zeros(nq)))
        v.flush()
        before = v.widget.messages_sent
        t0 = time.monotonic()
        for i in range(200):
            v.draw(_scene(np.full(nq, 0.005 * i)))
            if spacing:
                time.sleep(max(0.0, t0 + (i + 1) * spacing - time.monotonic()))
        elapsed = time.monotonic() - t0
        time.sleep(0.05)  # trailing timer flush
        n = v.widget.messages_sent - before
        print(f"200 draws {label} ({elapsed:.2f} s): {n} messages "
              f"({n / max(elapsed, 1e-9):.0f}/s)")
        v.close()


def bench_browser() -> None:
    from harness import (
        CHROMIUM,
        VoilaServer,
        launch_chromium,
        measure_slider_latency,
        open_demo,
        slider_burst,
        summary,
    )
    from playwright.sync_api import sync_playwright

    if not Path(CHROMIUM).exists():
        print(f"browser: skipped ({CHROMIUM} missing)")
        return
    with VoilaServer() as server, sync_playwright() as p:
        browser = launch_chromium(p, device_scale=1.0)
        try:
            demo = open_demo(browser, server.url)
            print(f"cold start: cell executed -> first frame with the hand "
                  f"{demo.cell_to_first_render_ms:.0f} ms (page.goto -> first frame "
                  f"{demo.goto_ms:.0f} ms)")
            lat = measure_slider_latency(demo.page, moves=20)
            print(f"slider -> redraw in browser, 20 moves: {summary(lat)}")
            lat_back = measure_slider_latency(demo.page, moves=20, key="ArrowLeft")
            burst = slider_burst(demo.page, events=200, duration_s=2.0)
            print(f"200 slider key events in {burst.seconds:.2f} s: {burst.messages} "
                  f"messages, {burst.frames} frames, last key -> final frame "
                  f"{burst.settle_ms:.0f} ms")
            again = measure_slider_latency(demo.page, moves=5, key="ArrowLeft")
            print(f"after the burst, 5 moves: median {statistics.median(again):.1f} ms "
                  f"(before: {statistics.median(lat_back):.1f} ms)")
        finally:
            browser.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-browser", action="store_true", help="Python figures only")
    args = parser.parse_args()
    bench_python()
    if not args.no_browser:
        bench_browser()


if __name__ == "__main__":
    main()

"""Slider -> redraw latency in the lessons' real pages (Voila + headless Chromium).

Run ``python benchmarks/bench_latency.py`` (``--lessons 01 02`` for some of them,
``--moves N`` per slider). Each lesson is served by its own Voila and opened the way the
browser tests open it (``?graspviz-test=1``); then arrow keys on one slider after another,
each timed in the page from the key press to the frame that shows the resulting batch
(:func:`student.slider_latency`) or, for lesson 02's SVG explorer, to the drawing marked
drawn (``explorer_latency`` of ``tests/browser/test_lesson02_browser.py``, with the
split: key -> data, of which kernel compute, data -> SVG, SVG -> frame).

Prints, per slider: median / p90 / max (ms) and the median's ratio to the 50 ms target
(a slider's redraw within 50 ms). These were the browser tests' latency assertions; a
figure like this depends on the machine's load, so it is measured here, not asserted.
"""

from __future__ import annotations

import statistics
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "browser"))

TARGET_MS = 50.0
MODELS = ["human-like hand", "Allegro hand", "Panda + Allegro", "UR5 + Allegro",
          "Alex (Psyonic hands)"]


def line(what: str, ms: list[float]) -> str:
    from harness import summary

    return (f"{what}: {summary(ms)}; median / {TARGET_MS:.0f} ms target = "
            f"{statistics.median(ms) / TARGET_MS:.2f}")


def lesson01(browser, moves: int) -> None:
    from harness import LESSON01, VoilaServer
    from student import Student, slider_latency

    with VoilaServer(LESSON01) as server:
        st = Student.open(browser, server.url)
        for model in MODELS:
            if model != MODELS[0]:
                st.select("model", model)
                st.check(f"model {model}", scene_changes=True)
            joints = [s for s in st.slider_labels() if " · " in s]
            arm = [j for j in joints if j.startswith("arm ")]
            hand = [j for j in joints if not j.startswith("arm ")]
            print(line(f"lesson 01, hand joint ({model}, {hand[1]})",
                       slider_latency(st, hand[1], moves)))
            if arm:
                print(line(f"lesson 01, arm joint ({model}, {arm[1]})",
                           slider_latency(st, arm[1], moves)))
            if model == MODELS[0]:
                print(line("lesson 01, object pose (object x)",
                           slider_latency(st, "object x (m)", moves)))
        st.page.close()


def lesson02(browser, moves: int) -> None:
    from harness import LESSON02, VoilaServer
    from student import Student
    from test_lesson02_browser import EXPLORER_SLIDERS, explorer_latency

    with VoilaServer(LESSON02) as server:
        st = Student.open(browser, server.url)
        parts: dict[str, list[float]] = {}
        for label in EXPLORER_SLIDERS:
            ms = explorer_latency(st, label, moves=moves, parts=parts)
            print(line(f"lesson 02, preshape explorer {label} key -> drawn (SVG)", ms))
        print("lesson 02, preshape explorer, all sliders, split: " + "; ".join(
            f"{name} median {statistics.median(ms):.1f} ms" for name, ms in parts.items()))
        st.page.close()


def lesson03(browser, moves: int) -> None:
    from harness import LESSON03, VoilaServer
    from student import slider_latency
    from test_lesson03_browser import open_students

    with VoilaServer(LESSON03) as server:
        pair, app = open_students(browser, server.url)
        print(line("lesson 03, two-hand view, synergy 1",
                   slider_latency(pair, "synergy 1", moves)))
        app.press("Step")
        print(line("lesson 03, App, synergy 1", slider_latency(app, "synergy 1", moves)))
        print(line("lesson 03, App, joint (index · PIP flexion)",
                   slider_latency(app, "index · PIP flexion", moves)))
        pair.page.close()


def tour(browser, moves: int) -> None:
    from harness import TOUR, VoilaServer
    from student import Student, slider_latency

    with VoilaServer(TOUR) as server:
        st = Student.open(browser, server.url)
        print(line("tour, App, synergy 1", slider_latency(st, "synergy 1", moves)))
        st.page.close()


LESSONS = {"01": lesson01, "02": lesson02, "03": lesson03, "00": tour}


def main() -> None:
    from harness import lesson_benchmark_args, measure_each_lesson

    args = lesson_benchmark_args(__doc__, sorted(LESSONS), ["01", "02", "03", "00"], 15,
                                 "arrow keys per slider")
    measure_each_lesson(args.lessons, lambda browser, name: LESSONS[name](browser, args.moves))


if __name__ == "__main__":
    main()

"""Every lesson as a new student meets it: page ready, then each control's key -> redraw.

Run ``python benchmarks/bench_lessons.py`` (``--lessons 03 08`` for some, ``--moves N`` per
control). Each lesson is served by its own Voila and opened in headless Chromium, one at a
time, at the device scale of a student's screen (1). Prints, per lesson:

* **page ready**: from the request until the 3-D view has drawn (Voila runs every cell
  before it sends the page), against the 5 s target;
* per control of the page (every enabled slider, dropdown and checkbox outside the views'
  toolbars; buttons start work of their own and are left out): **key -> redrawn**, median
  / p90 over ``--moves`` actions, against the 0.3 s target, at the lesson's default
  settings. An action is an arrow key on a slider (Right and Left in turn from its value
  at load: one step), the next option of a dropdown (and back), a click on a checkbox.
  "Redrawn" is the last change of the page outside the control itself (the 3-D view shows
  a new batch, a plot or a table is replaced; meshcat's own controls, which follow a
  playing animation, do not count) before the page stays still for
  :data:`QUIET_MS`: the time until the student sees the whole answer, not its first sign.
  An action after which nothing outside the control changed (a step too small to change
  the result) is counted, not timed; a key at an end of a slider's range (its readout
  stays) turns the slider the other way and is not counted.

The figures depend on the machine's load (printed beside them); they are measured here,
not asserted.
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "browser"))

#: Targets: page ready (s) and key -> redrawn (s).
PAGE_TARGET_S, CONTROL_TARGET_S = 5.0, 0.3
#: The page counts as redrawn once nothing outside the control changed for this long (ms).
QUIET_MS = 400.0
#: The longest an action may take to be redrawn (ms); longer is reported as a timeout.
ACTION_TIMEOUT_MS = 60_000.0
#: How long to wait for any change after an action before calling it a no-op (ms).
NOTHING_MS = 3_000.0
#: The lessons' notebooks, by number.
NOTEBOOKS = {"00": "00_tour.ipynb", "01": "01_meet_the_hands.ipynb",
             "02": "02_preshaping.ipynb", "03": "03_synergies.ipynb",
             "04": "04_contact_warping.ipynb", "05": "05_dmps.ipynb",
             "06": "06_goal_estimation.ipynb", "07": "07_medial_spheres.ipynb",
             "08": "08_human_like_selection.ipynb"}

# Mutations of the page outside the control being driven, timed in the page: a keydown or
# click marks the start (capture phase, before the widget sees it).
_PROBE = """() => {
  if (window.__gvBench) return;
  const b = window.__gvBench = {start: 0, last: 0, control: null};
  // meshcat's own controls (dat.GUI, class "dg") move with a playing animation: not an
  // answer to the action (the view's new batch is)
  const outside = n => {
    const el = n.nodeType === 1 ? n : n.parentElement;
    return !(el && ((b.control && b.control.contains(el)) || el.closest('.dg')));
  };
  new MutationObserver(records => {
    if (records.some(r => outside(r.target))) b.last = performance.now();
  }).observe(document.body, {subtree: true, childList: true, attributes: true,
                             characterData: true});
  for (const type of ['keydown', 'mousedown', 'change'])
    document.addEventListener(type, () => { if (!b.start) b.start = performance.now(); },
                              true);
}"""

# Wait (in the page) for the answer to the action just started: the last change outside
# the control before QUIET ms of stillness; null if nothing changed within NOTHING ms.
_WAIT = """async ([quiet, nothing, timeout]) => {
  const b = window.__gvBench;
  const t0 = performance.now();
  while (true) {
    await new Promise(r => setTimeout(r, 20));
    const now = performance.now();
    if (b.start && b.last > b.start && now - b.last > quiet) return b.last - b.start;
    if (b.start && !(b.last > b.start) && now - b.start > nothing) return null;
    if (now - t0 > timeout) return -1;
  }
}"""

# Mark ``el``'s widget as the control (its own changes do not count) and clear the start.
_ARM = """el => {
  const b = window.__gvBench;
  b.control = el.closest('.widget-slider, .widget-dropdown, .widget-checkbox') || el;
  b.start = 0;
}"""


def _controls(page: Any) -> list[tuple[str, str, int]]:
    """``(kind, description, nth)`` of every enabled slider, dropdown and checkbox."""
    return [tuple(c) for c in page.evaluate("""() => {
      const out = [], seen = {};
      const add = (kind, el, text) => {
        if (el.closest('.graspviz-toolbar')) return;  // Save HTML's, Reset view's: no lesson
        const key = kind + '|' + text;
        seen[key] = (seen[key] || 0) + 1;
        out.push([kind, text, seen[key] - 1]);
      };
      for (const el of document.querySelectorAll('.widget-slider')) {
        if (el.classList.contains('mod-disabled') || el.querySelector('.noUi-target[disabled]'))
          continue;
        const label = el.querySelector('.widget-label');
        add('slider', el, label ? label.textContent.trim() : '');
      }
      for (const el of document.querySelectorAll('.widget-dropdown')) {
        const s = el.querySelector('select');
        if (!s || s.disabled || s.options.length < 2) continue;
        const label = el.querySelector('.widget-label');
        add('dropdown', el, label ? label.textContent.trim() : '');
      }
      for (const el of document.querySelectorAll('.widget-checkbox')) {
        const i = el.querySelector('input');
        if (!i || i.disabled) continue;
        add('checkbox', el, el.innerText.trim());
      }
      return out;
    }""")]


def _element(page: Any, kind: str, text: str, nth: int) -> Any:
    selector = {"slider": ".widget-slider", "dropdown": ".widget-dropdown",
                "checkbox": ".widget-checkbox"}[kind]
    return page.evaluate_handle("""([sel, kind, text, nth]) => {
      const all = Array.from(document.querySelectorAll(sel)).filter(el => {
        const label = el.querySelector('.widget-label');
        const t = kind === 'checkbox' ? el.innerText.trim()
                                      : (label ? label.textContent.trim() : '');
        return t === text;
      });
      return all[nth] || null;
    }""", [selector, kind, text, nth]).as_element()


def _readout(el: Any) -> str:
    """A slider's readout text ("" for other controls)."""
    readout = el.query_selector(".widget-readout")
    return readout.inner_text() if readout is not None else ""


def _act(page: Any, kind: str, el: Any, k: int) -> None:
    """One action on control ``el``: the ``k``-th of its kind's sequence."""
    page.evaluate(_ARM, el)
    if kind == "slider":
        handle = el.query_selector(".noUi-handle")
        handle.focus()
        page.keyboard.press("ArrowRight" if k % 2 == 0 else "ArrowLeft")
    elif kind == "dropdown":
        select = el.query_selector("select")
        n = select.evaluate("s => s.options.length")
        i = select.evaluate("s => s.selectedIndex")
        # the next option, then back: a student's look at another choice
        select.select_option(index=(i + 1) % n if k % 2 == 0 else (i - 1) % n)
    else:
        el.query_selector("input").click()


def measure_lesson(browser: Any, number: str, moves: int) -> dict:
    """Open lesson ``number`` in Voila; its page-ready time and each control's timings."""
    from harness import NOTEBOOKS as NOTEBOOK_DIR
    from harness import VoilaServer

    out: dict[str, Any] = {"lesson": number, "controls": []}
    with VoilaServer(NOTEBOOK_DIR / NOTEBOOKS[number]) as server:
        page = browser.new_page(viewport={"width": 1280, "height": 900})
        t0 = time.monotonic()
        page.goto(server.url, timeout=900_000)
        page.wait_for_selector(".graspviz-viewer[data-graspviz-update]", timeout=900_000)
        out["page_ready_s"] = time.monotonic() - t0
        page.wait_for_timeout(1000)
        page.evaluate(_PROBE)
        for kind, text, nth in _controls(page):
            el = _element(page, kind, text, nth)
            if el is None or not el.is_visible():
                continue
            el.scroll_into_view_if_needed()
            first = 0  # Right first; a slider at its upper end turns at the first key
            times, none, slow = [], 0, 0
            for k in range(moves if kind == "slider" else 2 * max(1, moves // 4)):
                before = _readout(el)
                _act(page, kind, el, first + k)
                ms = page.evaluate(_WAIT, [QUIET_MS, NOTHING_MS, ACTION_TIMEOUT_MS])
                if kind == "slider" and _readout(el) == before:
                    first += 1  # at an end of its range: the other way from here on
                    continue
                if ms is None:
                    none += 1
                elif ms < 0:
                    slow += 1
                else:
                    times.append(ms / 1000.0)
            out["controls"].append({"kind": kind, "control": text, "nth": nth,
                                    "seconds": times, "no_change": none, "timeouts": slow})
        page.close()
    return out


def report(result: dict) -> list[str]:
    """The lesson's lines: page ready, then one line per control."""
    ready = result["page_ready_s"]
    lines = [f"lesson {result['lesson']}: page ready {ready:.1f} s "
             f"({ready / PAGE_TARGET_S:.1f}x the {PAGE_TARGET_S:.0f} s target)"]
    for c in result["controls"]:
        name = c["control"] + (f" #{c['nth'] + 1}" if c["nth"] else "")
        s = sorted(c["seconds"])
        if s:
            median = statistics.median(s)
            p90 = s[min(len(s) - 1, int(round(0.9 * (len(s) - 1))))]
            figures = (f"median {1000 * median:6.0f} ms, p90 {1000 * p90:6.0f} ms "
                       f"({median / CONTROL_TARGET_S:4.1f}x the 0.3 s target)")
        else:
            figures = "no redraw measured"
        extra = "".join([f", {c['no_change']} action(s) changed nothing" * bool(c["no_change"]),
                         f", {c['timeouts']} timed out" * bool(c["timeouts"])])
        lines.append(f"  {c['kind']:8s} {name[:44]:44s} {figures}{extra}")
    return lines


def main() -> None:
    from harness import lesson_benchmark_args, measure_each_lesson

    args = lesson_benchmark_args(__doc__, sorted(NOTEBOOKS), sorted(NOTEBOOKS), 6,
                                 "actions per slider")
    measure_each_lesson(args.lessons, lambda browser, number: print(
        "\n".join(report(measure_lesson(browser, number, args.moves)))))


if __name__ == "__main__":
    main()

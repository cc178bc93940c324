"""Drive a graspviz panel in a real page the way a student does, checking after each action.

:class:`Student` opens a Voila page with ``?graspviz-test=1`` (the viewer then reports its
scene tree to Python after every batch, and Python writes its comparison with the
current ``Scene`` into the viewer's ``data-graspviz-scene``). After every action it
checks three things (:meth:`Student.check`):

* no error box (``.graspviz-error``) and no traceback on the page;
* the 3-D canvas changed if the kernel sent the view a new batch (the scene changed);
* the viewer's scene tree, as the widget reported it back to Python, holds exactly the
  paths of the current ``Scene`` (no stale geometry, nothing missing).
"""

from __future__ import annotations

import json
import re
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from harness import VIEWER, assert_page_cells_ran

SLIDER = ".widget-slider"

# One call per check: wait (in the page) until the view settled, then read the error box,
# the traceback, Python's report and the batch shown, and diff the canvas against the copy
# kept at the last check. A Playwright call waits for a page whose main thread software
# rendering (SwiftShader) holds after each frame, so each call saved is worth a frame.
# ``slider``: a slider's handle as :data:`_FIND_READOUT` marked it (its readout, the
# readout's text before the move): the move brought a new value if the text changed (it
# changes in the key's or the Enter's handler: waited for at most ``readoutMs``), and then a
# new batch must come.
# pixels of the view's copy ``now`` that differ from ``was`` (summed RGB difference above
# 12; all of them when the view changed size): both page functions below count with it
_CHANGED_PIXELS = """  function changedPixels(now, was) {
    if (!now || !was) return 0;
    if (now.length !== was.length) return now.length / 4;
    let n = 0;
    for (let i = 0; i < now.length; i += 4) {
      const d = Math.abs(now[i] - was[i]) + Math.abs(now[i + 1] - was[i + 1])
        + Math.abs(now[i + 2] - was[i + 2]);
      if (d > 12) n++;
    }
    return n;
  }"""

_CHECK = """async ([sel, keys, opts]) => {
/*CHANGED*/
  const [changedKey, thumbKey] = keys;
  const {after, quiet, timeoutMs, slider, readoutMs, pixels} = opts;
  const el = document.querySelector(sel);
  const tick = () => new Promise(r => requestAnimationFrame(() => r()));
  const t0 = performance.now();
  if (el && window[changedKey] === undefined) {  // the time of the view's latest batch
    window[changedKey] = performance.now();
    new MutationObserver(() => { window[changedKey] = performance.now(); })
      .observe(el, {attributes: true, attributeFilter: ['data-graspviz-update']});
  }
  let text = null, moved = null, since = after;
  if (slider) {
    const readout = slider.__gvReadout, before = slider.__gvText;
    while (readout.textContent.trim() === before && performance.now() - t0 < readoutMs)
      await new Promise(r => setTimeout(r, 4));
    text = readout.textContent.trim();
    slider.__gvText = text;
    moved = text !== before;
    since = moved ? after : -1;
  }
  const settled = () => {
    if (!el || !el.dataset.graspvizScene) return false;
    const r = JSON.parse(el.dataset.graspvizScene);
    const shown = Number(el.dataset.graspvizUpdate);
    return shown > since && r.settled && r.update_id === r.latest_update_id
      && r.update_id === shown && !document.querySelector('.graspviz-busy')
      && performance.now() - window[changedKey] > quiet;
  };
  while (!settled()) {
    if (performance.now() - t0 > timeoutMs) return {timeout: true, text, moved, since};
    await tick();
  }
  const t1 = performance.now();
  const box = document.querySelector('.graspviz-error');
  const out = {text, moved, since, start: slider ? slider.__gvStart : null,
               report: JSON.parse(el.dataset.graspvizScene),
               update: Number(el.dataset.graspvizUpdate),
               error: box ? box.innerText.slice(0, 500) : '',
               traceback: document.body.innerText.includes('Traceback')};
  const t2 = performance.now();
  out.ms = [t1 - t0, t2 - t1, 0];
  if (!pixels) return out;
  el.graspvizKeepFrames = true;  // each frame keeps its pixels: no second render here
  el.graspvizCapture();
  const now = el.graspvizThumb;
  out.changed = changedPixels(now, window[thumbKey]);
  window[thumbKey] = now;
  // the status lines are drawn over the canvas, not in it: a change there counts too
  const status = el.querySelector('.graspviz-status');
  const lines = status && status.style.display !== 'none' ? status.innerText : '';
  out.statusChanged = lines !== window[thumbKey + 'Status'];
  window[thumbKey + 'Status'] = lines;
  out.ms = [t1 - t0, t2 - t1, performance.now() - t2];
  return out;
}"""

# changed pixels between the view's frame now and the one kept at the last call
_DIFF = """([sel, key, reset]) => {
/*CHANGED*/
  const el = document.querySelector(sel);
  el.graspvizKeepFrames = true;  // each frame keeps its pixels: no second render here
  el.graspvizCapture();
  const now = el.graspvizThumb;
  const n = changedPixels(now, window[key]);
  if (reset) window[key] = now;
  return n;
}"""
_CHECK, _DIFF = (f.replace("/*CHANGED*/", _CHANGED_PIXELS) for f in (_CHECK, _DIFF))

# the readout of the slider described exactly ``label``: the ``nth`` if there are several;
# with ``handle``, its handle instead, which keeps the readout and its text (for _CHECK)
# The view's layout as the student sees it, in CSS pixels of the canvas (origin top-left):
# the screen box of everything drawn under the scene paths ``prefixes`` (each vertex of
# every visible mesh, line or point set, projected with the view's camera), the boxes of
# the 3-D labels (sprites; a status line is not one) and of the status lines over it.
_LAYOUT = """([sel, index, prefixes]) => {
  const wrapper = document.querySelectorAll(sel)[index];
  const viewer = wrapper && wrapper.graspvizViewer;
  if (!viewer) return null;
  const canvas = viewer.renderer.domElement;
  const W = canvas.clientWidth, H = canvas.clientHeight;
  const camera = viewer.camera;
  camera.updateMatrixWorld();
  viewer.scene.updateMatrixWorld(true);
  const v = camera.position.clone();
  const subject = {x0: Infinity, y0: Infinity, x1: -Infinity, y1: -Infinity, n: 0};
  const seen = [];
  function add(x, y, z, m) {
    v.set(x, y, z).applyMatrix4(m).project(camera);
    if (v.z > 1 || v.z < -1) return;  // behind the camera or past its far plane
    const px = (v.x + 1) / 2 * W, py = (1 - v.y) / 2 * H;
    subject.x0 = Math.min(subject.x0, px); subject.x1 = Math.max(subject.x1, px);
    subject.y0 = Math.min(subject.y0, py); subject.y1 = Math.max(subject.y1, py);
    subject.n += 1;
  }
  function visible(o) {
    for (let a = o; a; a = a.parent) if (!a.visible) return false;
    return true;
  }
  const labels = [];
  viewer.scene.traverse((o) => {
    if (o.isSprite) {
      const u = o.userData || {};
      if (u.graspviz_label === undefined || u.graspviz_corner || !visible(o)) return;
      v.setFromMatrixPosition(o.matrixWorld).project(camera);
      const h = u.graspvizHeightPx || 24, w = h * (u.graspvizAspect || 1);
      const cx = (v.x + 1) / 2 * W, cy = (1 - v.y) / 2 * H;
      labels.push({text: String(u.graspviz_label), x0: cx - w / 2, x1: cx + w / 2,
                   y0: cy - h / 2, y1: cy + h / 2});
    }
  });
  const top = viewer.scene_tree.children["meshcat"];
  function walk(node, path) {
    for (const name of Object.keys(node.children)) {
      if (name === "<object>") continue;
      const p = `${path}/${name}`;
      const child = node.children[name];
      if (prefixes.some((q) => p === q || p.startsWith(q + "/"))) {
        child.object.traverse((o) => {
          if (!(o.isMesh || o.isLine || o.isPoints) || o.isSprite || !visible(o)) return;
          const pos = o.geometry && o.geometry.attributes && o.geometry.attributes.position;
          if (!pos) return;
          // every vertex (a box's corners would claim more than is drawn)
          for (let k = 0; k < pos.count; k++) add(pos.getX(k), pos.getY(k), pos.getZ(k),
                                                  o.matrixWorld);
          seen.push(p);
        });
      } else {
        walk(child, p);
      }
    }
  }
  if (top) walk(top, "");
  const c = canvas.getBoundingClientRect();
  const status = [...wrapper.querySelectorAll(".graspviz-status > div")].map((d) => {
    const r = d.getBoundingClientRect();
    return {text: d.textContent, x0: r.left - c.left, x1: r.right - c.left,
            y0: r.top - c.top, y1: r.bottom - c.top};
  }).filter((r) => r.x1 > r.x0);
  return {width: W, height: H, subject: subject.n ? subject : null, labels, status,
          paths: [...new Set(seen)]};
}"""


_FIND_READOUT = """([label, nth, handle]) => {
  const norm = t => t.replace(/\\s+/g, ' ').trim();
  const found = Array.from(document.querySelectorAll('.widget-slider')).filter(s => {
    const l = s.querySelector('.widget-label');
    return l && norm(l.textContent) === label; });
  const s = found.length > 1 ? found[nth] : found[0];
  if (!s) return null;
  const r = s.querySelector('.widget-readout');
  if (!handle) return r;
  const h = s.querySelector('.noUi-handle');
  h.__gvReadout = r;
  h.__gvText = h.__gvStart = r.textContent.trim();
  return h;
}"""

_READOUT_TEXT = f"""([label, nth]) => {{
  const r = ({_FIND_READOUT})([label, nth, false]);
  return r ? r.textContent.trim() : null; }}"""

# until a batch newer than ``before`` is shown, or ``ms`` passed: whether one came
_BATCH_OR_TIMEOUT = """async ([sel, before, ms]) => {
  const el = document.querySelector(sel);
  const t0 = performance.now();
  while (performance.now() - t0 < ms) {
    if (el && Number(el.dataset.graspvizUpdate) > before) return true;
    await new Promise(r => setTimeout(r, 10));
  }
  return !!el && Number(el.dataset.graspvizUpdate) > before;
}"""


@dataclass
class Student:
    page: Any
    log: list[str] = field(default_factory=list)
    actions: int = 0
    update: int = -1
    last_changed: int = 0
    timings: dict[str, float] = field(default_factory=dict)
    #: seconds spent in each phase of :meth:`check`, summed over its calls
    phases: dict[str, float] = field(default_factory=dict)
    #: the view this student watches (a CSS selector; its first match)
    sel: str = VIEWER
    #: how long a check waits for the page to settle (s)
    settle_timeout_s: float = 30.0
    #: no batch for this long before a check counts the page as settled (ms)
    quiet_ms: float = 40.0
    #: which of several controls with the same label this student uses (several panels)
    nth: int = 0

    # -- opening and waiting -----------------------------------------------------------
    @classmethod
    def open(cls, browser: Any, url: str, width: int = 1150, height: int = 900,
             load_timeout_ms: float = 180_000, settle_s: float = 30.0) -> Student:
        """Open the lesson page, wait (up to ``load_timeout_ms``) for the viewer's first
        scene report, then for the page to settle (up to ``settle_s``)."""
        page = browser.new_page(viewport={"width": width, "height": height})
        errors: list[str] = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.on("console", lambda m: m.type == "error" and "ERR_NAME_NOT_RESOLVED" not in m.text
                and print("[browser]", m.text[:300]))
        t0 = time.monotonic()
        page.goto(url + "?graspviz-test=1", timeout=load_timeout_ms)
        assert_page_cells_ran(page)
        page.wait_for_selector(f"{VIEWER}[data-graspviz-scene]", timeout=load_timeout_ms)
        me = cls(page)
        me.page_errors = errors
        me.timings["page ready (s)"] = time.monotonic() - t0
        me.settle(timeout_s=settle_s)
        me.changed_pixels()
        me.update = me.update_id()
        return me

    @property
    def view(self) -> Any:
        return self.page.locator(self.sel).first

    def _keys(self) -> list[str]:
        """The page globals holding this view's latest-batch time and kept pixels."""
        tag = re.sub(r"[^a-z]", "", self.sel)
        return [f"__gvChanged{tag}", f"__gvThumb{tag}"]

    def update_id(self) -> int:
        return int(self.view.get_attribute("data-graspviz-update") or -1)

    def report(self) -> dict:
        return json.loads(self.view.get_attribute("data-graspviz-scene") or "{}")

    def settle(self, after: int = -1, timeout_s: float | None = None,
               quiet_ms: float | None = None) -> dict:
        """Wait until the view rendered a batch newer than ``after`` and the kernel's
        latest, Python compared the view's tree with the current Scene, no action is busy,
        and no batch came for ``quiet_ms``. Returns Python's comparison."""
        return self._settle_and_read(after, timeout_s, quiet_ms, pixels=False)["report"]

    def _settle_and_read(self, after: int, timeout_s: float | None = None,
                         quiet_ms: float | None = None, slider: Any = None,
                         pixels: bool = True) -> dict:
        """:data:`_CHECK` in one call; raises ``TimeoutError`` with the view's state if the
        page does not settle. ``pixels``: also diff the canvas (and keep its copy)."""
        timeout_s = self.settle_timeout_s if timeout_s is None else timeout_s
        opts = {"after": after, "quiet": self.quiet_ms if quiet_ms is None else quiet_ms,
                "timeoutMs": timeout_s * 1000, "slider": slider, "readoutMs": 30,
                "pixels": pixels}
        t0 = time.monotonic()
        out = self.page.evaluate(_CHECK, [self.sel, self._keys(), opts])
        out["wall"] = time.monotonic() - t0
        if out.get("timeout"):
            state = self.view.evaluate("e => [e.graspvizTicks, e.graspvizState]")
            self.page.wait_for_timeout(500)
            state2 = self.view.evaluate("e => [e.graspvizTicks, e.graspvizState]")
            raise TimeoutError(f"the page did not settle (after batch {out['since']}): view "
                               f"shows batch {self.update_id()}, report {self.report()}, busy "
                               f"{self.page.locator('.graspviz-busy').count()}, frames "
                               f"(ticks, [needs_render, pending, applied, lost]) {state} "
                               f"then {state2}")
        return out

    def changed_pixels(self, reset: bool = True) -> int:
        """Pixels of the view that changed (summed RGB difference above 12) since the last
        call."""
        return int(self.page.evaluate(_DIFF, [self.sel, self._keys()[1], reset]))

    def wait_for_batch(self, before: int, max_ms: float) -> bool:
        """Wait until the view shows a batch newer than ``before`` (True), at most
        ``max_ms`` (then False if none came)."""
        return bool(self.page.evaluate(_BATCH_OR_TIMEOUT, [self.sel, before, max_ms]))

    # -- the three checks -----------------------------------------------------------------
    def check(self, what: str, scene_changes: bool = False, min_changed: int = 1) -> dict:
        """Settle, then check errors, the scene tree and the canvas after action ``what``.

        ``scene_changes``: the action changes the scene, so a new batch must come (and is
        waited for). Whenever a new batch came, the canvas must have changed by at least
        ``min_changed`` pixels.
        """
        out = self._settle_and_read(self.update if scene_changes else -1)
        return self._judge(what, out, min_changed)

    def _judge(self, what: str, out: dict, min_changed: int) -> dict:
        """The three checks on one :data:`_CHECK` result."""
        self.actions += 1
        # in the page: settle, page checks, pixel diff; the rest of the call's wall time is
        # the round trip (Playwright's, waiting for the page's main thread)
        in_page = [ms / 1000 for ms in out["ms"]]
        split = zip(("settle", "page checks", "pixel diff", "round trip"),
                    [*in_page, max(0.0, out["wall"] - sum(in_page))], strict=True)
        for name, dt in split:
            self.phases[name] = self.phases.get(name, 0.0) + dt
        report = out["report"]
        assert not out["error"], f"after {what}: error box: {out['error']}"
        assert not out["traceback"], f"after {what}: a traceback on the page"
        assert not self.page_errors, f"after {what}: page errors {self.page_errors}"
        assert report.get("matches"), (
            f"after {what}: the viewer's tree differs from the Scene: stale "
            f"{report.get('stale')[:8]}, missing {report.get('missing')[:8]}, "
            f"error {report.get('error')!r}")
        update, changed = out["update"], out["changed"]
        self.last_changed = changed if update != self.update else 0
        if update != self.update:  # a new batch: the canvas or the status lines changed
            assert changed >= min_changed or out.get("statusChanged"), (
                f"after {what}: the scene changed (batch {self.update} -> {update}) but the "
                f"canvas did not ({changed} pixels); commands "
                f"{self.view.evaluate('e => (e.graspvizBatchLog || []).slice(-12)')}")
        self.log.append(f"{what}: batch {self.update}->{update}, {changed} px, "
                        f"{report.get('n_objects')} objects")
        self.update = update
        return report

    def phase_summary(self) -> str:
        """Where the checks' time went: seconds per phase of :meth:`check`, summed."""
        return ", ".join(f"{k} {v:.1f} s" for k, v in self.phases.items())

    def screenshot(self, path: str) -> None:
        """The view as a PNG (to look at)."""
        self.view.screenshot(path=path)

    def layout(self, prefixes: list[str], index: int = 0) -> dict:
        """The layout (:data:`_LAYOUT`) of the ``index``-th view matching :attr:`sel`: the
        screen box of the scene paths ``prefixes`` (as ``/preshape/hand``), the labels' and
        status lines' boxes."""
        out = self.page.evaluate(_LAYOUT, [self.sel, index, list(prefixes)])
        assert out is not None, "the view has no viewer (not in test mode?)"
        return out

    def assert_framed(self, prefixes: list[str], what: str, min_share: float = 0.25,
                      index: int = 0) -> dict:
        """The subject (what is drawn under ``prefixes`` in the ``index``-th view) covers at
        least ``min_share`` of the view, and no label or status line lies over its screen
        box."""
        out = self.layout(prefixes, index)
        box = out["subject"]
        assert box is not None, f"{what}: nothing drawn under {prefixes}: {out['paths']}"
        view = {"x0": 0, "y0": 0, "x1": out["width"], "y1": out["height"]}
        share = overlap(box, view) / (out["width"] * out["height"])
        out["share"] = share
        assert share >= min_share, (
            f"{what}: the subject {prefixes} covers {share:.0%} of the view, under "
            f"{min_share:.0%} (its box {_rect(box)} in {out['width']}x{out['height']})")
        over = [(r["text"], overlap(r, box)) for r in out["labels"] + out["status"]]
        over = [(t, a) for t, a in over if a > 0]
        assert not over, f"{what}: labels over the subject {_rect(box)}: {over}"
        return out

    # -- controls -------------------------------------------------------------------------
    def slider(self, label: str) -> Any:
        """The ``.widget-slider`` whose description is exactly ``label``."""
        exact = re.compile(rf"^\s*{re.escape(label)}\s*$")
        return self.page.locator(SLIDER).filter(
            has=self.page.locator(".widget-label", has_text=exact)).first

    def slider_labels(self, within: str = "") -> list[str]:
        """Descriptions of every enabled slider on the page (optionally under a selector)."""
        return self.page.evaluate("""([within]) => {
          const root = within ? document.querySelector(within) : document;
          return Array.from(root.querySelectorAll('.widget-slider'))
            .filter(s => !s.classList.contains('mod-disabled')
                         && !s.querySelector('.noUi-target[disabled]'))
            .map(s => s.querySelector('.widget-label').textContent.trim()); }""", [within])

    def _readout_element(self, label: str) -> Any:
        """The readout element of the slider described exactly ``label`` (the ``nth`` if
        several panels have one), found in one call (an element handle)."""
        found = self.page.evaluate_handle(_FIND_READOUT, [label, self.nth, False])
        element = found.as_element()
        assert element is not None, f"no slider {label!r} on the page"
        return element

    def readout(self, label: str) -> str:
        """A slider's readout text (ipywidgets writes minus signs as U+2212)."""
        text = self.page.evaluate(_READOUT_TEXT, [label, self.nth])
        assert text is not None, f"no slider {label!r} on the page"
        return text.replace("\u2212", "-")

    def type_value(self, label: str, value: str, readout: Any = None) -> None:
        """Type ``value`` into a slider's readout, as a student does, and press Enter
        (``readout``: the readout element, if already found)."""
        box = readout if readout is not None else self._readout_element(label)
        # one edit of the readout's text (as typing over its selected text does), not a
        # key event per character: each waits for a page whose software renderer is busy
        box.fill(value)
        box.press("Enter")

    def drive_slider(self, label: str, min_changed: int = 1, back: bool = True) -> None:
        """Move slider ``label`` to its right end, its left end, then back (typed into its
        readout; without ``back`` the slider stays at its left end).

        Each move that changes the readout must bring a new batch (and pass the checks);
        the canvas must change on at least one of the moves (``min_changed`` pixels: a
        single move may be hidden, e.g. a thumb tip behind the palm). The slider is found
        once; after each move one call waits for the page and runs the checks."""
        t0 = time.monotonic()
        handle = self.page.evaluate_handle(_FIND_READOUT, [label, self.nth, True]).as_element()
        assert handle is not None, f"no slider {label!r} on the page"
        moves, start = [], ""
        for key in ("End", "Home", None) if back else ("End", "Home"):
            if key is None:
                readout = handle.evaluate_handle("h => h.__gvReadout").as_element()
                self.type_value(label, start.replace("\u2212", "-"), readout)
            else:
                handle.press(key)  # focuses the handle, then the key
            what = f"{label} -> {dict(End='right end', Home='left end').get(key, 'back')}"
            self.phases["slider moves"] = self.phases.get("slider moves", 0.0) + (
                time.monotonic() - t0)
            out = self._settle_and_read(self.update, slider=handle)
            self._judge(what, out, min_changed=0)
            t0 = time.monotonic()
            if key == "End":
                start = out["start"]
            if out["moved"]:
                moves.append(self.last_changed)
        if moves:
            assert max(moves) >= min_changed, (
                f"{label}: the scene changed but the canvas did not, on any move: {moves} px")

    def save_html(self, name: str) -> str:
        """Type ``name`` into the toolbar's file box and press Save HTML: under Voila the
        browser receives the page as a download named ``name`` (nothing is written on the
        server); wait for it and its "sent ... to your browser" message, and return the
        downloaded page's text."""
        self.page.fill(".graspviz-save-name input", name)
        with self.page.expect_download(timeout=30_000) as info:
            self.button("Save HTML").click()
        download = info.value
        assert download.suggested_filename == name, download.suggested_filename
        self.page.wait_for_selector("text=to your browser", timeout=20_000)
        return Path(download.path()).read_text(encoding="utf-8")

    def wait_for_items(self, items: list[str], timeout_s: float = 60.0,
                       stable_s: float = 0.0) -> dict:
        """Poll the reported scene until its items are ``items`` (the kernel may still be
        working through queued changes) and the report has not changed for ``stable_s``
        seconds (queued changes can pass through ``items`` on their way); the last report,
        whatever it holds."""
        deadline = time.monotonic() + timeout_s
        report = self.report()
        seen, since = json.dumps(report, sort_keys=True), time.monotonic()
        while time.monotonic() < deadline:
            if (sorted(report.get("items", [])) == sorted(items)
                    and time.monotonic() - since >= stable_s):
                break
            self.page.wait_for_timeout(200)
            report = self.report()
            now = json.dumps(report, sort_keys=True)
            if now != seen:
                seen, since = now, time.monotonic()
        return report

    def select(self, description: str, option: str) -> None:
        """Choose ``option`` in the dropdown described ``description``."""
        self.dropdown(description).select_option(option)

    def dropdown(self, description: str) -> Any:
        exact = re.compile(rf"^\s*{re.escape(description)}\s*$")
        return self.page.locator(".widget-dropdown").filter(
            has=self.page.locator(".widget-label", has_text=exact)).locator("select").first

    def options(self, description: str) -> list[str]:
        return self.dropdown(description).evaluate(
            "s => Array.from(s.options).map(o => o.textContent.replace(/\\u00a0/g, ' '))")

    def button(self, text: str) -> Any:
        return self.page.locator("button.jupyter-button", has_text=re.compile(
            rf"^\s*{re.escape(text)}\s*$")).first

    def press(self, button: str, what: str | None = None) -> str:
        """Press an App button, wait until it is no longer busy, check; the status text."""
        self.button(button).scroll_into_view_if_needed()
        before = self.update_id()
        self.button(button).click()
        self.page.wait_for_function("() => !document.querySelector('.graspviz-busy')",
                                    timeout=60_000)
        # a batch may follow the end of busy: until it is shown, or at most 300 ms
        came = self.wait_for_batch(before, 300)
        self.check(what or button, scene_changes=came)
        done = self.page.locator(".graspviz-done")
        return done.last.inner_text() if done.count() else ""

    def stage_text(self) -> str:
        """The App's "Stages" list as shown."""
        return self.page.locator(".widget-html", has_text="Stages").last.inner_text()


_LATENCY_PROBES = """el => {
  el.graspvizKeepFrames = false;  // no pixel read-back in the timed frames
  if (!window.__gvKeys) {
    window.__gvKeys = [];
    document.addEventListener('keydown', () => window.__gvKeys.push(performance.now()), true);
  }
  if (!el.__gvFrames) {
    el.__gvFrames = [];
    new MutationObserver(() => el.__gvFrames.push(performance.now()))
      .observe(el, {attributes: true, attributeFilter: ['data-graspviz-update']});
  }
}"""


def slider_latency(st: Student, label: str, moves: int = 15, pause_s: float = 0.35,
                   timeout_ms: float = 10_000) -> list[float]:
    """Arrow key on slider ``label`` -> the frame of ``st.view`` with the resulting batch,
    ``moves`` times, Right and Left alternately from a third of the range (ms, both ends
    timed in the page with ``performance.now()``). Every press must bring a frame within
    ``timeout_ms`` (a press taken for a stale echo brings none). ``pause_s`` between moves:
    software rendering (SwiftShader) holds the page's main thread for a while after a frame
    of a whole hand, and the next key must not wait for that. The timed frames keep no
    copy of their pixels (``graspvizKeepFrames``); the checks' baseline (batch, pixels) is
    left at the end state."""
    handle = st.slider(label).locator(".noUi-handle")
    handle.scroll_into_view_if_needed()
    low = float(handle.get_attribute("aria-valuemin"))
    high = float(handle.get_attribute("aria-valuemax"))
    # from a third of the range: at an end a synergy may clip every joint (nothing moves)
    st.type_value(label, f"{low + (high - low) / 3:.3f}")
    st.settle()
    view = st.view.element_handle()
    view.evaluate(_LATENCY_PROBES)
    handle.focus()
    out = []
    for k in range(moves):
        n = view.evaluate("el => el.__gvFrames.length")
        st.page.keyboard.press("ArrowRight" if k % 2 == 0 else "ArrowLeft")
        st.page.wait_for_function("([el, n]) => el.__gvFrames.length > n", arg=[view, n],
                                  timeout=timeout_ms)
        pressed, shown = view.evaluate(
            f"el => [window.__gvKeys[window.__gvKeys.length - 1], el.__gvFrames[{n}]]")
        out.append(float(shown - pressed))
        st.page.wait_for_timeout(pause_s * 1000)
    st.settle()
    st.changed_pixels()
    st.update = st.update_id()
    return out


#: The first render's wait on a shared machine, for the lessons that run heavy cells
#: before their explorer (07, 08).
PATIENT_LOAD_MS = 600_000


def open_patient(browser: Any, url: str, load_timeout_ms: float = PATIENT_LOAD_MS) -> Student:
    """:meth:`Student.open` with a longer wait for the first render (a shared machine)."""
    return Student.open(browser, url, load_timeout_ms=load_timeout_ms, settle_s=120)


def done_seconds(status: str) -> float:
    """The seconds a "done in X s" status reports."""
    m = re.search(r"done in ([0-9.]+) s", status)
    assert m, status
    return float(m.group(1))


def answer_exercise(page: Any, answers: list[tuple[str | tuple[str, ...], str]],
                    solution_text: str, timeout_ms: float = 30_000) -> list[str]:
    """Answer the exercise in the page's panel slot (the one visible ``.graspviz-exercise``)
    as a student does: for each ``(answer, expected words)`` type the number in its box (a
    tuple: one per box, in order), or choose it in its menu, press Check and wait for the
    words in the slot; then check that ``solution_text`` shows only after Show solution.
    Returns the slot's text after each answer."""
    slot = page.locator(".graspviz-lesson-panel .graspviz-exercise:visible")
    assert slot.count() == 1, f"{slot.count()} exercise slots visible"
    slot.scroll_into_view_if_needed()
    messages = []
    for answer, expect in answers:
        menu = slot.locator("select")
        if menu.count():
            menu.first.select_option(answer)
        else:
            values = (answer,) if isinstance(answer, str) else answer
            for box, value in zip(slot.locator("input").all(), values, strict=False):
                box.fill(value)
                box.press("Enter")
        slot.locator("button", has_text="Check").click()
        slot.locator(f"text={expect}").first.wait_for(timeout=timeout_ms)
        messages.append(slot.inner_text())
    assert solution_text not in slot.inner_text()  # hidden until asked for
    slot.locator("button", has_text="Show solution").click()
    slot.locator(f"text={solution_text}").first.wait_for(timeout=timeout_ms)
    slot.locator("button", has_text="Hide solution").click()
    return messages


def boxes_once_drawn(page, *locators, timeout_ms: int = 10_000):
    """The bounding boxes of ``locators`` read at one moment when all are drawn.

    A widget redrawn between ``wait_for`` and ``bounding_box`` has no box for that
    instant (``None``); the boxes are read again until all are there."""
    for _ in range(timeout_ms // 50):
        boxes = [loc.bounding_box() if loc.count() else None for loc in locators]
        if all(box is not None for box in boxes):
            return boxes
        page.wait_for_timeout(50)
    raise AssertionError(f"not all drawn within {timeout_ms} ms: {locators}")


def overlap(a: dict, b: dict) -> float:
    """The area (px²) where rectangles ``a`` and ``b`` (``x0, y0, x1, y1``) overlap."""
    w = min(a["x1"], b["x1"]) - max(a["x0"], b["x0"])
    h = min(a["y1"], b["y1"]) - max(a["y0"], b["y0"])
    return max(w, 0.0) * max(h, 0.0)


def _rect(r: dict) -> str:
    return f"({r['x0']:.0f}, {r['y0']:.0f})-({r['x1']:.0f}, {r['y1']:.0f})"

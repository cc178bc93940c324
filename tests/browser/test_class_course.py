"""The class server opened to a room (issue 20): hostile-client probes and the whole course.

One ``graspviz class`` server serving the whole course (a warm tour kernel, a cap of
:data:`CAP` kernels, short grace and idle times) answers, in order:

* HTTP probes as a client with no login sends them: the URLs it answers with 200 are
  exactly :data:`SERVED`; everything else (template files, ``/voila/files/``, Jupyter's
  own pages, path traversal, a symbolic link, a notebook outside the course) is 403 or 404
  from our template, with no outside link; the kernel REST endpoints refuse writes;
* a websocket client that drives Save HTML as the page would (the widgets' comm messages,
  in the page's websocket protocol; a client offering no subprotocol is refused): the
  kernel sends the page back as a download and no file appears on the server; code sent
  in an ``execute_request`` is dropped;
* a student in Chromium who opens the course index, the tour, follows every lesson link
  and comes back by the lesson's link to the tour: every page draws, no request leaves the
  machine and no request fails;
* a storm of 50 parallel page loads and 30 reloads: kernels stay at or under the cap (the
  rest get the "class is full" page, 503), memory stays bounded, and afterwards the server
  serves a real page again.
"""

from __future__ import annotations

import json
import os
import queue
import re
import threading
import time
import urllib.error
import urllib.request
import uuid
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
from harness import REPO, VIEWER, _descendants, class_fixture, wait_until
from harness import page_kernel_id as page_kernel
from test_class_offline import guarded_page

from graspviz import classroom

# serial: a memory cap under a storm, and no file changing in the served folder
pytestmark = [pytest.mark.browser, pytest.mark.serial]

CAP = 14  # kernels: the nine warm ones (one per notebook) and room for the walk
GRACE = 30  # s: a kernel no page connected to (a loaded 2-core machine needs it)
CULL_IDLE = 5  # s: a closed page's kernel
LESSONS = classroom.lessons()
TOUR = "voila/render/00_tour.ipynb"
#: Every URL pattern the server answers with 200 (from Voila's handler table as
#: ClassVoila changes it; the probes below check the ones marked in the tests).
SERVED = [
    "/ and /voila/tree[/<folder>] (the course index)",
    "/voila/render/<lesson>.ipynb (each lesson of notebooks/)",
    "/voila/static/<file> (Voila's scripts and styles)",
    "/voila/templates/<template>/static/<file> (template assets: our Font Awesome copy)",
    "/voila/labextensions/<file> (the widget front ends: ipywidgets, anywidget)",
    "/voila/api/themes/<file> (JupyterLab theme styles)",
    "/api/kernels/<id> (GET: one kernel's model) and its /channels websocket",
    "/voila/query/<id> (Voila's pre-heated kernel request-info websocket)",
]


course = class_fixture(None, pool=1, cull_idle=CULL_IDLE, refill_delay=0, max_kernels=CAP,
                       connect_grace=GRACE, lesson_pool=1)


def get(url: str, timeout: float = 120.0, method: str = "GET",
        data: bytes | None = None) -> tuple[int, str, str]:
    """(status, final URL, body) of one request, redirects followed."""
    req = urllib.request.Request(url, data=data, method=method)
    try:
        with urllib.request.urlopen(req, timeout=timeout) as r:
            return r.status, r.url, r.read().decode(errors="replace")
    except urllib.error.HTTPError as exc:
        return exc.code, exc.url, exc.read().decode(errors="replace")


def files_under(*roots: Path) -> dict[str, float]:
    """Every file (and link) under ``roots`` with its modification time."""
    out = {}
    for root in roots:
        for dirpath, _dirs, names in os.walk(root):
            for n in names:
                p = os.path.join(dirpath, n)
                out[p] = os.lstat(p).st_mtime
    return out


# -- HTTP probes ------------------------------------------------------------------------------
def test_only_the_course_is_served(course):
    base = course.url
    nb = REPO / "notebooks"
    planted = [nb / "probe_secret.svg", nb / "probe_sub" / "secret.png", nb / "probe_link.ipynb"]
    status, _, index = get(base)
    assert status == 200 and "https://" not in index
    links = re.findall(r'href="/voila/render/([^"]+)"', index)
    assert links == LESSONS  # the index lists every lesson, and only the lessons
    (nb / "probe_sub").mkdir(exist_ok=True)
    planted[0].write_text("<svg xmlns='http://www.w3.org/2000/svg'/>")
    planted[1].write_bytes(b"\x89PNG secret")
    planted[2].symlink_to(REPO / "tests" / "browser" / "viewer_demo.ipynb")
    try:
        for ok in ("voila/static/voila.js",
                   f"voila/templates/{classroom.TEMPLATE_NAME}/static/fontawesome/css/"
                   "all.min.css"):
            assert get(base + ok)[0] == 200, ok
        refused = [
            f"voila/templates/{classroom.TEMPLATE_NAME}/index.html.j2",
            f"voila/templates/{classroom.TEMPLATE_NAME}/conf.json",
            f"voila/templates/{classroom.TEMPLATE_NAME}/static/../conf.json",
            f"voila/templates/{classroom.TEMPLATE_NAME}/static/%2e%2e/conf.json",
            "voila/templates/lab/index.html.j2", "voila/templates/x",
            "voila/files/00_tour.ipynb", "voila/files/probe_secret.svg",
            "voila/files/probe_sub/secret.png", "voila/files/../README.md",
            "voila/render/../README.md", "voila/render/%2e%2e/README.md",
            "voila/render/..%2f..%2fREADME.md", "voila/render/%2e%2e%2fpyproject.toml",
            "voila/render/probe_link.ipynb", "voila/render/probe_secret.svg",
            "voila/render/../tests/browser/viewer_demo.ipynb",
            "voila/render/%2e%2e/tests/browser/viewer_demo.ipynb",
            "voila/tree/..", "voila/api/contents", "voila/api/contents/00_tour.ipynb",
            "tree", "lab", "api/contents", "api/contents/00_tour.ipynb", "api/kernels",
            "api/sessions", "api/terminals", "files/00_tour.ipynb", "notebooks/00_tour.ipynb",
            "login", "nope",
        ]
        answers = {}
        for path in refused:
            status, final, body = get(base + path, timeout=30)
            answers[path] = status
            assert status in (403, 404, 405), (path, status, final)
            assert "https://" not in body and "cdn" not in body.lower(), (path, body[:500])
            assert "secret" not in body.replace("probe_secret", "")
        print("refused:", answers)
    finally:
        planted[2].unlink()
        planted[0].unlink()
        planted[1].unlink()
        (nb / "probe_sub").rmdir()


def _kernel_of(page_html: str) -> str:
    config = re.search(r'<script id="jupyter-config-data"[^>]*>(.*?)</script>', page_html,
                       re.S)
    return json.loads(config.group(1))["kernelId"]


def test_kernel_rest_endpoints_refuse_writes(course):
    status, _, page = get(course.url + TOUR)
    assert status == 200
    kernel = _kernel_of(page)
    assert course.kernel_exists(kernel)
    for method, path in [("DELETE", f"api/kernels/{kernel}"),
                         ("POST", f"api/kernels/{kernel}/restart"),
                         ("POST", f"api/kernels/{kernel}/interrupt"),
                         ("POST", "api/kernels"), ("POST", f"voila/api/shutdown/{kernel}")]:
        status, _, body = get(course.url + path, method=method, data=b"{}", timeout=30)
        assert status in (403, 404, 405), (method, path, status)
        assert "https://" not in body
    assert course.kernel_exists(kernel)


# -- the websocket: Save HTML as a hostile client sends it -----------------------------------
class Channels:
    """A raw Jupyter kernel websocket, spoken as the page speaks it (Jupyter's
    ``v1.kernel.websocket.jupyter.org`` protocol: binary frames, little-endian offsets)."""

    PROTOCOL = "v1.kernel.websocket.jupyter.org"

    def __init__(self, url: str, kernel: str, protocol: str | None = PROTOCOL) -> None:
        import websocket

        ws_url = url.replace("http://", "ws://") + f"api/kernels/{kernel}/channels"
        self.ws = websocket.create_connection(
            ws_url, timeout=None, subprotocols=[protocol] if protocol else None)
        self.v1 = protocol is not None
        self.session = uuid.uuid4().hex
        # one reader thread with blocking reads: a read timeout inside a large frame (the
        # 0.9 MB download) would lose its bytes
        self.inbox: queue.Queue = queue.Queue()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        import websocket

        while True:
            try:
                opcode, data = self.ws.recv_data()
            except (websocket.WebSocketException, OSError):
                return
            if opcode == websocket.ABNF.OPCODE_BINARY and self.v1:
                n = int.from_bytes(data[:8], "little")
                offsets = [int.from_bytes(data[8 + 8 * i:16 + 8 * i], "little")
                           for i in range(n)]
                parts = [data[offsets[i]:offsets[i + 1]] for i in range(n - 1)]
                header, parent, metadata, content = (json.loads(x) for x in parts[1:5])
                self.inbox.put(({"channel": parts[0].decode(), "header": header,
                                 "msg_type": header["msg_type"], "parent_header": parent,
                                 "metadata": metadata, "content": content}, parts[5:]))
            elif opcode == websocket.ABNF.OPCODE_TEXT:
                self.inbox.put((json.loads(data), []))

    def send(self, msg_type: str, content: dict, channel: str = "shell") -> str:
        import websocket

        msg_id = uuid.uuid4().hex
        header = {"msg_id": msg_id, "msg_type": msg_type, "session": self.session,
                  "username": "student", "version": "5.4", "date": ""}
        if not self.v1:
            self.ws.send(json.dumps({"header": header, "parent_header": {}, "metadata": {},
                                     "content": content, "channel": channel}))
            return msg_id
        parts = [channel.encode()] + [json.dumps(x).encode()
                                      for x in (header, {}, {}, content)]
        offsets = [8 * (len(parts) + 2)]
        for part in parts:
            offsets.append(offsets[-1] + len(part))
        frame = b"".join([(len(parts) + 1).to_bytes(8, "little"),
                          *(o.to_bytes(8, "little") for o in offsets), *parts])
        self.ws.send(frame, opcode=websocket.ABNF.OPCODE_BINARY)
        return msg_id

    def receive(self, timeout: float) -> tuple[dict, list[bytes]] | None:
        try:
            return self.inbox.get(timeout=timeout)
        except queue.Empty:
            return None

    def messages(self, seconds: float):
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            got = self.receive(max(0.1, deadline - time.monotonic()))
            if got is not None:
                yield got


def test_save_html_through_the_websocket_writes_no_file(course):
    status, _, page = get(course.url + TOUR)
    assert status == 200
    watched = (REPO / "notebooks", REPO / "tests", Path.home())
    before = files_under(REPO / "notebooks", REPO / "tests")
    top = set(os.listdir(REPO)) | set(os.listdir(Path.home()))
    import websocket

    kernel = _kernel_of(page)
    with pytest.raises(websocket.WebSocketBadStatusException) as legacy:
        Channels(course.url, kernel, protocol=None)  # Jupyter's legacy protocol: refused
    assert legacy.value.status_code == 400
    ch = Channels(course.url, kernel)
    try:
        ch.send("comm_info_request", {"target_name": "jupyter.widget"})
        comms = {}
        for msg, _ in ch.messages(10):
            if msg["msg_type"] == "comm_info_reply":
                comms = msg["content"]["comms"]
                break
        assert comms, "no widget comm listed"
        for comm in comms:  # the widgets' states, as the page asks for them
            ch.send("comm_msg", {"comm_id": comm, "data": {"method": "request_state"}})
        states = {}
        for msg, _ in ch.messages(15):
            data = msg.get("content", {}).get("data", {})
            if msg["msg_type"] == "comm_msg" and data.get("method") == "update":
                states[msg["content"]["comm_id"]] = data["state"]
            if len(states) >= len(comms):
                break
        save = [c for c, s in states.items() if s.get("_model_name") == "ButtonModel"
                and s.get("description") == "Save HTML"]
        name = [c for c, s in states.items() if "graspviz-save-name" in s.get("_dom_classes", [])]
        assert save and name, "the tour's Save HTML widgets were not found"
        # code sent to the kernel is dropped by the server (no reply, no file)
        ch.send("execute_request", {"code": "open('/tmp/graspviz_probe_pwned', 'w')",
                                    "silent": False, "store_history": False,
                                    "user_expressions": {}, "allow_stdin": False})
        downloads, seen = [], []
        names = ["probe_one.html", "../probe_up.html", "x\u202elmth.exe.html", "con.html",
                 "/tmp/probe_abs.html"]
        for typed in names:
            ch.send("comm_msg", {"comm_id": name[0], "data": {
                "method": "update", "state": {"value": typed}, "buffer_paths": []}})
            ch.send("comm_msg", {"comm_id": save[0], "data": {
                "method": "custom", "content": {"event": "click"}}})
            for msg, buffers in ch.messages(20):
                content = msg.get("content", {})
                seen.append((msg["msg_type"], str(content)[:300], len(buffers)))
                if msg["msg_type"] == "execute_reply":
                    pytest.fail(f"the kernel ran code sent over the websocket: {content}")
                data = content.get("data", {})
                if (msg["msg_type"] == "comm_msg" and data.get("method") == "custom"
                        and data.get("content", {}).get("type") == "download"):
                    downloads.append((data["content"]["name"], buffers))
                    break
        # the valid names came back as downloads holding the page; the others were refused
        sent = [n for n, _ in downloads]
        assert sent == ["probe_one.html", "con.html"], (sent, [x for x in seen if x[0] != "status"])
        for _, buffers in downloads:
            assert b"<html" in buffers[0][:3000].lower() and len(buffers[0]) > 10_000
    finally:
        ch.ws.close()
    time.sleep(1)
    after = files_under(REPO / "notebooks", REPO / "tests")
    assert after == before, set(after) ^ set(before)
    assert set(os.listdir(REPO)) | set(os.listdir(Path.home())) == top, watched
    assert not Path("/tmp/graspviz_probe_pwned").exists()
    assert not Path("/tmp/probe_abs.html").exists()


# -- the course in a browser -----------------------------------------------------------------
def test_a_student_follows_the_whole_course(course, browser):
    page, outside = guarded_page(browser)
    failed: list[str] = []
    page.on("response", lambda r: failed.append(f"{r.status} {r.url}")
            if r.status >= 400 else None)
    t0 = time.monotonic()
    page.goto(course.url, timeout=60_000)
    page.click("a[href$='/voila/render/00_tour.ipynb']")
    page.wait_for_selector(f"{VIEWER}[data-graspviz-first-render]", timeout=120_000)
    hrefs = page.eval_on_selector_all(
        "a[href$='.ipynb']", "els => [...new Set(els.map(e => e.getAttribute('href')))]")
    lessons = [h for h in hrefs if h != "00_tour.ipynb"]
    assert lessons == LESSONS[1:], hrefs  # the tour links every lesson, in order
    drawn = {}
    for href in lessons:
        page.click(f"a[href='{href}'] >> nth=0")
        page.wait_for_url(re.compile(rf"/voila/render/{re.escape(href)}$"), timeout=60_000,
                          wait_until="commit")
        page.wait_for_selector(f"{VIEWER}[data-graspviz-first-render]", timeout=150_000)
        # served from the lesson's own warm pool
        assert f"Using pre-heated kernel: {page_kernel(page)} for {href}" in course.log_text()
        drawn[href] = round(time.monotonic() - t0, 1)
        back = page.locator("a[href='00_tour.ipynb']")
        assert back.count() >= 1, f"{href} has no link back to the tour"
        back.last.click()
        page.wait_for_url(re.compile(r"/voila/render/00_tour\.ipynb$"), timeout=60_000,
                          wait_until="commit")
        page.wait_for_selector("a[href='01_meet_the_hands.ipynb']", timeout=120_000)
    page.wait_for_timeout(1000)
    print(f"course walk: lessons drawn at {drawn} s; {time.monotonic() - t0:.0f} s in all")
    assert outside == [], outside
    assert failed == [], failed
    assert "the class is full" not in course.log_text()
    page.close()


# -- the storm -------------------------------------------------------------------------------
def _memory_bytes(pids: list[int]) -> int:
    total = 0
    for pid in pids:
        try:
            with open(f"/proc/{pid}/statm") as f:
                total += int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
        except OSError:
            pass
    return total


def test_a_storm_of_page_loads_stays_under_the_cap(course):
    wait_until(lambda: len(course.kernel_pids()) <= course.warm, GRACE + CULL_IDLE + 40,
               "the walk's kernels were not culled")
    samples: list[tuple[int, int]] = []
    stop = threading.Event()

    def sample():
        while not stop.is_set():
            kernels = course.kernel_pids()
            pids = [course.proc.pid] + _descendants(course.proc.pid)
            samples.append((len(kernels), _memory_bytes(pids)))
            time.sleep(0.2)

    sampler = threading.Thread(target=sample, daemon=True)
    sampler.start()
    t0 = time.monotonic()
    try:
        with ThreadPoolExecutor(50) as pool:
            first = list(pool.map(lambda _: get(course.url + TOUR, timeout=150), range(50)))
        with ThreadPoolExecutor(10) as pool:  # 30 reloads, ten students at a time
            reloads = list(pool.map(lambda _: get(course.url + TOUR, timeout=150),
                                    range(30)))
    finally:
        stop.set()
        sampler.join()
    took = time.monotonic() - t0
    answers = [s for s, _, _ in first + reloads]
    full = [b for s, _, b in first + reloads if s == 503]
    peak_kernels = max(k for k, _ in samples)
    peak_gb = max(m for _, m in samples) / 1e9
    print(f"storm: 50 parallel loads + 30 reloads in {took:.0f} s: "
          f"{answers.count(200)} pages, {answers.count(503)} 'class is full'; "
          f"kernels at most {peak_kernels} (cap {CAP}); server + kernels memory at most "
          f"{peak_gb:.2f} GB (RSS)")
    assert set(answers) <= {200, 503}, answers
    assert peak_kernels <= CAP and full and answers.count(200) >= 1
    assert all("The class is full: ask your teacher" in b and "https://" not in b
               for b in full)
    assert peak_gb < (CAP + 1) * 0.6, peak_gb  # at most ~0.6 GB a kernel, + the server
    # the unconnected kernels end after the grace; then a real page again, from the pool
    wait_until(lambda: len(course.kernel_pids()) <= course.warm, GRACE + 40,
               "the storm's kernels did not end after the connect grace")
    status, _, page = get(course.url + TOUR)
    assert status == 200 and "jupyter-config-data" in page
    assert "Meet the hands" in page and "application/vnd.jupyter.widget-view+json" in page
    assert course.kernel_exists(_kernel_of(page))

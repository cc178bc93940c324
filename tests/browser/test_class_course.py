"""The class server opened to a room (issue 20): hostile-client probes and the whole course.

What is proven where (each notebook runs once per CI run: no page here runs a lesson):

* **Each lesson on a course server** (the lessons' own browser tests,
  ``test_lessonNN_browser.py`` and ``test_tour_browser.py``): their fixtures are
  ``graspviz class`` serving the whole course (``conftest.py``'s ``course_server``), and
  each drives its lesson at ``voila/render/NN_name.ipynb`` of that server: that address
  serves a working lesson whose cells all ran.
* **The links between the lessons** (this module, :func:`test_a_student_follows_the_whole_course`):
  one ``graspviz class`` server (the same command, built the same way) serving a copy of
  the course in a temporary folder: the tour as it is, and each lesson as its Markdown
  cells only (:func:`markdown_only`: its name, text and links, no code cell), so that no
  lesson runs here and the probes' planted files disturb no other test. It keeps a warm
  tour kernel for each of the :data:`TOUR_PAGES` tour pages opened and no warm lesson. A
  student in Chromium opens the course index, then the tour (warm), and ctrl-clicks every
  lesson link of the tour, each opening a tab: each tab's address is exactly
  ``course.url + "voila/render/" + lesson``, every lesson in order (the address the
  lesson's own test drives on the session's course server), and the server renders each
  lesson once. (A Playwright route cannot record these: it does not see the first request
  of a tab a ctrl-click opens.) In each tab, as Voila renders the lesson's Markdown, the
  browser resolves the lesson's link back to the tour to the tour's own address
  (:func:`test_every_lesson_links_back_to_the_tour` checks the same links statically
  from the real notebooks, without a server), and the last lesson's link is clicked for
  real: the tour opens again from its warm pool, draws, its Font Awesome icons come from
  this server, and a Step press comes back from its kernel. No request leaves the machine
  and none fails.
* **What a client with no login can reach** (this module, on the same server): the URLs
  it answers with 200 are exactly :data:`SERVED`; everything else (template files,
  ``/voila/files/``, Jupyter's own pages, path traversal, a symbolic link, a notebook
  outside the course) is 403 or 404 from our template, with no outside link; the kernel
  REST endpoints refuse writes (on the kernel of the student's tour page,
  :func:`student`, which the next probe drives too and the walk starts from);
* **Save HTML over the websocket** (the widgets' comm messages, in the page's websocket
  protocol; a client offering no subprotocol is refused): the kernel sends the page back
  as a download; no file of the (unique, uuid) names asked for appears under the repo,
  the served folder, the server's working folder or the temp folder; code sent in an
  ``execute_request`` is dropped. The names are unique, so other tests writing files
  meanwhile cannot disturb the check: nothing here is ``serial``.

A second server, :data:`LIGHT_PAGE` with a cap of :data:`STORM_CAP` kernels, takes a
storm of twice the cap in parallel page loads and the cap's number of reloads: kernels
reach the cap and never pass it (the rest get the "class is full" page, 503), memory
stays bounded, and after the connect grace the server serves a real page again. The cap
counts kernels whatever notebook they run, so the storm's page is a light one.
"""

from __future__ import annotations

import json
import os
import queue
import re
import shutil
import tempfile
import threading
import time
import urllib.error
import urllib.request
import uuid
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any
from urllib.parse import urljoin

import nbformat
import pytest
from harness import (
    REPO,
    VIEWER,
    ClassServerProcess,
    _descendants,
    class_fixture,
    serving,
    wait_until,
)
from harness import page_kernel_id as page_kernel
from test_class_offline import ICONS, LIGHT_PAGE, button, guarded_page

from graspviz import classroom

pytestmark = pytest.mark.browser

#: Tour pages the module opens: the student's (:func:`student`: the probes drive its
#: kernel, the walk starts on it) and the walk's last (back from a lesson). The tour's
#: warm pool holds that many, and is not refilled (the longest refill delay): every tour
#: page is served warm and no tour runs for nobody.
TOUR_PAGES = 2
#: kernels: the warm tours, and a kernel for each lesson page the walk opens (each of
#: them runs no code: they are not all culled yet when the next opens)
CAP = TOUR_PAGES + len(classroom.lessons()) - 1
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


def copy_of_the_course() -> Path:
    """A temporary folder laid out as the repository around the course: ``notebooks/``
    (the tour, and each lesson as its Markdown cells only, :func:`markdown_only`: the
    walk's tabs run no lesson), ``README.md``, ``pyproject.toml`` and
    ``tests/browser/viewer_demo.ipynb`` (copies: what the path-traversal probes aim at
    exists beside the served folder, as in the repository). Returns the folder."""
    top = Path(tempfile.mkdtemp(prefix="graspviz-course-"))
    (top / "notebooks").mkdir()
    shutil.copy2(classroom.LESSONS_DIR / LESSONS[0], top / "notebooks" / LESSONS[0])
    for lesson in LESSONS[1:]:
        nbformat.write(markdown_only(lesson), top / "notebooks" / lesson)
    for rel in ("README.md", "pyproject.toml", "tests/browser/viewer_demo.ipynb"):
        (top / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(REPO / rel, top / rel)
    return top


def markdown_only(lesson: str) -> nbformat.NotebookNode:
    """``lesson``'s notebook with its Markdown cells only (its text and links, as written;
    no code cell): what the copy of the course serves under the lesson's name."""
    nb = nbformat.read(classroom.LESSONS_DIR / lesson, as_version=4)
    nb.cells = [c for c in nb.cells if c.cell_type == "markdown"]
    return nb


@pytest.fixture(scope="module")
def course():
    """``graspviz class`` serving a copy of the whole course (:func:`copy_of_the_course`):
    :data:`TOUR_PAGES` warm tours (never refilled), no warm lesson, a cap of :data:`CAP`
    kernels; its ``top`` is the copy's folder, removed at the end."""
    top = copy_of_the_course()
    try:
        running = ClassServerProcess(None, pool=TOUR_PAGES, cull_idle=CULL_IDLE,
                                     refill_delay=classroom.REFILL_RANGE[1],
                                     max_kernels=CAP, connect_grace=GRACE, lesson_pool=0,
                                     root=top / "notebooks").start()
        running.top = top
        with serving(running, "the course (a copy)"):
            running.wait_pool()
            yield running
    finally:
        shutil.rmtree(top, ignore_errors=True)


def get(url: str, timeout: float = 120.0, method: str = "GET",
        data: bytes | None = None) -> tuple[int, str, str]:
    """(status, final URL, body) of one request, redirects followed."""
    req = urllib.request.Request(url, data=data, method=method)
    try:
        with urllib.request.urlopen(req, timeout=timeout) as r:
            return r.status, r.url, r.read().decode(errors="replace")
    except urllib.error.HTTPError as exc:
        return exc.code, exc.url, exc.read().decode(errors="replace")


def files_named(names: set[str], *roots: Path) -> set[str]:
    """Every file (or link) under ``roots`` whose name is one of ``names`` (``.git``
    folders skipped)."""
    out = set()
    for root in roots:
        for dirpath, dirs, files in os.walk(root):
            dirs[:] = [d for d in dirs if d != ".git"]
            out |= {os.path.join(dirpath, n) for n in files if n in names}
    return out


# -- HTTP probes ------------------------------------------------------------------------------
def test_only_the_course_is_served(course):
    base = course.url
    nb = course.root  # the copy's notebooks/: the planted files disturb no other test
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


@dataclass
class TourTab:
    """The student's first page: the course index, then the tour by its link (guarded:
    requests off the machine are aborted and listed in ``outside``); ``failed`` lists
    the responses >= 400 of the page and the tabs it opens, ``loaded`` every request."""

    page: Any
    outside: list[str]
    failed: list[str]
    loaded: list[str]
    kernel: str
    seconds: float  # the index, then the tour drawn (s)


@pytest.fixture(scope="module")
def student(course, browser) -> TourTab:
    """The student's tour page, which the probes and the walk share (a tour page runs the
    tour: one page, one run). Its kernel is one of the tour's warm ones. Downloads are
    refused (the Save HTML probe's downloads reach the page too: none is saved)."""
    page, outside = guarded_page(browser, accept_downloads=False)
    context = page.context  # its tabs share the guard (a route on the context)
    failed: list[str] = []
    loaded: list[str] = []
    context.on("response", lambda r: failed.append(f"{r.status} {r.url}")
               if r.status >= 400 else None)
    context.on("request", lambda r: loaded.append(r.url))
    t0 = time.monotonic()
    page.goto(course.url, timeout=60_000)
    page.click("a[href$='/voila/render/00_tour.ipynb']")
    page.wait_for_selector(f"{VIEWER}[data-graspviz-first-render]", timeout=120_000)
    yield TourTab(page, outside, failed, loaded, page_kernel(page), time.monotonic() - t0)
    context.close()


@pytest.fixture(scope="module")
def tour_page(course, student) -> tuple[str, str]:
    """The student's tour page as the probes use it: its HTML and its kernel's id. The
    kernel is the tour's warm one (its widgets existed before the page connected)."""
    kernel = student.kernel
    assert f"Using pre-heated kernel: {kernel} for 00_tour.ipynb" in course.log_text()
    return student.page.content(), kernel


def test_kernel_rest_endpoints_refuse_writes(course, tour_page):
    _, kernel = tour_page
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


def test_save_html_through_the_websocket_writes_no_file(course, tour_page):
    import websocket

    token = uuid.uuid4().hex[:12]  # names no other test writes: parallel runs cannot disturb
    names = [f"probe_{token}.html", f"../probe_up_{token}.html",
             f"x{token}\u202elmth.exe.html", "con.html", f"/tmp/probe_abs_{token}.html"]
    pwned = f"/tmp/graspviz_probe_pwned_{token}"
    bases = {os.path.basename(n) for n in names} | {os.path.basename(pwned)}
    # where a write could land: the repo, the served folder and the copy around it, the
    # server's (and its kernels') working folder, the temp folder, the home folder's top
    roots = [REPO, course.top, course.root, course.notebook.parent,
             Path(tempfile.gettempdir())]
    before = files_named(bases, *roots)
    assert before <= {p for p in before if p.endswith("con.html")}, before
    home_before = set(os.listdir(Path.home())) & bases
    _, kernel = tour_page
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
        ch.send("execute_request", {"code": f"open({pwned!r}, 'w')",
                                    "silent": False, "store_history": False,
                                    "user_expressions": {}, "allow_stdin": False})
        downloads, refusals, seen = [], [], []
        for typed in names:
            ch.send("comm_msg", {"comm_id": name[0], "data": {
                "method": "update", "state": {"value": typed}, "buffer_paths": []}})
            click = ch.send("comm_msg", {"comm_id": save[0], "data": {
                "method": "custom", "content": {"event": "click"}}})
            # the kernel has handled the click once it reports idle for it: a download
            # came, or the panel's error area said why the name was refused
            for msg, buffers in ch.messages(60):
                content = msg.get("content", {})
                seen.append((msg["msg_type"], str(content)[:300], len(buffers)))
                if msg["msg_type"] == "execute_reply":
                    pytest.fail(f"the kernel ran code sent over the websocket: {content}")
                data = content.get("data", {})
                if (msg["msg_type"] == "comm_msg" and data.get("method") == "custom"
                        and data.get("content", {}).get("type") == "download"):
                    downloads.append((data["content"]["name"], buffers))
                if (msg["msg_type"] == "comm_msg" and data.get("method") == "update"
                        and "file name" in str(data.get("state", {}).get("value", ""))):
                    refusals.append(typed)
                if (msg["msg_type"] == "status" and content.get("execution_state") == "idle"
                        and msg["parent_header"].get("msg_id") == click):
                    break
            else:
                pytest.fail(f"the kernel did not finish the click for {typed!r}: {seen[-5:]}")
        # the valid names came back as downloads holding the page; the others were refused
        sent = [n for n, _ in downloads]
        assert sent == [names[0], "con.html"], (sent, [x for x in seen if x[0] != "status"])
        assert refusals == [n for n in names if n not in sent], (refusals, seen)
        for _, buffers in downloads:
            assert b"<html" in buffers[0][:3000].lower() and len(buffers[0]) > 10_000
    finally:
        ch.ws.close()
    # every click was handled (idle) before this point: a write would be on disk already
    after = files_named(bases, *roots)
    assert after == before, after - before
    assert set(os.listdir(Path.home())) & bases == home_before
    assert not Path(pwned).exists()


# -- the course in a browser -----------------------------------------------------------------
def test_every_lesson_links_back_to_the_tour():
    """Statically, from the notebooks: each lesson's Markdown, rendered to HTML by
    nbconvert (as Voila renders it), holds a link whose target, resolved against the
    lesson's address on a course server, is the tour's address."""
    from nbconvert.filters.markdown import markdown2html

    base = "http://127.0.0.1:8866/"
    for lesson in LESSONS[1:]:
        html = markdown2html("\n\n".join(c.source for c in markdown_only(lesson).cells))
        hrefs = re.findall(r'<a\s[^>]*href="([^"]+)"', html)
        targets = {urljoin(base + "voila/render/" + lesson, h) for h in hrefs}
        assert base + TOUR in targets, (lesson, hrefs)


def test_a_student_follows_the_whole_course(course, student):
    """The walk: the tour's links, the lessons' links back, one real click back to the
    tour. In the copy of the course each lesson is its Markdown cells only
    (:func:`markdown_only`): Voila serves and renders it as the lesson (its name, its text
    and links) on a kernel of its own, but runs no lesson code. (A route cannot stand in
    for the lesson's page: Playwright does not see the first request of a tab a ctrl-click
    opens.) The student opens each lesson's tab, finds its link back, and closes it."""
    page, outside, failed, loaded = student.page, student.outside, student.failed, student.loaded
    context = page.context
    tour_url = page.url
    assert tour_url == course.url + TOUR
    # the tour comes from its warm pool, in the course's folder mode (the pools are keyed
    # by the lessons' names, as Voila names them)
    first = student.kernel
    assert f"Using pre-heated kernel: {first} for 00_tour.ipynb" in course.log_text()
    t0 = time.monotonic() - student.seconds
    hrefs = page.eval_on_selector_all(
        "a[href$='.ipynb']", "els => [...new Set(els.map(e => e.getAttribute('href')))]")
    lessons = [h for h in hrefs if h != "00_tour.ipynb"]
    assert lessons == LESSONS[1:], hrefs  # the tour links every lesson, in order
    mark = len(course.log_text())
    t_links = time.monotonic()
    tabs, opened_at = [], []
    for href in lessons:
        with context.expect_page() as opened:  # the student's click opens a tab
            page.click(f"a[href='{href}'] >> nth=0", modifiers=["Control"])
        tab = opened.value
        tabs.append(tab)
        # the lesson's text as Voila renders it on the server (before any script runs)
        back = tab.locator("a[href='00_tour.ipynb']")
        back.last.wait_for(state="attached", timeout=120_000)
        # the link's target as the browser resolves it: the tour the student came from
        assert back.last.evaluate("a => a.href") == tour_url, href
        opened_at.append(tab.url)
        if href != lessons[-1]:  # read: the next tab (the last one leads back)
            tab.close(run_before_unload=True)
    # each click opened exactly the address the lesson's own test drives, in order, and
    # the server rendered each lesson once (it logs every notebook it renders)
    assert opened_at == [course.url + "voila/render/" + h for h in lessons], opened_at
    rendered = re.findall(r"Notebook (\S+\.ipynb) is not trusted", course.log_text()[mark:])
    assert sorted(rendered) == lessons, rendered
    tab = tabs[-1]
    t_back = time.monotonic()
    tab.locator("a[href='00_tour.ipynb']").last.click()  # back by the last lesson's link
    tab.wait_for_url(tour_url, timeout=60_000, wait_until="commit")
    tab.wait_for_selector(f"{VIEWER}[data-graspviz-first-render]", timeout=150_000)
    again = page_kernel(tab)
    assert again != first  # a page of its own, from the warm pool too
    assert f"Using pre-heated kernel: {again} for 00_tour.ipynb" in course.log_text()
    # the class page works offline: Font Awesome from this server, loaded and drawn ...
    icons = tab.evaluate(ICONS)
    assert len(icons) >= 4, icons
    for icon in icons:
        assert icon["family"].startswith("Font Awesome") and icon["loaded"], icon
        assert icon["glyph"] not in ("none", "normal", '""') and icon["width"] > 4, icon
    # ... and a button press reaches the kernel and comes back (Step runs the first stage)
    button(tab, "Reset").click()
    button(tab, "Step").click()
    tab.wait_for_selector("text=/step: .*: done in/", timeout=60_000)
    tab.wait_for_load_state("networkidle")  # what the last page loads is in the lists
    print(f"course walk: the tour drawn in {t_links - t0:.1f} s, {len(lessons)} lesson tabs "
          f"read in {t_back - t_links:.1f} s, back to the tour and Step in "
          f"{time.monotonic() - t_back:.1f} s")
    local_css = f"voila/templates/{classroom.TEMPLATE_NAME}/static/fontawesome/css/"
    assert any(local_css in u for u in loaded) and any(".woff2" in u for u in loaded)
    assert outside == [], outside
    assert failed == [], failed
    assert "the class is full" not in course.log_text()


# -- the storm -------------------------------------------------------------------------------
#: The storm's server: the cap is a count of kernels whatever notebook they run, so its page
#: is ``light_page.ipynb`` (one widget: a kernel costs its start only, not a lesson's run),
#: one warm kernel, room for STORM_CAP kernels, and a connect grace that holds them through
#: the storm (its pages never open their websocket).
STORM_CAP = 4  # kernels: the warm one and three more
STORM_GRACE = 10  # s: an unconnected kernel lives this long after the first tick sees it
STORM_LOADS, STORM_RELOADS = 2 * STORM_CAP, STORM_CAP  # the smallest storms past the cap

storm_server = class_fixture(LIGHT_PAGE, pool=1, cull_idle=STORM_GRACE, refill_delay=0,
                             max_kernels=STORM_CAP, connect_grace=STORM_GRACE)


def _memory_bytes(pids: list[int]) -> int:
    total = 0
    for pid in pids:
        try:
            with open(f"/proc/{pid}/statm") as f:
                total += int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
        except OSError:
            pass
    return total


def test_a_storm_of_page_loads_stays_under_the_cap(storm_server):
    """Twice the cap in parallel page loads, then the cap's number of reloads two at a
    time: the kernels reach the cap and never pass it (sampled in /proc every 0.2 s), every
    other load gets the "class is full" page (503, one refusal in the server's log each),
    memory stays bounded; after the grace the storm's kernels end and a real page is served
    from the refilled warm pool. Counts, not timings: safe on a loaded machine."""
    server = storm_server
    samples: list[tuple[int, int]] = []
    stop = threading.Event()

    def sample():
        while not stop.is_set():
            kernels = server.kernel_pids()
            pids = [server.proc.pid] + _descendants(server.proc.pid)
            samples.append((len(kernels), _memory_bytes(pids)))
            time.sleep(0.2)

    url = server.url
    sampler = threading.Thread(target=sample, daemon=True)
    sampler.start()
    t0 = time.monotonic()
    try:
        with ThreadPoolExecutor(STORM_LOADS) as pool:
            first = list(pool.map(lambda _: get(url, timeout=150), range(STORM_LOADS)))
        with ThreadPoolExecutor(2) as pool:  # reloads, two students at a time
            reloads = list(pool.map(lambda _: get(url, timeout=150), range(STORM_RELOADS)))
        # the cap is held: kernels at the cap for a while (the sampler sees them)
        wait_until(lambda: any(k == STORM_CAP for k, _ in samples), 30,
                   "the kernels never reached the cap")
    finally:
        stop.set()
        sampler.join()
    took = time.monotonic() - t0
    answers = [s for s, _, _ in first + reloads]
    full = [b for s, _, b in first + reloads if s == 503]
    peak_kernels = max(k for k, _ in samples)
    peak_gb = max(m for _, m in samples) / 1e9
    refusals = len(re.findall(r"the class is full \(\d+ kernels, the cap\)", server.log_text()))
    print(f"storm: {STORM_LOADS} parallel loads + {STORM_RELOADS} reloads in {took:.0f} s: "
          f"{answers.count(200)} pages, {answers.count(503)} 'class is full' "
          f"({refusals} refusals logged); kernels at most {peak_kernels} (cap {STORM_CAP}); "
          f"server + kernels memory at most {peak_gb:.2f} GB (RSS)")
    assert set(answers) <= {200, 503}, answers
    assert peak_kernels == STORM_CAP, samples  # the cap was hit and never passed
    # more loads than the cap: some were refused, each by the cap (the log's count)
    assert full and answers.count(200) >= 1 and refusals >= len(full), (answers, refusals)
    assert all("The class is full: ask your teacher" in b and "https://" not in b
               for b in full)
    assert peak_gb < (STORM_CAP + 1) * 0.6, peak_gb  # at most ~0.6 GB a kernel + the server
    # the unconnected kernels end after the grace; then a real page again, from the pool
    storm = {_kernel_of(b) for s, _, b in first + reloads if s == 200}
    wait_until(lambda: not storm & set(server.kernel_pids())
               and len(server.kernel_pids()) == server.warm, 3 * STORM_GRACE + 30,
               "the storm's kernels did not end after the connect grace")
    status, _, page = get(url)
    assert status == 200 and "jupyter-config-data" in page
    assert "application/vnd.jupyter.widget-view+json" in page
    assert server.kernel_exists(_kernel_of(page))
    assert f"Using pre-heated kernel: {_kernel_of(page)}" in server.log_text()

"""The hub on this machine, end to end (issue 27): ``graspviz hub`` with its default, the
shared-password authenticator, on 127.0.0.1, three students, headless Chromium.

One test, in the order a class goes: the hub starts on loopback; nobody gets in without
the class password (a wrong one, none, one character short, the wrong case), any name
gets in with it and is no admin, and a student cannot read another's account; three
students log in over HTTP (the hub's login form) and their servers start; each lands on the tour
(``default_url``) and opens lesson 01 as a Voila app, whose 3-D view draws with no request
leaving 127.0.0.1; one student's slider moves that student's view only; a student cannot
open another's server (403); once the pages close, the idle culler stops every server
and their kernels and processes are gone; the hub stops cleanly.
"""

from __future__ import annotations

import os
import time
from urllib.parse import urlsplit

import pytest
from hubharness import HubProcess, alive, descendants, listening

from graspviz import hub

CHROMIUM = "/usr/bin/chromium"
USERS = ["ada", "ben", "cleo"]
LESSON = "01_meet_the_hands.ipynb"
CULL_S = 10  # the culler's idle timeout in this test (seconds)
PASSWORD = "a class password"

pytestmark = pytest.mark.browser
if not os.path.exists(CHROMIUM):
    if os.environ.get("GRASPVIZ_REQUIRE_BROWSER") == "1":
        raise RuntimeError(f"GRASPVIZ_REQUIRE_BROWSER=1 but {CHROMIUM} is missing")
    pytestmark = [pytest.mark.browser, pytest.mark.skip(reason=f"{CHROMIUM} not found")]


def _local_only(page, outside: list[str]) -> None:
    """Abort and list every request of ``page`` to anywhere but this machine."""
    def route(r):
        host = urlsplit(r.request.url).hostname
        if r.request.url.startswith(("data:", "blob:")) or host in ("127.0.0.1", "localhost"):
            r.continue_()
        else:
            outside.append(r.request.url)
            r.abort()
    page.route("**/*", route)


def _open_lesson(context, url: str, outside: list[str]):
    """A page of ``context`` starting to load ``url``; returns at once (a student's server
    starts the lesson's kernel before it answers, so the three pages load together)."""
    page = context.new_page()
    page.errors = []
    page.on("pageerror", lambda e: page.errors.append(str(e)))
    _local_only(page, outside)
    page.evaluate("url => { window.location.href = url; }", url + "?graspviz-test=1")
    return page


def test_hub_three_students_then_culled_then_stopped(tmp_path):
    from harness import launch_chromium
    from playwright.sync_api import sync_playwright
    from student import Student

    t0 = time.monotonic()
    h = HubProcess(tmp_path, cull_servers=CULL_S, auth="shared-password",
                   password=PASSWORD).start()
    outside: list[str] = []
    phases: dict[str, float] = {"hub started": time.monotonic() - t0}
    try:
        state = h.built.state
        # the secrets are in this run's state folder, private, not in the course
        assert oct(state.stat().st_mode & 0o777) == "0o700"
        for secret in ("proxy_token", "jupyterhub_cookie_secret"):
            assert oct((state / secret).stat().st_mode & 0o777) == "0o600", secret
        assert not list(hub.LESSONS_DIR.glob("*secret*")) and not list(
            hub.LESSONS_DIR.glob("*.sqlite"))
        assert urlsplit(h.url).hostname == "127.0.0.1"
        # the class password lets in any name and nobody without it
        for name, password in [("ada", "wrong password"), ("ada", ""),
                               ("ben", PASSWORD[:-1]), ("ben", PASSWORD.upper())]:
            with pytest.raises(PermissionError):
                h.login(name, password)
        for name in ("ada", "ben"):
            h.login(name, PASSWORD)
            me = h.api(name, "GET", "/user")
            assert me.status_code == 200 and me.json()["name"] == name
            assert me.json()["admin"] is False
        assert h.api("ada", "GET", "/users/ben").status_code in (403, 404)
        phases["logins checked"] = time.monotonic() - t0

        with sync_playwright() as p:
            browser = launch_chromium(p)  # before the servers start: they idle meanwhile
            h.spawn_all(USERS)  # three students log in over HTTP at once, servers start
            h.wait_ready(USERS, timeout=90)
            phases["servers ready"] = time.monotonic() - t0
            # the proxy (the hub's address) and its API, the hub's API, the servers: all on
            # loopback only
            sockets = listening([h.proc.pid, *descendants(h.proc.pid)])
            assert len(sockets) >= 3 + len(USERS), sockets
            assert {ip for ip, _ in sockets} == {"127.0.0.1"}, sockets
            assert {int(h.built.env[f"GRASPVIZ_HUB_{k}PORT"]) for k in ("", "API_",
                    "PROXY_API_")} <= {port for _, port in sockets}
            contexts = {}
            for name in USERS:  # each student's browser holds that student's login only
                ctx = browser.new_context(viewport={"width": 1150, "height": 900})
                ctx.add_cookies([{"name": c.name, "value": c.value, "domain": "127.0.0.1",
                                  "path": c.path or "/"} for c in h.sessions[name].cookies])
                contexts[name] = ctx
            pages = {n: _open_lesson(contexts[n], f"{h.url}/user/{n}/voila/render/{LESSON}",
                                     outside) for n in USERS}
            # one server process per student, each its own; each lands on the tour
            owners = h.server_pids()
            assert sorted(owners) == sorted(USERS) and len(h.servers()) == len(USERS), owners
            for name in USERS:
                assert urlsplit(h.landing(name)).path == f"/user/{name}{hub.DEFAULT_URL}"

            students = {}
            for name, page in pages.items():  # the 3-D view of each draws
                page.wait_for_selector(".graspviz-viewer[data-graspviz-scene]",
                                       timeout=120_000)
                st = Student(page)
                st.page_errors = page.errors
                st.settle(timeout_s=60)
                report = st.report()
                # lesson 01's App: the hand, the object and the palm frame of its table
                assert report["matches"] and report["items"] == [
                    "hand", "object", "palm_frame/label", "palm_frame/x", "palm_frame/y",
                    "palm_frame/z"], report
                assert page.url.startswith(f"{h.url}/user/{name}/voila/render/{LESSON}")
                st.changed_pixels()
                st.update = st.update_id()
                students[name] = st
                phases[f"{name} drawn"] = time.monotonic() - t0

            phases["views drawn"] = time.monotonic() - t0
            # ada's slider moves ada's view, not ben's nor cleo's
            ada = students["ada"]
            label = next(s for s in ada.slider_labels() if s.endswith("(m)"))
            handle = ada.slider(label).locator(".noUi-handle")
            high = float(handle.get_attribute("aria-valuemax"))
            before = {n: students[n].readout(label) for n in USERS}
            ada.type_value(label, f"{high:.3f}")
            ada.check(f"ada's {label}", scene_changes=True)
            assert ada.readout(label) != before["ada"]
            assert ada.last_changed > 0
            for name in ("ben", "cleo"):
                other = students[name]
                other.settle(timeout_s=30)
                assert other.readout(label) == before[name], name
                assert other.update_id() == other.update, f"{name}'s view got a new batch"
                assert other.changed_pixels() == 0, f"{name}'s view changed"

            # ben cannot open ada's server: the hub refuses (403), no kernel starts
            kernels = len(descendants(owners["ada"]))
            intruder = contexts["ben"].new_page()
            response = intruder.goto(f"{h.url}/user/ada/voila/render/{LESSON}")
            assert response.status == 403, response.status
            assert len(descendants(owners["ada"])) == kernels
            assert outside == [], f"requests off the machine: {outside[:5]}"
            for ctx in contexts.values():
                ctx.close()
            browser.close()

        phases["pages closed"] = time.monotonic() - t0
        # the pages are closed: the culler stops every server, kernels and all
        procs = {pid: cmd for spid in h.servers() for pid, cmd in
                 [(spid, "server"), *descendants(spid).items()]}
        assert sum("ipykernel" in c for c in procs.values()) >= len(USERS), procs
        deadline = time.monotonic() + 3 * CULL_S + 30
        while any(h.server(n) for n in USERS) and time.monotonic() < deadline:
            time.sleep(0.5)
        assert not [n for n in USERS if h.server(n)], "the culler left servers running"
        assert all(f"Culling server {n} " in h.log_text() for n in USERS)
        deadline = time.monotonic() + 15
        while any(alive(p) for p in procs) and time.monotonic() < deadline:
            time.sleep(0.2)
        assert not [p for p in procs if alive(p)], "processes of culled servers are left"
        assert h.servers() == {}
        phases["servers culled"] = time.monotonic() - t0
    finally:
        status = h.stop()
    assert status == 0, h.log_text()[-2000:]
    assert h.left == {}, f"the hub left processes running: {h.left}"
    phases["hub stopped"] = time.monotonic() - t0
    print("hub test (s since start):", {k: round(v, 1) for k, v in phases.items()})

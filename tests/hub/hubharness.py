"""A graspviz hub on 127.0.0.1 for tests and ``benchmarks/bench_hub.py``.

:class:`HubProcess` starts ``jupyterhub -f deploy/jupyterhub/jupyterhub_config.py`` through
:func:`graspviz.hub.build` (the dummy authenticator, free ports, a state folder under the
test's temporary folder), logs users in over HTTP (the hub's login form, as a browser
does), starts their servers through the hub's REST API, and stops everything by PID.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import time
from pathlib import Path
from urllib.parse import urljoin

import requests
from harness import _descendants, free_port  # tests/browser is on sys.path (conftest)

from graspviz import hub

REPO = Path(__file__).resolve().parent.parent.parent


def descendants(pid: int) -> dict[int, str]:
    """PID -> command line of every descendant of ``pid`` (the browser harness's /proc
    walk)."""
    out: dict[int, str] = {}
    for child in _descendants(pid):
        try:
            with open(f"/proc/{child}/cmdline", "rb") as f:
                out[child] = f.read().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            out[child] = "?"
    return out


def alive(pid: int) -> bool:
    """Whether process ``pid`` runs (a zombie does not)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def rss_bytes(pid: int) -> int:
    """Resident memory of process ``pid`` (bytes; 0 if it is gone)."""
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return 0


def listening(pids: list[int]) -> list[tuple[str, int]]:
    """``(address, port)`` of every TCP socket in LISTEN state that processes ``pids`` hold
    (/proc/net/tcp and tcp6, sockets matched to the processes by inode)."""
    inodes: set[str] = set()
    for pid in pids:
        try:
            for fd in os.listdir(f"/proc/{pid}/fd"):
                target = os.readlink(f"/proc/{pid}/fd/{fd}")
                if target.startswith("socket:["):
                    inodes.add(target[8:-1])
        except OSError:
            continue
    out = []
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        with open(table) as f:
            for line in list(f)[1:]:
                fields = line.split()
                if fields[3] != "0A" or fields[9] not in inodes:  # 0A: LISTEN
                    continue
                hex_ip, hex_port = fields[1].split(":")
                raw = bytes.fromhex(hex_ip)
                if len(raw) == 4:
                    ip = socket.inet_ntop(socket.AF_INET, raw[::-1])
                else:  # four little-endian 32-bit words
                    words = b"".join(raw[i:i + 4][::-1] for i in range(0, 16, 4))
                    ip = socket.inet_ntop(socket.AF_INET6, words)
                out.append((ip, int(hex_port, 16)))
    return out


class HubProcess:
    """``graspviz hub`` on 127.0.0.1 and free ports (the dummy authenticator by default)."""

    def __init__(self, state_parent: Path, cull_servers: int = hub.CULL_SERVERS,
                 cull_idle: int = 600, auth: str = "dummy",
                 password: str | None = None) -> None:
        port = free_port()
        self.built = hub.build(port=port, auth=auth, password=password,
                               cull_servers=cull_servers,
                               cull_idle=cull_idle, state_parent=state_parent,
                               api_port=free_port(), proxy_api_port=free_port())
        self.url = self.built.url.rstrip("/")
        self.password = password  # the class password (shared-password), else None
        self.log = self.built.state / "hub.log"
        self.proc: subprocess.Popen | None = None
        self.sessions: dict[str, requests.Session] = {}

    def start(self, timeout: float = 60.0) -> HubProcess:
        """Start the hub; return once its login page answers (``timeout`` s)."""
        env = dict(self.built.env)
        path = os.pathsep.join(p for p in (str(REPO), env.get("PYTHONPATH", "")) if p)
        env["PYTHONPATH"] = path  # the servers and kernels import this checkout's graspviz
        with open(self.log, "wb") as log:
            self.proc = subprocess.Popen(self.built.argv, env=env, stdout=log,
                                         stderr=subprocess.STDOUT, cwd=self.built.state,
                                         start_new_session=True)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"the hub exited ({self.proc.returncode}):\n"
                                   f"{self.log_text()[-3000:]}")
            try:
                if requests.get(self.url + "/hub/login", timeout=2).status_code == 200:
                    return self
            except requests.RequestException:
                pass
            time.sleep(0.2)
        self.stop()
        raise TimeoutError(f"the hub did not answer in {timeout} s:\n{self.log_text()[-3000:]}")

    def log_text(self) -> str:
        return self.log.read_text(errors="replace") if self.log.exists() else ""

    def login(self, name: str, password: str | None = None) -> requests.Session:
        """Log ``name`` in through the hub's login form (HTTP), as a browser does, with
        ``password`` (default: the class password, or any for the dummy authenticator)."""
        if password is None:
            password = self.password if self.password is not None else "any"
        s = requests.Session()
        r = s.get(self.url + "/hub/login", timeout=10)
        r.raise_for_status()
        r = s.post(self.url + "/hub/login", timeout=30, allow_redirects=False,
                   data={"username": name, "password": password,
                         "_xsrf": s.cookies.get("_xsrf", path="/hub/")})
        if r.status_code != 302 or "jupyterhub-hub-login" not in s.cookies:
            raise PermissionError(f"login of {name!r}: HTTP {r.status_code}")
        self.sessions[name] = s
        return s

    def api(self, name: str, method: str, path: str, **kw) -> requests.Response:
        """A hub REST API request as user ``name`` (their login cookie)."""
        s = self.sessions[name]
        headers = {"X-XSRFToken": s.cookies.get("_xsrf", path="/hub/") or ""}
        return s.request(method, self.url + "/hub/api" + path, headers=headers, timeout=30,
                         **kw)

    def spawn(self, name: str) -> None:
        """Ask the hub to start ``name``'s server (returns at once)."""
        r = self.api(name, "POST", f"/users/{name}/server")
        if r.status_code not in (201, 202, 400):  # 400: already running
            raise AssertionError(f"spawn of {name!r}: HTTP {r.status_code} {r.text[:300]}")

    def spawn_all(self, names: list[str]) -> None:
        """Log in and start the servers of ``names`` at once (one thread each: the hub's
        spawn request answers only when the server is up, or after 10 s)."""
        from concurrent.futures import ThreadPoolExecutor

        def one(name: str) -> None:
            self.login(name)
            self.spawn(name)

        with ThreadPoolExecutor(len(names)) as pool:
            list(pool.map(one, names))

    def server(self, name: str) -> dict | None:
        """``name``'s default server as the hub's API reports it (None: not running)."""
        r = self.api(name, "GET", f"/users/{name}")
        r.raise_for_status()
        return r.json()["servers"].get("")

    def wait_ready(self, names: list[str], timeout: float = 60.0) -> None:
        """Wait until every user of ``names`` has a ready server."""
        deadline = time.monotonic() + timeout
        waiting = list(names)
        while waiting:
            models = {n: self.server(n) for n in waiting}
            waiting = [n for n in waiting if not (models[n] or {}).get("ready")]
            if waiting and time.monotonic() > deadline:
                raise TimeoutError(f"servers of {waiting} not ready in {timeout} s: "
                                   f"{models}")
            if waiting:
                time.sleep(0.25)

    def landing(self, name: str) -> str:
        """Where ``/user/<name>/`` sends a logged-in student (the redirect, not followed:
        opening it would start a kernel)."""
        url = f"{self.url}/user/{name}/"
        s = self.sessions[name]
        for _ in range(10):
            r = s.get(url, allow_redirects=False, timeout=30)
            loc = r.headers.get("location")
            if r.status_code not in (301, 302, 303, 307) or not loc:
                raise AssertionError(f"/user/{name}/ answered {r.status_code}, no redirect")
            url = urljoin(url, loc)
            if "/voila/" in url or "/hub/" not in url and "/oauth" not in url:
                return url
        raise AssertionError(f"/user/{name}/: too many redirects")

    def servers(self) -> dict[int, str]:
        """PID -> command line of the students' single-user servers running now."""
        if self.proc is None:
            return {}
        return {p: c for p, c in descendants(self.proc.pid).items()
                if "jupyterhub.singleuser" in c}

    def server_pids(self) -> dict[str, int]:
        """User name -> PID of that user's single-user server (its ``JUPYTERHUB_USER``)."""
        out: dict[str, int] = {}
        for pid in self.servers():
            try:
                with open(f"/proc/{pid}/environ", "rb") as f:
                    env = dict(v.split(b"=", 1) for v in f.read().split(b"\0") if b"=" in v)
            except OSError:
                continue
            out[env.get(b"JUPYTERHUB_USER", b"?").decode()] = pid
        return out

    def stop(self, timeout: float = 60.0) -> int | None:
        """Stop the hub (SIGTERM: it stops the servers and the proxy), then anything it
        left, by PID. Returns the hub's exit status (None if it had to be killed)."""
        if self.proc is None:
            return None
        pids = descendants(self.proc.pid)
        status: int | None = None
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
        try:
            status = self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        deadline = time.monotonic() + 10  # a server's kernels may still be shutting down
        while any(alive(p) for p in pids) and time.monotonic() < deadline:
            time.sleep(0.1)
        self.left = {p: c for p, c in pids.items() if alive(p)}
        for pid in self.left:
            try:
                os.kill(pid, signal.SIGKILL)
            except OSError:
                pass
        self.proc = None
        return status

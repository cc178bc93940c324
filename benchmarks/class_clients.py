"""Students whose browsers run on their own machines, for ``bench_class.py --one-browser``.

A student's page asks the class server for the same things whatever the browser does with
them: the page (Voila hands it a warm kernel), the scripts and styles it links and loads
(recorded once from a real Chromium page: :func:`record_static_paths`), then, over the
kernel's websocket (Jupyter's ``v1.kernel.websocket.jupyter.org`` protocol, serialised
with Jupyter Server's own functions), what ipywidgets' manager and graspviz's viewer ask:
``kernel_info_request``, the ``jupyter.widget.control`` comm's ``request_states``, and the
viewer's ``ready`` (meshcat's script and the whole scene come back). :func:`student` does
exactly that without drawing anything, so N - 1 of them load the server as N - 1 students
would while one real browser on this machine is timed: what a student sees when the others'
browsers are not on the server's cores.
"""

from __future__ import annotations

import asyncio
import json
import re
import time
import uuid
from datetime import datetime, timezone

from jupyter_server.services.kernels.connection.base import (
    deserialize_msg_from_ws_v1,
    serialize_msg_to_ws_v1,
)
from tornado.httpclient import AsyncHTTPClient, HTTPRequest
from tornado.websocket import websocket_connect

PROTOCOL = "v1.kernel.websocket.jupyter.org"
CONTROL_VERSION = "1.0.0"  # ipywidgets 8's control comm protocol
PARALLEL_FETCHES = 6  # a browser's connections per host
CONFIG = re.compile(r'<script id="jupyter-config-data" type="application/json">(.*?)</script>',
                    re.S)


def record_static_paths(page_requests: list[tuple[str, str]], base_url: str,
                        kernel_id: str) -> list[str]:
    """The GET paths (with queries) a real page fetched after the page itself, from
    ``(method, url)`` pairs; kernel-specific URLs left out."""
    out = []
    for method, url in page_requests:
        if method != "GET" or not url.startswith(base_url) or url == base_url:
            continue
        path = url[len(base_url):]
        if kernel_id in path or path.startswith("api/"):
            continue
        out.append(path)
    return list(dict.fromkeys(out))


def _message(msg_type: str, content: dict, session: str, metadata: dict | None = None) -> bytes:
    header = {"msg_id": uuid.uuid4().hex, "msg_type": msg_type, "session": session,
              "username": "student", "version": "5.3",
              "date": datetime.now(timezone.utc).isoformat()}
    parts = [json.dumps(x).encode() for x in (header, {}, metadata or {}, content)]
    return serialize_msg_to_ws_v1(parts, "shell")


async def student(base_url: str, static_paths: list[str], timeout_s: float = 300.0) -> dict:
    """Load one student's page without a browser; returns ``{"ready_s", "kernel_id",
    "bytes"}``: seconds from the page request until the viewer's scene arrived."""
    t0 = time.monotonic()
    http = AsyncHTTPClient(max_clients=PARALLEL_FETCHES)
    page = await http.fetch(base_url, request_timeout=timeout_s)
    kernel_id = json.loads(CONFIG.search(page.body.decode()).group(1))["kernelId"]
    received = len(page.body)
    gate = asyncio.Semaphore(PARALLEL_FETCHES)

    async def fetch(path: str) -> int:
        async with gate:
            r = await http.fetch(base_url + path, request_timeout=timeout_s, raise_error=False)
            return len(r.body or b"")

    received += sum(await asyncio.gather(*(fetch(p) for p in static_paths)))
    session = uuid.uuid4().hex
    ws_url = base_url.replace("http", "ws", 1) + (
        f"api/kernels/{kernel_id}/channels?session_id={session}")
    ws = await websocket_connect(HTTPRequest(ws_url, request_timeout=timeout_s),
                                 subprotocols=[PROTOCOL], max_message_size=1 << 30)
    control = uuid.uuid4().hex
    view = uuid.uuid4().hex[:19]
    await ws.write_message(_message("kernel_info_request", {}, session), binary=True)
    await ws.write_message(_message("comm_open", {"comm_id": control, "target_name":
                                                  "jupyter.widget.control", "data": {}},
                                    session, {"version": CONTROL_VERSION}), binary=True)
    await ws.write_message(_message("comm_msg", {"comm_id": control,
                                                 "data": {"method": "request_states"}},
                                    session), binary=True)
    deadline = t0 + timeout_s
    try:
        while time.monotonic() < deadline:
            frame = await asyncio.wait_for(ws.read_message(), deadline - time.monotonic())
            if frame is None:
                raise ConnectionError("the kernel's websocket closed")
            received += len(frame)
            _channel, parts = deserialize_msg_from_ws_v1(frame)
            msg_type = json.loads(parts[0]).get("msg_type")
            if msg_type != "comm_msg":
                continue
            data = json.loads(parts[3]).get("data", {})
            if data.get("method") == "update_states":
                viewers = [cid for cid, s in data["states"].items()
                           if "report_renders" in s.get("state", {})]
                for cid in viewers:  # what graspviz's viewer sends once it has started
                    await ws.write_message(_message("comm_msg", {"comm_id": cid, "data": {
                        "method": "custom", "content": {"type": "ready", "view_id": view,
                                                        "need_js": True}}}, session),
                        binary=True)
                await ws.write_message(_message("comm_close", {"comm_id": control,
                                                               "data": {}}, session),
                                       binary=True)
            elif (data.get("method") == "custom" and data.get("content", {}).get("type")
                  == "batch" and data["content"].get("target") == view):
                return {"ready_s": time.monotonic() - t0, "kernel_id": kernel_id,
                        "bytes": received}
        raise TimeoutError(f"no scene within {timeout_s} s")
    finally:
        ws.close()

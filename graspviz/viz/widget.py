"""A Jupyter widget that runs meshcat's own viewer and receives meshcat's own commands.

:class:`MeshcatWidget` is an `anywidget <https://anywidget.dev>`_ whose front end
(``widget.js``) hosts ``MeshCat.Viewer`` from the JavaScript bundle shipped inside the
``meshcat`` pip package. The widget is a *window* in meshcat-python's sense: pass it to
``meshcat.Visualizer(window=widget)`` and every ``set_object`` / ``set_transform`` /
``set_property`` / ``delete`` / ``set_animation`` is packed with u-msgpack exactly as
meshcat's own server would, then shipped as a binary buffer of a custom widget message.
No second port, no proxy: it works wherever widgets work (JupyterLab, Notebook 7, Voila,
JupyterHub/Binder).

Why the extra machinery
-----------------------
* **Batching and throttling.** Jupyter silently drops kernel-to-browser messages above
  about 1000/s. Commands are therefore queued and sent as ONE message per redraw (a list
  of buffers), at most ``max_rate`` messages per second; within a pending batch only the
  latest command per (path, kind) is kept, so a burst of slider events collapses into the
  final state.
* **Replay.** Voila runs the notebook before the page connects and anything sent before
  a view exists is lost. The widget keeps a scene cache (latest object / transform /
  property per path, deletes honoured) and replays it to every view that announces
  itself. The same cache gives :meth:`MeshcatWidget.static_html`.
* **The 850 KB viewer bundle is not widget state.** It is sent once per page, on request
  of the first view, as a binary message buffer and evaluated in a private scope; it is
  never a synced trait, so it is not saved into the notebook.
"""

from __future__ import annotations

import asyncio
import base64
import html
import threading
import time
import uuid
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import anywidget
import meshcat
import traitlets
import umsgpack

_HERE = Path(__file__).parent
#: meshcat's browser viewer: a UMD bundle exposing ``MeshCat.Viewer``.
MESHCAT_JS_PATH = Path(meshcat.__file__).parent / "viewer" / "dist" / "main.min.js"

_JS_CACHE: bytes | None = None


def meshcat_js() -> bytes:
    """The bytes of meshcat's viewer bundle (read once per process)."""
    global _JS_CACHE
    if _JS_CACHE is None:
        _JS_CACHE = MESHCAT_JS_PATH.read_bytes()
    return _JS_CACHE


def command_key(cmd: dict[str, Any]) -> tuple[str, str, str]:
    """Cache key of a lowered command: only the latest command per key matters."""
    kind = cmd["type"]
    path = cmd.get("path", "")
    prop = cmd.get("property", "") if kind == "set_property" else ""
    return kind, path, prop


def _under(path: str, root: str) -> bool:
    """True if scene path ``path`` is ``root`` or lies below it."""
    if root in ("", "/"):
        return True
    return path == root or path.startswith(root.rstrip("/") + "/")


class CommandCache:
    """Latest meshcat command per (kind, path[, property]), in first-needed order.

    ``record`` keeps the packed bytes of every command; a ``delete`` drops everything
    cached under its path and is itself kept (it may delete a default element such as
    ``/Grid``, which a fresh view has). ``commands()`` replays the current state.
    """

    def __init__(self) -> None:
        self._entries: dict[tuple[str, str, str], bytes] = {}

    def record(self, key: tuple[str, str, str], data: bytes) -> None:
        """Store ``data`` as the latest command for ``key``."""
        kind, path, _ = key
        if kind == "delete":
            for k in [k for k in self._entries if _under(k[1], path)]:
                del self._entries[k]
        # Move to the end: a re-created object must come after a delete of its path.
        self._entries.pop(key, None)
        self._entries[key] = data

    def commands(self) -> list[bytes]:
        """The packed commands that rebuild the cached state, in order."""
        return list(self._entries.values())

    def keys(self) -> list[tuple[str, str, str]]:
        """The cached keys ``(kind, path, property)``, in replay order."""
        return list(self._entries)

    def get(self, key: tuple[str, str, str]) -> bytes | None:
        """The packed command stored for ``key`` (``None`` if absent)."""
        return self._entries.get(key)

    def clear(self) -> None:
        """Forget everything."""
        self._entries.clear()

    def __len__(self) -> int:
        return len(self._entries)


def static_html_from_commands(commands: list[bytes], title: str = "graspviz") -> str:
    """A self-contained HTML page that shows the scene ``commands`` with no kernel.

    Same approach as meshcat's ``static_html``: the viewer bundle inline, then the
    msgpack commands as base64, decoded and applied *in order* (meshcat's own page uses
    one ``fetch`` per command, whose completion order is not guaranteed).
    """
    js = meshcat_js().decode("utf-8")
    b64 = ",\n".join(f'"{base64.b64encode(c).decode("ascii")}"' for c in commands)
    return f"""<!DOCTYPE html>
<html>
<head><meta charset="utf-8"><title>{html.escape(title)}</title>
<style>body {{ margin: 0; }} #meshcat-pane {{ width: 100vw; height: 100vh; overflow: hidden; }}
</style></head>
<body>
<div id="meshcat-pane"></div>
<script>
{js}
</script>
<script>
var viewer = new MeshCat.Viewer(document.getElementById("meshcat-pane"));
var graspvizCommands = [
{b64}
];
for (var i = 0; i < graspvizCommands.length; i++) {{
  var s = atob(graspvizCommands[i]);
  var u8 = new Uint8Array(s.length);
  for (var j = 0; j < s.length; j++) u8[j] = s.charCodeAt(j);
  try {{ viewer.handle_command_bytearray(u8); }} catch (e) {{ console.error(e); }}
}}
</script>
</body>
</html>
"""


class MeshcatWidget(anywidget.AnyWidget):
    """meshcat's viewer as a notebook widget, and a meshcat *window* for ``Visualizer``.

    Parameters
    ----------
    height : str
        CSS height of the view (e.g. ``"480px"``); the width follows the cell.
    max_rate : float
        Upper bound on messages per second to the front end (Hz). Commands arriving
        faster are coalesced into the next message.

    Notes
    -----
    Usage with meshcat-python::

        w = MeshcatWidget()
        vis = meshcat.Visualizer(window=w)
        vis["box"].set_object(meshcat.geometry.Box([0.1, 0.1, 0.1]))
        w  # display it

    Each view sets ``data-graspviz-update="N"`` on its ``.graspviz-viewer`` element after
    the first frame rendered with batch ``N`` applied (for latency measurements); with
    ``report_renders=True`` it also tells Python (:attr:`last_rendered_update`).
    """

    _esm = _HERE / "widget.js"

    height = traitlets.Unicode("480px").tag(sync=True)
    report_renders = traitlets.Bool(False).tag(sync=True)
    #: Epoch ms when this widget was created in the kernel (cold-start measurements).
    created_ms = traitlets.Float(0.0).tag(sync=True)

    def __init__(self, height: str = "480px", max_rate: float = 60.0, **kwargs: Any) -> None:
        super().__init__(height=height, created_ms=time.time() * 1000.0, **kwargs)
        self.cache = CommandCache()
        self.min_interval = 1.0 / float(max_rate)  # seconds between two messages
        #: Flush synchronously once a batch has waited this long (s): the kernel's event
        #: loop is not getting control (a long cell), so a scheduled flush would not run.
        self.max_delay = 3.0 * self.min_interval
        self.update_id = 0  # id of the latest batch sent
        self.messages_sent = 0  # batch messages sent (replays and JS excluded)
        self.commands_sent = 0
        self.views_ready = 0
        self.last_rendered_update = -1
        self.js_requests = 0
        self._pending: dict[tuple[str, str, str], bytes] = {}
        self._pending_since: float | None = None
        self._last_flush = -1e9
        self._hold = 0
        self._scheduled = False
        self._timer: threading.Timer | None = None
        self._lock = threading.RLock()
        self._listeners: list[Callable[[dict[str, Any], list[bytes]], None]] = []
        self._render_listeners: list[Callable[[int], None]] = []
        self.on_msg(self._on_front_end_msg)

    # -- meshcat window interface --------------------------------------------------------
    def send(self, command: Any, buffers: list[bytes] | None = None) -> None:  # type: ignore[override]
        """Queue a meshcat command (or send a raw widget message).

        meshcat's ``Visualizer`` calls ``window.send(command)`` with an object that has a
        ``lower()`` method (``SetObject``, ``SetTransform``, ...). A ``dict`` is taken to
        be a widget message and goes straight to the comm (ipywidgets' own ``send``).
        """
        if isinstance(command, dict):
            super().send(command, buffers)
            return
        self.send_lowered(command.lower())

    def send_lowered(self, cmd: dict[str, Any]) -> None:
        """Queue an already-lowered meshcat command ``{"type": ..., "path": ...}``."""
        data = umsgpack.packb(cmd)
        key = command_key(cmd)
        with self._lock:
            self.cache.record(key, data)
            if key[0] == "delete":
                for k in [k for k in self._pending if _under(k[1], key[1])]:
                    del self._pending[k]
            self._pending.pop(key, None)
            self._pending[key] = data
            if self._pending_since is None:
                self._pending_since = time.monotonic()
        if not self._hold:
            self._schedule()

    def get_scene(self) -> str:
        """meshcat's window API name for :meth:`static_html`."""
        return self.static_html()

    def get_image(self) -> None:
        """Not supported: the widget has no synchronous way to read the canvas back."""
        raise NotImplementedError("MeshcatWidget cannot capture images from Python")

    def close_window(self) -> None:
        """Stop pending timers (the widget itself is closed with ``close()``)."""
        if self._timer is not None:
            self._timer.cancel()

    # -- batching ------------------------------------------------------------------------
    @contextmanager
    def hold(self) -> Iterator[None]:
        """Collect every command sent inside the block into the same message."""
        self._hold += 1
        try:
            yield
        finally:
            self._hold -= 1
            if not self._hold and self._pending:
                self._schedule()

    def _schedule(self) -> None:
        now = time.monotonic()
        try:
            loop: asyncio.AbstractEventLoop | None = asyncio.get_running_loop()
        except RuntimeError:
            loop = None
        wait = self._last_flush + self.min_interval - now
        if loop is not None:
            # In a kernel: flush from the event loop, so everything one callback draws
            # ends up in one message, unless the loop is starved by a long cell.
            waited = now - (self._pending_since or now)
            if waited >= self.max_delay and wait <= 0:
                self.flush()
            elif not self._scheduled:
                self._scheduled = True
                loop.call_later(max(0.0, wait), self._scheduled_flush)
        elif wait <= 0:
            self.flush()
        elif self._timer is None:
            # No event loop (plain script): a timer thread sends the trailing batch.
            self._timer = threading.Timer(wait, self._timer_flush)
            self._timer.daemon = True
            self._timer.start()

    def _scheduled_flush(self) -> None:
        self._scheduled = False
        if self._hold:
            return
        wait = self._last_flush + self.min_interval - time.monotonic()
        if wait > 1e-4 and self._pending:
            self._schedule()
            return
        self.flush()

    def _timer_flush(self) -> None:
        self._timer = None
        wait = self._last_flush + self.min_interval - time.monotonic()
        if wait > 1e-4 and self._pending:
            self._schedule()  # a synchronous flush happened meanwhile: keep the spacing
            return
        self.flush()

    def flush(self) -> int:
        """Send the pending commands now as one message; returns how many were sent."""
        # The lock covers the send too: the trailing-batch timer thread and a synchronous
        # flush must not interleave, or a flush could return before the other thread's
        # message is out (and messages could leave out of order).
        with self._lock:
            if not self._pending:
                return 0
            buffers = list(self._pending.values())
            self._pending.clear()
            self._pending_since = None
            self.update_id += 1
            content = {"type": "batch", "update_id": self.update_id, "n": len(buffers)}
            self._last_flush = time.monotonic()
            self.messages_sent += 1
            self.commands_sent += len(buffers)
            super().send(content, buffers)
            for listener in self._listeners:
                listener(content, buffers)
        return len(buffers)

    def on_batch(self, callback: Callable[[dict[str, Any], list[bytes]], None]) -> None:
        """Call ``callback(content, buffers)`` for every message sent to the front end."""
        self._listeners.append(callback)

    def on_rendered(self, callback: Callable[[int], None]) -> None:
        """Call ``callback(update_id)`` when a view reports a rendered batch.

        Views only report when :attr:`report_renders` is true.
        """
        self._render_listeners.append(callback)

    # -- front end -----------------------------------------------------------------------
    def _on_front_end_msg(self, _widget: Any, content: dict[str, Any], _buffers: list) -> None:
        kind = content.get("type")
        if kind == "ready":
            self.replay(str(content.get("view_id", "")), need_js=bool(content.get("need_js")))
        elif kind == "rendered":
            self.last_rendered_update = int(content.get("update_id", -1))
            for listener in self._render_listeners:
                listener(self.last_rendered_update)

    def replay(self, view_id: str = "", need_js: bool = False) -> None:
        """Send the viewer JS (if asked) and the whole cached scene to one view."""
        self.flush()  # pending commands are already in the cache; send them to old views
        self.views_ready += 1
        if need_js:
            self.js_requests += 1
            super().send({"type": "viewer_js", "target": view_id}, [meshcat_js()])
        with self._lock:
            buffers = self.cache.commands()
            content = {
                "type": "batch",
                "replay": True,
                "target": view_id,
                "update_id": self.update_id,
                "n": len(buffers),
            }
        super().send(content, buffers)
        for listener in self._listeners:
            listener(content, buffers)

    # -- export --------------------------------------------------------------------------
    def static_html(self, title: str = "graspviz") -> str:
        """A standalone HTML page of the current scene (opens with no kernel)."""
        return static_html_from_commands(self.cache.commands(), title)

    def new_view_id(self) -> str:
        """A fresh id, as the front end makes (used by tests to fake a view)."""
        return uuid.uuid4().hex

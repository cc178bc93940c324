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
* **Camera framing** is a synced trait (:attr:`MeshcatWidget.camera`), so a view that
  connects late frames the scene too; the front end moves the orbit controls' target.
* **The front end reports its scene tree** (paths under ``/meshcat``) after each batch
  when :attr:`MeshcatWidget.report_scene` is on, or the page's query string contains
  ``graspviz-test``; :meth:`MeshcatWidget.on_scene_report` hands it to the
  :class:`graspviz.viz.Viewer`, which compares it with the current Scene and publishes
  the comparison with :meth:`MeshcatWidget.publish_scene_report` (the view writes it into
  its ``data-graspviz-scene`` attribute, for browser tests).
"""

from __future__ import annotations

import asyncio
import threading
import time
import uuid
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import anywidget
import traitlets
import umsgpack

from .commands import (
    MESHCAT_JS_PATH,
    CommandCache,
    command_key,
    extras_js,
    meshcat_js,
    path_under,
    static_html_from_commands,
)

_HERE = Path(__file__).parent

__all__ = ["MESHCAT_JS_PATH", "CommandCache", "MeshcatWidget", "command_key", "meshcat_js",
           "static_html_from_commands"]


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

    # viewer_extras.js (shared with the standalone page) goes first, in the same module
    _esm = extras_js() + "\n" + (_HERE / "widget.js").read_text(encoding="utf-8")

    height = traitlets.Unicode("480px").tag(sync=True)
    report_renders = traitlets.Bool(False).tag(sync=True)
    #: Epoch ms when this widget was created in the kernel (cold-start measurements).
    created_ms = traitlets.Float(0.0).tag(sync=True)
    #: Camera framing, world coordinates (m): ``{"center": [x, y, z], "radius": r,
    #: "direction": [dx, dy, dz], "seq": n}``; the view aims its orbit target at
    #: ``center`` and backs off along ``direction`` until the sphere fits.
    camera = traitlets.Dict().tag(sync=True)
    #: Views report their scene tree to Python after every batch (tests, debugging).
    report_scene = traitlets.Bool(False).tag(sync=True)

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
        self._scene_listeners: list[Callable[[dict[str, Any]], None]] = []
        #: The latest scene-tree report of each view, by view id: ``{"update_id": N,
        #: "objects": [paths with an object], "nodes": [every path under /meshcat]}``.
        self.front_end_scenes: dict[str, dict[str, Any]] = {}
        #: What Python concluded from the latest report (:meth:`publish_scene_report`).
        self.scene_report: dict[str, Any] = {}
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
                for k in [k for k in self._pending if path_under(k[1], key[1])]:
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
        if self._hold:  # a draw is under way (main thread): its end schedules the flush
            return
        wait = self._last_flush + self.min_interval - time.monotonic()
        if wait > 1e-4 and self._pending:
            self._schedule()  # a synchronous flush happened meanwhile: keep the spacing
            return
        self.flush()

    def flush_soon(self) -> int:
        """Send the pending commands now unless that would exceed ``max_rate`` (then the
        scheduled flush sends them); returns how many were sent. A callback calls it
        right after drawing, so that the widget updates it makes next do not delay the
        frame."""
        if self._hold or time.monotonic() - self._last_flush < self.min_interval:
            return 0
        return self.flush()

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
        elif kind == "scene_paths":
            report = {"view_id": str(content.get("view_id", "")),
                      "sent_ms": float(content.get("sent_ms", 0.0)),
                      "received_ms": time.time() * 1000.0,
                      "update_id": int(content.get("update_id", -1)),
                      "objects": sorted(str(p) for p in content.get("objects", [])),
                      "nodes": sorted(str(p) for p in content.get("nodes", []))}
            self.front_end_scenes[report["view_id"]] = report
            for callback in self._scene_listeners:
                callback(report)

    def on_scene_report(self, callback: Callable[[dict[str, Any]], None]) -> None:
        """Call ``callback(report)`` for every scene-tree report a view sends.

        ``report``: ``{"view_id", "update_id", "objects", "nodes"}`` where ``objects`` are
        the paths under ``/meshcat`` that hold an object and ``nodes`` every path there.
        """
        self._scene_listeners.append(callback)

    def publish_scene_report(self, report: dict[str, Any]) -> None:
        """Keep ``report`` (Python's comparison of a view's tree with the Scene) as
        :attr:`scene_report` and send it to the views, which write it into their
        ``data-graspviz-scene`` attribute (a custom message: trait updates were seen to
        arrive later than custom messages)."""
        self.scene_report = dict(report)
        super().send({"type": "scene_report", "report": self.scene_report})

    def request_scene_report(self) -> None:
        """Ask every view for a scene-tree report now (answers arrive asynchronously)."""
        self.flush()
        super().send({"type": "report_scene"})

    @property
    def settled(self) -> bool:
        """No command waits to be sent."""
        return not self._pending

    def replay(self, view_id: str = "", need_js: bool = False) -> None:
        """Send the viewer JS (if asked) and the whole cached scene to one view."""
        self.flush()  # pending commands are already in the cache; send them to old views
        self.views_ready += 1
        if need_js:
            self.js_requests += 1
            super().send({"type": "viewer_js", "target": view_id}, [meshcat_js()])
        with self._lock:
            # animations are live only: a late view replays the state, not a past motion
            buffers = self.cache.commands(skip_kinds=("set_animation",))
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
        return static_html_from_commands(self.cache.commands(), title, camera=self.camera)

    def new_view_id(self) -> str:
        """A fresh id, as the front end makes (used by tests to fake a view)."""
        return uuid.uuid4().hex

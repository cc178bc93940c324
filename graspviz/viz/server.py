"""meshcat's own zmq + tornado server as a viewer window (the opt-in fallback back end).

meshcat's server listens on **all interfaces** (``0.0.0.0``) although it prints a
``127.0.0.1`` URL; see :mod:`graspviz.viz.viewer`.
"""

from __future__ import annotations

from typing import Any

import umsgpack

from .commands import CommandCache, command_key, static_html_from_commands


class ServerWindow:
    """meshcat's own zmq server as a window, plus our cache (for ``static_html``)."""

    def __init__(self, zmq_url: str | None = None) -> None:
        from meshcat.visualizer import ViewerWindow

        self.inner = ViewerWindow(zmq_url=zmq_url, start_server=zmq_url is None, server_args=[])
        self.web_url = self.inner.web_url
        self.cache = CommandCache()

    def send(self, command: Any) -> None:
        cmd = command.lower()
        self.inner.send(command)
        self.cache.record(command_key(cmd), umsgpack.packb(cmd))

    def send_lowered(self, cmd: dict[str, Any]) -> None:
        class _Lowered:
            def lower(self) -> dict[str, Any]:
                return cmd

        self.send(_Lowered())

    def get_scene(self) -> str:
        return static_html_from_commands(self.cache.commands())

    def close(self) -> None:
        proc = getattr(self.inner, "server_proc", None)
        if proc is not None:
            proc.kill()
            proc.wait()

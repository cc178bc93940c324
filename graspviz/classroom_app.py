"""The Voila application of ``graspviz class``: Voila's own, tightened.

``python -m graspviz.classroom_app`` takes Voila's command line (``graspviz.classroom``
builds it) and runs :class:`ClassVoila`, a :class:`voila.app.Voila` that differs in six
places only:

* **Template URLs**: Voila's template static handler answers a URL of the template folder
  that is not ``<template>/static/<file>`` (``/voila/templates/graspviz-class/conf.json``,
  ``.../index.html.j2``) with HTTP 500 (an ``assert`` in ``parse_url_path``).
  :class:`TemplateStaticFiles` answers 404 instead, and serves nothing but files under a
  template's ``static`` folder.
* **Notebooks of the course only**: in folder mode Voila renders any notebook the contents
  manager reaches, and it follows a symbolic link out of the served folder.
  :class:`CourseNotebooks` renders a ``.ipynb`` file only if its real path is the file
  itself inside the served folder (no link on the way), else 404.
* **Kernel websockets speak the page's protocol only**: the Voila page opens its kernel's
  websocket with Jupyter's ``v1.kernel.websocket.jupyter.org`` subprotocol. A client that
  offers none gets Jupyter Server's legacy protocol, and there a widget message carrying a
  buffer of about 1 MB (Save HTML's download) kept the server's event loop busy and its
  memory growing by about 16 MB/s until it was killed (measured here; the cause inside
  Jupyter Server is not pinned down). :class:`PageProtocolWebsocket` answers such a
  client 400 instead.
* **No contents API**: in folder mode Voila adds ``/voila/api/contents`` (a listing of the
  served folder, for its JavaScript tree page); the class template's course index is
  rendered on the server, so :class:`ClassVoila` leaves that handler out (404).
* **Error pages**: every handler, Voila's and Jupyter Server's, renders its error page with
  Voila's template environment, hence the class template's own ``error.html`` (local
  styles, no CDN) instead of Jupyter Server's or Voila's stock page (which links Font
  Awesome from a CDN).
* **Templates compiled once**: Voila builds a Jinja environment for every page it renders,
  so every page compiled the class template and all it extends again (more of a page's
  server time than the rest of the rendering). :class:`CompiledTemplates` keeps the
  compiled code in memory for the server's life, for environments of the same options;
  a template whose source changes is compiled again (Jinja checks the source's checksum).

Nothing else in graspviz imports this module; Voila's settings stay Voila's.
"""

from __future__ import annotations

import os
import posixpath
import warnings
from typing import Any

import jinja2
import tornado.web
from voila.app import Voila
from voila.exporter import VoilaExporter
from voila.static_file_handler import TemplateStaticFileHandler
from voila.tornado.contentshandler import VoilaContentsHandler
from voila.tornado.handler import TornadoVoilaHandler
from voila.tornado.kernel_websocket_handler import VoilaKernelWebsocketHandler

__all__ = ["PAGE_PROTOCOL", "ClassVoila", "CompiledTemplates", "CourseNotebooks",
           "PageProtocolWebsocket", "TemplateStaticFiles", "main"]

#: The kernel websocket subprotocol the Voila page speaks (JupyterLab's services).
PAGE_PROTOCOL = "v1.kernel.websocket.jupyter.org"


class TemplateStaticFiles(TemplateStaticFileHandler):
    """Voila's template static handler, answering 404 (not 500) to any URL that is not
    ``<template>/static/<file>``."""

    def parse_url_path(self, path: str) -> str:
        parts = path.split("/", 2)
        if (len(parts) != 3 or not parts[0] or parts[1] != "static" or not parts[2]
                or ".." in path.split("/") or posixpath.normpath(path) != path):
            raise tornado.web.HTTPError(404)
        return super().parse_url_path(path)


class CourseNotebooks(TornadoVoilaHandler):
    """Voila's notebook page (folder mode), for a ``.ipynb`` file of the served folder
    reached without a symbolic link; anything else is 404."""

    async def get(self, path: str | None = None) -> None:
        root = os.path.realpath(self.contents_manager.root_dir)
        wanted = os.path.normpath(os.path.join(root, path or ""))
        if (not wanted.startswith(root + os.sep) or not wanted.endswith(".ipynb")
                or os.path.realpath(wanted) != wanted or not os.path.isfile(wanted)):
            raise tornado.web.HTTPError(404)
        await super().get(path)


class PageProtocolWebsocket(VoilaKernelWebsocketHandler):
    """Voila's kernel websocket, for clients that offer :data:`PAGE_PROTOCOL` only (HTTP
    400 otherwise)."""

    async def get(self, *args: Any, **kwargs: Any) -> Any:
        offered = self.request.headers.get("Sec-WebSocket-Protocol", "")
        if PAGE_PROTOCOL not in [p.strip() for p in offered.split(",")]:
            raise tornado.web.HTTPError(400, f"kernel websockets must offer the "
                                        f"{PAGE_PROTOCOL} subprotocol, as the page does")
        return await super().get(*args, **kwargs)


class CompiledTemplates(jinja2.BytecodeCache):
    """Jinja's compiled templates, in memory, shared by every template environment of the
    same options (async or not, and the extensions: what the compiled code depends on)."""

    def __init__(self) -> None:
        self.code: dict[tuple, bytes] = {}

    @staticmethod
    def _key(bucket: jinja2.bccache.Bucket) -> tuple:
        env = bucket.environment
        return env.is_async, tuple(sorted(env.extensions)), bucket.key

    def load_bytecode(self, bucket: jinja2.bccache.Bucket) -> None:
        code = self.code.get(self._key(bucket))
        if code is not None:
            bucket.bytecode_from_string(code)  # reset by Jinja if the checksum differs

    def dump_bytecode(self, bucket: jinja2.bccache.Bucket) -> None:
        self.code[self._key(bucket)] = bucket.bytecode_to_string()


#: The server's compiled templates (:class:`CompiledTemplates`).
COMPILED_TEMPLATES = CompiledTemplates()
_voila_environment = VoilaExporter.environment


def _page_environment(exporter: VoilaExporter) -> jinja2.Environment:
    """Voila's environment of a page, with :data:`COMPILED_TEMPLATES`."""
    env = _voila_environment.fget(exporter)
    env.bytecode_cache = COMPILED_TEMPLATES
    return env


class ClassVoila(Voila):
    """Voila with :class:`TemplateStaticFiles` and one template environment for every
    error page (see the module docstring)."""

    def init_settings(self) -> dict[str, Any]:
        settings = super().init_settings()
        settings["jinja2_env"] = settings["voila_jinja2_env"]
        return settings

    def init_handlers(self) -> list:
        handlers = []
        for spec in super().init_handlers():
            if spec[1] is VoilaContentsHandler:
                continue
            if spec[1] is VoilaKernelWebsocketHandler:
                spec = (spec[0], PageProtocolWebsocket, *spec[2:])
            if spec[1] is TornadoVoilaHandler and "render" in spec[0]:
                spec = (spec[0], CourseNotebooks, *spec[2:])
            if spec[1] is TemplateStaticFileHandler:
                spec = (spec[0], TemplateStaticFiles, *spec[2:])
            handlers.append(spec)
        return handlers


def main() -> None:
    """Run :class:`ClassVoila` with the command line's arguments."""
    # an empty list option (file_allowlist=[]) is the only way to say "nothing" on
    # Voila's command line; traitlets warns that list literals are old style
    warnings.filterwarnings("ignore", message=r"--\S+=.* is deprecated in traitlets 5")
    VoilaExporter.environment = property(_page_environment)  # this server process only
    ClassVoila.launch_instance()


if __name__ == "__main__":
    main()

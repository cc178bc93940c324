"""The Voila application of ``graspviz class``: Voila's own, tightened.

``python -m graspviz.classroom_app`` takes Voila's command line (``graspviz.classroom``
builds it) and runs :class:`ClassVoila`, a :class:`voila.app.Voila` that differs in three
places only:

* **Template URLs**: Voila's template static handler answers a URL of the template folder
  that is not ``<template>/static/<file>`` (``/voila/templates/graspviz-class/conf.json``,
  ``.../index.html.j2``) with HTTP 500 (an ``assert`` in ``parse_url_path``).
  :class:`TemplateStaticFiles` answers 404 instead, and serves nothing but files under a
  template's ``static`` folder.
* **No contents API**: in folder mode Voila adds ``/voila/api/contents`` (a listing of the
  served folder, for its JavaScript tree page); the class template's course index is
  rendered on the server, so :class:`ClassVoila` leaves that handler out (404).
* **Error pages**: every handler, Voila's and Jupyter Server's, renders its error page with
  Voila's template environment, hence the class template's own ``error.html`` (local
  styles, no CDN) instead of Jupyter Server's or Voila's stock page (which links Font
  Awesome from a CDN).

Nothing else in graspviz imports this module; Voila's settings stay Voila's.
"""

from __future__ import annotations

import warnings
from typing import Any

import tornado.web
from voila.app import Voila
from voila.static_file_handler import TemplateStaticFileHandler
from voila.tornado.contentshandler import VoilaContentsHandler

__all__ = ["ClassVoila", "TemplateStaticFiles", "main"]


class TemplateStaticFiles(TemplateStaticFileHandler):
    """Voila's template static handler, answering 404 (not 500) to any URL that is not
    ``<template>/static/<file>``."""

    def parse_url_path(self, path: str) -> str:
        parts = path.split("/", 2)
        if len(parts) != 3 or not parts[0] or parts[1] != "static" or not parts[2]:
            raise tornado.web.HTTPError(404)
        return super().parse_url_path(path)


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
            if spec[1] is TemplateStaticFileHandler:
                spec = (spec[0], TemplateStaticFiles, *spec[2:])
            handlers.append(spec)
        return handlers


def main() -> None:
    """Run :class:`ClassVoila` with the command line's arguments."""
    # an empty list option (file_allowlist=[]) is the only way to say "nothing" on
    # Voila's command line; traitlets warns that list literals are old style
    warnings.filterwarnings("ignore", message=r"--\S+=\[.*for containers is deprecated")
    ClassVoila.launch_instance()


if __name__ == "__main__":
    main()

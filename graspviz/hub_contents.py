"""The contents manager of a student's server under ``graspviz hub``: read only.

A student's single-user server serves the course folder. Jupyter Server's contents API
(``/user/<name>/api/contents/...``) would let a student write a notebook into that folder
and have Voila run it; :class:`ReadOnlyContents` refuses every write (save, new file,
upload, rename, delete, checkpoint) with HTTP 403 and reads as Jupyter Server's own
:class:`~jupyter_server.services.contents.largefilemanager.AsyncLargeFileManager` does.
The single-user server imports it by name (``ServerApp.contents_manager_class``).
"""

from __future__ import annotations

from typing import Any

from jupyter_server.services.contents.largefilemanager import AsyncLargeFileManager
from tornado.web import HTTPError

__all__ = ["READ_ONLY_REASON", "ReadOnlyContents"]

READ_ONLY_REASON = "the course is read only: a student's server writes no file"


class ReadOnlyContents(AsyncLargeFileManager):
    """Jupyter Server's file contents, with every write refused (HTTP 403)."""

    def _refuse(self, path: str) -> None:
        raise HTTPError(403, f"{READ_ONLY_REASON} (refused a write to {path!r})")

    async def save(self, model: dict, path: str = "") -> Any:
        self._refuse(path)

    async def delete_file(self, path: str) -> None:
        self._refuse(path)

    async def rename_file(self, old_path: str, new_path: str) -> None:
        self._refuse(old_path)

    async def new(self, model: dict | None = None, path: str = "") -> Any:
        self._refuse(path)

    async def new_untitled(self, path: str = "", type: str = "", ext: str = "") -> Any:
        self._refuse(path)

    async def copy(self, from_path: str, to_path: str | None = None) -> Any:
        self._refuse(to_path or from_path)

    async def create_checkpoint(self, path: str) -> Any:
        self._refuse(path)

    async def restore_checkpoint(self, checkpoint_id: str, path: str) -> None:
        self._refuse(path)

    async def delete_checkpoint(self, checkpoint_id: str, path: str) -> None:
        self._refuse(path)

"""A widget that hands a page to the browser as a download: "Save HTML" of a 2-D view.

The 3-D views send their page over the meshcat widget's own comm
(:class:`graspviz.viz.widget.MeshcatWidget`). A panel whose view is something else
(lesson 02's SVG explorer, lesson 05's DMP plots) carries a :class:`DownloadSender` in its
toolbar instead: :meth:`DownloadSender.send_page` sends ``{"type": "download", ...}`` with
the page as one binary buffer, and the front end (``download.js``) saves it in the
student's browser. Nothing is written on the kernel's disk.
"""

from __future__ import annotations

import uuid
from pathlib import Path

import anywidget

__all__ = ["DownloadSender"]


class DownloadSender(anywidget.AnyWidget):
    """An invisible widget whose only job is to carry downloads to the browser."""

    _esm = (Path(__file__).parent / "download.js").read_text(encoding="utf-8")

    def send_page(self, name: str, page: str, mime: str = "text/html") -> int:
        """Send ``page`` (text) to be saved as ``name``; returns the bytes sent."""
        data = page.encode("utf-8")
        self.send({"type": "download", "name": name, "mime": mime, "id": uuid.uuid4().hex},
                  [data])
        return len(data)

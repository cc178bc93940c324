"""meshcat commands as data: the scene cache both back ends keep, and the standalone page.

* :class:`CommandCache` keeps the latest packed meshcat command per (kind, path[, property])
  so that a view connecting late (Voila) gets the current scene replayed, and so that
  :func:`static_html_from_commands` can export it.
* :func:`static_html_from_commands` writes a page with meshcat's viewer bundle, graspviz's
  viewer extras (readable labels, camera framing; ``viewer_extras.js``) and the commands.
"""

from __future__ import annotations

import base64
import html
import json
from pathlib import Path
from typing import Any

import meshcat

_HERE = Path(__file__).parent
#: meshcat's browser viewer: a UMD bundle exposing ``MeshCat.Viewer``.
MESHCAT_JS_PATH = Path(meshcat.__file__).parent / "viewer" / "dist" / "main.min.js"
#: graspviz's additions to meshcat's viewer, shared by the widget and the static page.
EXTRAS_JS_PATH = _HERE / "viewer_extras.js"

_JS_CACHE: bytes | None = None


def meshcat_js() -> bytes:
    """The bytes of meshcat's viewer bundle (read once per process)."""
    global _JS_CACHE
    if _JS_CACHE is None:
        _JS_CACHE = MESHCAT_JS_PATH.read_bytes()
    return _JS_CACHE


def extras_js() -> str:
    """The source of ``viewer_extras.js`` (labels, framing, scene-tree report)."""
    return EXTRAS_JS_PATH.read_text(encoding="utf-8")


def command_key(cmd: dict[str, Any]) -> tuple[str, str, str]:
    """Cache key of a lowered command: only the latest command per key matters."""
    kind = cmd["type"]
    path = cmd.get("path", "")
    prop = cmd.get("property", "") if kind == "set_property" else ""
    return kind, path, prop


def path_under(path: str, root: str) -> bool:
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
            for k in [k for k in self._entries if path_under(k[1], path)]:
                del self._entries[k]
        # Move to the end: a re-created object must come after a delete of its path.
        self._entries.pop(key, None)
        self._entries[key] = data

    def discard(self, key: tuple[str, str, str]) -> None:
        """Forget the command stored for ``key`` (no-op if absent)."""
        self._entries.pop(key, None)

    def commands(self, skip_kinds: tuple[str, ...] = ()) -> list[bytes]:
        """The packed commands that rebuild the cached state, in order.

        ``skip_kinds`` leaves out commands of those kinds (e.g. ``("set_animation",)``).
        """
        return [data for key, data in self._entries.items() if key[0] not in skip_kinds]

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


def static_html_from_commands(commands: list[bytes], title: str = "graspviz",
                              camera: dict[str, Any] | None = None) -> str:
    """A self-contained HTML page that shows the scene ``commands`` with no kernel.

    Same approach as meshcat's ``static_html``: the viewer bundle inline, then the
    msgpack commands as base64, decoded and applied *in order* (meshcat's own page uses
    one ``fetch`` per command, whose completion order is not guaranteed). ``camera``
    is a framing (see :meth:`graspviz.viz.Viewer.frame`) applied once the scene is in.
    """
    js = meshcat_js().decode("utf-8")
    b64 = ",\n".join(f'"{base64.b64encode(c).decode("ascii")}"' for c in commands)
    cam = json.dumps(camera or {})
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
{extras_js()}
</script>
<script>
var viewer = new MeshCat.Viewer(document.getElementById("meshcat-pane"));
graspvizExtras.safeDisposal(viewer);
var graspvizCommands = [
{b64}
];
for (var i = 0; i < graspvizCommands.length; i++) {{
  var s = atob(graspvizCommands[i]);
  var u8 = new Uint8Array(s.length);
  for (var j = 0; j < s.length; j++) u8[j] = s.charCodeAt(j);
  try {{ viewer.handle_command_bytearray(u8); }} catch (e) {{ console.error(e); }}
}}
var graspvizCamera = {cam};
graspvizExtras.styleLabels(viewer);
if (graspvizCamera.center) graspvizExtras.frame(viewer, graspvizCamera);
var graspvizRender = viewer.render.bind(viewer);
viewer.render = function () {{ graspvizExtras.scaleLabels(viewer); graspvizRender(); }};
viewer.set_dirty();
</script>
</body>
</html>
"""

"""Does a view hold exactly the current scene? The paths a Scene puts under ``/meshcat``,
compared with the paths a view reports from its own scene tree.

A view's tree (meshcat's ``SceneNode``\\ s under ``/meshcat``) has a node per path, and an
``<object>`` child under each path that holds an object. A Scene puts an object at
``/meshcat/<item>`` for every item but robots, and at ``/meshcat/<robot>/<geometry>`` for
each drawn geometry of a robot (whose own node carries the pose); groups such as
``/meshcat/preshape`` sit between. Anything else in the view is stale, anything absent is
missing.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import graspviz
from graspviz.scene import RobotItem, Scene

ROOT = "/meshcat"


def expected_paths(scene: Scene, geometry_paths: Callable[[RobotItem], list[str]]
                   ) -> tuple[set[str], set[str]]:
    """``(objects, nodes)``: the paths ``scene`` puts under ``/meshcat``.

    ``objects`` hold an object (an item; a robot's drawn geometries, given by
    ``geometry_paths(item)``); ``nodes`` are every path of the tree (objects, robot roots
    and the groups between).
    """
    objects: set[str] = set()
    for name in scene.names():
        item = scene.get(name)
        if isinstance(item, RobotItem):
            objects.update(geometry_paths(item))
        else:
            objects.add(f"{ROOT}/{name}")
    nodes = set(objects) | {f"{ROOT}/{r.name}" for r in scene.robots}
    for p in list(nodes):
        parts = p.split("/")
        nodes.update("/".join(parts[:k]) for k in range(3, len(parts)))
    return objects, nodes


def compare(report: dict[str, Any], objects: set[str], nodes: set[str], items: list[str],
            latest_update_id: int, settled: bool, error: str = "") -> dict[str, Any]:
    """Python's verdict on a view's ``report`` (``{"update_id", "objects", "nodes"}``).

    Returns ``{"matches", "stale" (paths that should not be there), "missing", "error",
    "update_id" (the view's batch), "latest_update_id" (Python's), "settled" (the view has
    every batch sent), "n_objects", "items" (the scene's item names), "source" (the
    graspviz package that answered)}`` plus the report's timestamps.
    """
    got_objects, got_nodes = set(report["objects"]), set(report["nodes"])
    stale = sorted((got_objects - objects) | (got_nodes - nodes))
    missing = sorted((objects - got_objects) | (nodes - got_nodes))
    return {"matches": not stale and not missing and not error, "stale": stale,
            "missing": missing, "error": error, "update_id": report["update_id"],
            "latest_update_id": latest_update_id, "settled": settled,
            "n_objects": len(got_objects), "items": items,
            "sent_ms": report.get("sent_ms", 0.0), "received_ms": report.get("received_ms", 0.0),
            "source": str(Path(graspviz.__file__).parent)}

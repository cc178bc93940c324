"""Draw a :class:`graspviz.scene.Scene` in Meshcat, incrementally.

:class:`Viewer` turns plain scene data into meshcat commands. The first
:meth:`Viewer.draw` of an item sends its geometry; later draws of an item with the same
name and the same geometry (checked by a cheap fingerprint) send only transforms, and
only those that changed. Items missing from a new scene are deleted. Robots are drawn
from their Pinocchio visual model, loaded once per robot item; a new ``q`` costs one
forward-kinematics pass and one ``set_transform`` per visual geometry.

Two back ends:

* ``"widget"`` (default): :class:`graspviz.viz.widget.MeshcatWidget`, meshcat's viewer
  inside a notebook widget, fed through the widget comm, batched (one message per
  redraw) and throttled (at most ~60 messages/s). Works in JupyterLab, Notebook 7,
  Voila and JupyterHub/Binder.
* ``"server"`` (opt-in fallback): meshcat's own zmq + tornado server shown in an iframe.
  Note that meshcat's server listens on **all interfaces** (``0.0.0.0``, port 7000 or
  the next free one) although it prints a ``127.0.0.1`` URL: anyone who can reach the
  machine can see (and send to) the scene. Prefer the widget on shared machines.

Scene paths are ``/meshcat/<item name>``; a robot's visual geometries sit under
``/meshcat/<item name>/<geometry name>``. Nothing else lives under ``/meshcat``: a
removed item takes its path with it, and so does a group left empty (``preshape/`` once
its last item is gone), so the viewer's tree holds exactly the current scene's paths
(:meth:`Viewer.expected_paths`; with the widget, each view's own tree is compared with
it on request, :meth:`Viewer.check_scene`). The floor (``/Floor``) and meshcat's own
elements (cameras, lights) live outside ``/meshcat``.

:meth:`Viewer.frame` aims the camera at everything drawn (the widget moves meshcat's
orbit target; meshcat's server back end can only move the camera, which keeps looking at
the origin).
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import meshcat
import meshcat.animation as mca
import meshcat.geometry as mg
import numpy as np

from graspviz.errors import InputError
from graspviz.scene import Animation, RobotItem, Scene

from . import animation as anim
from . import framing, scene_check
from . import robot_geometry as rg
from .commands import CommandCache, static_html_from_commands
from .drawing import ROOT, RobotResolver, SceneDrawer
from .geometry import rgb_int
from .server import ServerWindow
from .widget import MeshcatWidget

__all__ = ["DEFAULT_CAMERA", "ROOT", "Viewer"]

#: Default camera position in world coordinates (m): a three-quarter view of a hand
#: at the origin, used until the first :meth:`Viewer.frame`.
DEFAULT_CAMERA = (0.3, -0.3, 0.25)
#: The floor: a light square (side ``FLOOR_SIZE`` m, centred at ``FLOOR_CENTRE``) at
#: z = 0 with a 10 cm grid, drawn unlit so that it reads the same from every side.
FLOOR_SIZE = 1.8
FLOOR_CENTRE = (-0.1, 0.0)
FLOOR_COLOR = (0.92, 0.89, 0.80)
FLOOR_GRID_COLOR = (0.70, 0.66, 0.56)


# -- the viewer -----------------------------------------------------------------------------
class Viewer(SceneDrawer):
    """Draws :class:`graspviz.scene.Scene` objects in Meshcat, sending only what changed.

    Parameters
    ----------
    backend : {"widget", "server"}
        ``"widget"`` (default) runs meshcat's viewer in a notebook widget; ``"server"``
        starts meshcat's zmq server (binds ``0.0.0.0:7000``, all interfaces!) and shows
        it in an iframe.
    height : str
        CSS height of the view, e.g. ``"480px"``.
    resolve_robot : callable, optional
        ``resolve_robot(name) -> robot`` with ``.model`` (``pin.Model``) and
        ``.visual_model`` (``pin.GeometryModel``); defaults to :func:`graspviz.robots.load`.
    camera_position : (3,) array_like, optional
        Camera position in world coordinates (m) until the first :meth:`frame`; ``None``
        keeps meshcat's default.
    max_rate : float
        Widget back end: at most this many messages per second (Hz).
    zmq_url : str, optional
        Server back end: connect to an already running meshcat server.
    floor : bool
        Draw a floor at z = 0 (with a 10 cm grid) instead of meshcat's 20 m grid.

    Attributes
    ----------
    scene_source : callable or None
        ``scene_source() -> Scene``: the scene the view *should* show (a panel sets it to
        its controller's); :meth:`check_scene` compares a view's tree with it. ``None``:
        the last scene drawn.

    Examples
    --------
    >>> viewer = Viewer()                      # doctest: +SKIP
    >>> viewer.draw(scene); viewer.frame(); viewer   # doctest: +SKIP
    """

    def __init__(
        self,
        backend: str = "widget",
        *,
        height: str = "480px",
        resolve_robot: RobotResolver | None = None,
        camera_position: Any = DEFAULT_CAMERA,
        max_rate: float = 60.0,
        zmq_url: str | None = None,
        floor: bool = True,
    ) -> None:
        self.backend = backend
        self.widget: MeshcatWidget | None = None
        self._server: ServerWindow | None = None
        if backend == "widget":
            self.widget = MeshcatWidget(height=height, max_rate=max_rate)
            window: Any = self.widget
        elif backend == "server":
            self._server = ServerWindow(zmq_url)
            window = self._server
        else:
            raise ValueError(f"backend must be 'widget' or 'server', got {backend!r}")
        super().__init__(window, resolve_robot)
        self.height = height
        self.vis = meshcat.Visualizer(window=window)
        self.scene_source: Callable[[], Scene] | None = None
        self.last_report: dict[str, Any] = {}
        self.camera: dict[str, Any] = {}
        if camera_position is not None:
            self.set_camera(camera_position)
        if floor:
            self._draw_floor()
        if self.widget is not None:
            self.widget.on_scene_report(self._on_scene_report)

    # -- display -------------------------------------------------------------------------
    def _repr_mimebundle_(self, **kwargs: Any) -> Any:
        if self.widget is not None:
            return self.widget._repr_mimebundle_(**kwargs)
        return {"text/html": self._iframe_html()}

    def _iframe_html(self) -> str:
        url = self._server.web_url if self._server else ""
        return (f'<div style="height: {self.height}; width: 100%"><iframe src="{url}" '
                'style="width: 100%; height: 100%; border: none"></iframe></div>')

    # -- low level -----------------------------------------------------------------------
    def set_camera(self, position: Any) -> None:
        """Place the camera at ``position (3,)`` world coordinates (m).

        Uses ``set_property("position")`` on ``/Cameras/default/rotated/<object>``
        (Pinocchio's ``setCameraPreset`` is broken with meshcat 0.3.2); that node lives in
        meshcat's y-up rotated frame, so world ``(x, y, z)`` becomes ``(x, z, -y)``. The
        orbit target does not move: prefer :meth:`frame`.
        """
        x, y, z = (float(c) for c in np.asarray(position, dtype=float).reshape(3))
        self.window.send_lowered({"type": "set_property",
                                  "path": "/Cameras/default/rotated/<object>",
                                  "property": "position", "value": [x, z, -y]})

    def set_property(self, path: str, key: str, value: Any) -> None:
        """Raw meshcat ``set_property`` (``value`` must be plain Python: lists, floats)."""
        self.window.send_lowered({"type": "set_property", "path": path,
                                  "property": key, "value": value})

    def _draw_floor(self) -> None:
        """A floor at z = 0 under ``/Floor`` (outside ``/meshcat``); meshcat's grid hidden,
        its world axes shortened to 12.5 cm."""
        with self.batch():
            self.set_property("/Grid", "visible", False)
            # meshcat's world axes are 0.5 m long: longer than a hand, they cross it
            self.set_property("/Axes", "scale", [0.25, 0.25, 0.25])
            cx, cy = FLOOR_CENTRE
            plane = mg.Mesh(mg.Box([FLOOR_SIZE, FLOOR_SIZE, 0.004]),
                            mg.MeshBasicMaterial(color=rgb_int(FLOOR_COLOR)))
            self._set_object("/Floor/plane", plane)
            T = np.eye(4)
            T[:3, 3] = [cx, cy, -0.003]  # top 1 mm under z = 0
            self._set_transform("/Floor/plane", T)
            # 10 cm pieces: a long line with an end behind the camera is dropped whole by
            # some renderers (SwiftShader), so grid lines come in short segments
            ticks = np.arange(-FLOOR_SIZE / 2, FLOOR_SIZE / 2 + 1e-9, 0.1)
            a, b = np.meshgrid(ticks, ticks[:-1], indexing="ij")
            a, b = a.ravel(), b.ravel()
            zero = np.zeros_like(a)
            starts = np.concatenate([np.c_[cx + a, cy + b, zero], np.c_[cx + b, cy + a, zero]])
            ends = np.concatenate([np.c_[cx + a, cy + b + 0.1, zero],
                                   np.c_[cx + b + 0.1, cy + a, zero]])
            pts = np.empty((2 * len(starts), 3))
            pts[0::2], pts[1::2] = starts, ends
            grid = mg.LineSegments(mg.PointsGeometry(pts.T.astype(np.float32)),
                                   mg.LineBasicMaterial(color=rgb_int(FLOOR_GRID_COLOR)))
            self._set_object("/Floor/grid", grid)
            T = np.eye(4)
            T[2, 3] = 0.001  # 2 mm above the plane: no depth fight at grazing views
            self._set_transform("/Floor/grid", T)

    # -- what the view should hold ---------------------------------------------------------
    def _geometry_paths(self, item: RobotItem) -> list[str]:
        state = self._robot_state(item)
        if state.paths:
            return [p for p in state.paths if p]
        return [f"{self._path(item.name)}/{g.name}" for g in state.visual_model.geometryObjects]

    def expected_paths(self, scene: Scene) -> tuple[set[str], set[str]]:
        """``(objects, nodes)``: the paths ``scene`` puts under ``/meshcat``
        (:func:`graspviz.viz.scene_check.expected_paths`)."""
        return scene_check.expected_paths(scene, self._geometry_paths)

    def _on_scene_report(self, report: dict[str, Any]) -> None:
        self.last_report = self.compare(report)
        if self.widget is not None:
            self.widget.publish_scene_report(self.last_report)

    def compare(self, report: dict[str, Any]) -> dict[str, Any]:
        """Compare a view's scene-tree ``report`` with the scene it should show
        (:attr:`scene_source`, else the last drawn); see
        :func:`graspviz.viz.scene_check.compare`."""
        try:
            scene = self.scene_source() if self.scene_source is not None else self.last_scene
            scene = scene or Scene()
            objects, nodes = self.expected_paths(scene)
            items, error = sorted(scene.names()), ""
        except Exception as exc:  # noqa: BLE001 - a report must not raise in a callback
            objects, nodes, items, error = set(), set(), [], f"{type(exc).__name__}: {exc}"
        latest = self.widget.update_id if self.widget is not None else report["update_id"]
        settled = report["update_id"] == latest and (self.widget is None or self.widget.settled)
        return scene_check.compare(report, objects, nodes, items, latest, settled, error)

    def check_scene(self) -> None:
        """Ask the views for their scene trees; :attr:`last_report` and the widget's
        ``scene_report`` get the comparison when they answer (asynchronously)."""
        if self.widget is not None:
            self.widget.request_scene_report()

    # -- camera ----------------------------------------------------------------------------
    def scene_points(self, scene: Scene | None = None) -> np.ndarray:
        """World points ``(N, 3)`` (m) whose box holds everything in ``scene`` but labels."""
        scene = scene if scene is not None else (self.last_scene or Scene())
        return framing.scene_points(
            scene, lambda r: rg.world_corners(self._robot_state(r), r.q, r.T_base_to_world))

    def frame(self, scene: Scene | None = None, direction: Any = framing.DEFAULT_VIEW) -> dict:
        """Aim the camera at everything in ``scene`` (default: the last drawn).

        The view looks along ``direction`` (world, target to camera) at the centre of the
        scene, as close as lets all of it show below the status lines (the notebook
        widget, from the outline of the scene's points; meshcat's own server frames the
        bounding sphere). Returns the framing ``{"center", "radius", "box", "points",
        "min_radius", "min_half", "direction", "seq"}``.
        """
        points = self.scene_points(scene)
        centre, radius = framing.bounding_sphere(points)
        d = np.asarray(direction, dtype=float).reshape(3)
        seq = int(self.camera.get("seq", 0)) + 1
        self.camera = {"center": [float(c) for c in centre], "radius": float(radius),
                       "box": framing.bounding_box(points), "points": framing.outline(points),
                       "min_radius": framing.MIN_RADIUS, "min_half": framing.MIN_HALF_HEIGHT,
                       "direction": [float(c) for c in d / np.linalg.norm(d)], "seq": seq}
        if self.widget is not None:
            self.widget.camera = dict(self.camera)
        else:  # meshcat's server: the target stays at the origin, move the camera only
            dist = radius / np.sin(np.radians(75.0) / 2)
            self.set_camera(centre + d / np.linalg.norm(d) * dist)
        return dict(self.camera)

    def frames(self, scene: Scene | None = None) -> bool:
        """True if everything in ``scene`` (default: the last drawn) lies in the framing."""
        return framing.fits(self.scene_points(scene), self.camera)

    # -- animation -------------------------------------------------------------------------
    def make_animation(self, animation: Animation, fps: int = 30) -> mca.Animation:
        """The animation as a ``meshcat.animation.Animation`` (every frame, every track;
        :meth:`play` sends a lighter equivalent). Items must have been drawn before."""
        return anim.meshcat_animation(self.vis, animation, self._path, self._robot_poses, fps)

    # -- export ----------------------------------------------------------------------------
    @property
    def cache(self) -> CommandCache:
        """The scene cache (latest command per path) both back ends keep."""
        return self.window.cache

    def flush(self) -> None:
        """Send pending commands now (widget back end; no-op for the server)."""
        if self.widget is not None:
            self.widget.flush()

    def static_html(self, title: str = "graspviz") -> str:
        """Standalone HTML page of the current scene; opens from ``file://``, no kernel."""
        return static_html_from_commands(self.cache.commands(), title, camera=self.camera)

    def save_html(self, path: str | Path, title: str = "graspviz") -> Path:
        """Write :meth:`static_html` to ``path`` (a file name ending in ``.html``) and
        return it.

        Refuses, with :class:`~graspviz.errors.InputError`, any other suffix and a path
        that is a symbolic link (a link is never written through, even one created between
        the check and the write: the file is opened with ``O_NOFOLLOW``).
        """
        path = Path(path)
        if path.suffix.lower() != ".html":
            raise InputError(f"save_html writes only .html files, got {path.name!r}",
                             "path", str(path))
        if path.is_symlink():
            raise InputError(f"save_html does not write through a symbolic link: {path} "
                             f"is one", "path", str(path))
        data = self.static_html(title).encode("utf-8")
        flags = os.O_WRONLY | os.O_CREAT | os.O_TRUNC | getattr(os, "O_NOFOLLOW", 0)
        try:
            fd = os.open(path, flags, 0o644)
        except OSError as exc:
            if path.is_symlink():  # a link appeared after the check
                raise InputError(f"save_html does not write through a symbolic link: "
                                 f"{path} is one", "path", str(path)) from None
            raise exc
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        return path

    def close(self) -> None:
        """Close the widget, or stop the meshcat server this viewer started."""
        if self.widget is not None:
            self.widget.close_window()
            self.widget.close()
        if self._server is not None:
            self._server.close()

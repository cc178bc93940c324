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
``/meshcat/<item name>/<geometry name>``.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Iterator
from contextlib import contextmanager, nullcontext
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import meshcat
import meshcat.animation as mca
import meshcat.commands
import meshcat.geometry as mg
import meshcat.path
import numpy as np
import pinocchio as pin

from graspviz.scene import (
    Animation,
    LabelItem,
    LinesItem,
    MeshItem,
    PointsItem,
    RobotItem,
    Scene,
    TrajectoryItem,
)

from .geometry import (
    MAX_SPHERE_POINTS,
    MeshFile,
    TextSprite,
    ZCylinder,
    capsule_mesh,
    crc,
    lower_matrix,
    phong,
    rgb_int,
    spheres_mesh,
    with_scale,
)
from .server import ServerWindow
from .widget import CommandCache, MeshcatWidget, static_html_from_commands

try:  # Pinocchio 3+ ships coal; older builds call it hppfcl.
    import coal as _fcl
except ImportError:  # pragma: no cover - depends on the Pinocchio build
    try:
        import hppfcl as _fcl  # type: ignore[no-redef]
    except ImportError:
        _fcl = None

ROOT = "/meshcat"
#: Default camera position in world coordinates (m): a three-quarter view of a hand
#: at the origin. Meshcat's orbit controls keep looking at the origin.
DEFAULT_CAMERA = (0.3, -0.3, 0.25)

RobotResolver = Callable[[str], Any]


# -- per-item bookkeeping -------------------------------------------------------------------
@dataclass
class _RobotState:
    robot: Any
    model: pin.Model
    data: pin.Data
    visual_model: pin.GeometryModel
    visual_data: pin.GeometryData
    paths: list[str] = field(default_factory=list)  # one per visual geometry ("" = skipped)
    scales: list[np.ndarray] = field(default_factory=list)


@dataclass
class _ItemState:
    kind: str
    fingerprint: tuple
    robot: _RobotState | None = None


def _default_resolver(name: str) -> Any:
    from graspviz import robots  # lazy: the engine module is heavier than the view

    return robots.load(name)


# -- the viewer -----------------------------------------------------------------------------
class Viewer:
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
        Camera position in world coordinates (m); ``None`` keeps :data:`DEFAULT_CAMERA`.
    max_rate : float
        Widget back end: at most this many messages per second (Hz).
    zmq_url : str, optional
        Server back end: connect to an already running meshcat server.

    Examples
    --------
    >>> viewer = Viewer()                      # doctest: +SKIP
    >>> viewer.draw(scene); viewer             # doctest: +SKIP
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
        self.height = height
        self.window = window
        self.vis = meshcat.Visualizer(window=window)
        self.resolve_robot: RobotResolver = resolve_robot or _default_resolver
        self._robots: dict[str, Any] = {}  # resolved robots by model name
        self._items: dict[str, _ItemState] = {}
        self._last_T: dict[str, np.ndarray] = {}  # last transform sent, by path
        self._animation_fp: tuple | None = None
        if camera_position is not None:
            self.set_camera(camera_position)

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
    @contextmanager
    def batch(self) -> Iterator[None]:
        """Send everything drawn inside the block as one message (widget back end)."""
        ctx = self.widget.hold() if self.widget is not None else nullcontext()
        with ctx:
            yield

    def _path(self, name: str) -> str:
        return f"{ROOT}/{name}"

    def _set_transform(self, path: str, T: np.ndarray, force: bool = False) -> None:
        last = self._last_T.get(path)
        if not force and last is not None and np.array_equal(last, T):
            return  # unchanged: nothing to send
        self._last_T[path] = np.array(T, dtype=float, copy=True)
        self.window.send_lowered(
            {"type": "set_transform", "path": path, "matrix": lower_matrix(T)}
        )

    def _set_object(self, path: str, obj: Any, material: Any = None) -> None:
        if isinstance(obj, mg.Geometry):
            obj = mg.Mesh(obj, material or mg.MeshPhongMaterial())
        cmd = {"type": "set_object", "path": path, "object": obj.lower()}
        self.window.send_lowered(cmd)

    def _delete(self, path: str) -> None:
        self.window.send_lowered({"type": "delete", "path": path})
        for p in [p for p in self._last_T if p == path or p.startswith(path + "/")]:
            del self._last_T[p]

    def set_camera(self, position: Any) -> None:
        """Place the camera at ``position (3,)`` world coordinates (m), looking at the origin.

        Uses ``set_property("position")`` on ``/Cameras/default/rotated/<object>``
        (Pinocchio's ``setCameraPreset`` is broken with meshcat 0.3.2); that node lives in
        meshcat's y-up rotated frame, so world ``(x, y, z)`` becomes ``(x, z, -y)``.
        """
        x, y, z = (float(c) for c in np.asarray(position, dtype=float).reshape(3))
        self.window.send_lowered({"type": "set_property",
                                  "path": "/Cameras/default/rotated/<object>",
                                  "property": "position", "value": [x, z, -y]})

    def set_property(self, path: str, key: str, value: Any) -> None:
        """Raw meshcat ``set_property`` (``value`` must be plain Python: lists, floats)."""
        self.window.send_lowered({"type": "set_property", "path": path,
                                  "property": key, "value": value})

    # -- drawing ---------------------------------------------------------------------------
    def draw(self, scene: Scene) -> None:
        """Draw ``scene``, sending only what changed since the previous draw.

        New items (or items whose geometry fingerprint changed) get ``set_object``;
        known items get ``set_transform`` for poses that moved; items absent from
        ``scene`` are deleted. With the widget back end the whole draw is one message.
        Labels are camera-facing text sprites (meshcat's ``_text`` texture).
        If ``scene.animation`` is set and new, it is loaded and played once.
        """
        with self.batch():
            names = set(scene.names())
            for name in sorted(set(self._items) - names):
                self._forget(name, delete=True)
            for item in scene.meshes:
                self._draw_mesh(item)
            for item in scene.robots:
                self._draw_robot(item)
            for item in scene.points:
                self._draw_points(item)
            for item in scene.lines:
                self._draw_lines(item)
            for item in scene.trajectories:
                self._draw_trajectory(item)
            for item in scene.labels:
                self._draw_label(item)
            if scene.animation is not None and scene.animation.frames:
                fp = (id(scene.animation), len(scene.animation.frames),
                      scene.animation.duration)
                if fp != self._animation_fp:
                    self.play(scene.animation)

    def clear(self) -> None:
        """Delete every drawn item."""
        with self.batch():
            for name in sorted(self._items):
                self._forget(name, delete=True)

    def _forget(self, name: str, delete: bool) -> None:
        if name not in self._items:
            return
        if delete:
            self._delete(self._path(name))
        del self._items[name]
        # Deleting "a" deletes "a/b" in the viewer too: forget it so it is redrawn.
        for other in [n for n in self._items if n.startswith(name + "/")]:
            del self._items[other]

    def _needs_object(self, name: str, kind: str, fingerprint: tuple) -> bool:
        state = self._items.get(name)
        if state is not None and state.kind == kind and state.fingerprint == fingerprint:
            return False
        if state is not None and (state.kind != kind or kind == "robot"):
            self._forget(name, delete=True)
        self._items[name] = _ItemState(kind, fingerprint)
        return True

    def _draw_mesh(self, item: MeshItem) -> None:
        fp = (item.vertices.shape, item.faces.shape, crc(item.vertices), crc(item.faces),
              tuple(item.color), item.opacity)
        path = self._path(item.name)
        if self._needs_object(item.name, "mesh", fp):
            geom = mg.TriangularMeshGeometry(item.vertices, item.faces)
            self._set_object(path, geom, phong(item.color, item.opacity))
        self._set_transform(path, item.T_mesh_to_world)

    def _draw_points(self, item: PointsItem) -> None:
        fp = (item.positions.shape, crc(item.positions), crc(item.colors), item.size)
        if not self._needs_object(item.name, "points", fp):
            return
        path = self._path(item.name)
        if len(item.positions) <= MAX_SPHERE_POINTS:
            v, f, c = spheres_mesh(item.positions, item.size / 2.0, item.colors)
            geom = mg.TriangularMeshGeometry(v, f, color=c)
            self._set_object(path, geom, phong((1, 1, 1), 1.0, vertex_colors=True))
        else:
            cloud = mg.PointCloud(item.positions.T.astype(np.float32),
                                  np.asarray(item.colors, dtype=np.float32).T, size=item.size)
            self._set_object(path, cloud)
        self._set_transform(path, np.eye(4))

    def _draw_lines(self, item: LinesItem) -> None:
        fp = (item.starts.shape, crc(item.starts), crc(item.ends), tuple(item.color))
        if not self._needs_object(item.name, "lines", fp):
            return
        pts = np.empty((2 * len(item.starts), 3))
        pts[0::2], pts[1::2] = item.starts, item.ends
        obj = mg.LineSegments(mg.PointsGeometry(pts.T.astype(np.float32)),
                              mg.LineBasicMaterial(color=rgb_int(item.color)))
        self._set_object(self._path(item.name), obj)
        self._set_transform(self._path(item.name), np.eye(4))

    def _draw_trajectory(self, item: TrajectoryItem) -> None:
        fp = (item.positions.shape, crc(item.positions), tuple(item.color))
        if not self._needs_object(item.name, "trajectory", fp):
            return
        obj = mg.Line(mg.PointsGeometry(item.positions.T.astype(np.float32)),
                      mg.LineBasicMaterial(color=rgb_int(item.color)))
        self._set_object(self._path(item.name), obj)
        self._set_transform(self._path(item.name), np.eye(4))

    def _draw_label(self, item: LabelItem) -> None:
        path = self._path(item.name)
        if self._needs_object(item.name, "label", (item.text,)):
            self._set_object(path, TextSprite(item.text))
        T = np.eye(4)
        T[:3, 3] = item.position
        self._set_transform(path, T)

    # -- robots ----------------------------------------------------------------------------
    def _robot(self, model_name: str) -> Any:
        if model_name not in self._robots:
            self._robots[model_name] = self.resolve_robot(model_name)
        return self._robots[model_name]

    def _draw_robot(self, item: RobotItem) -> None:
        fp = (item.model, None if item.color is None else tuple(item.color), item.opacity)
        path = self._path(item.name)
        if self._needs_object(item.name, "robot", fp):
            robot = self._robot(item.model)
            state = _RobotState(robot, robot.model, robot.model.createData(),
                                robot.visual_model, pin.GeometryData(robot.visual_model))
            self._items[item.name].robot = state
            for gobj in robot.visual_model.geometryObjects:
                gpath = f"{path}/{gobj.name}"
                ok = self._load_geometry(gpath, gobj, item)
                state.paths.append(gpath if ok else "")
                state.scales.append(np.asarray(gobj.meshScale, dtype=float).copy())
        state = self._items[item.name].robot
        assert state is not None
        self._set_transform(path, item.T_base_to_world)
        for gpath, T in zip(state.paths, self.robot_placements(state, item.q), strict=True):
            if gpath:
                self._set_transform(gpath, T)

    @staticmethod
    def robot_placements(state: _RobotState, q: np.ndarray) -> list[np.ndarray]:
        """Poses ``(4, 4)`` of each visual geometry (scale applied) in the robot's root frame."""
        q = np.asarray(q, dtype=float)
        if q.shape != (state.model.nq,):
            raise ValueError(f"q must have shape ({state.model.nq},), got {q.shape}")
        pin.framesForwardKinematics(state.model, state.data, q)
        pin.updateGeometryPlacements(state.model, state.data, state.visual_model,
                                     state.visual_data)
        return [with_scale(M.homogeneous, s)
                for M, s in zip(state.visual_data.oMg, state.scales, strict=True)]

    def _load_geometry(self, path: str, gobj: Any, item: RobotItem) -> bool:
        """``set_object`` for one Pinocchio visual geometry; ``False`` if unsupported."""
        if item.color is not None:
            rgba = (*item.color, item.opacity)
        else:
            c = np.asarray(gobj.meshColor, dtype=float)
            rgba = (c[0], c[1], c[2], float(c[3]) * item.opacity)
        material = phong(rgba[:3], rgba[3])
        mesh_path = str(gobj.meshPath or "")
        suffix = Path(mesh_path).suffix.lower()
        geom = gobj.geometry
        try:
            if suffix == ".dae" and Path(mesh_path).is_file():
                # Collada keeps its own materials/textures unless the model overrides them.
                from pinocchio.visualize.meshcat_visualizer import DaeMeshGeometry

                obj = DaeMeshGeometry(mesh_path)
                obj.path = meshcat.path.Path(tuple(p for p in path.split("/") if p))
                if gobj.overrideMaterial or item.color is not None:
                    obj.material = material
                self.window.send_lowered(obj.lower())
                return True
            if suffix in (".stl", ".obj") and Path(mesh_path).is_file():
                self._set_object(path, MeshFile(mesh_path), material)
                return True
            obj = self._primitive(geom)
            if obj is not None:
                self._set_object(path, obj, material)
                return True
        except Exception as err:  # a broken asset should not kill the whole robot
            warnings.warn(f"could not draw geometry {gobj.name!r}: {err}", stacklevel=3)
            return False
        warnings.warn(f"geometry {gobj.name!r} ({type(geom).__name__}) is not drawable",
                      stacklevel=3)
        return False

    @staticmethod
    def _primitive(geom: Any) -> Any:
        """meshcat geometry for a coal shape or mesh (``None`` if not supported)."""
        if _fcl is None:
            return None
        if isinstance(geom, _fcl.Capsule):
            v, f = capsule_mesh(2.0 * geom.halfLength, geom.radius)
            return mg.TriangularMeshGeometry(v, f)
        if isinstance(geom, _fcl.Cylinder):
            return ZCylinder(2.0 * geom.halfLength, geom.radius)
        if isinstance(geom, _fcl.Box):
            return mg.Box([float(x) for x in 2.0 * np.asarray(geom.halfSide)])
        if isinstance(geom, _fcl.Sphere):
            return mg.Sphere(float(geom.radius))
        if isinstance(geom, _fcl.Ellipsoid):
            return mg.Ellipsoid([float(r) for r in geom.radii])
        if isinstance(geom, (_fcl.BVHModelBase, _fcl.ConvexBase)):
            from pinocchio.visualize.meshcat_visualizer import loadMesh

            return loadMesh(geom)
        return None

    # -- animation -------------------------------------------------------------------------
    def make_animation(self, animation: Animation, fps: int = 30) -> mca.Animation:
        """Build a meshcat animation from ``animation`` frames (robots and poses).

        Robot items get tracks for each visual geometry, items in ``frame.transforms``
        a track for their node. Point positions in ``frame.points`` cannot be keyframed
        by meshcat (they are geometry, not a pose) and are ignored here; draw them per
        frame from Python instead. Items must have been drawn before.
        """
        anim = mca.Animation(default_framerate=fps)
        for frame in animation.frames:
            k = int(round(frame.time * fps))
            with anim.at_frame(self.vis, k) as f:
                for name, T in frame.transforms.items():
                    self._keyframe(f, self._path(name), np.asarray(T, dtype=float))
                for name, q in frame.robots.items():
                    state = self._items.get(name)
                    if state is None or state.robot is None:
                        raise KeyError(f"animation refers to robot {name!r}, not drawn yet")
                    for gpath, T in zip(state.robot.paths,
                                        self.robot_placements(state.robot, q), strict=True):
                        if gpath:
                            self._keyframe(f, gpath, T)
        return anim

    @staticmethod
    def _keyframe(frame_vis: Any, path: str, T: np.ndarray) -> None:
        sub = frame_vis
        for part in path.split("/")[2:]:  # drop "" and "meshcat": frame_vis is at /meshcat
            sub = sub[part]
        scale = np.linalg.norm(T[:3, :3], axis=0)
        R = np.eye(4)
        R[:3, :3] = T[:3, :3] / scale
        sub.set_property("position", "vector3", [float(x) for x in T[:3, 3]])
        sub.set_property("quaternion", "quaternion", [float(x) for x in mca.js_quaternion(R)])
        if not np.allclose(scale, 1.0):
            sub.set_property("scale", "vector3", [float(s) for s in scale])

    def play(self, animation: Animation, repetitions: int = 1, play: bool = True) -> None:
        """Load ``animation`` into the view (meshcat's Animations panel can replay it)."""
        anim = self.make_animation(animation)
        self._animation_fp = (id(animation), len(animation.frames), animation.duration)
        cmd = meshcat.commands.SetAnimation(anim, play=play, repetitions=repetitions).lower()
        self.window.send_lowered(cmd)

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
        return static_html_from_commands(self.cache.commands(), title)

    def save_html(self, path: str | Path, title: str = "graspviz") -> Path:
        """Write :meth:`static_html` to ``path`` and return it."""
        path = Path(path)
        path.write_text(self.static_html(title), encoding="utf-8")
        return path

    def close(self) -> None:
        """Close the widget, or stop the meshcat server this viewer started."""
        if self.widget is not None:
            self.widget.close_window()
            self.widget.close()
        if self._server is not None:
            self._server.close()

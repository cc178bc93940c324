"""Incremental drawing of a :class:`graspviz.scene.Scene` into a meshcat window.

:class:`SceneDrawer` keeps, per item it drew, a fingerprint of its geometry and the last
transform sent per path: a new draw sends ``set_object`` only for new or changed items,
``set_transform`` only for poses that moved, and deletes items absent from the new scene
together with the groups they leave empty. Robots come from their Pinocchio visual model
(:mod:`graspviz.viz.robot_geometry`); a scene's animation is played once
(:mod:`graspviz.viz.animation`) and stopped when its result goes or the student moves
something while it plays. :class:`graspviz.viz.Viewer` adds the back ends, the camera,
the check of a view's tree and the export.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager, nullcontext
from dataclasses import dataclass
from typing import Any

import meshcat.geometry as mg
import numpy as np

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

from . import animation as anim
from . import robot_geometry as rg
from .geometry import (
    MAX_SPHERE_POINTS,
    TextSprite,
    crc,
    lower_matrix,
    phong,
    rgb_int,
    spheres_mesh,
)

ROOT = "/meshcat"
RobotResolver = Callable[[str], Any]


@dataclass
class ItemState:
    """What the drawer knows of a drawn item: its kind, geometry fingerprint, robot."""

    kind: str
    fingerprint: tuple
    robot: rg.RobotState | None = None


def default_resolver(name: str) -> Any:
    """:func:`graspviz.robots.load` (imported lazily: the engine is heavier than the view)."""
    from graspviz import robots

    return robots.load(name)


def ancestors(name: str) -> list[str]:
    """``"a/b/c"`` -> ``["a/b", "a"]`` (deepest first)."""
    parts = name.split("/")
    return ["/".join(parts[:k]) for k in range(len(parts) - 1, 0, -1)]


class SceneDrawer:
    """Draws scenes into ``window`` (a meshcat window with ``send_lowered``), incrementally.

    ``resolve_robot(name) -> robot`` gives a robot item's model (``.model``,
    ``.visual_model``); ``hold()`` of the window, if it has one, makes a draw one message.
    """

    def __init__(self, window: Any, resolve_robot: RobotResolver | None = None) -> None:
        self.window = window
        self.resolve_robot: RobotResolver = resolve_robot or default_resolver
        self.last_scene: Scene | None = None
        self._robots: dict[str, Any] = {}  # resolved robots by model name
        self._items: dict[str, ItemState] = {}
        self._last_T: dict[str, np.ndarray] = {}  # last transform sent, by path
        self._animation_fp: tuple | None = None
        self._animation_end = 0.0  # time.monotonic() when the playing animation ends
        self._animated: set[str] = set()  # item names the loaded animation moves
        self._sent = 0  # transforms sent during the current draw

    # -- low level -----------------------------------------------------------------------
    @contextmanager
    def batch(self) -> Iterator[None]:
        """Send everything drawn inside the block as one message (widget back end)."""
        hold = getattr(self.window, "hold", None)
        ctx = hold() if hold is not None else nullcontext()
        with ctx:
            yield

    def _path(self, name: str) -> str:
        return f"{ROOT}/{name}"

    def _set_transform(self, path: str, T: np.ndarray, force: bool = False) -> None:
        last = self._last_T.get(path)
        if not force and last is not None and np.array_equal(last, T):
            return  # unchanged: nothing to send
        self._last_T[path] = np.array(T, dtype=float, copy=True)
        self._sent += 1
        self.window.send_lowered(
            {"type": "set_transform", "path": path, "matrix": lower_matrix(T)}
        )

    def _set_object(self, path: str, obj: Any, material: Any = None) -> None:
        rg.send_object(self.window, path, obj, material)

    def _delete(self, path: str) -> None:
        self.window.send_lowered({"type": "delete", "path": path})
        for p in [p for p in self._last_T if p == path or p.startswith(path + "/")]:
            del self._last_T[p]

    # -- drawing ---------------------------------------------------------------------------
    def draw(self, scene: Scene) -> None:
        """Draw ``scene``, sending only what changed since the previous draw.

        New items (or items whose geometry fingerprint changed) get ``set_object``;
        known items get ``set_transform`` for poses that moved; items absent from
        ``scene`` are deleted, and so are groups they leave empty. With the widget back
        end the whole draw is one message. Labels are camera-facing text sprites.
        If ``scene.animation`` is set and new, it is loaded and played once; a scene
        without it, or a change of pose while it plays, stops it.
        """
        with self.batch():
            self._sent = 0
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
            for k, item in enumerate(scene.labels):
                self._draw_label(item, k)
            self._update_animation(scene)
        self.last_scene = scene

    def _update_animation(self, scene: Scene) -> None:
        anim = scene.animation if scene.animation is not None and scene.animation.frames \
            else None
        fp = None if anim is None else (id(anim), len(anim.frames), anim.duration)
        if fp is not None and fp != self._animation_fp:
            self.play(anim)
            return
        playing = time.monotonic() < self._animation_end
        if self._animation_fp is not None and (fp is None or (playing and self._sent)):
            # the animation's result is gone, or the student moved something while it
            # played: stop it and put every animated pose where the scene says
            self.stop_animation()
            for item in scene.robots:
                if item.name in self._animated:
                    self._draw_robot(item, force=True)

    def stop_animation(self) -> None:
        """Stop and unload the animation (the poses stay where it left them)."""
        self.window.send_lowered(anim.set_animation_command([], play=False))
        self._animation_fp = None
        self._animation_end = 0.0
        self._animated = set()

    def clear(self) -> None:
        """Delete every drawn item."""
        with self.batch():
            for name in sorted(self._items):
                self._forget(name, delete=True)
        self.last_scene = Scene()

    def _forget(self, name: str, delete: bool) -> None:
        if name not in self._items:
            return
        if delete:
            self._delete(self._path(name))
        del self._items[name]
        # Deleting "a" deletes "a/b" in the viewer too: forget it so it is redrawn.
        for other in [n for n in self._items if n.startswith(name + "/")]:
            del self._items[other]
        if delete:  # a group ("preshape/" for "preshape/joints") left empty goes too
            for group in ancestors(name):
                if not any(n == group or n.startswith(group + "/") for n in self._items):
                    self._delete(self._path(group))

    def _needs_object(self, name: str, kind: str, fingerprint: tuple) -> bool:
        state = self._items.get(name)
        if state is not None and state.kind == kind and state.fingerprint == fingerprint:
            return False
        if state is not None and (state.kind != kind or kind == "robot"):
            self._forget(name, delete=True)
        self._items[name] = ItemState(kind, fingerprint)
        return True

    def _draw_mesh(self, item: MeshItem) -> None:
        fp = (item.vertices.shape, item.faces.shape, crc(item.vertices), crc(item.faces),
              tuple(item.color), item.opacity, item.on_top)
        path = self._path(item.name)
        if self._needs_object(item.name, "mesh", fp):
            geom = mg.TriangularMeshGeometry(item.vertices, item.faces)
            self._set_object(path, geom, phong(item.color, item.opacity, on_top=item.on_top))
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

    def _draw_label(self, item: LabelItem, order: int = 0) -> None:
        """A label; ``order``: its place among the scene's labels (status lines are listed
        in it)."""
        path = self._path(item.name)
        key = (item.text, item.corner, order if item.corner else 0)
        if self._needs_object(item.name, "label", key):
            self._set_object(path, TextSprite(item.text, corner=item.corner, order=order))
        T = np.eye(4)
        T[:3, 3] = item.position
        self._set_transform(path, T)

    # -- robots ----------------------------------------------------------------------------
    def _robot(self, model_name: str) -> Any:
        if model_name not in self._robots:
            self._robots[model_name] = self.resolve_robot(model_name)
        return self._robots[model_name]

    def _draw_robot(self, item: RobotItem, force: bool = False) -> None:
        fp = (item.model, None if item.color is None else tuple(item.color), item.opacity)
        path = self._path(item.name)
        if self._needs_object(item.name, "robot", fp):
            robot = self._robot(item.model)
            state = rg.new_state(robot)
            self._items[item.name].robot = state
            for gobj in robot.visual_model.geometryObjects:
                gpath = f"{path}/{gobj.name}"
                ok = rg.load_geometry(self.window, gpath, gobj, item.color, item.opacity)
                state.paths.append(gpath if ok else "")
                state.scales.append(np.asarray(gobj.meshScale, dtype=float).copy())
        state = self._items[item.name].robot
        assert state is not None
        self._set_transform(path, item.T_base_to_world, force)
        for gpath, T in zip(state.paths, self.robot_placements(state, item.q), strict=True):
            if gpath:
                self._set_transform(gpath, T, force)

    @staticmethod
    def robot_placements(state: rg.RobotState, q: np.ndarray) -> list[np.ndarray]:
        """Poses ``(4, 4)`` of each visual geometry (scale applied) in the robot's root frame."""
        return rg.placements(state, q)

    def _load_geometry(self, path: str, gobj: Any, item: RobotItem) -> bool:
        """``set_object`` for one Pinocchio visual geometry; ``False`` if unsupported."""
        return rg.load_geometry(self.window, path, gobj, item.color, item.opacity)

    @staticmethod
    def _primitive(geom: Any) -> Any:
        """meshcat geometry for a coal shape or mesh (``None`` if not supported)."""
        return rg.primitive(geom)

    def _robot_state(self, item: RobotItem) -> rg.RobotState:
        """The drawn state of ``item``, or a fresh one (nothing drawn) for another model."""
        known = self._items.get(item.name)
        if known is not None and known.robot is not None and known.fingerprint[0] == item.model:
            return known.robot
        return rg.new_state(self._robot(item.model))

    # -- animation -------------------------------------------------------------------------
    def _robot_poses(self, name: str, q: np.ndarray) -> list[tuple[str, np.ndarray]]:
        """``(path, pose)`` of each drawn geometry of robot item ``name`` at ``q``."""
        state = self._items.get(name)
        if state is None or state.robot is None:
            raise KeyError(f"animation refers to robot {name!r}, not drawn yet")
        return [(p, T) for p, T in zip(state.robot.paths,
                                       self.robot_placements(state.robot, q), strict=True) if p]

    def play(self, animation: Animation, repetitions: int = 1, play: bool = True,
             fps: int = 30) -> None:
        """Load ``animation`` into the view and play it (meshcat's Animations panel can
        replay it). At most :data:`graspviz.viz.animation.MAX_KEYFRAMES` keyframes are
        sent; poses that never move are left out (:mod:`graspviz.viz.animation`)."""
        frames = anim.keyframe_indices(len(animation.frames))
        tracks = anim.pose_tracks(animation, self._path, self._robot_poses, frames)
        times = [int(round(animation.frames[int(i)].time * fps)) for i in frames]
        lowered = anim.lower_animation(tracks, np.asarray(times), fps, self._last_T)
        self._animation_fp = (id(animation), len(animation.frames), animation.duration)
        self._animation_end = time.monotonic() + animation.duration * repetitions + 0.3
        self._animated = {n for f in animation.frames for n in (*f.robots, *f.transforms)}
        self.window.send_lowered(anim.set_animation_command(lowered, play, repetitions))

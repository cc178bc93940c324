"""Plain-data description of what to draw.

A :class:`Scene` is what the engine hands to a view: meshes with poses and colours,
robot configurations, point sets, line sets, trajectories, text labels and an
optional timed animation. It holds numpy arrays and strings only, never a viewer
object, so tests can inspect it and any view (Meshcat in a notebook, a static HTML
page, a matplotlib plot) can draw it.

Conventions
-----------
* Positions are in metres, in the world frame.
* Poses are homogeneous transforms ``T_<thing>_to_world`` of shape ``(4, 4)``.
* Colours are RGB triples in ``[0, 1]``.
* Every element has a ``name``; names are unique within a scene and become paths in
  the viewer's scene tree (``"object"``, ``"hand"``, ``"preshape/joints"``), so
  a redraw can update only what changed.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ._checks import check_points

Color = tuple[float, float, float]

#: Named colours used across lessons (the paper's Figure 4 palette among them).
COLORS: dict[str, Color] = {
    "red": (0.85, 0.1, 0.1),
    "green": (0.1, 0.7, 0.2),
    "blue": (0.15, 0.3, 0.9),
    "magenta": (0.85, 0.1, 0.85),
    "black": (0.05, 0.05, 0.05),
    "orange": (1.0, 0.55, 0.0),
    "grey": (0.6, 0.6, 0.6),
    "object": (0.95, 0.75, 0.35),
    "skin": (0.93, 0.76, 0.64),
}

#: Seed 000, Figure 4: CMC red; index green, middle blue, ring magenta, little black (the
#: thumb, which the paper does not optimise, orange). Plots and the 3-D view share these.
FINGER_COLORS: dict[str, Color] = {
    "cmc": COLORS["red"], "thumb": COLORS["orange"], "index": COLORS["green"],
    "middle": COLORS["blue"], "ring": COLORS["magenta"], "little": COLORS["black"],
}


def _as_points(array: np.ndarray, what: str) -> np.ndarray:
    return check_points(what, array, min_rows=0)


def _as_transform(T: np.ndarray | None, what: str) -> np.ndarray:
    if T is None:
        return np.eye(4)
    T = np.asarray(T, dtype=float)
    if T.shape != (4, 4):
        raise ValueError(f"{what} must be a (4, 4) homogeneous transform, got shape {T.shape}")
    return T


def _as_color(color: Color | str, what: str = "color") -> Color:
    if isinstance(color, str):
        if color not in COLORS:
            raise ValueError(f"unknown {what} {color!r}; named colours are {sorted(COLORS)}")
        return COLORS[color]
    rgb = tuple(float(c) for c in color)
    if len(rgb) != 3 or not all(0.0 <= c <= 1.0 for c in rgb):
        raise ValueError(f"{what} must be an RGB triple in [0, 1], got {color!r}")
    return rgb  # type: ignore[return-value]


@dataclass
class MeshItem:
    """A triangle mesh: ``vertices (V, 3)`` metres in its own frame, ``faces (F, 3)`` int."""

    name: str
    vertices: np.ndarray
    faces: np.ndarray
    T_mesh_to_world: np.ndarray = field(default_factory=lambda: np.eye(4))
    color: Color = COLORS["object"]
    opacity: float = 1.0
    #: Drawn over everything else, never hidden (a frame's axes inside the palm).
    on_top: bool = False


@dataclass
class RobotItem:
    """A robot or hand drawn from its Pinocchio visual model.

    ``model`` is the name understood by :func:`graspviz.robots.load` (``"allegro"``,
    ``"humanlike"``, ``"panda+allegro"``, ...); ``q`` its configuration ``(nq,)``;
    ``T_base_to_world`` places the model's root frame.
    """

    name: str
    model: str
    q: np.ndarray
    T_base_to_world: np.ndarray = field(default_factory=lambda: np.eye(4))
    color: Color | None = None
    opacity: float = 1.0


@dataclass
class PointsItem:
    """A point set drawn as small spheres: ``positions (N, 3)`` metres, ``colors (N, 3)``."""

    name: str
    positions: np.ndarray
    colors: np.ndarray
    size: float = 0.004


@dataclass
class LinesItem:
    """Line segments from ``starts (N, 3)`` to ``ends (N, 3)`` (e.g. correspondences)."""

    name: str
    starts: np.ndarray
    ends: np.ndarray
    color: Color = COLORS["grey"]


@dataclass
class TrajectoryItem:
    """A polyline through ``positions (T, 3)`` metres (e.g. a DMP rollout of the wrist)."""

    name: str
    positions: np.ndarray
    color: Color = COLORS["red"]


@dataclass
class LabelItem:
    """A short text shown at ``position (3,)`` metres, or, with ``corner``, a status line:
    shown in the view's top-left corner, under the earlier ones, so that it never lies over
    the geometry (its position is then unused)."""

    name: str
    text: str
    position: np.ndarray
    corner: bool = False


@dataclass
class AnimationFrame:
    """One timed frame: new configurations of robots and new poses of items, by name.

    ``time`` in seconds from the start; ``robots`` maps a robot item's name to ``q``;
    ``transforms`` maps an item's name to its ``(4, 4)`` pose; ``points`` maps a point
    item's name to new ``positions (N, 3)``.
    """

    time: float
    robots: dict[str, np.ndarray] = field(default_factory=dict)
    transforms: dict[str, np.ndarray] = field(default_factory=dict)
    points: dict[str, np.ndarray] = field(default_factory=dict)


@dataclass
class Animation:
    """A list of :class:`AnimationFrame` in increasing time, played back by a view."""

    frames: list[AnimationFrame] = field(default_factory=list)
    title: str = ""

    @property
    def duration(self) -> float:
        """Time of the last frame in seconds (0 for an empty animation)."""
        return self.frames[-1].time if self.frames else 0.0


@dataclass
class Scene:
    """Everything a view draws, as plain data. Build it with the ``add_*`` methods."""

    meshes: list[MeshItem] = field(default_factory=list)
    robots: list[RobotItem] = field(default_factory=list)
    points: list[PointsItem] = field(default_factory=list)
    lines: list[LinesItem] = field(default_factory=list)
    trajectories: list[TrajectoryItem] = field(default_factory=list)
    labels: list[LabelItem] = field(default_factory=list)
    animation: Animation | None = None

    # -- building ---------------------------------------------------------------------
    def names(self) -> list[str]:
        """All item names, in drawing order."""
        groups = (self.meshes, self.robots, self.points, self.lines, self.trajectories, self.labels)
        return [item.name for group in groups for item in group]

    def _check_name(self, name: str) -> str:
        if not name or not isinstance(name, str):
            raise ValueError(f"scene item names must be non-empty strings, got {name!r}")
        if name in self.names():
            raise ValueError(f"scene already has an item named {name!r}")
        return name

    def add_mesh(
        self,
        name: str,
        vertices: np.ndarray,
        faces: np.ndarray,
        T_mesh_to_world: np.ndarray | None = None,
        color: Color | str = "object",
        opacity: float = 1.0,
        on_top: bool = False,
    ) -> MeshItem:
        """Add a triangle mesh (``vertices (V, 3)`` metres, ``faces (F, 3)`` indices);
        ``on_top``: drawn over everything else."""
        faces = np.asarray(faces, dtype=np.int64)
        vertices = _as_points(vertices, f"mesh {name!r} vertices")
        if faces.ndim != 2 or faces.shape[1] != 3:
            raise ValueError(f"mesh {name!r} faces must have shape (F, 3), got {faces.shape}")
        if faces.size and (faces.min() < 0 or faces.max() >= len(vertices)):
            raise ValueError(f"mesh {name!r} faces index outside 0..{len(vertices) - 1}")
        item = MeshItem(
            self._check_name(name),
            vertices,
            faces,
            _as_transform(T_mesh_to_world, f"mesh {name!r} pose"),
            _as_color(color),
            float(opacity),
            bool(on_top),
        )
        self.meshes.append(item)
        return item

    def add_robot(
        self,
        name: str,
        model: str,
        q: np.ndarray,
        T_base_to_world: np.ndarray | None = None,
        color: Color | str | None = None,
        opacity: float = 1.0,
    ) -> RobotItem:
        """Add a robot drawn from its visual model, at configuration ``q (nq,)``."""
        item = RobotItem(
            self._check_name(name),
            str(model),
            np.asarray(q, dtype=float).copy(),
            _as_transform(T_base_to_world, f"robot {name!r} pose"),
            None if color is None else _as_color(color),
            float(opacity),
        )
        self.robots.append(item)
        return item

    def add_points(
        self,
        name: str,
        positions: np.ndarray,
        colors: np.ndarray | Color | str = "red",
        size: float = 0.004,
    ) -> PointsItem:
        """Add points ``positions (N, 3)`` metres, one colour or ``colors (N, 3)``."""
        positions = _as_points(positions, f"points {name!r}")
        if isinstance(colors, str) or np.ndim(colors) == 1:
            rgb = np.tile(np.asarray(_as_color(colors)), (len(positions), 1))  # type: ignore[arg-type]
        else:
            rgb = np.asarray(colors, dtype=float)
            if rgb.shape != positions.shape:
                raise ValueError(
                    f"points {name!r}: colors must have shape {positions.shape}, got {rgb.shape}"
                )
        item = PointsItem(self._check_name(name), positions, rgb, float(size))
        self.points.append(item)
        return item

    def add_lines(
        self, name: str, starts: np.ndarray, ends: np.ndarray, color: Color | str = "grey"
    ) -> LinesItem:
        """Add segments from ``starts (N, 3)`` to ``ends (N, 3)``."""
        starts = _as_points(starts, f"lines {name!r} starts")
        ends = _as_points(ends, f"lines {name!r} ends")
        if starts.shape != ends.shape:
            raise ValueError(f"lines {name!r}: {starts.shape} starts but {ends.shape} ends")
        item = LinesItem(self._check_name(name), starts, ends, _as_color(color))
        self.lines.append(item)
        return item

    def add_trajectory(
        self, name: str, positions: np.ndarray, color: Color | str = "red"
    ) -> TrajectoryItem:
        """Add a polyline through ``positions (T, 3)``."""
        item = TrajectoryItem(
            self._check_name(name), _as_points(positions, f"trajectory {name!r}"), _as_color(color)
        )
        self.trajectories.append(item)
        return item

    def add_axes(self, name: str, T_frame_to_world: np.ndarray, length: float = 0.04,
                 thickness: float = 0.003) -> list[MeshItem]:
        """Add a frame's axes as three bars ``length`` m long and ``thickness`` m thick from
        its origin: ``name/x`` red, ``name/y`` green, ``name/z`` blue (the usual RGB), drawn
        over everything else (a palm frame's origin lies inside the palm)."""
        from .objects import Box  # a box's mesh, written once there

        T = _as_transform(T_frame_to_world, f"axes {name!r} pose")
        items = []
        for k, (axis, color) in enumerate(zip("xyz", ("red", "green", "blue"), strict=True)):
            size = np.full(3, float(thickness))
            size[k] = float(length)
            vertices, faces = Box(*size).mesh()
            vertices = vertices + size * np.eye(3)[k] / 2  # from the origin along the axis
            items.append(self.add_mesh(f"{name}/{axis}", vertices, faces, T, color=color,
                                       on_top=True))
        return items

    def add_label(self, name: str, text: str, position: np.ndarray | None = None,
                  corner: bool = False) -> LabelItem:
        """Add a text label at ``position (3,)`` metres, or, with ``corner``, a status line
        in the view's corner (see :class:`LabelItem`; ``position`` is then optional)."""
        if position is None and not corner:
            raise ValueError(f"label {name!r} needs a position (or corner=True)")
        at = np.zeros(3) if position is None else _as_points(position, f"label {name!r}")[0]
        item = LabelItem(self._check_name(name), str(text), at, bool(corner))
        self.labels.append(item)
        return item

    # -- reading ----------------------------------------------------------------------
    def get(self, name: str):
        """The item called ``name`` (``KeyError`` listing the names if absent)."""
        groups = (self.meshes, self.robots, self.points, self.lines, self.trajectories, self.labels)
        for group in groups:
            for item in group:
                if item.name == name:
                    return item
        raise KeyError(f"no scene item {name!r}; items are {self.names()}")

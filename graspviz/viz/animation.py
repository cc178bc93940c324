"""A :class:`graspviz.scene.Animation` as meshcat's ``set_animation`` command.

:func:`pose_tracks` gathers, for every scene path an animation moves, its pose ``(4, 4)``
at every frame: an item's node for ``frame.transforms``, each visual geometry of a robot
for ``frame.robots`` (forward kinematics). :func:`lower_animation` writes them as meshcat's
lowered clips directly (numpy and SciPy, no per-keyframe Python objects), keeping at most
:data:`MAX_KEYFRAMES` frames and leaving out tracks that never move from where the scene
already has them: a preshape replay of 50 iterations on a 30-geometry hand was 0.3 s
through ``meshcat.animation`` and its packing 0.15 s more.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import meshcat.animation as mca
import numpy as np
from scipy.spatial.transform import Rotation

from graspviz.scene import Animation

#: At most this many keyframes per clip (evenly spread, the last one kept).
MAX_KEYFRAMES = 30


def keyframe_indices(n: int, max_keyframes: int = MAX_KEYFRAMES) -> np.ndarray:
    """Indices of the frames kept out of ``n``: all if few, else evenly spread with the
    first and the last."""
    if n <= max_keyframes:
        return np.arange(n)
    return np.unique(np.round(np.linspace(0, n - 1, max_keyframes)).astype(int))


def pose_tracks(animation: Animation, path_of: Callable[[str], str],
                robot_poses: Callable[[str, np.ndarray], list[tuple[str, np.ndarray]]],
                frames: np.ndarray) -> dict[str, np.ndarray]:
    """``{path: poses (K, 4, 4)}`` for the kept ``frames`` of ``animation``.

    ``path_of(name)`` is an item's scene path; ``robot_poses(name, q)`` the ``(path, pose)``
    of each drawn geometry of robot item ``name`` at ``q``. A path an animation frame does
    not mention keeps its previous pose (or, before the first mention, is left out).
    """
    tracks: dict[str, list[np.ndarray]] = {}
    for k, index in enumerate(frames):
        frame = animation.frames[int(index)]
        poses: list[tuple[str, np.ndarray]] = [
            (path_of(name), np.asarray(T, dtype=float)) for name, T in frame.transforms.items()]
        for name, q in frame.robots.items():
            poses += robot_poses(name, np.asarray(q, dtype=float))
        for path, T in poses:
            track = tracks.setdefault(path, [])
            while len(track) < k:  # not mentioned at first: hold the first known pose
                track.append(T)
            track.append(T)
        for track in tracks.values():
            while len(track) < k + 1:
                track.append(track[-1])
    return {path: np.stack(track) for path, track in tracks.items()}


def lower_animation(tracks: Mapping[str, np.ndarray], times: np.ndarray, fps: int,
                    current: Mapping[str, np.ndarray] | None = None) -> list[dict[str, Any]]:
    """meshcat's lowered ``animations`` list for pose ``tracks`` at frame ``times``.

    Position and quaternion keys for each path (a scale track where the scale is not 1);
    a track that stays where ``current[path]`` (the pose drawn now) has it is left out.
    """
    times = [int(t) for t in np.asarray(times)]
    out = []
    for path, Ts in tracks.items():
        Ts = np.asarray(Ts, dtype=float)
        now = None if current is None else current.get(path)
        if now is not None and np.allclose(Ts, np.asarray(now)[None], atol=1e-12):
            continue  # never moves from where it is drawn
        scale = np.linalg.norm(Ts[:, :3, :3], axis=1)  # column norms, (K, 3)
        quats = Rotation.from_matrix(Ts[:, :3, :3] / scale[:, None, :]).as_quat()  # x y z w
        for k in range(1, len(quats)):  # no sign flips between keys (shortest slerp)
            if np.dot(quats[k], quats[k - 1]) < 0:
                quats[k] = -quats[k]
        track_list = [
            {"name": ".position", "type": "vector3",
             "keys": [{"time": t, "value": [float(x) for x in p]}
                      for t, p in zip(times, Ts[:, :3, 3], strict=True)]},
            {"name": ".quaternion", "type": "quaternion",
             "keys": [{"time": t, "value": [float(x) for x in q]}
                      for t, q in zip(times, quats, strict=True)]},
        ]
        if not np.allclose(scale, 1.0):
            track_list.append({"name": ".scale", "type": "vector3",
                               "keys": [{"time": t, "value": [float(x) for x in s]}
                                        for t, s in zip(times, scale, strict=True)]})
        out.append({"path": path, "clip": {"fps": fps, "name": "default",
                                           "tracks": track_list}})
    return out


def set_animation_command(animations: list[dict[str, Any]], play: bool = True,
                          repetitions: int = 1) -> dict[str, Any]:
    """The lowered ``set_animation`` command (as ``meshcat.commands.SetAnimation``)."""
    return {"type": "set_animation", "animations": animations,
            "options": {"play": play, "repetitions": repetitions}, "path": ""}


def meshcat_animation(vis: Any, animation: Animation, path_of: Callable[[str], str],
                      robot_poses: Callable[[str, np.ndarray], list[tuple[str, np.ndarray]]],
                      fps: int = 30) -> mca.Animation:
    """The same as a ``meshcat.animation.Animation`` on visualizer ``vis`` (every frame,
    every track): the reference :func:`lower_animation` is checked against.

    Point positions in ``frame.points`` cannot be keyframed by meshcat (they are geometry,
    not a pose) and are ignored.
    """
    out = mca.Animation(default_framerate=fps)
    for frame in animation.frames:
        k = int(round(frame.time * fps))
        with out.at_frame(vis, k) as f:
            poses = [(path_of(name), np.asarray(T, dtype=float))
                     for name, T in frame.transforms.items()]
            for name, q in frame.robots.items():
                poses += robot_poses(name, np.asarray(q, dtype=float))
            for path, T in poses:
                sub = f
                for part in path.split("/")[2:]:  # drop "" and "meshcat": f is at /meshcat
                    sub = sub[part]
                scale = np.linalg.norm(T[:3, :3], axis=0)
                R = np.eye(4)
                R[:3, :3] = T[:3, :3] / scale
                sub.set_property("position", "vector3", [float(x) for x in T[:3, 3]])
                sub.set_property("quaternion", "quaternion",
                                 [float(x) for x in mca.js_quaternion(R)])
                if not np.allclose(scale, 1.0):
                    sub.set_property("scale", "vector3", [float(s) for s in scale])
    return out

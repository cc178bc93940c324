"""A robot's visual geometry in meshcat: one object per Pinocchio visual geometry.

:class:`RobotState` is what the viewer keeps per drawn robot item (model, data, the
scene path of each geometry and its mesh scale, its local bounding box);
:func:`load_geometry` turns one Pinocchio ``GeometryObject`` into a meshcat
``set_object`` (Collada files keep their own materials, STL/OBJ meshes and coal
primitives get a Phong material); :func:`placements` and :func:`world_corners` give the
geometries' poses and bounding-box corners for a configuration.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import meshcat
import meshcat.geometry as mg
import numpy as np
import pinocchio as pin

from .geometry import MeshFile, ZCylinder, capsule_mesh, phong, with_scale

try:  # Pinocchio 3+ ships coal; older builds call it hppfcl.
    import coal as _fcl
except ImportError:  # pragma: no cover - depends on the Pinocchio build
    try:
        import hppfcl as _fcl  # type: ignore[no-redef]
    except ImportError:
        _fcl = None


@dataclass
class RobotState:
    """A drawn robot: its Pinocchio models and, per visual geometry, path and scale."""

    robot: Any
    model: pin.Model
    data: pin.Data
    visual_model: pin.GeometryModel
    visual_data: pin.GeometryData
    paths: list[str] = field(default_factory=list)  # one per visual geometry ("" = skipped)
    scales: list[np.ndarray] = field(default_factory=list)
    boxes: np.ndarray | None = None  # (G, 8, 3) local bounding-box corners (unscaled)


def new_state(robot: Any) -> RobotState:
    """A :class:`RobotState` for ``robot`` (``.model``, ``.visual_model``), nothing drawn."""
    return RobotState(robot, robot.model, robot.model.createData(), robot.visual_model,
                      pin.GeometryData(robot.visual_model))


def placements(state: RobotState, q: np.ndarray) -> list[np.ndarray]:
    """Poses ``(4, 4)`` of each visual geometry (scale applied) in the robot's root frame."""
    q = np.asarray(q, dtype=float)
    if q.shape != (state.model.nq,):
        raise ValueError(f"q must have shape ({state.model.nq},), got {q.shape}")
    pin.framesForwardKinematics(state.model, state.data, q)
    pin.updateGeometryPlacements(state.model, state.data, state.visual_model,
                                 state.visual_data)
    scales = state.scales or [np.asarray(g.meshScale, dtype=float)
                              for g in state.visual_model.geometryObjects]
    return [with_scale(M.homogeneous, s)
            for M, s in zip(state.visual_data.oMg, scales, strict=True)]


def local_boxes(visual_model: pin.GeometryModel) -> np.ndarray:
    """``(G, 8, 3)``: corners of each geometry's local bounding box, metres, unscaled.

    A geometry whose box coal cannot compute gets eight copies of its origin.
    """
    out = np.zeros((len(visual_model.geometryObjects), 8, 3))
    signs = np.array([[i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)], dtype=float)
    for g, gobj in enumerate(visual_model.geometryObjects):
        try:
            geom = gobj.geometry
            geom.computeLocalAABB()
            lo = np.asarray(geom.aabb_local.min_, dtype=float)
            hi = np.asarray(geom.aabb_local.max_, dtype=float)
        except Exception:  # noqa: BLE001 - no box: fall back to the origin
            continue
        if np.all(np.isfinite(lo)) and np.all(np.isfinite(hi)):
            out[g] = lo + signs * (hi - lo)
    return out


def world_corners(state: RobotState, q: np.ndarray, T_base_to_world: np.ndarray) -> np.ndarray:
    """``(8 G, 3)`` world corners (m) of every drawn geometry's box at ``q``."""
    if state.boxes is None:
        state.boxes = local_boxes(state.visual_model)
    Ts = placements(state, q)
    keep = [i for i, p in enumerate(state.paths) if p] if state.paths else range(len(Ts))
    pts = [state.boxes[i] @ Ts[i][:3, :3].T + Ts[i][:3, 3] for i in keep]
    if not pts:
        return np.zeros((0, 3))
    local = np.concatenate(pts)
    T = np.asarray(T_base_to_world, dtype=float)
    return local @ T[:3, :3].T + T[:3, 3]


def load_geometry(window: Any, path: str, gobj: Any, color: Any, opacity: float) -> bool:
    """``set_object`` for one Pinocchio visual geometry at ``path``; ``False`` if unsupported.

    ``color`` (RGB in [0, 1]) overrides the geometry's own colour unless ``None``.
    """
    if color is not None:
        rgba = (*color, opacity)
    else:
        c = np.asarray(gobj.meshColor, dtype=float)
        rgba = (c[0], c[1], c[2], float(c[3]) * opacity)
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
            if gobj.overrideMaterial or color is not None:
                obj.material = material
            window.send_lowered(obj.lower())
            return True
        if suffix in (".stl", ".obj") and Path(mesh_path).is_file():
            send_object(window, path, MeshFile(mesh_path), material)
            return True
        obj = primitive(geom)
        if obj is not None:
            send_object(window, path, obj, material)
            return True
    except Exception as err:  # a broken asset should not kill the whole robot
        warnings.warn(f"could not draw geometry {gobj.name!r}: {err}", stacklevel=3)
        return False
    warnings.warn(f"geometry {gobj.name!r} ({type(geom).__name__}) is not drawable",
                  stacklevel=3)
    return False


def send_object(window: Any, path: str, obj: Any, material: Any = None) -> None:
    """Lower and send ``set_object`` of ``obj`` (a geometry gets ``material``)."""
    if isinstance(obj, mg.Geometry):
        obj = mg.Mesh(obj, material or mg.MeshPhongMaterial())
    window.send_lowered({"type": "set_object", "path": path, "object": obj.lower()})


def primitive(geom: Any) -> Any:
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

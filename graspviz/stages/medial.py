"""Stage "medial": seed 002's grid of medial spheres and their local symmetry (Sec. III-A).

Lesson 07's explorer. The object is the stage's own input ``medial_object`` (the paper's
cylinder or box, :func:`graspviz.human.paper_object`, or a sphere of radius
``SPHERE_RADIUS``), in its own frame (object frame = world). Runs
:func:`graspviz.medial.medial_spheres` at the ``resolution`` option (m), keeps the spheres
of radius at least ``min_radius`` (m) and object angle at least ``min_angle`` (rad)
(:meth:`graspviz.medial.MedialSpheres.filter`, the paper's removal of edges and corners)
and finds their :func:`graspviz.medial.local_symmetry`.

It draws the object translucent, every sphere centre coloured by its object angle (blue
at 0 to red at pi, :func:`angle_colors`) with the kept ones bigger, the ``N_BALLS``
largest kept spheres as translucent balls, and the local symmetry: axes as black segments
along the axis, planes as short black normals.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..human import paper_object
from ..inputs import InputSpec
from ..medial import LocalSymmetry, MedialSpheres, local_symmetry, medial_spheres
from ..objects import Shape, Sphere
from ..pipeline import Stage, StageContext

__all__ = ["MEDIAL_OBJECTS", "MedialResult", "MedialStage", "N_BALLS", "SPHERE_RADIUS",
           "angle_colors", "medial_object"]

#: The objects the stage offers.
MEDIAL_OBJECTS = ("cylinder", "box", "sphere")
#: Radius of the sphere it offers, m.
SPHERE_RADIUS = 0.03
#: How many of the largest kept spheres are drawn as balls.
N_BALLS = 6


def medial_object(kind: str) -> Shape:
    """The object ``kind`` of :data:`MEDIAL_OBJECTS`, in its own frame."""
    return Sphere(radius=SPHERE_RADIUS) if kind == "sphere" else paper_object(kind)


def angle_colors(angles: np.ndarray) -> np.ndarray:
    """RGB ``(N, 3)`` from object angles (rad): blue at 0 to red at pi."""
    u = np.clip(np.asarray(angles) / np.pi, 0.0, 1.0)[:, None]
    return (1 - u) * np.array([0.15, 0.3, 0.9]) + u * np.array([0.85, 0.1, 0.1])


@dataclass
class MedialResult:
    """All spheres, the kept ones and the kept ones' local symmetry."""

    kind: str
    spheres: MedialSpheres
    kept: MedialSpheres
    symmetry: LocalSymmetry


class MedialStage(Stage[MedialResult]):
    """The medial spheres of ``medial_object`` (module docstring)."""

    name = "medial"
    title = "Medial spheres and local symmetry (seed 002 A)"
    inputs = ("medial_object",)
    input_specs = (InputSpec("medial_object", "cylinder", choices=MEDIAL_OBJECTS,
                             doc="the object whose medial spheres are computed"),)
    option_specs = (
        InputSpec("resolution", 0.004, 0.002, 0.010, unit="m", doc="grid spacing"),
        InputSpec("min_radius", 0.010, 0.0, 0.035, unit="m", doc="filter: least radius"),
        InputSpec("min_angle", math.radians(120.0), 0.0, math.pi, unit="rad",
                  doc="filter: least object angle"),
    )

    def run(self, ctx: StageContext) -> MedialResult:
        options = ctx.options
        kind = ctx.inputs["medial_object"]
        spheres = medial_spheres(medial_object(kind), float(options["resolution"]))
        kept = spheres.filter(min_radius=float(options["min_radius"]),
                              min_angle=float(options["min_angle"]))
        return MedialResult(kind, spheres, kept, local_symmetry(kept))

    def draw(self, ctx: StageContext, result: MedialResult, scene) -> None:
        shape = medial_object(result.kind)
        # the object rests on the floor (z = 0): everything is drawn lifted by its lowest
        # point's depth below its centre (the result stays in the object's frame)
        lift = np.array([0.0, 0.0, -float(shape.bounds()[0][2])])
        T_object = np.eye(4)
        T_object[:3, 3] = lift
        vertices, faces = shape.mesh()
        scene.add_mesh("medial/object", vertices, faces, T_object, color="object",
                       opacity=0.25)
        m, f, sym = result.spheres, result.kept, result.symmetry
        if len(m):
            scene.add_points("medial/all", m.centres + lift, angle_colors(m.angles),
                             size=0.002)
        if len(f):
            scene.add_points("medial/kept", f.centres + lift, angle_colors(f.angles),
                             size=0.005)
            ball_v, ball_f = Sphere(radius=1.0).mesh(16)
            for k, i in enumerate(np.argsort(-f.radii, kind="stable")[:N_BALLS]):
                T = np.eye(4)
                T[:3, :3] *= f.radii[i]
                T[:3, 3] = f.centres[i] + lift
                scene.add_mesh(f"medial/ball_{k}", ball_v, ball_f, T, color="blue",
                               opacity=0.15)
            half = np.where(sym.kinds == "axis", 1.0, 0.4)[:, None] * m.resolution
            ends = sym.directions * half
            scene.add_lines("medial/symmetry", f.centres + lift - ends,
                            f.centres + lift + ends, "black")

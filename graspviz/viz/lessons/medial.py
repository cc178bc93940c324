"""Lesson 07's explorer of the grid of medial spheres (seed 002, Sec. III-A).

An object dropdown (the paper's cylinder and box, a sphere) and sliders for the grid
resolution (mm), the filter's minimum radius (mm) and minimum object angle (deg) recompute
:func:`graspviz.medial.medial_spheres`, :meth:`~graspviz.medial.MedialSpheres.filter` and
:func:`graspviz.medial.local_symmetry` and redraw: the object translucent, every sphere
centre coloured by its object angle (blue 0 deg to red 180 deg) with the kept ones bigger,
the largest kept spheres as translucent balls, and the local symmetry: axes as black
segments along the axis, planes as short black normals. Numbers go below; engine errors
into the panel.
"""

from __future__ import annotations

import ipywidgets as W
import numpy as np

from graspviz.human import paper_object
from graspviz.medial import local_symmetry, medial_spheres
from graspviz.objects import Sphere
from graspviz.scene import Scene

from ..viewer import Viewer
from ._guard import guarded

#: The objects the explorer offers.
OBJECTS = ("cylinder", "box", "sphere")
#: How many of the largest kept spheres are drawn as balls.
N_BALLS = 6


def _object(kind: str):
    return Sphere(radius=0.03) if kind == "sphere" else paper_object(kind)


def angle_colors(angles: np.ndarray) -> np.ndarray:
    """RGB ``(N, 3)`` from object angles (rad): blue at 0 to red at pi."""
    u = np.clip(np.asarray(angles) / np.pi, 0.0, 1.0)[:, None]
    return (1 - u) * np.array([0.15, 0.3, 0.9]) + u * np.array([0.85, 0.1, 0.1])


class MedialExplorer:
    """Sliders bound to the grid of medial spheres (see the module docstring)."""

    def __init__(self, kind: str = "cylinder", viewer: Viewer | None = None) -> None:
        self.viewer = viewer or Viewer(camera_position=(0.25, -0.3, 0.2))
        style = {"description_width": "150px"}
        layout = W.Layout(width="460px")
        self.kind = W.Dropdown(options=list(OBJECTS), value=kind, description="object",
                               style=style)
        self.resolution = W.FloatSlider(value=4.0, min=2.0, max=10.0, step=0.5,
                                        description="grid (mm)", style=style, layout=layout,
                                        continuous_update=False)
        self.min_radius = W.FloatSlider(value=10.0, min=0.0, max=35.0, step=0.5,
                                        description="min radius (mm)", style=style,
                                        layout=layout, continuous_update=False)
        self.min_angle = W.FloatSlider(value=120.0, min=0.0, max=180.0, step=5.0,
                                       description="min object angle (deg)", style=style,
                                       layout=layout, continuous_update=False)
        self.info = W.HTML()
        self.error_area = W.HTML()
        self.spheres = self.kept = self.symmetry = None
        for w in (self.kind, self.resolution, self.min_radius, self.min_angle):
            w.observe(lambda _change: self.update(), names="value")
        controls = W.VBox([self.kind, self.resolution, self.min_radius, self.min_angle,
                           self.info, self.error_area])
        self.viewer.widget.layout = W.Layout(flex="1 1 auto", min_width="300px")
        self.widget = W.HBox([self.viewer.widget, controls])
        self.update()

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)

    def update(self) -> None:
        """Recompute the spheres for the controls' values and redraw (errors to the panel)."""
        guarded(self.error_area, self._update)

    def scene(self) -> Scene:
        """What the view shows now (object frame = world)."""
        obj = _object(self.kind.value)
        scene = Scene()
        vertices, faces = obj.mesh()
        scene.add_mesh("object", vertices, faces, color="object", opacity=0.25)
        m, f, sym = self.spheres, self.kept, self.symmetry
        if len(m):
            scene.add_points("medial/all", m.centres, angle_colors(m.angles), size=0.002)
        if len(f):
            scene.add_points("medial/kept", f.centres, angle_colors(f.angles), size=0.005)
            ball_v, ball_f = Sphere(radius=1.0).mesh(16)
            for k, i in enumerate(np.argsort(-f.radii, kind="stable")[:N_BALLS]):
                T = np.eye(4)
                T[:3, :3] *= f.radii[i]
                T[:3, 3] = f.centres[i]
                scene.add_mesh(f"medial/ball_{k}", ball_v, ball_f, T, color="blue",
                               opacity=0.15)
            half = np.where(sym.kinds == "axis", 1.0, 0.4)[:, None] * m.resolution
            ends = sym.directions * half
            scene.add_lines("medial/symmetry", f.centres - ends, f.centres + ends, "black")
        return scene

    def _update(self) -> None:
        obj = _object(self.kind.value)
        self.spheres = medial_spheres(obj, self.resolution.value / 1000)
        self.kept = self.spheres.filter(min_radius=self.min_radius.value / 1000,
                                        min_angle=np.radians(self.min_angle.value))
        self.symmetry = local_symmetry(self.kept)
        self.viewer.draw(self.scene())
        m, f, sym = self.spheres, self.kept, self.symmetry
        counts = ", ".join(f"{sym.count(k)} {k}" for k in ("axis", "plane", "point", "volume")
                           if sym.count(k))
        largest = f"{1000 * m.radii.max():.1f} mm" if len(m) else "-"
        self.info.value = (f"<b>{len(m)}</b> medial spheres (largest radius {largest}); the "
                           f"filter keeps <b>{len(f)}</b>; local symmetry: {counts or 'none'}")

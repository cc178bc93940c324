"""Lesson 08's selection explorer (seed 002, Sec. III-D and IV-C): move the object, watch the
choice change.

A :class:`graspviz.controller.Controller` with the Alex humanoid, the object and
``plan_grasps=True`` runs the hypotheses and their rating once; then sliders for the
object's ``x``, ``y`` and yaw and a criterion dropdown (``d_z``, ``euclidean``, ``nearest``)
rerun only the selection (``controller.run_stage("select")``) and redraw the scene (the
paper's Figure 3, the robot at the selected grasp). The **Execute** button runs the
``execute`` stage and plays the animation; *Reset view* frames the object and its
hypotheses again, and *Save HTML* saves the scene with its animation. The summary says
which hypothesis was selected, its rank and rating, and how many more human-like ones were
skipped and why. Every call is a plain controller call, so a test drives the same sliders
headless.
"""

from __future__ import annotations

import html
from typing import Any

import ipywidgets as W

from graspviz.controller import Controller
from graspviz.scene import Scene

from ..lesson_panel import LessonPanel
from ..viewer import Viewer

#: Where the view looks from (world, m) before the first framing.
CAMERA = (0.7, -0.8, 0.75)
#: Direction (target to camera, world) the view frames the object and its hypotheses from:
#: the side of the object away from the robot, a little above: the arm reaching for it
#: does not hide it, and the rays stay apart.
VIEW = (0.5, -1.0, 1.0)


def figure3_part(scene: Scene) -> Scene:
    """What the view frames: the object and the paper's Figure 3 (rays, orientations,
    wrists, human fingertips), not the whole humanoid, the table or the labels."""
    return Scene(meshes=[m for m in scene.meshes if not m.name.startswith("select/table/")],
                 points=list(scene.points), lines=list(scene.lines))


class SelectionExplorer(LessonPanel):
    """Object-pose sliders and a criterion dropdown bound to the selection stage."""

    save_default = "grasp_selection.html"
    view_direction = VIEW

    def __init__(self, obj: str = "box", controller: Controller | None = None,
                 viewer: Viewer | None = None, object_z: float = 0.2) -> None:
        super().__init__(controller or Controller(robot="alex_psyonic", object=obj,
                                                  object_z=object_z, plan_grasps=True),
                         viewer or Viewer(camera_position=CAMERA))
        c = self.controller
        style = {"description_width": "150px"}

        def slider(name: str, label: str, lo: float, hi: float, step: float) -> Any:
            return self.slider(label, float(c.inputs[name]), lo, hi, step)

        self.x = slider("object_x", "object x (m)", -0.3, 0.6, 0.01)
        self.y = slider("object_y", "object y (m)", -0.5, 0.5, 0.01)
        self.yaw = slider("object_yaw", "object yaw (rad)", -3.14, 3.14, 0.05)
        self.criterion = W.Dropdown(options=list(c.input_specs["criterion"].choices),
                                    value=c.inputs["criterion"],
                                    description="criterion", style=style)
        self.execute_button = W.Button(description="Execute", tooltip="pre-pose, grasp, "
                                       "close, lift")
        self.summary = W.HTML()
        self.history: list[tuple[float, float, float, int]] = []  # (x, y, yaw, rank)
        for w in (self.x, self.y, self.yaw):
            w.observe(lambda _change: self.update(), names="value")
        self.criterion.observe(lambda _change: self.update(), names="value")
        self.execute_button.on_click(lambda _b: self.execute())
        self.build([self.x, self.y, self.yaw, self.criterion, self.execute_button,
                    self.summary])
        self.update()

    @property
    def selection(self):
        """The current :class:`graspviz.hypotheses.Selection` (or ``None``)."""
        return self.controller.selection

    def update(self) -> None:
        """Apply the controls, rerun the selection and redraw."""
        self.attempt(self._update)

    def execute(self) -> None:
        """Run the execution stage and draw its animation."""
        self.attempt(self._execute)

    def frame_scene(self) -> Scene:
        """What the view frames (and Reset view): the object and its hypotheses."""
        return figure3_part(self.viewer.last_scene)

    def _update(self) -> None:
        c = self.controller
        c.set(object_x=self.x.value, object_y=self.y.value, object_yaw=self.yaw.value,
              criterion=self.criterion.value)
        c.run_stage("select")
        s = c.selection
        self.history.append((self.x.value, self.y.value, self.yaw.value, s.rank))
        scene = c.scene()
        self.viewer.draw(scene)
        self.frame_if_needed()
        ranking = c.ranking
        if s.found:
            why = {}
            for _, reason in s.skipped:
                why[reason] = why.get(reason, 0) + 1
            skipped = ", ".join(f"{n} {r}" for r, n in why.items()) or "none"
            self.summary.value = (
                f"selected: the hypothesis ranked <b>{s.rank + 1}</b> of {len(ranking)} "
                f"({ranking.criterion} = {1000 * ranking.ratings[s.rank]:.1f} mm); skipped "
                f"before it: {skipped}; {1000 * s.seconds_per_try:.1f} ms per hypothesis "
                f"tried<br><i>rated against synthetic human data</i>")
        else:
            self.summary.value = f"<b>{html.escape(s.summary)}</b>"

    def _execute(self) -> None:
        c = self.controller
        c.run_stage("execute")
        scene = c.scene()
        self.viewer.draw(scene)
        self.frame_if_needed()

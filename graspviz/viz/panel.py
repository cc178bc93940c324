"""The widget panel: ipywidgets bound to a :class:`graspviz.controller.Controller`.

``App(controller)`` shows the 3-D view and, beside it, the controls: model (hand or robot),
object type and sizes, object pose, grasp type, five synergy sliders, joint sliders,
Step / Run / Reset, the stage list, a progress bar, a fingertip table, "save as HTML"
and an error area. Every callback is one controller call followed by one redraw; any
exception from the engine is shown in the error area (a callback never fails silently).

"Save HTML" writes only inside the app's ``html_dir``: the name typed is a bare file name
ending in ``.html`` (no path separator, no ``..``, no control character), and an existing
file is replaced only when the "overwrite" box is ticked, by renaming a fresh file over it
(a symbolic link there is replaced, never followed). Under Voila a viewer who cannot run
code can therefore write nothing outside ``html_dir``.
"""

from __future__ import annotations

import functools
import html
import math
import os
import tempfile
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import Any

import ipywidgets as W
import numpy as np

from graspviz.controller import INPUTS, Controller
from graspviz.errors import InputError

from .viewer import DEFAULT_CAMERA, Viewer

#: Camera position (world, m) that frames an arm standing behind the object.
ROBOT_CAMERA = (0.65, -0.95, 0.65)

#: The model dropdown: label -> (hand, robot) controller inputs.
MODELS: dict[str, tuple[str, str | None]] = {
    "human-like hand": ("humanlike", None),
    "Allegro hand": ("allegro", None),
    "Panda + Allegro": ("allegro", "panda+allegro"),
    "UR5 + Allegro": ("allegro", "ur5+allegro"),
    "Alex (Psyonic hands)": ("humanlike", "alex_psyonic"),
}

#: Slider ranges of object sizes (metres).
SIZE_RANGES = {"radius": (0.005, 0.08), "height": (0.02, 0.3), "size_x": (0.01, 0.3),
               "size_y": (0.01, 0.3), "size_z": (0.01, 0.3), "handle_radius": (0.01, 0.045),
               "handle_thickness": (0.004, 0.015), "wall": (0.002, 0.01)}

#: Longest file name (UTF-8 bytes) "Save HTML" accepts.
MAX_NAME_BYTES = 200

_SLIDER_LAYOUT = W.Layout(width="98%")
_STYLE = {"description_width": "90px"}


def _slider(description: str, value: float, low: float, high: float, step: float,
            fmt: str = ".3f", disabled: bool = False) -> W.FloatSlider:
    return W.FloatSlider(value=value, min=low, max=high, step=step, description=description,
                         readout_format=fmt, continuous_update=True, layout=_SLIDER_LAYOUT,
                         style=_STYLE, disabled=disabled)


class App:
    """The notebook app: a 3-D view plus widgets, all bound to one controller.

    Parameters
    ----------
    controller : Controller, optional
        The engine state; a default :class:`Controller` if omitted.
    viewer : Viewer, optional
        The 3-D view; a new in-notebook :class:`Viewer` if omitted.
    joints : bool
        Show one slider per hand joint (lesson 01).
    html_dir : str or Path
        The one directory "Save HTML" writes into (see the module docstring).
    """

    def __init__(self, controller: Controller | None = None, viewer: Viewer | None = None,
                 joints: bool = True, html_dir: str | Path = ".") -> None:
        self.controller = controller or Controller()
        self.viewer = viewer or Viewer(
            camera_position=ROBOT_CAMERA if self.controller.robot is not None else DEFAULT_CAMERA)
        self.html_dir = Path(html_dir)
        self.errors: list[str] = []  # every message shown, for tests and the curious
        self.controller.progress = self._on_progress
        self._updating = False  # set while the app itself moves widgets

        c = self.controller
        self.error_area = W.HTML(layout=W.Layout(min_height="0px"))
        self.stage_view = W.HTML()
        self.progress = W.FloatProgress(value=0.0, min=0.0, max=1.0, description="progress",
                                        style=_STYLE, layout=_SLIDER_LAYOUT)
        self.progress_text = W.Label()
        self.fingertip_view = W.HTML()

        model_label = next((k for k, (hand, robot) in MODELS.items()
                            if robot == c.robot and (robot is not None or hand == c.hand.name)),
                           "human-like hand")
        self.model = W.Dropdown(options=list(MODELS), value=model_label, description="model",
                                style=_STYLE)
        self.object_kind = W.Dropdown(options=list(INPUTS["object"].choices),
                                      value=c.inputs["object"], description="object",
                                      style=_STYLE)
        self.size_box = W.VBox()
        # ranges rounded inwards to the step, so that 0 is a slider value
        self.pose = {
            name: _slider(name.replace("object_", "object "), c.inputs[name],
                          math.ceil(INPUTS[name].low / step) * step,
                          math.floor(INPUTS[name].high / step) * step, step)
            for name, step in (("object_x", 0.005), ("object_y", 0.005), ("object_z", 0.005),
                               ("object_yaw", 0.01))
        }
        spec = c.input_specs.get("grasp_type")
        types = list(spec.choices) if spec is not None else ["(no grasp space stage)"]
        self.grasp_type = W.Dropdown(options=types, value=c.inputs.get("grasp_type", types[0])
                                     if c.inputs.get("grasp_type") in types else types[0],
                                     description="grasp type", style=_STYLE)
        self.synergy = [_slider(f"synergy {k + 1}", 0.0, -1.0, 1.0, 0.01, disabled=True)
                        for k in range(5)]
        self.synergy_note = W.HTML()
        self.joint_box = W.VBox()
        self.show_joints = joints

        self.step_button = W.Button(description="Step", icon="step-forward",
                                    tooltip="run the next stage")
        self.run_button = W.Button(description="Run", icon="play", tooltip="run all stages")
        self.reset_button = W.Button(description="Reset", icon="undo",
                                     tooltip="forget stage results")
        self.save_button = W.Button(description="Save HTML", icon="download",
                                    tooltip="save the current scene as a standalone page")
        self.save_name = W.Text(value="graspviz_scene.html", layout=W.Layout(width="200px"))
        self.save_overwrite = W.Checkbox(value=False, description="overwrite", indent=False,
                                         layout=W.Layout(width="100px"))
        self.save_result = W.HTML()
        self.record_name = W.Text(value="my_grasp", description="new type", style=_STYLE,
                                  layout=W.Layout(width="250px"))
        self.record_button = W.Button(description="Record", icon="circle",
                                      tooltip="record the hand's posture as a demonstration")
        self.record_result = W.HTML()

        # -- bindings: each is one controller call, then a redraw --------------------------
        self.model.observe(self._guard(self._on_model), names="value")
        self.object_kind.observe(self._guard(self._on_object_kind), names="value")
        for name, slider in self.pose.items():
            slider.observe(self._guard(functools.partial(self._on_input, name)), names="value")
        self.grasp_type.observe(self._guard(self._on_grasp_type), names="value")
        for slider in self.synergy:
            slider.observe(self._guard(self._on_synergy), names="value")
        self.step_button.on_click(self._guard(lambda _: self._do(c.step)))
        self.run_button.on_click(self._guard(lambda _: self._do(c.run)))
        self.reset_button.on_click(self._guard(lambda _: self._do(c.reset)))
        self.save_button.on_click(self._guard(self._on_save))
        self.record_button.on_click(self._guard(self._on_record))

        self._build_size_sliders()
        self._build_joint_sliders()
        self._sync_synergy()
        controls = W.VBox([
            self.model, self.object_kind, self.size_box, *self.pose.values(),
            W.HTML("<b>Grasp</b>"), self.grasp_type, self.synergy_note, *self.synergy,
            W.HBox([self.record_name, self.record_button]), self.record_result,
            W.HBox([self.step_button, self.run_button, self.reset_button]),
            self.stage_view, self.progress, self.progress_text,
            W.Accordion(children=[self.joint_box], titles=("joints",), selected_index=0)
            if joints else W.HTML(),
            self.fingertip_view, W.HBox([self.save_button, self.save_name, self.save_overwrite]),
            self.save_result,
        ], layout=W.Layout(width="380px"))
        view = self.viewer.widget if self.viewer.widget is not None else W.HTML(
            self.viewer._iframe_html())
        view.layout = W.Layout(flex="1 1 auto", min_width="300px")
        self.widget = W.VBox([W.HBox([view, controls]), self.error_area])
        self._guard(lambda: self.redraw())()

    # -- display --------------------------------------------------------------------------
    def _repr_mimebundle_(self, **kwargs: Any) -> Any:
        return self.widget._repr_mimebundle_(**kwargs)

    # -- error handling -------------------------------------------------------------------
    def _guard(self, fn: Callable) -> Callable:
        """Wrap a callback so that any exception is shown in the error area."""

        @functools.wraps(fn)
        def wrapped(*args: Any, **kwargs: Any) -> Any:
            if self._updating:
                return None
            try:
                result = fn(*args, **kwargs)
            except Exception as exc:  # noqa: BLE001 - every error must reach the panel
                self.show_error(exc)
                return None
            self.error_area.value = ""
            return result

        return wrapped

    def show_error(self, exc: BaseException) -> None:
        """Show ``exc`` as a readable message (details folded) in the error area."""
        message = f"{type(exc).__name__}: {exc}"
        self.errors.append(message)
        details = html.escape("".join(traceback.format_exception(exc))[-3000:])
        self.error_area.value = (
            '<div style="color:#a00;background:#fee;border:1px solid #d99;padding:6px;'
            f'border-radius:4px"><b>{html.escape(message)}</b>'
            f"<details><summary>details</summary><pre>{details}</pre></details></div>")

    # -- callbacks --------------------------------------------------------------------------
    def _do(self, action: Callable[[], Any]) -> None:
        action()
        self._sync_synergy()
        self._sync_joints()  # a stage may have moved the hand (the preshape optimum)
        self.redraw()

    def _on_input(self, name: str, change: dict) -> None:
        self.controller.set(**{name: change["new"]})
        self.redraw()

    def _on_model(self, change: dict) -> None:
        hand, robot = MODELS[change["new"]]
        self.controller.set(hand=hand, robot=robot)
        self.viewer.set_camera(ROBOT_CAMERA if robot is not None else DEFAULT_CAMERA)
        self._build_joint_sliders()
        self._sync_synergy()
        self.redraw()

    def _on_object_kind(self, change: dict) -> None:
        self.controller.set(object=change["new"])
        self._build_size_sliders()
        self.redraw()

    def _on_size(self, name: str, change: dict) -> None:
        sizes = dict(self.controller.inputs["object_size"])
        sizes[name] = change["new"]
        self.controller.set(object_size=sizes)
        self.redraw()

    def _on_grasp_type(self, change: dict) -> None:
        c = self.controller
        had_space = getattr(c, "grasp_space", None) is not None
        c.set(grasp_type=change["new"])
        if had_space and "grasp_space" in c.stages:
            c.run_stage("grasp_space")  # cheap (a cached PCA): keep the sliders alive
        self._sync_synergy()
        self._sync_joints()
        self.redraw()

    def _on_record(self, _button: Any) -> None:
        c = self.controller
        c.record(self.record_name.value)
        n = c.grasp_library.n_recorded(c.grasp_type)
        self._updating = True
        try:
            self.grasp_type.options = list(c.grasp_library.grasp_types)
            self.grasp_type.value = c.grasp_type
        finally:
            self._updating = False
        self.record_result.value = (f"recorded posture {n} of <b>{html.escape(c.grasp_type)}"
                                    "</b>; grasp space refitted")
        self._sync_synergy()
        self.redraw()

    def _on_synergy(self, _change: dict) -> None:
        self.controller.set(synergy=[s.value for s in self.synergy])
        self._sync_joints()
        self.redraw()

    def _on_joint(self, joint: str, change: dict) -> None:
        self.controller.set_joint(joint, change["new"])
        self._sync_synergy(values_only=True)
        self.redraw()

    def _on_save(self, _button: Any) -> None:
        self.save_result.value = ""
        path = self.save_named(self.save_name.value, overwrite=self.save_overwrite.value)
        self.save_overwrite.value = False  # every overwrite is asked for again
        self.save_result.value = f"saved <code>{html.escape(str(path))}</code>"

    def _on_progress(self, stage: str, fraction: float, message: str) -> None:
        self.progress.value = fraction
        self.progress_text.value = message

    # -- widgets that depend on the state --------------------------------------------------
    def _build_size_sliders(self) -> None:
        obj = self.controller.object
        sliders = []
        for name, (low, high) in SIZE_RANGES.items():
            if hasattr(obj, name):
                slider = _slider(name, float(getattr(obj, name)), low, high, 0.001)
                slider.observe(self._guard(functools.partial(self._on_size, name)),
                               names="value")
                sliders.append(slider)
        self.size_box.children = sliders

    def _build_joint_sliders(self) -> None:
        if not self.show_joints:
            return
        hand, q = self.controller.hand, self.controller.hand_q
        sliders = []
        for i, name in enumerate(hand.joint_names):
            lo, hi = float(hand.lower[i]), float(hand.upper[i])
            slider = _slider(name, float(np.clip(q[i], lo, hi)), lo, hi, 0.01, fmt=".2f")
            slider.style = {"description_width": "120px"}
            slider.observe(self._guard(functools.partial(self._on_joint, name)), names="value")
            sliders.append(slider)
        self.joint_sliders = dict(zip(hand.joint_names, sliders, strict=True))
        self.joint_box.children = sliders

    def _sync_joints(self) -> None:
        if not self.show_joints:
            return
        self._updating = True
        try:
            for name, value in zip(self.controller.hand.joint_names, self.controller.hand_q,
                                   strict=True):
                self.joint_sliders[name].value = float(value)
        finally:
            self._updating = False

    def _sync_synergy(self, values_only: bool = False) -> None:
        space = getattr(self.controller, "grasp_space", None)
        self._updating = True
        try:
            if space is None:
                for s in self.synergy:
                    s.disabled = True
                self.synergy_note.value = (
                    "<i>Synergy sliders unlock once a grasp space exists: press "
                    "<b>Step</b> until the <code>grasp_space</code> stage has run.</i>")
                return
            g = self.controller.synergy
            low, high = space.latent_lower, space.latent_upper
            for k, s in enumerate(self.synergy):
                if not values_only:
                    lo, hi = float(low[k]), float(high[k])
                    span = hi - lo if hi > lo else 1.0
                    s.min, s.max = -1e9, 1e9  # avoid min > max while moving both
                    s.min, s.max, s.step = lo, hi, span / 200
                s.value = float(np.clip(g[k], s.min, s.max))
                s.disabled = False
            kind = html.escape(str(self.controller.grasp_type))
            self.synergy_note.value = f"<i>grasp space: {kind}</i>"
        finally:
            self._updating = False

    # -- drawing ---------------------------------------------------------------------------
    def redraw(self) -> None:
        """Draw the controller's scene and refresh the stage list and fingertip table."""
        c = self.controller
        self.viewer.draw(c.scene())
        marks = []
        for name in c.stages:
            done = name in c.results
            marks.append(f"{'&#10003;' if done else '&#9675;'} {html.escape(name)}"
                         + (" &larr; next" if name == c.next_stage else ""))
        self.stage_view.value = ("<b>Stages</b><br>" + "<br>".join(marks)) if marks else (
            "<b>Stages</b><br><i>no stage applies to these inputs</i>")
        tips = c.fingertips()
        rows = "".join(f"<tr><td>{html.escape(f)}</td>" + "".join(
            f"<td>{1000 * v:.1f}</td>" for v in p) + "</tr>"
            for f, p in zip(c.hand.finger_names, tips, strict=True))
        self.fingertip_view.value = (
            "<b>Fingertips</b> (world, mm)<table><tr><th></th><th>x</th><th>y</th><th>z</th>"
            f"</tr>{rows}</table>")

    def save_named(self, name: str, overwrite: bool = False) -> Path:
        """What "Save HTML" does: save the scene as the file ``name`` inside ``html_dir``.

        ``name`` must be a bare file name ending in ``.html``, at most
        :data:`MAX_NAME_BYTES` bytes, with no path separator, no ``..``, no control
        character and no leading dot (:class:`~graspviz.errors.InputError` otherwise). An
        existing file is replaced only with ``overwrite=True`` (``FileExistsError``
        otherwise). Returns the path written.
        """
        if not isinstance(name, str) or not name.strip():
            raise InputError("give a file name ending in .html", "file name", name)
        seps = {"/", "\\", os.sep, os.altsep} - {None}
        if any(sep in name for sep in seps):
            raise InputError(f"the file name must be a bare name (it is saved in "
                             f"{self.html_dir}), with no path separator, got {name!r}",
                             "file name", name)
        if ".." in name or name.startswith("."):
            raise InputError(f"the file name must not contain '..' nor start with '.', got "
                             f"{name!r}", "file name", name)
        if any(ord(ch) < 32 or ord(ch) == 127 for ch in name):
            raise InputError(f"the file name must not contain control characters, got "
                             f"{name!r}", "file name", name)
        if len(name.encode("utf-8", "surrogatepass")) > MAX_NAME_BYTES:
            raise InputError(f"the file name must be at most {MAX_NAME_BYTES} bytes long",
                             "file name", name)
        return self.save_html(self.html_dir / name, overwrite=overwrite)

    def save_html(self, path: str | Path, overwrite: bool = False) -> Path:
        """Save the current scene (and animation) as a standalone HTML page at ``path``.

        The Python API (any directory: code can write anywhere anyway); the button goes
        through :meth:`save_named`. An existing file is replaced only with
        ``overwrite=True``, by renaming a freshly written file over it (a symbolic link is
        replaced, never followed); else ``FileExistsError``.
        """
        path = Path(path)
        if path.suffix.lower() != ".html":
            raise InputError(f"the file name must end in .html, got {path.name!r}",
                             "file name", path.name)
        self.viewer.flush()
        page = self.viewer.static_html()
        if not overwrite:
            try:
                with open(path, "x", encoding="utf-8") as fh:  # O_EXCL: never follows a link
                    fh.write(page)
            except FileExistsError:
                raise FileExistsError(f"{path.name} exists in {path.parent}; tick "
                                      f"'overwrite' (overwrite=True) to replace it, or choose "
                                      f"another name") from None
            return path
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".graspviz-", suffix=".html.tmp")
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                fh.write(page)
            os.chmod(tmp, 0o644)
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
        return path

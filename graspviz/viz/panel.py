"""The widget panel: a 3-D view, a view toolbar and sections bound to a controller.

``App(controller)`` shows the 3-D view with the shared view toolbar above it (reset view,
save as HTML) and, beside it, a column of sections (:mod:`graspviz.viz.sections`): the
model (hand or robot), the object's type, sizes and pose, the grasp type and five
synergy sliders, Record, Step / Run / Reset with the stage list and progress, the joint
sliders and the fingertip table. ``App(controller, sections=LESSON_01)`` keeps only the
sections a lesson needs; the full App (the default) is for free play.

Every callback is one controller call followed by one redraw; an exception is shown next
to the control that raised it (a callback never fails silently) and kept in
:attr:`App.errors`. The panel always shows the controller's state as it is: after its
own callbacks, and after every notebook cell (IPython's ``post_run_cell``), so headless
calls such as ``app.controller.run()`` show too. The view frames the hand, robot and
object whenever the model or the object changes, or something leaves the view.

"Save HTML" has two modes (:data:`SAVE_MODES`):

* ``"download"`` (under Voila, hence under ``graspviz class``): the kernel sends the page
  to the student's browser over the widget's comm, and the browser saves it as a download
  on the student's own machine. Nothing is written on the server's disk, whatever a client
  sends to the widgets.
* ``"file"`` (JupyterLab on one's own machine): the page is written inside the app's
  ``html_dir``. The name typed is a bare file name ending in ``.html`` (no path separator,
  no ``..``, no control character), and an existing file is replaced only when the
  "overwrite" box is ticked, by renaming a fresh file over it (a symbolic link there is
  replaced, never followed).

The mode is ``"download"`` when the kernel runs under Voila (Voila puts ``VOILA_BASE_URL``
in every kernel's environment) or ``graspviz class`` (``GRASPVIZ_CLASS``), else
``"file"``; ``App(save_mode=...)`` chooses it explicitly.
"""

from __future__ import annotations

import functools
import html
import os
import tempfile
import traceback
import unicodedata
import uuid
import weakref
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import ipywidgets as W
import numpy as np

from graspviz.controller import Controller
from graspviz.errors import InputError
from graspviz.scene import Scene

from .joints import JointsSection
from .pipeline_sections import GraspSection, RecordSection, StagesSection
from .sections import (
    MODELS,
    SIZE_RANGES,
    FingertipsSection,
    ModelSection,
    ObjectSection,
    PoseSection,
    Section,
    error_box,
)
from .viewer import DEFAULT_CAMERA, Viewer

#: Every section, in the order the panel shows them.
SECTIONS: dict[str, type[Section]] = {
    "model": ModelSection, "object": ObjectSection, "pose": PoseSection,
    "grasp": GraspSection, "record": RecordSection, "stages": StagesSection,
    "joints": JointsSection, "fingertips": FingertipsSection,
}
#: Lesson 01 (meet the hands): models, the object, the joints and where the fingertips are.
LESSON_01 = ("model", "object", "pose", "joints", "fingertips")
#: Lesson 02 (preshaping): the model, the cylinder, Step / Run / Reset and the fingertips.
LESSON_02 = ("model", "object", "stages", "fingertips")
#: Lesson 03 (synergies): the grasp type and synergy sliders, Record, the stages (the grasp
#: space is a stage) and the joints to pose a grasp with.
LESSON_03 = ("grasp", "record", "stages", "joints")

#: Seconds between two syncs of the widgets a continuous slider moves indirectly (the
#: other joints, the synergy sliders): Jupyter drops messages above ~1000/s.
SYNC_INTERVAL = 0.12

#: Longest file name (UTF-8 bytes) "Save HTML" accepts.
MAX_NAME_BYTES = 200
#: What "Save HTML" does: send the page to the browser as a download, or write a file.
SAVE_MODES = ("download", "file")
#: Environment variables whose presence means a served app (Voila, ``graspviz class``).
SERVED_ENV = ("VOILA_BASE_URL", "VOILA_KERNEL_ID", "GRASPVIZ_CLASS")


def default_save_mode(environ: Any = None) -> str:
    """``"download"`` if the kernel is served (any of :data:`SERVED_ENV` is set in
    ``environ``, ``os.environ`` by default), else ``"file"``."""
    env = os.environ if environ is None else environ
    return "download" if any(env.get(k) for k in SERVED_ENV) else "file"

__all__ = ["App", "LESSON_01", "LESSON_02", "LESSON_03", "MODELS", "SAVE_MODES", "SECTIONS",
           "SIZE_RANGES", "default_save_mode"]

_LIVE: weakref.WeakSet = weakref.WeakSet()
_HOOKED = False


def _refresh_live_apps(*_args: Any) -> None:
    """After every notebook cell: each App shows its controller's state."""
    for app in list(_LIVE):
        app.guard(app.refresh)()


def _hook_cells() -> None:
    global _HOOKED
    if _HOOKED:
        return
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython comes with ipywidgets
        return
    ip = get_ipython()
    if ip is not None:
        ip.events.register("post_run_cell", _refresh_live_apps)
        _HOOKED = True


class App:
    """The notebook app: a 3-D view plus sections of widgets, bound to one controller.

    Parameters
    ----------
    controller : Controller, optional
        The engine state; a default :class:`Controller` if omitted.
    viewer : Viewer, optional
        The 3-D view; a new in-notebook :class:`Viewer` if omitted.
    joints : bool
        Show the joint sliders (``False`` drops the ``"joints"`` section).
    html_dir : str or Path
        The one directory "Save HTML" writes into in ``"file"`` mode (see the module
        docstring).
    save_mode : {"download", "file"}, optional
        What "Save HTML" does; :func:`default_save_mode` if omitted (``"download"`` under
        Voila and ``graspviz class``: nothing is written on the server).
    sections : sequence of str, optional
        The sections to show (names of :data:`SECTIONS`, shown in that order); all of
        them by default. :data:`LESSON_01`, :data:`LESSON_02` and :data:`LESSON_03`
        are the lessons' panels.
    """

    def __init__(self, controller: Controller | None = None, viewer: Viewer | None = None,
                 joints: bool = True, html_dir: str | Path = ".",
                 sections: Any = None, save_mode: str | None = None) -> None:
        self.controller = controller or Controller()
        self.viewer = viewer or Viewer(camera_position=DEFAULT_CAMERA)
        self.viewer.scene_source = self.current_scene
        self.html_dir = Path(html_dir)
        self.save_mode = default_save_mode() if save_mode is None else save_mode
        if self.save_mode not in SAVE_MODES:
            raise InputError(f"save_mode must be one of {list(SAVE_MODES)}, got "
                             f"{save_mode!r}", "save_mode", save_mode)
        self.downloads_sent = 0  # pages sent to the browser by "Save HTML" (download mode)
        self.errors: list[str] = []  # every message shown, for tests and the curious
        self.record_errors: list[str] = []  # what the Record button raised
        self.arm_q: dict[str, float] = {}  # arm joints the student moved (radians)
        self.controller.progress = self._on_progress
        self._quiet = 0  # > 0 while the app itself moves widgets
        self._quiet_generation = 0  # numbers the outermost quiet() blocks
        self._later_handle: Any = None
        self._later_sections: set[str] = set()
        names = list(SECTIONS) if sections is None else list(sections)
        unknown = [n for n in names if n not in SECTIONS]
        if unknown:
            raise ValueError(f"unknown sections {unknown}; sections are {list(SECTIONS)}")
        if not joints and "joints" in names:
            names.remove("joints")
        self.show_joints = "joints" in names
        self.error_area = W.HTML(layout=W.Layout(min_height="0px", width="100%"))

        # the shared view toolbar
        self.reset_view_button = W.Button(description="Reset view", icon="crosshairs",
                                          tooltip="frame the hand, robot and object again",
                                          layout=W.Layout(width="110px"))
        self.save_button = W.Button(description="Save HTML", icon="download",
                                    tooltip="save the current scene as a standalone page",
                                    layout=W.Layout(width="110px"))
        self.save_name = W.Text(value="graspviz_scene.html", layout=W.Layout(width="200px"))
        self.save_overwrite = W.Checkbox(value=False, description="overwrite", indent=False,
                                         layout=W.Layout(width="100px"))
        self.save_result = W.HTML()
        if self.save_mode == "download":  # the browser saves it: nothing to overwrite here
            self.save_overwrite.layout.display = "none"
            self.save_button.tooltip = ("download the current scene as a standalone page "
                                        "(your browser saves it)")
        # classes for scripts and browser tests (the text box has no label of its own)
        self.save_name.add_class("graspviz-save-name")
        self.save_overwrite.add_class("graspviz-save-overwrite")
        self.reset_view_button.on_click(self.guard(lambda _: self.frame()))
        self.save_button.on_click(self.guard(self._on_save))
        self.toolbar = W.HBox([self.reset_view_button, self.save_button, self.save_name,
                               self.save_overwrite, self.save_result],
                              layout=W.Layout(align_items="center"))

        self.sections: dict[str, Section] = {}
        for name in SECTIONS:
            if name in names:
                self.sections[name] = SECTIONS[name](self)
        self._alias_widgets()
        controls = W.VBox([s.widget for s in self.sections.values()],
                          layout=W.Layout(width="440px", min_width="440px"))
        view = self.viewer.widget if self.viewer.widget is not None else W.HTML(
            self.viewer._iframe_html())
        view.layout = W.Layout(flex="1 1 auto", min_width="320px")
        self.widget = W.VBox([self.toolbar, self.error_area,
                              W.HBox([view, controls], layout=W.Layout(width="100%"))])
        self.guard(self.refresh)()
        self.guard(self.frame)()
        _LIVE.add(self)
        _hook_cells()

    def _alias_widgets(self) -> None:
        """The widgets under their historic names (``app.model``, ``app.step_button``...)."""
        s = self.sections
        if "model" in s:
            self.model = s["model"].dropdown
        if "object" in s:
            self.object_kind, self.size_box = s["object"].kind, s["object"].size_box
        if "pose" in s:
            self.pose = s["pose"].sliders
        if "grasp" in s:
            g = s["grasp"]
            self.grasp_type, self.synergy, self.synergy_note = g.grasp_type, g.synergy, g.note
        if "record" in s:
            r = s["record"]
            self.record_name, self.record_button, self.record_result = (r.name_box, r.button,
                                                                        r.result)
        if "stages" in s:
            st = s["stages"]
            self.step_button, self.run_button, self.reset_button = st.buttons
            self.stage_view, self.progress = st.stage_view, st.progress
            self.progress_text, self.stage_status = st.progress_text, st.status
        if "joints" in s:
            self.joint_box = s["joints"].box_widget
        if "fingertips" in s:
            self.fingertip_view = s["fingertips"].view

    @property
    def joint_sliders(self) -> dict[str, W.FloatSlider]:
        """The hand's joint sliders by joint name (empty without the joints section)."""
        joints = self.sections.get("joints")
        return joints.sliders if joints is not None else {}

    @property
    def arm_sliders(self) -> dict[str, W.FloatSlider]:
        """The arm's joint sliders by joint name (empty for a hand alone)."""
        joints = self.sections.get("joints")
        return {n: r.slider for n, r in joints.arm_rows.items()} if joints is not None else {}

    # -- display --------------------------------------------------------------------------
    def _repr_mimebundle_(self, **kwargs: Any) -> Any:
        return self.widget._repr_mimebundle_(**kwargs)

    # -- error handling -------------------------------------------------------------------
    @contextmanager
    def quiet(self) -> Iterator[None]:
        """While inside, widget changes the app itself makes call no callback."""
        self._quiet += 1
        if self._quiet == 1:
            self._quiet_generation += 1
        try:
            yield
        finally:
            self._quiet -= 1

    def guard(self, fn: Callable, section: Section | None = None) -> Callable:
        """Wrap a callback so that any exception is shown next to its control.

        The message goes to ``section.message`` (or the panel's error area) and to
        :attr:`errors`; a successful call clears that area.
        """
        area = section.message if section is not None else self.error_area

        @functools.wraps(fn)
        def wrapped(*args: Any, **kwargs: Any) -> Any:
            if self._quiet:
                return None
            try:
                result = fn(*args, **kwargs)
            except Exception as exc:  # noqa: BLE001 - every error must reach the panel
                self.show_error(exc, area)
                if fn is not self.refresh:
                    try:  # the widgets show what the controller kept
                        self.refresh()
                    except Exception as again:  # noqa: BLE001
                        self.show_error(again, self.error_area)
                return None
            if area.value:
                area.value = ""
            return result

        return wrapped

    #: Old name of :meth:`guard`.
    _guard = guard

    def show_error(self, exc: BaseException, area: W.HTML | None = None) -> None:
        """Show ``exc`` as a readable message (details folded) in ``area``."""
        self.errors.append(f"{type(exc).__name__}: {exc}")
        details = "".join(traceback.format_exception(exc))[-3000:]
        (area or self.error_area).value = error_box(exc, details)

    # -- state ----------------------------------------------------------------------------
    def robot_q(self) -> np.ndarray:
        """The robot's configuration as shown: the controller's, with the arm joints the
        student moved (the controller keeps the arm at its home pose)."""
        c = self.controller
        q = c.robot_q.copy()
        robot = c.robot_model
        for name, i in zip(robot.arm_joint_names, robot.arm_q_indices, strict=True):
            if name in self.arm_q:
                q[i] = self.arm_q[name]
        return q

    def moved_away(self) -> list[str]:
        """Stages whose result put the hand in a posture it has left since."""
        c = self.controller
        out = []
        for name in c.done:
            state = c.stage(name).hand_state(c, c.results[name])
            if state is not None and not np.allclose(np.asarray(state[0], dtype=float),
                                                     c.hand_q, atol=1e-9):
                out.append(name)
        return out

    def current_scene(self) -> Scene:
        """What the view shows: the controller's scene, with the arm where the student
        put it, and without the markers of a result the hand has moved away from."""
        c = self.controller
        scene = c.scene()
        if c.robot_model is not None and self.arm_q:
            for item in scene.robots:
                if item.name == "robot":
                    item.q = self.robot_q()
        for name in self.moved_away():
            scene.meshes, scene.points, scene.lines, scene.trajectories, scene.labels = (
                [i for i in group if not i.name.startswith(name + "/")]
                for group in (scene.meshes, scene.points, scene.lines, scene.trajectories,
                              scene.labels))
            scene.robots = [r for r in scene.robots if not r.name.startswith(name + "/")]
            probe = Scene()
            c.stage(name).draw(c, c.results[name], probe)
            if probe.animation is not None:
                scene.animation = None
        return scene

    def fingertips(self) -> np.ndarray:
        """Fingertip positions ``(F, 3)`` metres in the world, as shown."""
        c = self.controller
        robot = c.robot_model
        if robot is None or not self.arm_q:
            return c.fingertips()
        T = c.T_robot_base_to_world
        return robot.fingertips(self.robot_q()) @ T[:3, :3].T + T[:3, 3]

    # -- callbacks shared by the sections ---------------------------------------------------
    def set_model(self, hand: str, robot: str | None) -> None:
        """Switch to another hand or robot (its arm at home), rebuild, redraw and frame."""
        self.controller.set(hand=hand, robot=robot)
        self.arm_q = {}
        self.refresh()
        self.frame()

    def _on_progress(self, stage: str, fraction: float, message: str) -> None:
        stages = self.sections.get("stages")
        if stages is not None:
            stages.on_progress(stage, fraction, message)

    # -- drawing ---------------------------------------------------------------------------
    def redraw(self) -> None:
        """Draw the current scene and refresh the stage list and fingertip table."""
        self.viewer.draw(self.current_scene())
        if self.viewer.widget is not None:  # the frame first, the tables after
            self.viewer.widget.flush_soon()
        for name in ("stages", "fingertips"):
            if name in self.sections:
                self.sections[name].sync()

    def refresh(self) -> None:
        """Show the controller's state everywhere (every section), then redraw."""
        self._cancel_later()
        with self.quiet():
            for section in self.sections.values():
                section.sync()
        self.redraw()

    def refresh_later(self, *sections: str) -> None:
        """Sync ``sections`` (names; the view is drawn already) soon: at most every
        :data:`SYNC_INTERVAL` s in a kernel, now without an event loop. For the widgets a
        continuous slider moves indirectly (the other joints, the synergy sliders)."""
        import asyncio

        self._later_sections.update(n for n in sections if n in self.sections)
        try:
            loop = asyncio.get_running_loop()
        except RuntimeError:
            self._run_later()
            return
        if self._later_handle is None:
            self._later_handle = loop.call_later(SYNC_INTERVAL, self._run_later)

    def _run_later(self) -> None:
        self._later_handle = None
        names, self._later_sections = self._later_sections, set()

        def sync() -> None:
            with self.quiet():
                for name in names:
                    self.sections[name].sync()

        self.guard(sync)()

    def _cancel_later(self) -> None:
        if self._later_handle is not None:
            self._later_handle.cancel()
            self._later_handle = None
        self._later_sections = set()

    def frame(self) -> None:
        """Aim the view at the hand, robot and object (the reset-view button)."""
        self.viewer.frame(self.viewer.last_scene)

    def frame_if_needed(self) -> None:
        """Frame again only if something left the framed sphere."""
        if not self.viewer.frames():
            self.frame()

    def _on_save(self, _button: Any) -> None:
        self.save_result.value = ""
        if self.save_mode == "download":
            name, size = self.send_download(self.save_name.value)
            self.save_result.value = (f"sent <code>{html.escape(name)}</code> "
                                      f"({size / 1e3:.0f} kB) to your browser, which saves "
                                      f"it")
            return
        path = self.save_named(self.save_name.value, overwrite=self.save_overwrite.value)
        self.save_overwrite.value = False  # every overwrite is asked for again
        self.save_result.value = f"saved <code>{html.escape(str(path))}</code>"

    def send_download(self, name: str) -> tuple[str, int]:
        """What "Save HTML" does in ``"download"`` mode: send the scene's standalone page
        to the browser, which saves it as the download ``name``. Nothing is written on
        this machine's disk.

        ``name`` follows :meth:`check_name`'s rules. Returns ``(name, bytes sent)``.
        Raises :class:`~graspviz.errors.InputError` if the view has no widget (a meshcat
        server view cannot carry a download).
        """
        name = self.check_name(name)
        widget = self.viewer.widget
        if widget is None:
            raise InputError("this view is a meshcat server, not a widget: it cannot send a "
                             "download; use save_html(path) from code", "viewer", None)
        self.viewer.flush()
        data = self.viewer.static_html().encode("utf-8")
        self.downloads_sent += 1
        widget.send({"type": "download", "name": name, "mime": "text/html",
                     "id": uuid.uuid4().hex}, [data])
        return name, len(data)

    def check_name(self, name: str) -> str:
        """``name`` if it is a bare file name ending in ``.html``, at most
        :data:`MAX_NAME_BYTES` bytes, with no path separator, no ``..``, no control
        character and no leading dot; else :class:`~graspviz.errors.InputError`."""
        if not isinstance(name, str) or not name.strip():
            raise InputError("give a file name ending in .html", "file name", name)
        seps = {"/", "\\", os.sep, os.altsep} - {None}
        if any(sep in name for sep in seps):
            where = self.html_dir if self.save_mode == "file" else "your downloads"
            raise InputError(f"the file name must be a bare name (it is saved in "
                             f"{where}), with no path separator, got {name!r}",
                             "file name", name)
        if ".." in name or name.startswith("."):
            raise InputError(f"the file name must not contain '..' nor start with '.', got "
                             f"{name!r}", "file name", name)
        if any(unicodedata.category(ch) in ("Cc", "Cf") for ch in name):
            raise InputError(f"the file name must not contain control characters (nor format "
                             f"characters such as a right-to-left override), got {name!r}",
                             "file name", name)
        if len(name.encode("utf-8", "surrogatepass")) > MAX_NAME_BYTES:
            raise InputError(f"the file name must be at most {MAX_NAME_BYTES} bytes long",
                             "file name", name)
        if not name.lower().endswith(".html"):
            raise InputError(f"the file name must end in .html, got {name!r}",
                             "file name", name)
        return name

    def save_named(self, name: str, overwrite: bool = False) -> Path:
        """What "Save HTML" does in ``"file"`` mode: save the scene as the file ``name``
        inside ``html_dir``.

        ``name`` follows :meth:`check_name`'s rules. An existing file is replaced only with
        ``overwrite=True`` (``FileExistsError`` otherwise). Returns the path written.
        """
        if self.save_mode != "file":
            raise InputError(f"Save HTML writes no file in {self.save_mode!r} mode (the "
                             f"browser saves the download)", "save_mode", self.save_mode)
        name = self.check_name(name)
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

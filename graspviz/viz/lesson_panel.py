"""The one base of every lesson panel: :class:`LessonPanel`.

Every panel of the lessons (the :class:`graspviz.viz.App` and each explorer of
:mod:`graspviz.viz.lessons`) is a :class:`LessonPanel` over one
:class:`graspviz.controller.Controller`: its inputs are controller inputs or stage options,
its 3-D drawing is the stages' ``draw`` (:meth:`LessonPanel.stage_scene` or the
controller's :meth:`~graspviz.controller.Controller.scene`), and its numbers come from the
stages' results. The base gives each of them the same

* **view toolbar** above the view, one per panel: *Reset view* and *Save HTML* (the view
  as a standalone page; see "Save HTML" below). On a 3-D view, Reset view frames what is
  drawn and the page is the meshcat scene. A panel with a 2-D view (lesson 02's SVG
  explorer, lesson 05's DMP plots) gives the page of its figure (:meth:`LessonPanel.view_page`)
  and its own :meth:`LessonPanel.frame`: those figures have no zoom or pan (their axes are
  fitted to each result), so Reset view redraws the current figure and leaves every
  slider where it is;
* **error area** (:attr:`LessonPanel.error_area`): what a callback raises is shown there
  as a red box (:func:`graspviz.viz.sections.error_box`, ``color:#a00``; the browser tests
  find it by that colour) instead of escaping into the notebook's log; a callback that
  succeeds clears it (:meth:`LessonPanel.guard`, :meth:`LessonPanel.attempt`);
* **layout rule** (:meth:`LessonPanel.build`): the 3-D view (or the panel's own drawing)
  gets at least :data:`MIN_VIEW_WIDTH` and grows; the controls are a fixed-width column
  beside it (:data:`CONTROLS_WIDTH`), which wraps below the view when the page is too
  narrow for both; nothing the controls show can squeeze the view;
* **exercise slot** (:meth:`LessonPanel.set_exercise`) under both: one framed box, titled
  (:data:`EXERCISE_CLASS`), hidden while empty, holding the lesson's
  :class:`~graspviz.viz.lessons.answers.AnswerBox`, ``ChoiceBox`` or ``CheckButton``
  (:mod:`graspviz.viz.exercises` builds each lesson's);
* **slider helper** (:meth:`LessonPanel.slider`), style and ``_repr_mimebundle_``.

"Save HTML" has two modes (:data:`SAVE_MODES`):

* ``"download"`` (under Voila, hence under ``graspviz class``): the kernel sends the page
  to the student's browser over a widget's comm (the meshcat widget's, or the toolbar's
  :class:`~graspviz.viz.download.DownloadSender` for a 2-D view), and the browser saves it
  as a download on the student's own machine. Nothing is written on the server's disk,
  whatever a client sends to the widgets.
* ``"file"`` (JupyterLab on one's own machine): the page is written inside the panel's
  ``html_dir``. The name typed is a bare file name ending in ``.html`` (no path separator,
  no ``..``, no control character), and an existing file is replaced only when the
  "overwrite" box is ticked, by renaming a fresh file over it (a symbolic link there is
  replaced, never followed).

The mode is ``"download"`` when the kernel runs under Voila (Voila puts ``VOILA_BASE_URL``
in every kernel's environment) or ``graspviz class`` (``GRASPVIZ_CLASS``), else
``"file"``; ``save_mode=...`` chooses it explicitly.
"""

from __future__ import annotations

import html
import os
import tempfile
import traceback
import unicodedata
import uuid
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, TypeVar

import ipywidgets as W

from graspviz.controller import Controller
from graspviz.errors import InputError
from graspviz.scene import Scene

from . import framing
from .download import DownloadSender
from .sections import STYLE, error_box, slider
from .viewer import Viewer

__all__ = ["CONTROLS_WIDTH", "EXERCISE_CLASS", "EXPLORER_ERROR", "LessonPanel",
           "MAX_NAME_BYTES",
           "MIN_VIEW_WIDTH", "SAVE_MODES", "SERVED_ENV", "default_save_mode", "guarded"]

T = TypeVar("T")

#: The least width of a panel's 3-D view (or drawing); it takes whatever else is free.
MIN_VIEW_WIDTH = "560px"
#: The width of a panel's controls column.
CONTROLS_WIDTH = "440px"
#: CSS class of an explorer's error box (the App's own is ``graspviz-error``).
EXPLORER_ERROR = "graspviz-explorer-error"
#: CSS class of the exercise slot (the browser tests find the exercise by it).
EXERCISE_CLASS = "graspviz-exercise"
#: CSS class of the view toolbar.
TOOLBAR_CLASS = "graspviz-toolbar"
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


def guarded(area: Any, fn: Callable[[], T], css_class: str = EXPLORER_ERROR,
            note: str = "") -> tuple[bool, T | None]:
    """Run ``fn()``; show what it raises in ``area`` (an ``ipywidgets.HTML``).

    Returns ``(True, fn's result)`` after clearing ``area``, or ``(False, None)`` when
    ``fn`` raised (``area`` shows :func:`~graspviz.viz.sections.error_box` of it, with
    ``note`` under the message).
    """
    try:
        result = fn()
    except Exception as exc:  # noqa: BLE001 - every engine error reaches the panel
        area.value = error_box(exc, css_class=css_class, note=note)
        return False, None
    if area.value:
        area.value = ""
    return True, result


class LessonPanel:
    """The base of every lesson panel (see the module docstring).

    Parameters
    ----------
    controller : Controller
        The engine state the panel is bound to.
    viewer : Viewer, optional
        The 3-D view; ``None`` for a panel without one (lesson 02's planar explorer and
        lesson 05's DMP plots draw 2-D figures instead: they override :meth:`view_page`
        and :meth:`frame`, and share the same toolbar).
    html_dir : str or Path
        The one directory "Save HTML" writes into in ``"file"`` mode.
    save_mode : {"download", "file"}, optional
        What "Save HTML" does; :func:`default_save_mode` if omitted.
    """

    #: CSS class of this panel's error box.
    error_class = EXPLORER_ERROR
    #: The file name Save HTML offers first (each panel of a page offers its own).
    save_default = "graspviz_scene.html"
    #: Where the 3-D view looks from (world, from the subject towards the camera).
    view_direction: tuple[float, float, float] = framing.DEFAULT_VIEW
    #: What Save HTML saves, in its tooltip.
    view_kind = "the current scene"

    def __init__(self, controller: Controller, viewer: Viewer | None = None, *,
                 html_dir: str | Path = ".", save_mode: str | None = None) -> None:
        self.controller = controller
        self.viewer = viewer
        self._framed = False  # the view has been framed once (frame_if_needed)
        self.html_dir = Path(html_dir)
        self.save_mode = default_save_mode() if save_mode is None else save_mode
        if self.save_mode not in SAVE_MODES:
            raise InputError(f"save_mode must be one of {list(SAVE_MODES)}, got "
                             f"{save_mode!r}", "save_mode", save_mode)
        self.downloads_sent = 0  # pages sent to the browser by "Save HTML" (download mode)
        self.errors: list[str] = []  # every message shown, for tests and the curious
        self.error_area = W.HTML(layout=W.Layout(min_height="0px", width="100%"))
        self.exercise_title = W.HTML()
        self.exercise_area = W.VBox(layout=W.Layout(
            width="100%", display="none", border="1px solid #9db3cc", padding="4px 10px",
            margin="10px 0 0 0"))
        self.exercise_area.add_class(EXERCISE_CLASS)
        self.exercise: tuple[Any, ...] = ()  # the boxes in the exercise slot
        # a 2-D view's downloads go through this widget (a 3-D view's through meshcat's)
        self.sender = DownloadSender() if viewer is None else None
        self.toolbar = self._make_toolbar()
        self.widget: W.Widget = W.VBox()

    # -- the view toolbar ----------------------------------------------------------------
    def _make_toolbar(self) -> W.HBox:
        self.reset_view_button = W.Button(description="Reset view", icon="crosshairs",
                                          tooltip="frame what the view shows again",
                                          layout=W.Layout(width="110px"))
        self.save_button = W.Button(description="Save HTML", icon="download",
                                    tooltip=f"save {self.view_kind} as a standalone page",
                                    layout=W.Layout(width="110px"))
        self.save_name = W.Text(value=self.save_default, layout=W.Layout(width="220px"))
        self.save_overwrite = W.Checkbox(value=False, description="overwrite", indent=False,
                                         layout=W.Layout(width="100px"))
        self.save_result = W.HTML()
        if self.save_mode == "download":  # the browser saves it: nothing to overwrite here
            self.save_overwrite.layout.display = "none"
            self.save_button.tooltip = (f"download {self.view_kind} as a standalone page "
                                        "(your browser saves it)")
        # classes for scripts and browser tests (the text box has no label of its own)
        self.save_name.add_class("graspviz-save-name")
        self.save_overwrite.add_class("graspviz-save-overwrite")
        self.reset_view_button.on_click(self.guard(lambda _: self.frame()))
        self.save_button.on_click(self.guard(self._on_save))
        parts = [self.reset_view_button, self.save_button, self.save_name,
                 self.save_overwrite, self.save_result]
        if self.sender is not None:
            parts.append(self.sender)
        bar = W.HBox(parts, layout=W.Layout(align_items="center"))
        bar.add_class(TOOLBAR_CLASS)
        return bar

    # -- layout --------------------------------------------------------------------------
    def build(self, controls: Sequence[W.Widget], view: W.Widget | None = None,
              controls_width: str = CONTROLS_WIDTH) -> W.Widget:
        """Lay the panel out (the module docstring's rule) and return :attr:`widget`:
        the toolbar and the error area on top, then the view (the 3-D view unless
        ``view`` is given) and the column of ``controls`` beside it, the exercise slot
        below."""
        if view is None:
            if self.viewer is None:
                raise InputError("a panel without a 3-D view must give its own view",
                                 "view", None)
            view = self.viewer.widget if self.viewer.widget is not None else W.HTML(
                self.viewer._iframe_html())
        view.layout.flex = f"1 1 {MIN_VIEW_WIDTH}"
        view.layout.min_width = MIN_VIEW_WIDTH
        self.view_widget = view
        self.controls = W.VBox(list(controls), layout=W.Layout(
            width=controls_width, min_width=controls_width, flex="0 0 auto"))
        self.body = W.HBox([view, self.controls],
                           layout=W.Layout(width="100%", flex_flow="row wrap",
                                           align_items="flex-start"))
        self.widget = W.VBox([self.toolbar, self.error_area, self.body, self.exercise_area],
                             layout=W.Layout(width="100%"))
        self.widget.add_class("graspviz-lesson-panel")
        return self.widget

    def set_exercise(self, *boxes: Any, title: str = "") -> None:
        """Put the lesson's exercise in the panel's exercise slot, under the view and the
        controls, in place of any exercise there (running a cell again does not add a
        second one). ``boxes``: ``AnswerBox``, ``ChoiceBox``, ``CheckButton`` or any
        widget; ``title``: HTML after "Exercise" (what to answer)."""
        self.exercise = ()
        self.exercise_area.children = []
        self.add_exercise(*boxes, title=title)

    def add_exercise(self, *boxes: Any, title: str | None = None) -> None:
        """Add exercise boxes to the slot (after those there); ``title`` as in
        :meth:`set_exercise` (``None`` keeps the one shown). The slot shows once it holds a
        box."""
        if title is not None:
            self.exercise_title.value = (
                "<div style='font-weight:600;color:#1f4e79;margin:2px 0 4px'>Exercise"
                + (f" · {title}" if title else "") + "</div>")
        if not self.exercise_title.value:
            self.exercise_title.value = ("<div style='font-weight:600;color:#1f4e79;"
                                         "margin:2px 0 4px'>Exercise</div>")
        self.exercise = (*self.exercise, *boxes)
        self.exercise_area.children = [self.exercise_title,
                                       *(getattr(b, "widget", b) for b in self.exercise)]
        self.exercise_area.layout.display = "flex" if self.exercise else "none"

    @staticmethod
    def slider(description: str, value: float, low: float, high: float, step: float,
               fmt: str = ".2f", kind: str = "float", continuous: bool = False,
               width: str = "100%") -> W.Widget:
        """A slider of the panels' style: ``kind`` ``"float"`` (the range reaches the
        front end before the value, :class:`~graspviz.viz.sections.RangeFirstSlider`),
        ``"int"``, or ``"log"`` (``low``/``high``/``step`` are base-10 exponents);
        ``continuous`` reports while dragging, else on release."""
        if kind == "float":
            s = slider(description, value, low, high, step, fmt, continuous=continuous)
        elif kind == "int":
            s = W.IntSlider(value=int(value), min=int(low), max=int(high), step=int(step),
                            description=description, style=STYLE,
                            continuous_update=continuous)
        elif kind == "log":
            s = W.FloatLogSlider(value=value, base=10, min=low, max=high, step=step,
                                 description=description, style=STYLE,
                                 continuous_update=continuous)
        else:
            raise InputError(f"kind must be 'float', 'int' or 'log', got {kind!r}",
                             "kind", kind)
        s.layout = W.Layout(width=width)
        return s

    @staticmethod
    def checkbox(description: str, value: bool) -> W.Checkbox:
        """A switch of the panels' style: its label beside the box, as wide as the column
        (never cut short)."""
        return W.Checkbox(value=bool(value), description=description, indent=False,
                          layout=W.Layout(width="100%"))

    # -- errors --------------------------------------------------------------------------
    def guard(self, fn: Callable, section: Any = None) -> Callable:
        """Wrap a callback so that any exception is shown in the error area (or
        ``section.message``) and kept in :attr:`errors`; a successful call clears it."""
        def wrapped(*args: Any, **kwargs: Any) -> Any:
            area = section.message if section is not None else self.error_area
            try:
                result = fn(*args, **kwargs)
            except Exception as exc:  # noqa: BLE001 - every error must reach the panel
                self.show_error(exc, area)
                return None
            if area.value:
                area.value = ""
            return result

        return wrapped

    def attempt(self, fn: Callable[[], T], note: str = "") -> tuple[bool, T | None]:
        """Run ``fn()`` guarded: ``(True, result)``, or ``(False, None)`` with the error
        shown in the error area (``note`` under it) and kept in :attr:`errors`."""
        ok, result = guarded(self.error_area, fn, self.error_class, note)
        if not ok:
            self.errors.append(self.error_area.value)
        return ok, result

    def show_error(self, exc: BaseException, area: W.HTML | None = None) -> None:
        """Show ``exc`` as a readable message (the traceback folded) in ``area``."""
        self.errors.append(f"{type(exc).__name__}: {exc}")
        details = "".join(traceback.format_exception(exc))[-3000:]
        (area or self.error_area).value = error_box(exc, details, css_class=self.error_class)

    # -- display -------------------------------------------------------------------------
    def _repr_mimebundle_(self, **kwargs: Any) -> Any:
        return self.widget._repr_mimebundle_(**kwargs)

    def stage_scene(self, *names: str) -> Scene:
        """What stages ``names`` draw of their current results, alone (no object, no hand):
        for panels whose view shows only a stage's own drawing."""
        c, scene = self.controller, Scene()
        for name in names:
            if name in c.results:
                c.stage(name).draw(c, c.results[name], scene)
        return scene

    def frame_scene(self) -> Scene | None:
        """What the view frames: all it shows (the last scene drawn); a panel whose subject
        is a part of it returns that part."""
        return None if self.viewer is None else self.viewer.last_scene

    def frame(self) -> None:
        """Aim the view at :meth:`frame_scene` along :attr:`view_direction` (the Reset view
        button); a 2-D panel redraws its figure instead (see the module docstring)."""
        if self.viewer is not None:
            self.viewer.frame(self.frame_scene(), direction=self.view_direction)
            self._framed = True

    def frame_if_needed(self) -> None:
        """Frame the view the first time it draws, then again only when the subject
        (:meth:`frame_scene`) leaves the framing: a student's own turn of the camera stays
        otherwise."""
        if self.viewer is None:
            return
        if not self._framed or not self.viewer.frames(self.frame_scene()):
            self.frame()

    def view_page(self) -> str:
        """What Save HTML saves: the view as a standalone HTML page that opens from
        ``file://`` without a kernel. The 3-D view's meshcat scene (and animation) by
        default; a panel with a 2-D view overrides it with its figure."""
        viewer = self._require_viewer()
        viewer.flush()
        return viewer.static_html()

    # -- Save HTML -----------------------------------------------------------------------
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

    def _require_viewer(self) -> Viewer:
        if self.viewer is None:
            raise InputError("this panel has no view to save", "viewer", None)
        return self.viewer

    def send_download(self, name: str) -> tuple[str, int]:
        """What "Save HTML" does in ``"download"`` mode: send the scene's standalone page
        to the browser, which saves it as the download ``name``. Nothing is written on
        this machine's disk.

        ``name`` follows :meth:`check_name`'s rules. Returns ``(name, bytes sent)``.
        Raises :class:`~graspviz.errors.InputError` if the view has no widget (a meshcat
        server view cannot carry a download).
        """
        name = self.check_name(name)
        if self.sender is not None:  # a 2-D view: the toolbar's own sender carries it
            size = self.sender.send_page(name, self.view_page())
            self.downloads_sent += 1
            return name, size
        viewer = self._require_viewer()
        widget = viewer.widget
        if widget is None:
            raise InputError("this view is a meshcat server, not a widget: it cannot send a "
                             "download; use save_html(path) from code", "viewer", None)
        data = self.view_page().encode("utf-8")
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
        """Save the view (:meth:`view_page`: the 3-D scene and animation, or a 2-D
        panel's figure) as a standalone HTML page at ``path``.

        The Python API (any directory: code can write anywhere anyway); the button goes
        through :meth:`save_named`. An existing file is replaced only with
        ``overwrite=True``, by renaming a freshly written file over it (a symbolic link is
        replaced, never followed); else ``FileExistsError``.
        """
        path = Path(path)
        if path.suffix.lower() != ".html":
            raise InputError(f"the file name must end in .html, got {path.name!r}",
                             "file name", path.name)
        page = self.view_page()
        if not overwrite:
            try:
                with open(path, "x", encoding="utf-8") as fh:  # O_EXCL: never follows a link
                    fh.write(page)
            except FileExistsError:
                folder = ("the notebook's folder" if str(path.parent) in ("", ".")
                          else str(path.parent))
                raise FileExistsError(f"{path.name} exists already in {folder}; tick "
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

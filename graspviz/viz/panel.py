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

The toolbar, the error area, the layout, "Save HTML" and its two modes are those of every
lesson panel (:class:`graspviz.viz.lesson_panel.LessonPanel`). The panel draws what the
controller says: ``controller.scene(include_stale=False)`` (the arm at the controller's
``arm_q``, without the markers of a result the hand has moved away from,
:meth:`graspviz.controller.Controller.stale`).
"""

from __future__ import annotations

import functools
import weakref
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import ipywidgets as W
import numpy as np

from graspviz.controller import Controller
from graspviz.scene import Scene

from .joints import JointsSection
from .lesson_panel import (
    MAX_NAME_BYTES,
    SAVE_MODES,
    SERVED_ENV,
    LessonPanel,
    default_save_mode,
)
from .pipeline_sections import GraspSection, RecordSection, StagesSection
from .sections import (
    MODELS,
    SIZE_RANGES,
    FingertipsSection,
    ModelSection,
    ObjectSection,
    PoseSection,
    Section,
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

__all__ = ["App", "LESSON_01", "LESSON_02", "LESSON_03", "MAX_NAME_BYTES", "MODELS",
           "SAVE_MODES", "SECTIONS", "SERVED_ENV", "SIZE_RANGES", "default_save_mode"]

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


class App(LessonPanel):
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

    #: CSS class of the App's error boxes (the browser tours look for it).
    error_class = "graspviz-error"

    def __init__(self, controller: Controller | None = None, viewer: Viewer | None = None,
                 joints: bool = True, html_dir: str | Path = ".",
                 sections: Any = None, save_mode: str | None = None) -> None:
        self._quiet = 0  # > 0 while the app itself moves widgets
        self._quiet_generation = 0  # numbers the outermost quiet() blocks
        super().__init__(controller or Controller(),
                         viewer or Viewer(camera_position=DEFAULT_CAMERA),
                         html_dir=html_dir, save_mode=save_mode)
        self.viewer.scene_source = self.current_scene
        self.record_errors: list[str] = []  # what the Record button raised
        self.controller.progress = self._on_progress
        self._later_handle: Any = None
        self._later_sections: set[str] = set()
        names = list(SECTIONS) if sections is None else list(sections)
        unknown = [n for n in names if n not in SECTIONS]
        if unknown:
            raise ValueError(f"unknown sections {unknown}; sections are {list(SECTIONS)}")
        if not joints and "joints" in names:
            names.remove("joints")
        self.show_joints = "joints" in names
        self.sections: dict[str, Section] = {}
        for name in SECTIONS:
            if name in names:
                self.sections[name] = SECTIONS[name](self)
        self.build([s.widget for s in self.sections.values()])
        self.guard(self.refresh)()
        self.guard(self.frame)()
        _LIVE.add(self)
        _hook_cells()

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
        :attr:`errors`; a successful call clears that area. While the app itself moves
        widgets (:meth:`quiet`) the callback is not called; after an error, the widgets
        show what the controller kept.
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

    # -- state ----------------------------------------------------------------------------
    def current_scene(self) -> Scene:
        """What the view shows: the controller's scene without the results it says are
        stale (:meth:`graspviz.controller.Controller.stale`), and what the sections draw
        (the fingertip table's palm frame)."""
        scene = self.controller.scene(include_stale=False)
        for section in self.sections.values():
            section.draw(scene)
        return scene

    def fingertips(self) -> np.ndarray:
        """Fingertip positions ``(F, 3)`` metres in the world
        (:meth:`graspviz.controller.Controller.fingertips`)."""
        return self.controller.fingertips()

    # -- callbacks shared by the sections ---------------------------------------------------
    def set_model(self, hand: str, robot: str | None) -> None:
        """Switch to another hand or robot (its arm at home), rebuild, redraw and frame."""
        self.controller.set(hand=hand, robot=robot)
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

    def frame_if_needed(self) -> None:
        """Frame again only if something left the framed sphere."""
        if not self.viewer.frames():
            self.frame()

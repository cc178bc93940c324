"""The sections a panel is built from, one idea each, all bound to the App's controller.

A panel (:class:`graspviz.viz.App`) is a 3-D view, the shared view toolbar and a column
of sections chosen by name: ``"model"`` (hand or robot), ``"object"`` (type and sizes),
``"pose"`` (the object's pose), ``"grasp"`` (grasp type and the five synergy sliders),
``"record"`` (record your own grasp type), ``"stages"`` (Step / Run / Reset, the stage
list and progress; those three in :mod:`graspviz.viz.pipeline_sections`), ``"joints"``
(:mod:`graspviz.viz.joints`) and ``"fingertips"`` (their positions). Each section builds
its widgets, binds each of them to one controller call, shows its own errors in its
``message`` area (right under its controls) and, in ``sync()``, shows the controller's
state as it is, whoever changed it.
"""

from __future__ import annotations

import functools
import html
import math
from typing import TYPE_CHECKING, Any

import ipywidgets as W
import numpy as np

from graspviz import objects
from graspviz.controller import INPUTS
from graspviz.robots import catalog
from graspviz.scene import Scene

if TYPE_CHECKING:  # pragma: no cover
    from .panel import App

#: The model menu: label -> (hand, robot) controller inputs (from the one model catalogue,
#: :data:`graspviz.robots.catalog.MODELS`).
MODELS: dict[str, tuple[str, str | None]] = catalog.menu()
#: Models the controller knows but the menu leaves out; shown when a cell picks them.
MORE_MODELS: dict[str, tuple[str, str | None]] = catalog.menu(in_menu=False)

#: Slider ranges of object sizes (metres) and their labels.
SIZE_RANGES = {"radius": (0.005, 0.08), "height": (0.02, 0.3), "size_x": (0.01, 0.3),
               "size_y": (0.01, 0.3), "size_z": (0.01, 0.3), "handle_radius": (0.01, 0.045),
               "handle_thickness": (0.004, 0.015), "wall": (0.002, 0.01)}
SIZE_LABELS = {"radius": "radius (m)", "height": "height (m)", "size_x": "size x (m)",
               "size_y": "size y (m)", "size_z": "size z (m)",
               "handle_radius": "handle radius (m)", "handle_thickness": "handle thickness (m)",
               "wall": "wall (m)"}
#: The size sliders' step, m: half a millimetre, so that seed 000's 25.5 mm cylinder and
#: the mugs' half-millimetre walls sit on the grid (a default off the grid made the first
#: key a snap that reads as an echo: the slider moved, the object did not).
SIZE_STEP = 0.0005
#: The size sliders' readout: a tenth of a millimetre shows every value of the grid.
SIZE_FORMAT = ".4f"

STYLE = {"description_width": "150px"}
WIDE = W.Layout(width="100%")


class RangeFirstSlider(W.FloatSlider):
    """A ``FloatSlider`` whose state messages carry its range before its value.

    ``hold_sync()`` collects the changed names in a ``set``, so the order of ``min``,
    ``max``, ``step`` and ``value`` in the message it sends depended on the kernel's string
    hash seed. ipywidgets' slider view handles a message's changes in that order: a
    ``value`` handled before the new range was set into the old one, clamped or snapped to
    the old step, and sent back; the app took that value for a student's move, so on most
    hash seeds a change of grasp type moved the hand to a clamped synergy value and drew
    it two or three times (``tests/viz/test_slider_order.py``). With the range first, the
    view sets the new range and the value together.
    """

    _RANGE = ("min", "max", "step")

    def send_state(self, key=None) -> None:  # noqa: ANN001 - ipywidgets' signature
        if key is not None and not isinstance(key, str):
            names = list(key)
            key = ([n for n in self._RANGE if n in names]
                   + sorted(n for n in names if n not in self._RANGE and n != "value")
                   + (["value"] if "value" in names else []))
        super().send_state(key)


def slider(description: str, value: float, low: float, high: float, step: float,
           fmt: str = ".3f", disabled: bool = False, continuous: bool = True) -> W.FloatSlider:
    """A float slider of the panel's style (``value`` clipped into ``[low, high]``); its
    range reaches the front end before its value (:class:`RangeFirstSlider`);
    ``continuous`` reports while dragging, else on release."""
    return RangeFirstSlider(value=float(np.clip(value, low, high)), min=low, max=high, step=step,
                         description=description, readout_format=fmt,
                         continuous_update=continuous, layout=W.Layout(width="100%"),
                         style=STYLE, disabled=disabled)


#: After the app wrote a slider, at most this many values the front end sends are taken
#: for values it had queued before it saw the write (one in flight, one queued: ipywidgets
#: sends one message per widget at a time and keeps only the latest waiting).
STALE_MESSAGES = 2
#: At most this many values of one slider are remembered as possible echoes.
_MAX_PENDING = 8


class _Sent:
    """What the app wrote on one slider that the front end has not answered yet."""

    def __init__(self) -> None:
        self.values: list[tuple[float, float]] = []  # (value, step); first: before the writes
        self.stale_left = 0
        self.generation: int | None = None
        self.answering = False

    def clear(self) -> None:
        self.values, self.stale_left = [], 0


def _sent(widget: W.Widget) -> _Sent:
    state = widget.__dict__.get("_graspviz_sent")
    if state is None:
        state = widget.__dict__["_graspviz_sent"] = _Sent()
    return state


def _tolerance(widget: W.FloatSlider, step: float = 0.0) -> float:
    return max(step, float(widget.step)) / 2 + 1e-12


def is_echo(widget: W.FloatSlider, new: float, current: float) -> bool:
    """True if a slider's new value is no student's move, but the front end echoing.

    ipywidgets' slider view sends its value back whenever it (re)draws with a value that
    is not on its step grid, or after a change of range (the value ``current`` snapped to
    the step); and a state update it had queued before the app set the slider arrives
    after, with the value the slider had before. Neither must move the controller: they
    made the synergy sliders snap back, and a late echo of joint values the app had
    written pulled the hand back while a synergy slider moved it on.

    The slider keeps what the app sent it (:func:`mark_set`): the value it had before
    the app's first unanswered write and each value written since. A value within half a
    step of ``current`` is an echo. The echo of the latest write shows the front end has
    caught up, and a value none of the remembered ones explains is a student's move: either
    forgets them all. A value near an earlier one is stale, at most
    :data:`STALE_MESSAGES` times after a write (what the front end can have had on its way):
    it is answered by showing ``current`` again. No clock and no ipywidgets internals are
    read: only the values compared.
    """
    sent = _sent(widget)
    if sent.answering:  # the app's own answer to a stale value, below
        return True
    if abs(float(new) - float(current)) <= _tolerance(widget):
        if sent.values and abs(float(new) - sent.values[-1][0]) <= _tolerance(
                widget, sent.values[-1][1]):
            sent.clear()
        return True
    if not sent.values:
        return False
    near = [abs(float(new) - value) <= _tolerance(widget, step) for value, step in sent.values]
    if near[-1]:  # the echo of the latest write: the front end has caught up
        sent.clear()
        return True
    if not any(near) or sent.stale_left <= 0:  # a student's move
        sent.clear()
        return False
    sent.stale_left -= 1  # a value from before the latest write: show the controller's
    shown = float(np.clip(current, widget.min, widget.max))
    _remember(widget, float(widget.value), shown, generation=None)
    sent.answering = True
    try:
        widget.value = shown
    finally:
        sent.answering = False
    return True


def _remember(widget: W.Widget, old: float, new: float, generation: int | None) -> None:
    """Add a write of the app (``old`` -> ``new``) to what the front end may send back."""
    sent = _sent(widget)
    step = float(widget.step)
    same_block = generation is not None and sent.generation == generation
    if same_block and sent.values:  # one quiet() block: only its last value reaches the front end
        sent.values = [*sent.values[:-1], (new, step)]
    else:
        values = sent.values or [(old, step)]
        sent.values = [*values, (new, step)][-_MAX_PENDING:]
        sent.stale_left = STALE_MESSAGES
    sent.generation = generation


def mark_set(widget: W.Widget, change: dict, generation: int) -> None:
    """Remember that the app (not the student) changed a slider from ``change["old"]`` to
    ``change["new"]``: the front end may send either back (see :func:`is_echo`).

    ``generation`` numbers the app's ``quiet()`` blocks: within one (a range change
    clamps the value, then sets it) only the last value written is kept, with the value
    from before the block.
    """
    _remember(widget, float(change["old"]), float(change["new"]), generation)


def show_value(widget: W.FloatSlider, value: float) -> None:
    """Show ``value`` on a slider (clipped to its range), unless it shows it already to
    within half a step (the front end keeps a value on its step grid)."""
    v = float(np.clip(value, widget.min, widget.max))
    if abs(v - widget.value) > widget.step / 2 + 1e-12:
        widget.value = v


def error_box(exc: BaseException, details: str = "", css_class: str = "graspviz-error",
              note: str = "") -> str:
    """HTML of a readable error message: a red box (``color:#a00``) of class ``css_class``
    with the exception's type and message, ``note`` (HTML) under it and the traceback
    ``details`` folded, if given."""
    message = html.escape(str(exc))
    folded = (f"<details><summary>details</summary><pre>{html.escape(details)}</pre>"
              "</details>") if details else ""
    below = f"<br><i>{note}</i>" if note else ""
    return (f'<div class="{html.escape(css_class)}" style="color:#a00;background:#fee;'
            'border:1px solid #d99;padding:4px 6px;border-radius:4px;margin:2px 0">'
            f"<b>{html.escape(type(exc).__name__)}:</b> {message}{below}{folded}</div>")


def model_label(controller: Any) -> str:
    """The menu label of the controller's hand or robot."""
    hand, robot = controller.inputs["hand"], controller.inputs["robot"]
    for label, (h, r) in {**MODELS, **MORE_MODELS}.items():
        if r == robot and (robot is not None or h == hand):
            return label
    return f"{robot or hand}"


class Section:
    """Base class: ``widget`` (what the panel shows), ``message`` (its errors), ``sync``."""

    name = "section"
    title = ""

    def __init__(self, app: App) -> None:
        self.app = app
        self.message = W.HTML(layout=W.Layout(min_height="0px", width="100%"))
        self.widget: W.Widget = W.VBox()

    @property
    def c(self) -> Any:
        return self.app.controller

    def box(self, *children: W.Widget) -> W.VBox:
        head = [W.HTML(f"<b>{html.escape(self.title)}</b>")] if self.title else []
        return W.VBox([*head, *children, self.message],
                      layout=W.Layout(width="100%", margin="0 0 6px 0"))

    def bind(self, widget: W.Widget, callback: Any, names: str = "value") -> None:
        widget.observe(self.app.guard(callback, self), names=names)
        if isinstance(widget, W.FloatSlider):  # what the app sets, it marks (is_echo)
            widget.observe(lambda change: self.app._quiet and mark_set(
                widget, change, self.app._quiet_generation), names="value")

    def sync(self) -> None:
        """Show the controller's state."""

    def draw(self, scene: Scene) -> None:
        """Add what this section shows in the 3-D view to ``scene`` (nothing by default)."""


class ModelSection(Section):
    """The hand or robot menu."""

    name = "model"

    def __init__(self, app: App) -> None:
        super().__init__(app)
        label = model_label(self.c)
        options = list(MODELS) + ([label] if label not in MODELS else [])
        self.dropdown = W.Dropdown(options=options, value=label, description="model",
                                   style=STYLE, layout=W.Layout(width="430px", max_width="100%"))
        self.bind(self.dropdown, self._on_change)
        self.widget = self.box(self.dropdown)

    def _on_change(self, change: dict) -> None:
        hand, robot = {**MODELS, **MORE_MODELS}[change["new"]]
        self.app.set_model(hand, robot)

    def sync(self) -> None:
        label = model_label(self.c)
        with self.app.quiet():
            if label not in self.dropdown.options:
                self.dropdown.options = [*MODELS, label]
            if self.dropdown.value != label:
                self.dropdown.value = label


class ObjectSection(Section):
    """The object type and its sizes."""

    name = "object"

    def __init__(self, app: App) -> None:
        super().__init__(app)
        self.kind = W.Dropdown(options=list(INPUTS["object"].choices),
                               value=self.c.inputs["object"], description="object", style=STYLE)
        self.size_box = W.VBox(layout=WIDE)
        self.sizes: dict[str, W.FloatSlider] = {}
        self.bind(self.kind, self._on_kind)
        self._build()
        self.widget = self.box(self.kind, self.size_box)

    def _build(self) -> None:
        obj = self.c.object
        self.sizes = {}
        for name, (low, high) in self.ranges().items():
            value = float(getattr(obj, name))
            s = slider(SIZE_LABELS[name], value, low, high, SIZE_STEP, fmt=SIZE_FORMAT)
            self.bind(s, functools.partial(self._on_size, name))
            self.sizes[name] = s
        self.size_box.children = list(self.sizes.values())

    def ranges(self) -> dict[str, tuple[float, float]]:
        """Per size of the current object, the slider range (m) in which the object stays
        valid with its other sizes as they are (a mug's wall must stay thinner than its
        radius...): :data:`SIZE_RANGES` narrowed by bisection on the object's own checks."""
        kind, obj = self.c.inputs["object"], self.c.object
        names = [n for n in SIZE_RANGES if hasattr(obj, n)]
        sizes = {n: float(getattr(obj, n)) for n in names}

        def valid(name: str, value: float) -> bool:
            try:
                objects.make_object(kind, **{**sizes, name: value})
            except (ValueError, TypeError):
                return False
            return True

        def edge(name: str, good: float, bad: float) -> float:
            if valid(name, bad):
                return bad
            for _ in range(40):
                if abs(good - bad) <= SIZE_STEP / 4:
                    break
                mid = (good + bad) / 2
                good, bad = (mid, bad) if valid(name, mid) else (good, mid)
            return good

        out = {}
        for name in names:
            low, high = SIZE_RANGES[name]
            value = sizes[name]
            low, high = min(low, value), max(high, value)
            lo = edge(name, value, low)
            hi = edge(name, value, high)
            # on the slider's grid, inside the valid interval
            lo = min(value, math.ceil(lo / SIZE_STEP - 1e-9) * SIZE_STEP)
            hi = max(value, math.floor(hi / SIZE_STEP + 1e-9) * SIZE_STEP)
            out[name] = (lo, hi)
        return out

    def _on_kind(self, change: dict) -> None:
        self.c.set(object=change["new"])
        self._build()
        self.app.redraw()
        self.app.frame()

    def _on_size(self, name: str, change: dict) -> None:
        if is_echo(self.sizes[name], change["new"], getattr(self.c.object, name)):
            return
        sizes = dict(self.c.inputs["object_size"])
        sizes[name] = change["new"]
        self.c.set(object_size=sizes)
        self.app.redraw()
        self.app.frame_if_needed()
        self.app.refresh_later("object")  # the other sizes' valid ranges follow

    def sync(self) -> None:
        with self.app.quiet():
            if self.kind.value != self.c.inputs["object"]:
                self.kind.value = self.c.inputs["object"]
            obj = self.c.object
            if set(self.sizes) != {n for n in SIZE_RANGES if hasattr(obj, n)}:
                self._build()
            for name, (low, high) in self.ranges().items():
                s, value = self.sizes[name], float(getattr(obj, name))
                with s.hold_sync():
                    if (s.min, s.max) != (low, high):
                        s.min, s.max = -1e9, 1e9
                        s.min, s.max = low, high
                        s.value = value
                    show_value(s, value)


class PoseSection(Section):
    """The object's position and yaw."""

    name = "pose"

    def __init__(self, app: App) -> None:
        super().__init__(app)
        self.sliders: dict[str, W.FloatSlider] = {}
        for name, step, label in (("object_x", 0.005, "object x (m)"),
                                  ("object_y", 0.005, "object y (m)"),
                                  ("object_z", 0.005, "object z (m)"),
                                  ("object_yaw", 0.01, "object yaw (rad)")):
            spec = INPUTS[name]
            # ranges rounded inwards to the step, so that 0 is a slider value
            low = math.ceil(spec.low / step) * step
            high = math.floor(spec.high / step) * step
            s = slider(label, self.c.inputs[name], low, high, step)
            self.bind(s, functools.partial(self._on_change, name))
            self.sliders[name] = s
        self.widget = self.box(*self.sliders.values())

    def _on_change(self, name: str, change: dict) -> None:
        if is_echo(self.sliders[name], change["new"], self.c.inputs[name]):
            return
        self.c.set(**{name: change["new"]})
        self.app.redraw()
        self.app.frame_if_needed()

    def sync(self) -> None:
        with self.app.quiet():
            for name, s in self.sliders.items():
                show_value(s, self.c.inputs[name])


#: Length of the palm frame's axes drawn with the fingertip table (m).
PALM_AXES_LENGTH = 0.05
#: The status line that says which axis is which.
PALM_FRAME_STATUS = "palm frame (the fingertip table's): x red, y green, z blue"


class FingertipsSection(Section):
    """The fingertip positions in the hand's palm frame (mm), the frame lesson 01's
    exercise uses (for a robot: the palm frame at the end of its arm)."""

    name = "fingertips"

    def __init__(self, app: App) -> None:
        super().__init__(app)
        self.view = W.HTML()
        self.widget = self.box(self.view)

    def draw(self, scene: Scene) -> None:
        """The palm frame the table is in, as red, green and blue axes (x, y, z)."""
        scene.add_axes("palm_frame", self.c.T_hand_to_world, length=PALM_AXES_LENGTH)
        scene.add_label("palm_frame/label", PALM_FRAME_STATUS, corner=True)

    def sync(self) -> None:
        T = self.c.T_hand_to_world
        tips = (self.app.fingertips() - T[:3, 3]) @ T[:3, :3]  # world -> palm frame
        rows = "".join(f"<tr><td>{html.escape(f)}</td>" + "".join(
            f"<td style='text-align:right;padding:0 6px'>{1000 * v:.1f}</td>" for v in p)
            + "</tr>" for f, p in zip(self.c.hand.finger_names, tips, strict=True))
        value = ("<b>Fingertips</b> (palm frame, mm)<table><tr><th></th><th>x</th><th>y</th>"
                 f"<th>z</th></tr>{rows}</table>")
        if self.view.value != value:
            self.view.value = value

"""The sections of a panel that drive the pipeline's stages (see :mod:`.sections`).

* ``"grasp"``: the grasp type and the five synergy sliders of the grasp space (seed 001 A),
  their range the demonstrations' latent range;
* ``"record"``: record the human-like hand's posture as a demonstration of your own grasp
  type, with the count at the button;
* ``"stages"``: Step / Run / Reset, a busy sign while they run and the time they really
  took, the stage list, the progress bar.
"""

from __future__ import annotations

import functools
import html
import time
from typing import TYPE_CHECKING, Any

import ipywidgets as W
import numpy as np

from .sections import STYLE, WIDE, Section, is_echo, show_value, slider

if TYPE_CHECKING:  # pragma: no cover
    from .panel import App

#: Postures the record-your-own exercise needs (``check_record_exercise``'s default).
RECORD_TARGET = 3


class GraspSection(Section):
    """The grasp type and the five synergy sliders of its grasp space (seed 001 A)."""

    name = "grasp"
    title = "Grasp"

    def __init__(self, app: App) -> None:
        super().__init__(app)
        self.grasp_type = W.Dropdown(options=["(no grasp space stage)"], description="grasp type",
                                     style=STYLE)
        self.synergy = [slider(f"synergy {k + 1}", 0.0, -1.0, 1.0, 0.01, disabled=True)
                        for k in range(5)]
        self.note = W.HTML()
        self._space_key: Any = None
        self.bind(self.grasp_type, self._on_grasp_type)
        for k, s in enumerate(self.synergy):
            self.bind(s, functools.partial(self._on_synergy, k))
        self.sync()
        self.widget = self.box(self.grasp_type, self.note, *self.synergy)

    def _on_grasp_type(self, change: dict) -> None:
        c = self.c
        owner = c.input_owner("grasp_type")  # the stage whose inputs this section sets
        had_space = owner is not None and owner in c.results
        c.set(grasp_type=change["new"])
        if had_space and owner in c.stages:
            c.run_stage(owner)  # its result came from these sliders: keep them alive
        self.app.refresh()

    def _on_synergy(self, k: int, change: dict) -> None:
        g = np.array(self.c.synergy, dtype=float)
        if self.synergy[k].disabled or is_echo(self.synergy[k], change["new"], g[k]):
            return
        g[k] = change["new"]  # only the slider moved: the others keep the exact values
        self.c.set(synergy=g)
        self.app.redraw()
        self.app.refresh_later("joints", "grasp")  # the joints follow the synergy

    def sync(self) -> None:
        c = self.c
        spec = c.input_specs.get("grasp_type")
        library = getattr(c, "grasp_library", None) if spec is not None else None
        applies = "grasp_space" in c.stages
        with self.app.quiet():
            if spec is None or library is None:
                options = ["(no grasp space stage)"]
            else:
                options = list(library.grasp_types)
            if list(self.grasp_type.options) != options:
                self.grasp_type.options = options
            value = c.inputs.get("grasp_type")
            if value in options and self.grasp_type.value != value:
                self.grasp_type.value = value
            self.grasp_type.disabled = not applies
            space = getattr(c, "grasp_space", None) if applies else None
            if space is None:
                if self._space_key != "none":  # locked, at the space's mean (g = 0)
                    for s in self.synergy:
                        s.value = float(np.clip(0.0, s.min, s.max))
                        # `disabled` in a message of its own, after the value: ipywidgets'
                        # slider view skips it when its value snaps in the same message
                        s.disabled = True
                    self._space_key = "none"
                self.note.value = (
                    "<i>Synergy sliders unlock once a grasp space exists: press <b>Step</b> "
                    "until the <code>grasp_space</code> stage has run.</i>" if applies else
                    f"<i>No grasp space for the {html.escape(c.hand.name)} hand.</i>")
                return
            key = (id(space), c.inputs.get("grasp_type"))
            g = np.asarray(c.synergy, dtype=float)
            low, high = space.latent_lower, space.latent_upper
            for k, s in enumerate(self.synergy):
                # range, step and value in one message: the front end re-snaps the value
                # it has whenever the range changes
                with s.hold_sync():
                    if key != self._space_key:
                        lo, hi = float(low[k]), float(high[k])
                        span = hi - lo if hi > lo else 1.0
                        s.min, s.max = -1e9, 1e9
                        s.min, s.max, s.step = lo, lo + span, span / 200
                        s.value = float(np.clip(g[k], s.min, s.max))
                    show_value(s, g[k])
                if s.disabled:  # a message of its own (see above)
                    s.disabled = False
            self._space_key = key
            outside = [k + 1 for k in range(5) if not low[k] - 1e-9 <= g[k] <= high[k] + 1e-9]
            extra = (f"; the hand lies outside the demonstrations' range on synergy "
                     f"{', '.join(map(str, outside))}" if outside else "")
            self.note.value = (f"<i>grasp space: {html.escape(str(c.grasp_type))} "
                               f"(sliders span the demonstrations' latent range){extra}</i>")


class RecordSection(Section):
    """Record the human-like hand's posture as a demonstration of your own grasp type."""

    name = "record"

    def __init__(self, app: App) -> None:
        super().__init__(app)
        self.name_box = W.Text(value="my_grasp", description="new type", style=STYLE,
                               layout=W.Layout(width="260px"))
        self.button = W.Button(description="Record", icon="circle",
                               tooltip="record the hand's posture as a demonstration",
                               layout=W.Layout(width="90px"))
        self.result = W.HTML()
        self.button.on_click(self.app.guard(self._on_record, self))
        self.widget = self.box(W.HBox([self.name_box, self.button]), self.result)

    def _on_record(self, _button: Any) -> None:
        c = self.c
        self.result.value = ""
        try:
            c.record(self.name_box.value)
        except Exception as exc:
            self.app.record_errors.append(f"{type(exc).__name__}: {exc}")
            raise
        n = c.grasp_library.n_recorded(c.grasp_type)
        name = html.escape(c.grasp_type)
        text = (f"{n} of {RECORD_TARGET} recorded for <b>{name}</b>: record "
                f"{RECORD_TARGET - n} more for the exercise" if n < RECORD_TARGET else
                f"{n} recorded for <b>{name}</b>, enough for the exercise (it needs "
                f"{RECORD_TARGET})")
        self.result.value = (f'<span class="graspviz-recorded" style="color:#1a7f37">'
                             f"&#10003; {text}; grasp space refitted</span>")
        self.app.refresh()

    def sync(self) -> None:
        ok = self.c.hand.name == "humanlike" and self.c.inputs["robot"] is None
        self.button.disabled = not ok
        self.button.tooltip = ("record the hand's posture as a demonstration" if ok else
                               "recording poses the human-like hand on its own")


class StagesSection(Section):
    """Step / Run / Reset, what they are doing and how long they took, the stage list."""

    name = "stages"
    title = "Stages"

    def __init__(self, app: App) -> None:
        super().__init__(app)
        self.step_button = W.Button(description="Step", icon="step-forward",
                                    tooltip="run the next stage", layout=W.Layout(width="90px"))
        self.run_button = W.Button(description="Run", icon="play", tooltip="run all stages",
                                   layout=W.Layout(width="90px"))
        self.reset_button = W.Button(description="Reset", icon="undo",
                                     tooltip="forget stage results", layout=W.Layout(width="90px"))
        self.status = W.HTML()
        self.stage_view = W.HTML()
        self._had_results = bool(self.c.results)
        self.progress = W.FloatProgress(value=0.0, min=0.0, max=1.0, description="progress",
                                        style=STYLE, layout=WIDE)
        self.progress_text = W.Label()
        c = self.c
        self.step_button.on_click(self.app.guard(
            lambda _: self._act(f"step: {c.next_stage or 'nothing left'}", c.step), self))
        self.run_button.on_click(self.app.guard(lambda _: self._act("run", c.run), self))
        self.reset_button.on_click(self.app.guard(lambda _: self._act("reset", c.reset), self))
        self.widget = self.box(W.HBox([self.step_button, self.run_button, self.reset_button]),
                               self.status, self.stage_view, self.progress, self.progress_text)

    @property
    def buttons(self) -> list[W.Button]:
        return [self.step_button, self.run_button, self.reset_button]

    def _act(self, label: str, action: Any) -> None:
        """Run ``action`` showing that it is busy, then how long it really took."""
        start = time.perf_counter()
        self.status.value = f'<span class="graspviz-busy">&#8987; {html.escape(label)}...</span>'
        for b in self.buttons:
            b.disabled = True
        try:
            action()
            if action == self.c.reset:
                self.progress.value, self.progress_text.value = 0.0, ""
            self.app.refresh()
            self.app.frame_if_needed()  # a stage's markers or labels may lie outside the view
        except Exception:
            self.status.value = (f"&#10007; {html.escape(label)} failed after "
                                 f"{time.perf_counter() - start:.2f} s")
            raise
        finally:
            for b in self.buttons:
                b.disabled = False
            self.sync()
        self.status.value = (f'<span class="graspviz-done">&#10003; {html.escape(label)}: done '
                             f"in {time.perf_counter() - start:.2f} s</span>")

    def on_progress(self, stage: str, fraction: float, message: str) -> None:
        self.progress.value = fraction
        self.progress_text.value = message

    def sync(self) -> None:
        c = self.c
        marks = []
        stale = c.stale()
        for name in c.stages:
            done = name in c.results
            moved = name in stale
            t = c.timings.get(name)
            mark = ("&#10003; " if done else "&#9675; ") + html.escape(name)
            if done and t is not None:
                mark += f" ({t:.2f} s)"
            if moved:
                mark += " <i>(the hand has moved since: its markers are hidden)</i>"
            if name == c.next_stage:
                mark += " &larr; next"
            marks.append(mark)
        if marks:
            value = "<b>Stages</b><br>" + "<br>".join(marks)
        else:  # say what each stage would need, so the student knows what to change
            needs = "".join(f"<li>{html.escape(name)}: needs {html.escape(what)}</li>"
                            for name, what in c.waiting().items() if what)
            value = ("<b>Stages</b><br><i>no stage applies to these inputs</i>"
                     + (f"<ul style='margin:2px 0;padding-left:18px'>{needs}</ul>"
                        if needs else ""))
        if self.stage_view.value != value:
            self.stage_view.value = value
        if self._had_results and not c.results:  # results forgotten (Reset, a cell)
            self.progress.value, self.progress_text.value = 0.0, ""
        self._had_results = bool(c.results)
        # nothing to step or run (or reset): the button says so instead of failing
        left = c.next_stage is not None
        self.step_button.disabled = self.run_button.disabled = not left
        self.reset_button.disabled = not c.results
        self.step_button.tooltip = (f"run the next stage: {c.next_stage}" if left else
                                    "every stage has run: change an input or press Reset")

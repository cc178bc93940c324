"""Answer an exercise with widgets: number boxes, Check, and a solution shown on request.

In Voila a student cannot type code, so a lesson's exercise also gets an
:class:`AnswerBox`: one number box per component, a **Check** button that runs the
lesson's checker (an :class:`graspviz.exercises.ExerciseResult`, shown as a friendly
message, never a traceback) and a **Show solution** toggle that reveals the worked
solution only when asked.
"""

from __future__ import annotations

import html
from collections.abc import Callable, Sequence
from typing import Any

import ipywidgets as W
import numpy as np


class _SolutionToggle:
    """The part every answer widget shares: a Check button whose checker's message (an
    :class:`graspviz.exercises.ExerciseResult`, never a traceback) goes to ``result``, and
    a solution revealed only on request. A subclass sets ``widget`` and ``check()``."""

    def _build_solution(self, solution: str, explanation: str,
                        check_tooltip: str = "run the checker") -> None:
        self.check_button = W.Button(description="Check", icon="check",
                                     tooltip=check_tooltip)
        self.solution_button = W.ToggleButton(value=False, description="Show solution",
                                              icon="eye", tooltip="show the worked solution")
        self.result = W.HTML()
        self.solution = W.HTML(
            f"{explanation}<pre style='background:#f6f6f6;padding:6px'>"
            f"{html.escape(solution)}</pre>", layout=W.Layout(display="none"))
        self.check_button.on_click(lambda _b: self.check())
        self.solution_button.observe(self._toggle, names="value")

    def _repr_mimebundle_(self, **kwargs: Any) -> Any:
        return self.widget._repr_mimebundle_(**kwargs)

    def _show(self, call: Callable[[], Any]) -> Any:
        try:
            result = call()
        except Exception as exc:  # noqa: BLE001 - a checker must never show a traceback
            self.result.value = ("<div style='color:#b35900'>The checker could not read this "
                                 f"answer: {html.escape(str(exc))}</div>")
            return None
        self.result.value = result._repr_html_()
        return result

    def _toggle(self, change: dict) -> None:
        shown = bool(change["new"])
        self.solution.layout.display = "block" if shown else "none"
        self.solution_button.description = "Hide solution" if shown else "Show solution"


class AnswerBox(_SolutionToggle):
    """Number boxes + Check + Show solution for a checker taking an array answer.

    Parameters
    ----------
    checker : callable
        ``checker(answer (n,)) -> ExerciseResult``.
    fields : sequence of str
        One label per component, e.g. ``("x (m)", "y (m)", "z (m)")``.
    solution : str
        The worked solution (Python source), shown verbatim on request.
    explanation : str
        HTML shown above the solution.
    step : float
        Step of the number boxes.
    """

    def __init__(self, checker: Callable[[Any], Any], fields: Sequence[str],
                 solution: str = "", explanation: str = "", step: float = 0.001) -> None:
        self.checker = checker
        label = max(60, 8 * max((len(f) for f in fields), default=0))  # never cut a label
        self.boxes = [W.FloatText(value=0.0, description=f, step=step,
                                  style={"description_width": f"{label}px"},
                                  layout=W.Layout(width=f"{label + 130}px")) for f in fields]
        self._build_solution(solution, explanation,
                             check_tooltip="check the numbers in the boxes")
        self.widget = W.VBox([W.HBox(self.boxes), W.HBox([self.check_button,
                                                          self.solution_button]),
                              self.result, self.solution])

    @property
    def answer(self) -> np.ndarray:
        """The numbers in the boxes, shape ``(n,)``."""
        return np.array([b.value for b in self.boxes], dtype=float)

    def check(self) -> Any:
        """Run the checker on the boxes and show its message; returns its result."""
        return self._show(lambda: self.checker(self.answer))


class ChoiceBox(_SolutionToggle):
    """A menu of answers + Check + Show solution, for a checker taking one choice.

    Parameters
    ----------
    checker : callable
        ``checker(choice: str | None) -> ExerciseResult`` (``None`` while nothing is
        chosen).
    choices : sequence of str
        The answers offered.
    solution, explanation : str
        As in :class:`AnswerBox`.
    description : str
        The menu's label.
    """

    def __init__(self, checker: Callable[[Any], Any], choices: Sequence[str],
                 solution: str = "", explanation: str = "",
                 description: str = "your answer") -> None:
        self.checker = checker
        # "" stands for no choice yet: a Dropdown shows nothing at all for the value None
        self.menu = W.Dropdown(options=[("(choose)", ""), *[(c, c) for c in choices]],
                               value="", description=description,
                               style={"description_width": "90px"})
        self._build_solution(solution, explanation)
        self.widget = W.VBox([W.HBox([self.menu, self.check_button, self.solution_button]),
                              self.result, self.solution])

    @property
    def answer(self) -> str | None:
        """The choice in the menu (``None`` before one is made)."""
        return self.menu.value or None

    def check(self) -> Any:
        """Run the checker on the menu's choice and show its message; returns its result
        (``None`` with nothing chosen yet: the message asks for a choice; the checker's own
        message for a missing answer speaks of code, which a student using the menu has
        none of)."""
        if self.answer is None:
            self.result.value = ("<div style='border-left:4px solid #555;padding:4px 8px'>"
                                 "<b style='color:#555'>Not answered yet: choose an answer in "
                                 "the menu, then press Check</b></div>")
            return None
        return self._show(lambda: self.checker(self.answer))


class CheckButton(_SolutionToggle):
    """Check + Show solution for an exercise done in a panel (no answer to type).

    ``checker() -> ExerciseResult`` reads what the student did (e.g. the postures recorded
    in an app); ``solution`` and ``explanation`` as in :class:`AnswerBox`.
    """

    def __init__(self, checker: Callable[[], Any], solution: str = "",
                 explanation: str = "") -> None:
        self.checker = checker
        self._build_solution(solution, explanation)
        self.widget = W.VBox([W.HBox([self.check_button, self.solution_button]), self.result,
                              self.solution])

    def check(self) -> Any:
        """Run the checker and show its message; returns its result."""
        return self._show(self.checker)

"""The result every exercise checker returns (a checker never raises on a wrong answer)."""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class ExerciseResult:
    """Outcome of an exercise check.

    Attributes
    ----------
    passed : bool
        The answer is right (also the result's truth value).
    summary : str
        One line for the student: ``"Correct: ..."``, ``"Not yet: ..."`` (with a hint
        naming the mistake) or ``"Not answered yet: ..."``.
    details : tuple of str
        One line per check, for checkers that make several (``"ok: ..."``/``"fix: ..."``).
    answered : bool
        ``False`` while the student's answer is still ``None``.
    value : object
        What the checker computed on the way (e.g. the fitted grasp space), or ``None``.
    """

    passed: bool
    summary: str
    details: tuple[str, ...] = ()
    answered: bool = True
    value: Any = None

    @property
    def messages(self) -> tuple[str, ...]:
        """The summary followed by the details."""
        return (self.summary, *self.details)

    def __bool__(self) -> bool:
        return self.passed

    def __str__(self) -> str:
        return "\n".join([self.summary, *("  " + m for m in self.details)])

    def _repr_html_(self) -> str:
        import html

        color = "#1a7f37" if self.passed else ("#555" if not self.answered else "#b35900")
        lines = "".join(f"<li>{html.escape(m)}</li>" for m in self.details)
        return (f"<div style='border-left:4px solid {color};padding:4px 8px'>"
                f"<b style='color:{color}'>{html.escape(self.summary)}</b>"
                f"{'<ul>' + lines + '</ul>' if lines else ''}</div>")


def in_voila() -> bool:
    """True in a kernel that Voila started (a page where students cannot type code)."""
    return os.environ.get("SERVER_SOFTWARE", "").startswith("voila") or any(
        k in os.environ for k in ("VOILA_KERNEL_ID", "VOILA_REQUEST_URL", "VOILA_BASE_URL"))


def not_answered(what: str) -> ExerciseResult:
    """The result for an answer still left as ``None``.

    In Voila, where no code can be typed, it says so (and where to answer instead).
    """
    if in_voila():
        return ExerciseResult(False, "This page runs in Voila, where code cannot be typed: "
                                     "use the answer boxes of the exercise, or open the "
                                     "notebook in JupyterLab to answer in code.",
                              answered=False)
    return ExerciseResult(False, f"Not answered yet: {what}", answered=False)

"""Engine errors into a lesson panel's error area: the one guard the panels share.

A lesson panel runs an engine call on every change of its widgets. Whatever that call
raises is shown in the panel's ``error_area`` (an ``ipywidgets.HTML``) as
``<div style="color:#a00"><b>Type:</b> message</div>`` (the browser tests find it by that
colour) instead of escaping into the notebook's log, and a call that succeeds clears it.
"""

from __future__ import annotations

import html
from collections.abc import Callable
from typing import Any, TypeVar

T = TypeVar("T")


def error_html(exc: BaseException) -> str:
    """The HTML a panel's error area shows for ``exc``: its type and message."""
    return (f'<div style="color:#a00"><b>{type(exc).__name__}:</b> '
            f"{html.escape(str(exc))}</div>")


def guarded(area: Any, fn: Callable[[], T]) -> tuple[bool, T | None]:
    """Run ``fn()``; show what it raises in ``area`` (an ``ipywidgets.HTML``).

    Returns ``(True, fn's result)`` after clearing ``area``, or ``(False, None)`` when
    ``fn`` raised (``area`` shows :func:`error_html` of the exception).
    """
    try:
        result = fn()
    except Exception as exc:  # noqa: BLE001 - every engine error reaches the panel
        area.value = error_html(exc)
        return False, None
    area.value = ""
    return True, result

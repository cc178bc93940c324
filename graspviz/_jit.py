"""One source per numeric kernel: ``njit`` compiles it with numba when numba imports.

graspviz writes each numeric kernel once, as plain Python loops over floats and numpy
arrays, and decorates it with :func:`njit`. With numba installed (a dependency of the
package) that is :func:`numba.njit`: the kernel is compiled on first use and its machine
code cached beside the source (``cache=True``). Without numba :func:`njit` returns the
function unchanged, so the same source runs as Python, only slower. There is no second
implementation to choose: :data:`COMPILED` only says which of the two runs.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

__all__ = ["COMPILED", "njit"]

try:
    from numba import njit as _numba_njit
except ImportError:  # pragma: no cover - numba is a dependency
    _numba_njit = None

#: Whether :func:`njit` compiles (numba imported) or leaves the functions as Python.
COMPILED: bool = _numba_njit is not None


def njit(*args: Any, **options: Any) -> Any:
    """``numba.njit(*args, **options)``, or the identity without numba.

    Used as ``@njit`` or ``@njit(cache=True, nogil=True)``. A compiled function keeps its
    Python source as ``.py_func`` (numba's attribute; tests compare the two).
    """
    if _numba_njit is not None:
        return _numba_njit(*args, **options)
    if len(args) == 1 and callable(args[0]) and not options:
        return args[0]

    def identity(fn: Callable) -> Callable:
        return fn

    return identity

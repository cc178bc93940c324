"""Which implementation the quality functions run: compiled loops (numba) or numpy.

``"compiled"`` (the default when numba can be imported): the force-closure simplex and the
polar walks as loops over one grasp at a time, compiled by numba
(:mod:`._simplex_compiled`, :mod:`._polar_compiled`). ``"numpy"``: the same algorithms
with all grasps in lock step in numpy arrays, no compiler needed (slower: see
:func:`graspviz.quality.epsilon`). Both give the same answers (to round-off for epsilon;
``tests/quality/test_backends.py``).
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from ..errors import InputError

BACKENDS = ("compiled", "numpy")
#: Fewest items a thread of :func:`split_run` gets (fewer threads below that).
MIN_CHUNK = 256


@functools.cache
def compiled_available() -> bool:
    """Whether numba can be imported (then ``"compiled"`` is the default)."""
    try:
        import numba  # noqa: F401
    except ImportError:
        return False
    return True


def resolve(backend: str | None) -> str:
    """``backend`` checked, ``None`` meaning the default."""
    if backend is None:
        return "compiled" if compiled_available() else "numpy"
    if backend not in BACKENDS:
        raise InputError(f"backend must be one of {BACKENDS}, got {backend!r}", "backend",
                         backend)
    if backend == "compiled" and not compiled_available():
        raise InputError("backend='compiled' needs numba (pip install numba); "
                         "backend='numpy' runs without it", "backend", backend)
    return backend


def split_run(fn: Callable[[slice], np.ndarray], n_items: int, workers: int) -> np.ndarray:
    """``fn`` on ``workers`` contiguous slices of ``range(n_items)`` side by side (threads:
    the compiled functions release the GIL), concatenated. Each item's result depends only
    on the item, so the answer does not depend on ``workers``."""
    n = max(1, min(int(workers), n_items // MIN_CHUNK))
    if n == 1:
        return fn(slice(0, n_items))
    edges = np.linspace(0, n_items, n + 1).astype(int)
    pieces = [slice(int(a), int(b)) for a, b in zip(edges[:-1], edges[1:], strict=True)]
    with ThreadPoolExecutor(max_workers=n) as pool:
        return np.concatenate(list(pool.map(fn, pieces)))


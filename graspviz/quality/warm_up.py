"""``python -m graspviz.quality.warm_up``: compile graspviz.quality's loops now.

numba compiles the force-closure simplex and the epsilon walks on first use and caches the
machine code beside their source (about 10 s once; later processes load it in well under a
second). :mod:`graspviz.warm_up`, which ``scripts/setup`` and Binder's ``postBuild`` run,
calls this, so that a lesson's first force-closure test does not wait for the compiler.
"""

from __future__ import annotations

import time

import numpy as np

from ._backend import compiled_available
from .closure import epsilon

__all__ = ["warm_up"]


def warm_up() -> float:
    """Compile (or load) the loops for 3-D and planar grasps; returns the seconds it took
    (0 without numba)."""
    if not compiled_available():
        return 0.0
    t0 = time.perf_counter()
    a = 2.0 * np.pi * np.arange(3) / 3
    ring = np.stack([np.cos(a), np.sin(a), np.zeros(3)], axis=1)
    epsilon(ring, ring, 0.5)                   # the simplex and the walks, 3-D
    epsilon(ring[:, :2], ring[:, :2], 0.5)     # and planar
    return time.perf_counter() - t0


if __name__ == "__main__":
    print(f"graspviz.quality: compiled loops ready in {warm_up():.1f} s")

"""``python -m graspviz.warm_up``: compile graspviz's numba loops now, once per checkout.

numba compiles each kernel (:func:`graspviz._jit.njit`) on first use and caches the machine
code beside its source; later processes load it. ``scripts/setup`` and Binder's
``postBuild`` run this, so that no lesson waits for the compiler: the force-closure simplex
and the epsilon walks (:mod:`graspviz.quality`, 3-D and planar grasps) and Eq. 1's finger
sums (:mod:`graspviz.preshape`). ``benchmarks/bench_warm_up.py`` times it.
"""

from __future__ import annotations

import time

import numpy as np

__all__ = ["warm_up"]


def warm_up() -> float:
    """Compile (or load) every compiled loop; returns the seconds it took."""
    from graspviz import preshape
    from graspviz.quality import epsilon

    t0 = time.perf_counter()
    a = 2.0 * np.pi * np.arange(3) / 3
    ring = np.stack([np.cos(a), np.sin(a), np.zeros(3)], axis=1)
    epsilon(ring, ring, 0.5)                   # the simplex and the walks, 3-D
    epsilon(ring[:, :2], ring[:, :2], 0.5)     # and planar
    preshape.optimize_power_grasp(0.0255, preshape.HandParams.table1())
    return time.perf_counter() - t0


if __name__ == "__main__":
    print(f"graspviz: compiled loops ready in {warm_up():.1f} s")

"""``python -m graspviz.warm_up``: compile graspviz's numba loops now, once per checkout.

numba compiles on first use and caches the machine code beside the source; later
processes load it in well under a second. ``scripts/setup`` and Binder's ``postBuild``
run this, so that no lesson waits for the compiler: the force-closure simplex and the
epsilon walks (:mod:`graspviz.quality`, about 10 s) and Eq. 1's finger sums
(:mod:`graspviz.preshape`, a few seconds): 12.7 s in all on the CI machine.
"""

from __future__ import annotations

import time

__all__ = ["warm_up"]


def warm_up() -> float:
    """Compile (or load) every compiled loop; returns the seconds it took."""
    from graspviz import preshape
    from graspviz.quality.warm_up import warm_up as warm_quality

    t0 = time.perf_counter()
    warm_quality()
    preshape.optimize_power_grasp(0.0255, preshape.HandParams.table1())
    return time.perf_counter() - t0


if __name__ == "__main__":
    print(f"graspviz: compiled loops ready in {warm_up():.1f} s")

"""Fit time of the default grasp spaces (graspviz.synergies.grasp_space), printed.

Run ``python benchmarks/bench_synergies.py``. Each first call generates the synthetic
demonstrations of its type (cached per type: ``multi`` reuses the per-type data), maps
them to the hand and fits the PCA; the second call hits the cache. Also printed: the
explained variance of PC1, PC1+2 and PC1-5 per type and hand.
"""

from __future__ import annotations

import time

import numpy as np


def main() -> None:
    t0 = time.perf_counter()
    from graspviz import robots, synergies

    robots.load_hand("humanlike")
    robots.load_hand("allegro")
    print(f"imports and hand models: {time.perf_counter() - t0:.3f} s (not counted below)")
    print(f"{'grasp type':12s} {'hand':10s} {'first (s)':>9s} {'cached (us)':>11s} "
          f"{'PC1 %':>6s} {'PC1+2 %':>8s} {'PC1-5 %':>8s}")
    for hand in ("allegro", "humanlike"):
        for grasp_type in synergies.GRASP_TYPES:
            t = time.perf_counter()
            space = synergies.grasp_space(grasp_type, hand)
            first = time.perf_counter() - t
            t = time.perf_counter()
            synergies.grasp_space(grasp_type, hand)
            cached = time.perf_counter() - t
            cum = 100 * np.cumsum(space.explained_variance_ratio)
            print(f"{grasp_type:12s} {hand:10s} {first:9.3f} {1e6 * cached:11.1f} "
                  f"{cum[0]:6.1f} {cum[1]:8.1f} {cum[4]:8.1f}")
    from graspviz import demos

    t = time.perf_counter()
    d = demos.synthetic_demonstrations("multi")
    gen = time.perf_counter() - t
    t = time.perf_counter()
    synergies.GraspSpace.fit(d.postures(), 5)
    fit = time.perf_counter() - t
    print(f"multi from scratch: generate {d.n_demos} demos x {d.n_steps} steps {gen:.3f} s, "
          f"SVD fit of {d.n_demos * d.n_steps} postures {1e3 * fit:.1f} ms")


if __name__ == "__main__":
    main()

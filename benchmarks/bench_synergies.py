"""Fit time of the default grasp spaces (graspviz.synergies.grasp_space), printed, with the
figures issue 9 asks for.

Run ``python benchmarks/bench_synergies.py``. The first call of a type reads its synthetic
demonstrations (the generator's seed-0 output, shipped in ``graspviz/data/demos``:
:mod:`graspviz.demos.shipped`; cached per type: ``multi`` reuses the per-type data), maps
them to the hand and fits the PCA; the second call hits the cache. Printed: the first
``grasp_space("multi")`` time with the shipped data and with the generator (ratio), the
1 s budget of a lesson's Step beside them, the explained variance of
PC1, PC1+2 and PC1-5 per type and hand (trajectories, as seed 001; and final postures),
the redraws the feasibility checks asked for, the share of final-posture variance object
size explains per type, and Santello's per-subject analysis on final postures.
"""

from __future__ import annotations

import time

import numpy as np


def main() -> None:
    t0 = time.perf_counter()
    from graspviz import demos, robots, synergies

    robots.load_hand("humanlike")
    robots.load_hand("allegro")
    print(f"imports and hand models: {time.perf_counter() - t0:.3f} s (not counted below)")
    t = time.perf_counter()
    c = time.process_time()
    synergies.grasp_space("multi", "allegro")
    wall, cpu = time.perf_counter() - t, time.process_time() - c
    print(f"first grasp_space('multi'), shipped data: {wall:.3f} s wall, {cpu:.3f} s CPU "
          f"(budget of a lesson's Step: 1 s; {cpu / 1.0:.2f} of it)")
    synergies.library._default_demos.cache_clear()
    t, c = time.perf_counter(), time.process_time()
    synergies.fit_space(demos.concatenate([demos.synthetic_demonstrations(g)
                                           for g in demos.SYNTHETIC_TYPES]), "allegro")
    gen_wall, gen_cpu = time.perf_counter() - t, time.process_time() - c
    print(f"the same with the generator (432 demonstrations made): {gen_wall:.3f} s wall, "
          f"{gen_cpu:.3f} s CPU ({gen_cpu / max(cpu, 1e-9):.1f}x the shipped path)")
    for on in ("trajectory", "final"):
        print(f"\nfitted on {on}")
        print(f"{'grasp type':12s} {'hand':10s} {'first (s)':>9s} {'cached (us)':>11s} "
              f"{'PC1 %':>6s} {'PC1+2 %':>8s} {'PC1-5 %':>8s}")
        for hand in ("allegro", "humanlike"):
            for grasp_type in synergies.GRASP_TYPES:
                t = time.perf_counter()
                space = synergies.grasp_space(grasp_type, hand, on=on)
                first = time.perf_counter() - t
                t = time.perf_counter()
                synergies.grasp_space(grasp_type, hand, on=on)
                cached = time.perf_counter() - t
                cum = 100 * np.cumsum(space.explained_variance_ratio)
                print(f"{grasp_type:12s} {hand:10s} {first:9.3f} {1e6 * cached:11.1f} "
                      f"{cum[0]:6.1f} {cum[1]:8.1f} {cum[4]:8.1f}")
    multi = synergies.default_demonstrations("multi")
    print("\nshare of final-posture variance explained by object size (linear, quadratic)")
    lin = synergies.size_variance_shares(multi, 1)
    quad = synergies.size_variance_shares(multi, 2)
    for g in lin:
        print(f"  {g:12s} {demos.GRASP_CLASS[g]:12s} {100 * lin[g]:5.1f} %  {100 * quad[g]:5.1f} %")
    result = synergies.per_subject_variance(multi)
    print("\nSantello's analysis: one PCA per subject on final postures (human-like hand)")
    for s, n, cum in zip(result.subjects, result.n_postures, 100 * result.cumulative,
                         strict=True):
        print(f"  subject {s}: {n} postures, PC1 {cum[0]:5.1f}  PC1+2 {cum[1]:5.1f}  "
              f"PC1-3 {cum[2]:5.1f}  PC1-4 {cum[3]:5.1f}  PC1-5 {cum[4]:5.1f} %")
    m = 100 * result.mean_cumulative
    print(f"  mean: PC1 {m[0]:5.1f}  PC1+2 {m[1]:5.1f}  PC1-3 {m[2]:5.1f}  PC1-4 {m[3]:5.1f}  "
          f"PC1-5 {m[4]:5.1f} %   (Santello 1998: 63.9, 84.4, 90.8, 94.9)")
    k, rms = synergies.reconstruction_error(multi, max_components=10)
    print("\nreconstruction error of final postures, leave one subject out (deg RMS): "
          + ", ".join(f"{kk}: {e:.2f}" for kk, e in zip(k, rms, strict=True)))
    from graspviz.demos.synthetic import draw_subject, final_postures, trial_parameters

    print("\nper type: generation alone, and trials drawn again by the feasibility checks")
    for g in demos.SYNTHETIC_TYPES:
        objects = demos.OBJECTS[g]
        who = np.repeat(np.arange(9), 8)
        pick = (np.tile(np.arange(8), 9) + who) % len(objects)
        names = [objects[k][0] for k in pick]
        sizes = np.array([objects[k][1] for k in pick])
        params = trial_parameters([draw_subject(0, s) for s in range(9)], who)
        rng = np.random.default_rng([0, 1 + demos.SYNTHETIC_TYPES.index(g)])
        t = time.perf_counter()
        _, _, redraws = final_postures(g, names, sizes, params, rng)
        print(f"  {g:12s} {time.perf_counter() - t:6.3f} s   {int((redraws > 0).sum()):2d} of "
              f"{len(redraws)} trials drawn again ({int(redraws.sum())} extra draws)")


if __name__ == "__main__":
    main()

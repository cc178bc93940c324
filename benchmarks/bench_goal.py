"""Benchmark of graspviz.goal (seed 001 D) and of Table I, printed as figures and ratios.

Run ``python benchmarks/bench_goal.py`` (``--quick``: fewer cases and a smaller Table I).

1. **Goal estimation on reachable contacts**: 100 seeded synthetic goals per grasp space
   (a known wrist pose and latent vector, the contacts at its fingertips, as in
   ``tests/goal``): median wall-clock and CPU time per estimation against the target
   (5 ms) and the paper's one to five seconds, median iterations, time per iteration,
   and the share recovered below 0.5 mm.
2. **Goal estimation on warped contacts** (Table I's inputs): the same figures for the
   contacts of the reference grasps warped onto random target mugs; these are not
   reachable exactly, so every estimation runs its restarts (up to four starts).
3. **The whole Table I command** (``graspviz table1``, n = 50, seed 0): wall-clock and CPU
   time, of which the warps, and the table itself.

The machine may be shared: CPU seconds of a single-threaded call are close to its wall
time on an idle machine, so both are printed.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np
from scipy.spatial.transform import Rotation

from graspviz.experiments import PAPER_SECONDS, fingertip_error_table, random_target_mugs
from graspviz.goal import LatentHand, contacts_for_hand, downward_start, estimate_goal
from graspviz.robots import load_hand
from graspviz.synergies import grasp_space
from graspviz.warping import SOURCE_MUG, reference_grasps, warp

TYPES = ("multi", "tripod", "surrounding", "lateral")
TARGET_SECONDS = 0.005


def known_goal(hand, space, seed):
    """Contacts of a seeded known goal (the tests' synthetic case)."""
    rng = np.random.default_rng(seed)
    g = np.clip(rng.normal(size=space.n_components) * np.sqrt(space.explained_variance),
                space.latent_lower, space.latent_upper)
    lh = LatentHand(hand, space, range(4))
    R0 = Rotation.from_rotvec(downward_start(lh, np.zeros((4, 3)))[3:6])
    yaw = Rotation.from_rotvec([0.0, 0.0, rng.uniform(-np.pi, np.pi)])
    axis = rng.normal(size=3)
    axis[2] = 0.0
    tilt = Rotation.from_rotvec(axis / np.linalg.norm(axis) * rng.uniform(0.0, np.pi / 2))
    y = np.concatenate([rng.uniform(-0.3, 0.3, 3), (tilt * yaw * R0).as_rotvec(), g])
    return lh.fingertips(y)


def measure(hand, space, cases, fingers=None):
    wall, cpu, its, errs = [], [], [], []
    for contacts in cases:
        t0, c0 = time.perf_counter(), time.process_time()
        r = estimate_goal(hand, space, contacts, fingers=fingers)
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
        its.append(r.iterations * r.starts)
        errs.append(r.mean_error)
    return (statistics.median(wall), statistics.median(cpu), statistics.median(its),
            float(np.mean(np.array(errs) < 5e-4)), float(np.mean(errs)))


def row(name, wall, cpu, its, ok, mean):
    per_it = 1e6 * cpu / max(its, 1)
    print(f"{name:12s} {1000 * wall:8.2f} {1000 * cpu:8.2f} {cpu / TARGET_SECONDS:9.2f} "
          f"{PAPER_SECONDS[0] / cpu:8.0f}-{PAPER_SECONDS[1] / cpu:<6.0f} {its:6.0f} "
          f"{per_it:8.0f} {100 * ok:6.0f}% {1000 * mean:8.2f}")


HEADER = (f"{'grasp space':12s} {'wall ms':>8s} {'CPU ms':>8s} {'CPU/5ms':>9s} "
          f"{'vs 1-5 s (x)':>15s} {'iters':>6s} {'us/iter':>8s} {'<0.5mm':>7s} {'mean mm':>8s}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    n_cases = 20 if args.quick else 100
    n_table = 10 if args.quick else 50
    hand = load_hand("allegro")

    print(f"1. Goal estimation on reachable contacts ({n_cases} seeded synthetic goals per "
          "space; iterations summed over the starts used; medians)")
    print(HEADER)
    for t in TYPES:
        space = grasp_space(t, "allegro")
        row(t, *measure(hand, space, [known_goal(hand, space, s) for s in range(n_cases)]))

    n_mugs = 5 if args.quick else 20
    print(f"\n2. Goal estimation on warped contacts ({n_mugs} random target mugs, seed 0)")
    print(HEADER)
    warps = [warp(SOURCE_MUG, m, n_points=500, seed=i)
             for i, m in enumerate(random_target_mugs(n_mugs, 0))]
    for t in TYPES:
        cases, names = [], None
        for w in warps:
            pts, names = contacts_for_hand(hand, w.map_contacts(reference_grasps(t)))
            cases.append(pts)
        row(t, *measure(hand, grasp_space(t, "allegro"), cases, names))

    print(f"\n3. The whole Table I (graspviz table1 --n {n_table} --seed 0)")
    t0, c0 = time.perf_counter(), time.process_time()
    table = fingertip_error_table(n=n_table, seed=0)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    print(f"   {wall:.1f} s wall, {cpu:.1f} s CPU (warps {table.warp_seconds:.1f} s wall); "
          f"per target {wall / n_table:.2f} s for 1 warp + 4 estimations; the paper: "
          f"{PAPER_SECONDS[0]:g}-{PAPER_SECONDS[1]:g} s per estimation alone")
    print(table.format())


if __name__ == "__main__":
    main()

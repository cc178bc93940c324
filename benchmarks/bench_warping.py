"""Benchmark of graspviz.warping (seed 001 B): speed, exactness and accuracy, printed.

Run ``python benchmarks/bench_warping.py`` (``--quick`` for fewer repeats and trials).
Needs ``pycpd`` for the last table (``pip install -e ".[bench]"``).

1. **Warp time** of the source mug onto the ``"wide"`` mug for N = 250, 500, 1000, 2000
   points per shape (default settings), split into its steps (of the fastest run), with
   the growth exponent ``log(t2 / t1) / log(N2 / N1)`` between sizes and the ratio to
   the target, 0.3 s at N = 1000. Times are the minimum over repeats (the machine is
   shared: the median moves with the load, the minimum much less; both are printed).
2. **The assignment alone**, on the same aligned point sets: the dense solver
   (``linear_sum_assignment`` on the ``N x N`` matrix of the equivalent gain form), the
   paper's literal ``2N x 2N`` matrix with dummy rows and columns (``linear_sum_assignment``
   too), and graspviz's sparse solver (nearest-neighbour candidates,
   ``min_weight_full_bipartite_matching``, dual certificate). Agreement: identical pairs
   and equal cost; and what the first sparse round alone (no certificate) costs more.
3. **Alignment accuracy**: a known rigid transform with the points permuted (rotation,
   translation, true pairs recovered); two independent samplings of a mug under random
   rotations, graspviz's hypothesis check against the paper's densest cluster.
4. **Contacts across the mug family**: handle contacts that stay on the handle.
5. **Coherent point drift** (``pycpd``, rigid, its defaults) against graspviz on the same
   point sets: 1000 + 1000 points of an ellipsoid under a random rotation (the issue's
   case; an ellipsoid has four proper symmetries, so the error is also given up to them),
   of a mug under a random rotation, and of a mug and the mug scaled by 1.1: time and
   contact-transfer error against the known truth.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import time

import numpy as np
from scipy.optimize import linear_sum_assignment
from scipy.spatial.distance import cdist
from scipy.spatial.transform import Rotation

from graspviz import objects as O
from graspviz import warping as W

SIZES = (250, 500, 1000, 2000)
TARGET = (1000, 0.3)


CPU = {}  # the fastest call's CPU seconds, by the function timed last


def timed(fn, repeat):
    """``(output of the fastest call, its wall seconds, the median wall seconds)`` of
    ``fn()``; the fastest call's CPU seconds go to ``CPU["last"]`` (on a loaded machine the
    CPU time of a single-threaded call is close to its wall time on an idle one)."""
    best, times, cpus = None, [], []
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        times.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
        if times[-1] == min(times):
            best = out
    CPU["last"] = min(cpus)
    return best, min(times), statistics.median(times)


def growth(ns, ts):
    points = list(zip(ns, ts, strict=True))
    return [math.log(t2 / t1) / math.log(n2 / n1)
            for (n1, t1), (n2, t2) in zip(points, points[1:], strict=False)]


def rotation_error(R1, R2):
    return float(np.degrees(np.arccos(np.clip((np.trace(R1.T @ R2) - 1) / 2, -1, 1))))


def literal_paper_matrix(x, n, y, m, L):
    """Eqs. 1-6 as one 2N x 2N matrix: real block (forbidden pairs infinite), dummy
    columns and rows with cost L on their diagonal, dummy-dummy block zero."""
    Ns, Nt = len(x), len(y)
    C = np.full((Ns + Nt, Nt + Ns), np.inf)
    C[:Ns, :Nt] = np.where(n @ m.T >= 0, cdist(x, y), np.inf)
    C[np.arange(Ns), Nt + np.arange(Ns)] = L
    C[Ns + np.arange(Nt), np.arange(Nt)] = L
    C[Ns:, Nt:] = 0.0
    return C


def table_warp(repeat):
    fam = W.mug_family()
    print(f"\n1. warp time, source mug -> 'wide' mug (min of {repeat}; median in brackets)")
    print(f"{'N':>5s} {'total (s)':>16s} {'CPU (s)':>8s} {'alignment':>10s} "
          f"{'assignment':>11s} {'interp.':>8s} {'method':>7s}")
    mins, cpus, warps = [], [], {}
    for N in SIZES:
        w, best, median = timed(lambda N=N: W.warp(fam["source"], fam["wide"], n_points=N),
                                repeat)
        warps[N] = w
        mins.append(best)
        cpus.append(CPU["last"])
        t = w.timings
        print(f"{N:5d} {best:8.3f} [{median:6.3f}] {cpus[-1]:8.3f} {t['alignment']:10.3f} "
              f"{t['assignment']:11.3f} {t.get('interpolation', 0.0):8.3f} "
              f"{w.assignment.method:>7s}")
    for label, ts in (("wall", mins), ("CPU", cpus)):
        g = growth(SIZES, ts)
        print(f"growth exponents ({label}): " + ", ".join(
            f"{a}->{b}: {e:.2f}" for a, b, e in zip(SIZES, SIZES[1:], g, strict=False)))
    k = SIZES.index(TARGET[0])
    print(f"N = {TARGET[0]}: {mins[k]:.3f} s wall, {cpus[k]:.3f} s CPU; "
          f"{mins[k] / TARGET[1]:.2f} x (wall), {cpus[k] / TARGET[1]:.2f} x (CPU) the "
          f"{TARGET[1]} s target")
    return warps


def table_assignment(warps, repeat):
    print("\n2. the assignment alone, on the aligned point sets of table 1 "
          f"(min of {repeat} runs; s)")
    print("(dense and sparse: wall/CPU)")
    print(f"{'N':>5s} {'dense NxN':>11s} {'paper 2Nx2N':>12s} {'sparse':>13s} {'rounds':>7s} "
          f"{'same pairs':>10s} {'cost diff (m)':>14s} {'1st round only: extra cost':>27s}")
    dense_times = []
    for N, w in warps.items():
        T = w.T_source_to_target
        src = (w.aligned(w.source_points), w.source_normals @ T[:3, :3].T)
        tgt = (w.target_points, w.target_normals)
        dense, t_dense, _ = timed(lambda s=src, t=tgt: W.assign(s, t, method="dense"), repeat)
        c_dense = CPU["last"]
        sparse, t_sparse, _ = timed(lambda s=src, t=tgt: W.assign(s, t, method="sparse"), repeat)
        c_sparse = CPU["last"]
        first = W.assign(src, tgt, method="sparse", certify=False)
        L = dense.dummy_cost
        C = literal_paper_matrix(*src, *tgt, L)
        (r, c), t_paper, _ = timed(lambda C=C: linear_sum_assignment(C), 1)
        real = (r < N) & (c < N)
        paper_pairs = np.column_stack([r[real], c[real]])
        paper_pairs = paper_pairs[np.argsort(paper_pairs[:, 0])]
        same = np.array_equal(dense.pairs, sparse.pairs) and np.array_equal(dense.pairs,
                                                                           paper_pairs)
        dense_times.append(c_dense)
        print(f"{N:5d} {t_dense:5.3f}/{c_dense:5.3f} {t_paper:12.3f} "
              f"{t_sparse:6.3f}/{c_sparse:6.3f} {sparse.rounds:7d} "
              f"{str(same):>10s} {abs(sparse.cost - dense.cost):14.2e} "
              f"{first.cost - dense.cost:20.3f} m ({len(first.unassigned_source)} unassigned)")
    g = growth(list(warps), dense_times)
    print("dense growth exponents (CPU): " + ", ".join(f"{e:.2f}" for e in g))


def table_alignment(trials):
    print("\n3. alignment accuracy")
    rot, trans, recovered = [], [], []
    for k in range(trials):
        rng = np.random.default_rng(k)
        x, n = W.SOURCE_MUG.sample_surface(1000, seed=10 + k)
        R = Rotation.random(random_state=100 + k).as_matrix()
        t = rng.uniform(-0.2, 0.2, 3)
        perm = rng.permutation(1000)
        w = W.warp((x, n), ((x @ R.T + t)[perm], (n @ R.T)[perm]), seed=k)
        rot.append(rotation_error(w.T_source_to_target[:3, :3], R))
        trans.append(np.linalg.norm(w.T_source_to_target[:3, 3] - t))
        recovered.append(np.sum(np.argsort(perm)[w.pairs[:, 0]] == w.pairs[:, 1]) / 1000)
    print(f"known transform + permutation, {trials} trials, 1000 points: rotation error max "
          f"{max(rot):.2e} deg, translation max {1000 * max(trans):.2e} mm, true pairs "
          f"recovered min {100 * min(recovered):.1f} %")
    for recipe, densest in (("graspviz (hypotheses checked)", False),
                            ("paper (densest cluster + ICP)", True)):
        errors = []
        for k in range(trials):
            rng = np.random.default_rng(k)
            x, n = W.SOURCE_MUG.sample_surface(1000, seed=100 + k)
            y, m = W.SOURCE_MUG.sample_surface(1000, seed=200 + k)
            R = Rotation.random(random_state=k).as_matrix()
            t = rng.uniform(-0.2, 0.2, 3)
            a = W.align((x, n), (y @ R.T + t, m @ R.T), seed=k, densest_only=densest)
            errors.append((rotation_error(a.T_source_to_target[:3, :3], R),
                           np.linalg.norm(a.T_source_to_target[:3, 3] - t)))
        e = np.array(errors)
        good = np.sum((e[:, 0] < 2) & (e[:, 1] < 0.002))
        print(f"two samplings of one mug, random rotations, {recipe}: {good}/{trials} within "
              f"2 deg and 2 mm; rotation error median {np.median(e[:, 0]):.2f}, max "
              f"{e[:, 0].max():.1f} deg")


def table_family(seeds):
    print("\n4. reference contacts warped across the mug family (handle contacts kept within "
          "2 mm of the target's handle; largest distance to the target's surface)")
    grasps = W.reference_grasps()
    for N in (1000, 2000):
        for name, mug in W.mug_family().items():
            kept = total = 0
            gap = 0.0
            for seed in range(seeds):
                w = W.warp(W.SOURCE_MUG, mug, n_points=N, seed=seed)
                for g in grasps.values():
                    c = w.map_contacts(g)
                    gap = max(gap, float(np.abs(mug.signed_distance(c.points)).max()))
                    kept += int(np.sum((np.abs(mug.part_distances(c.points)[1]) < 0.002)
                                       & g.on_handle))
                    total += int(g.on_handle.sum())
            print(f"N = {N:4d} {name:14s} {kept:3d} / {total:3d} kept, surface gap "
                  f"{1e3 * gap:.1e} mm")


def ellipsoid(n, seed, axes=(0.06, 0.04, 0.025)):
    a = np.asarray(axes)
    u = np.random.default_rng(seed).normal(size=(n, 3))
    p = a * u / np.linalg.norm(u, axis=1, keepdims=True)
    g = p / a**2
    return p, g / np.linalg.norm(g, axis=1, keepdims=True)


def table_cpd(seeds):
    try:
        from pycpd import RigidRegistration
    except ImportError:
        print("\n5. pycpd is not installed: pip install -e '.[bench]'")
        return
    print("\n5. coherent point drift (pycpd, rigid) against graspviz, 1000 + 1000 points")
    print(f"{'case':28s} {'method':9s} {'time (s)':>9s} {'contact error mean / max (mm)':>30s}"
          f" {'up to symmetry':>15s}")
    symmetries = [np.eye(3)] + [np.diag(d) for d in ((1, -1, -1), (-1, 1, -1), (-1, -1, 1))]
    contacts_mug = np.vstack([g.contacts for g in W.reference_grasps().values()])
    for seed in range(seeds):
        R = Rotation.random(random_state=1000 + seed).as_matrix()
        t = np.random.default_rng(seed).uniform(-0.05, 0.05, 3)
        x, n = ellipsoid(1000, 2 * seed + 1)
        y, m = ellipsoid(1000, 2 * seed + 2)
        cases = [(f"ellipsoid, rotation {seed}", (x, n), (y @ R.T + t, m @ R.T), x[:20],
                  lambda c, R=R, t=t: c @ R.T + t, symmetries)]
        x, n = W.SOURCE_MUG.sample_surface(1000, seed=10 + seed)
        y, m = W.SOURCE_MUG.sample_surface(1000, seed=20 + seed)
        cases.append((f"mug, rotation {seed}", (x, n), (y @ R.T + t, m @ R.T), contacts_mug,
                      lambda c, R=R, t=t: c @ R.T + t, [np.eye(3)]))
        if seed == 0:
            big = O.Mug(radius=0.044, height=0.1045, handle_radius=0.033,
                        handle_thickness=0.0132, wall=0.0055)
            cases.append(("mug -> mug scaled by 1.1", (x, n), big.sample_surface(1000, seed=30),
                          contacts_mug, lambda c: 1.1 * c, [np.eye(3)]))
        for label, src, tgt, contacts, truth, syms in cases:
            w, t_ours, _ = timed(lambda s=src, g=tgt, k=seed: W.warp(s, g, seed=k), 1)
            ours = w.map_contacts(contacts).points
            reg = RigidRegistration(X=tgt[0], Y=src[0])
            _, t_cpd, _ = timed(reg.register, 1)
            cpd = reg.transform_point_cloud(Y=contacts)
            for method, mapped, secs in (("graspviz", ours, t_ours), ("pycpd", cpd, t_cpd)):
                err = np.linalg.norm(mapped - truth(contacts), axis=1)
                # up to a symmetry S of the shape: the truth is R S c + t
                sym = min(np.linalg.norm(mapped - truth(contacts @ S.T), axis=1).max()
                          for S in syms)
                print(f"{label:28s} {method:9s} {secs:9.2f} {1e3 * err.mean():14.1f} / "
                      f"{1e3 * err.max():6.1f} {1e3 * sym:15.1f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repeats and trials")
    args = parser.parse_args()
    repeat, trials, seeds = (1, 4, 1) if args.quick else (3, 20, 3)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"graspviz.warping benchmark ({'quick' if args.quick else 'full'}); load average "
          f"{load:.2f} on {os.cpu_count()} cores")
    t0 = time.perf_counter()
    W.reference_grasps()
    print(f"reference grasps: {time.perf_counter() - t0:.2f} s (once per session)")
    warps = table_warp(repeat)
    table_assignment(warps, min(repeat, 2))
    table_alignment(trials)
    table_family(seeds if not args.quick else 1)
    table_cpd(seeds if not args.quick else 1)


if __name__ == "__main__":
    main()

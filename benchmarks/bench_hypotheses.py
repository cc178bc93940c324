"""Seed 002's figures: medial spheres, hypotheses, force closure and epsilon, rating and
ranking, selection by inverse kinematics. Printed as figures and ratios to the targets.

Run ``python benchmarks/bench_hypotheses.py``. Targets (issue 14): force closure and epsilon
for 10,000 grasps under 0.5 s together (vectorised), rating and ranking of 10,000 hypotheses
under 50 ms. Wall and CPU seconds are both printed (the machine may be shared: the load
average is printed too); epsilon runs on up to two threads by default, so its CPU seconds
can exceed its wall seconds, and it is timed on one thread as well. Its exact reference
(Qhull, one hull per closing grasp) runs on all 10,000 grasps, which takes about a minute
of CPU.
The 10,000 grasps are the contacts of the generated hypotheses (Alex's Psyonic
hand on the paper's cylinder and box), each repeated with its points moved by up to 2 mm
and its normals turned by up to 0.1 rad (numpy seed 0). The human data are the labelled
synthetic recordings (graspviz.human.synthetic_recordings, seed 0).
"""

from __future__ import annotations

import os
import time

import numpy as np


def _timed_cpu(fn, *args, **kwargs):
    t, c = time.perf_counter(), time.process_time()
    out = fn(*args, **kwargs)
    return out, time.perf_counter() - t, time.process_time() - c


def _timed(fn, *args, **kwargs):
    t = time.perf_counter()
    out = fn(*args, **kwargs)
    return out, time.perf_counter() - t


def main() -> None:
    t0 = time.perf_counter()
    from graspviz import robots
    from graspviz.human import human_reference, paper_object, process, rank, synthetic_recordings
    from graspviz.hypotheses import generate, select
    from graspviz.medial import medial_spheres
    from graspviz.objects import pose_xyz_yaw
    from graspviz.quality import contact_wrenches, epsilon, force_closure, hull_epsilon
    from graspviz.quality.certificate import BEYOND, CERTIFIED, DELTA, MAX_CONES, UNDECIDED, certify
    from graspviz.quality.polar import DEFAULT_STARTS, WORKERS, polar_epsilon, polar_walks
    from graspviz.quality.positive_span import origin_inside_hull

    alex = robots.load_robot("alex_psyonic")
    print(f"imports and the Alex model: {time.perf_counter() - t0:.2f} s (not counted below)")
    # the compiled loops are compiled on first use and cached: time that first call alone
    a = 2 * np.pi * np.arange(3) / 3
    ring = np.stack([np.cos(a), np.sin(a), np.zeros(3)], axis=1)
    _, t_first = _timed(epsilon, ring, ring, 0.5)
    print(f"first epsilon call (numba compiles the loops, or loads them from its cache): "
          f"{t_first:.2f} s (not counted below)")

    print("\n-- medial spheres (4 mm grid) and hypotheses (Alex's Psyonic hand) --")
    made = {}
    for kind in ("cylinder", "box"):
        obj = paper_object(kind)
        spheres, dt = _timed(medial_spheres, obj, 0.004)
        kept = spheres.filter(0.4 * spheres.radii.max(), np.radians(120))
        H, dh = _timed(generate, obj, alex.hand)
        made[kind] = (obj, H)
        print(f"{kind:8s} medial spheres {dt * 1e3:7.1f} ms: {len(spheres):5d} spheres, "
              f"{len(kept):4d} kept | hypotheses {dh:6.2f} s: {H.tried:4d} approaches, "
              f"{len(H):4d} in force closure ({1e3 * dh / max(H.tried, 1):.1f} ms per approach)")

    print("\n-- force closure + epsilon, 10,000 grasps (target < 0.5 s together) --")
    rng = np.random.default_rng(0)
    contacts = [(h.contacts, h.normals) for kind in made for h in made[kind][1]
                if len(h.contacts) == 5]
    G = 10_000
    pick = rng.integers(0, len(contacts), G)
    P = np.array([contacts[i][0] for i in pick]) + rng.uniform(-0.002, 0.002, (G, 5, 3))
    N = np.array([contacts[i][1] for i in pick]) + rng.uniform(-0.1, 0.1, (G, 5, 3))
    N /= np.linalg.norm(N, axis=-1, keepdims=True)
    rho = 0.5 * paper_object("box").size
    kw = dict(centre=np.zeros(3), torque_scale=rho)
    print(f"load average before (1, 5, 15 min): {', '.join(f'{x:.1f}' for x in os.getloadavg())}"
          f" on {os.cpu_count()} cores; threads: {WORKERS} (workers=None)")
    fc, t_fc, c_fc = _timed_cpu(force_closure, P, N, 0.5, **kw)
    print(f"force closure alone (exact: rank test + phase-1 simplex, compiled): {t_fc:.2f} s "
          f"wall, {c_fc:.2f} s CPU, {fc.mean() * 100:.0f} % in closure")
    runs = [_timed_cpu(epsilon, P, N, 0.5, **kw) for _ in range(3)]
    eps = runs[0][0]
    assert np.array_equal(eps > 0, fc)
    walls = sorted(r[1] for r in runs)
    t_eps, c_eps = walls[1], sorted(r[2] for r in runs)[1]
    print(f"epsilon (method='polar', the default; its closure test "
          f"included, eps > 0 exactly when in closure), three runs: "
          f"{', '.join(f'{t:.3f}' for t in walls)} s wall; median {t_eps:.3f} s wall, "
          f"{c_eps:.2f} s CPU = force closure + epsilon together: {t_eps / 0.5:.2f} x the "
          f"0.5 s target: {'met' if t_eps < 0.5 else 'missed'}")
    W, t_w, c_w = _timed_cpu(contact_wrenches, P, N, 0.5, **kw)
    closed, t_c, c_c = _timed_cpu(origin_inside_hull, W)
    walked, t_p, c_p = _timed_cpu(polar_walks, W, closed)
    Wn, scale, go, bounds, bases = walked
    status, t_v, c_v = _timed_cpu(certify, Wn, go, bases, bounds)
    rest = go[status != CERTIFIED]
    _, t_q, c_q = _timed_cpu(lambda: [hull_epsilon(W[g]) for g in rest])
    print(f"  its parts: wrenches {t_w:.3f} s wall / {c_w:.3f} s CPU, closure test {t_c:.3f} /"
          f" {c_c:.3f}, polar walks ({DEFAULT_STARTS} per closing grasp) {t_p:.3f} / {c_p:.3f},"
          f" proofs (up to {MAX_CONES} cones each) {t_v:.3f} / {c_v:.3f}, Qhull for the "
          f"{rest.size} not proved {t_q:.3f} / {c_q:.3f}")
    print(f"  proofs: {int(np.sum(status == CERTIFIED))} of {go.size} closing grasps certified "
          f"(walks' value within {DELTA:g} of epsilon), {int(np.sum(status == BEYOND))} shown "
          f"overestimated by the walks, {int(np.sum(status == UNDECIDED))} undecided within "
          f"{MAX_CONES} cones")
    one, t_one, c_one = _timed_cpu(epsilon, P, N, 0.5, workers=1, **kw)
    print(f"  on one thread (workers=1): {t_one:.3f} s wall, {c_one:.2f} s CPU, same values: "
          f"{np.array_equal(one, eps)}")
    exact, t_exact, c_exact = _timed_cpu(epsilon, P, N, 0.5, method="qhull", **kw)
    closing = int(fc.sum())
    per = c_exact / max(closing, 1)
    rel = np.abs(eps[fc] / exact[fc] - 1.0)
    print(f"epsilon, exact Qhull facets (method='qhull', the reference), all {G} grasps: "
          f"{t_exact:.2f} s wall, {c_exact:.2f} s CPU ({1e3 * per:.2f} ms CPU per closing "
          f"grasp: polar is {c_exact / c_eps:.0f} x faster in CPU)")
    print(f"polar (walks, proofs, Qhull for the rest) vs Qhull on those {closing} closing "
          f"grasps: largest relative difference {rel.max():.1e} (stated: {DELTA:g}), zero "
          f"pattern identical: {np.array_equal(eps > 0, exact > 0)}")
    walks_only = polar_epsilon(W, closed)
    rel_w = walks_only[fc] / exact[fc] - 1.0
    print(f"the walks alone ({DEFAULT_STARTS} per grasp, no proof): "
          f"{int(np.sum(rel_w > DELTA))} of {closing} above epsilon by more than {DELTA:g} "
          f"(by up to {rel_w.max() * 100:.2g} %)")
    for label, opts in (("n_starts=4", dict(n_starts=4)), ("n_starts=8", dict(n_starts=8)),
                        ("n_starts=24", dict(n_starts=24))):
        other, t_o, c_o = _timed_cpu(epsilon, P, N, 0.5, **opts, **kw)
        rel_o = np.abs(other[fc] / exact[fc] - 1.0)
        print(f"with {label}: {t_o:.2f} s wall, {c_o:.2f} s CPU; largest relative difference "
              f"to Qhull {rel_o.max():.1e}")

    print("\n-- rating and ranking 10,000 hypotheses (target < 50 ms) --")
    obj, H = made["box"]
    grasps = [process(r) for r in synthetic_recordings("box", seed=0)]
    human = human_reference(grasps, obj, participant=0)
    many = [H.hypotheses[i % len(H)] for i in range(G)]
    for criterion in ("d_z", "euclidean", "nearest"):
        ranking, t_rank = _timed(rank, many, human, criterion)
        print(f"{criterion:9s}: {1e3 * t_rank:6.1f} ms ({t_rank / 0.05:.2f} x the target)")

    print("\n-- selection with inverse kinematics (arm + spine joints, 3 restarts) --")
    base = np.eye(4)
    base[:3, 3] = (-0.3, 0.29, 0.4)
    for kind in ("cylinder", "box"):
        obj, H = made[kind]
        ranking = rank(H.hypotheses, human_reference(
            [process(r) for r in synthetic_recordings(kind, seed=0)], obj, participant=0))
        for x, y in ((0.0, 0.0), (0.3, 0.0), (0.6, -0.5)):
            s = select(ranking, alex, pose_xyz_yaw(x, y, 0.2, 0.0), base, obj=obj,
                       plan=False)
            ik_tries = sum(1 for _, why in s.skipped if why == "unreachable") + s.found
            print(f"{kind:8s} object at ({x:4.1f}, {y:4.1f}, 0.2) m: {s.summary}; "
                  f"{1e3 * s.seconds_per_try:.1f} ms per tried hypothesis "
                  f"({1e3 * s.seconds / max(ik_tries, 1):.1f} ms per inverse kinematics)")


if __name__ == "__main__":
    main()

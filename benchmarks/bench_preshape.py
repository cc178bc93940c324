"""Benchmark of graspviz.preshape: median time of optimize_power_grasp for the paper's case
(planar model, both basins of Eq. 1 searched) and of optimize_power_grasp_3d (3-D hands).

Targets: under 20 ms (planar model) and under 200 ms (3-D human-like hand). Also prints the
number of objective evaluations of the whole search (seeds, one Nelder-Mead run per basin
and its restarts; fminsearch's budget is 200 n = 400 per run), the single fminsearch run of
the paper's procedure for comparison, and the Rosenbrock reference (scipy / MATLAB
fminsearch: 159 evaluations).

The 3-D cases run with and without the thumb in the objective, with the default contact
search (``method="auto"``: closed form for planar fingers, sampling for the others, i.e.
the Allegro thumb) and, for comparison, all-sampling. The minimum time is printed next to
the median: on a shared machine the median moves with the load, the minimum much less.

Run: ``python benchmarks/bench_preshape.py``.
"""

from __future__ import annotations

import statistics
import time

import numpy as np
from scipy.optimize import minimize, rosen

from graspviz import preshape as ps
from graspviz.optim import nelder_mead


def times_ms(fn, repeat: int) -> tuple[float, float]:
    """Median and minimum wall time of ``fn()`` over ``repeat`` calls, ms."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(times), min(times)


def main() -> None:
    ps.largest_wrappable_radius()  # cached once, not part of the timed call
    ps.largest_wrappable_radius(ps.HandParams.table1(printed=True))
    rows = []
    ps.largest_wrappable_radius(model="paper")
    for label, kwargs in [
        ("planar, Table 1 (t3 = 7 mm)", {}),
        ("planar, one fminsearch (paper's way)", {"x0": [0.0, ps.DEFAULT_ALPHA0]}),
        ("planar, paper reading", {"model": "paper"}),
        ("planar, t3 = 25 mm as printed", {"params": ps.HandParams.table1(printed=True)}),
        ("planar, index inclined -20 deg", {"inclination": ps.FIGURE4_INCLINATION}),
    ]:
        res = ps.optimize_power_grasp(0.0255, **kwargs)
        med, best = times_ms(lambda kw=kwargs: ps.optimize_power_grasp(0.0255, **kw), 30)
        rows.append((label, med, best, 20.0, res))
    try:
        from graspviz.objects import Cylinder
        from graspviz.robots import load_hand

        for name in ("humanlike", "allegro"):
            hand = load_hand(name)
            obj = Cylinder(radius=0.0255)
            ps.largest_wrappable_radius_3d(hand)  # once per hand, not part of the timed call
            for thumb in (False, True):
                for method, repeat in (("auto", 15), ("sampling", 3)):
                    kw = {"include_thumb": thumb, "method": method}
                    res = ps.optimize_power_grasp_3d(hand, obj, **kw)
                    med, best = times_ms(
                        lambda h=hand, o=obj, k=kw: ps.optimize_power_grasp_3d(h, o, **k), repeat)
                    label = f"3-D {name}{', thumb' if thumb else ''}, {method}"
                    rows.append((label, med, best, 200.0, res))
    except ImportError as exc:  # pragma: no cover
        print(f"3-D benchmark skipped: {exc}")
    print(f"{'case':38s} {'median ms':>9s} {'min ms':>7s} {'target':>6s} {'ratio':>5s} "
          f"{'evals':>5s} {'us/eval':>7s}  minima: x [mm] alpha [deg] f [m] (* on a bound/kink)")
    for label, med, best, target, res in rows:
        minima = "; ".join(f"{m.x * 1e3:6.2f} {np.degrees(m.alpha):7.2f} {m.objective:.6f}"
                           f"{'*' if m.on_bound else ''}" for m in res.minima)
        print(f"{label:38s} {med:9.2f} {best:7.2f} {target:6.0f} {med / target:5.2f} "
              f"{res.n_evaluations:5d} {1e3 * med / res.n_evaluations:7.0f}  {minima}")
    ours = nelder_mead(rosen, [-1.2, 1.0])
    ref = minimize(rosen, [-1.2, 1.0], method="Nelder-Mead",
                   options={"xatol": 1e-4, "fatol": 1e-4})
    print(f"fminsearch budget 200 n = 400 evaluations; Rosenbrock: ours {ours.nfev} "
          f"evaluations / {ours.nit} iterations, scipy {ref.nfev} / {ref.nit}, "
          f"MATLAB fminsearch documents f = 8.1777e-10 (ours {ours.fun:.4e})")


if __name__ == "__main__":
    main()

"""Seed 002's Figure 3 finding over many synthetic participants: in how many object x
participant cases the five most human-like hypotheses (Eq. 3) lie between the object's
centre of mass and its top, and how that follows the participant's own grasp height.

Run ``python benchmarks/bench_figure3.py [n_seeds]`` (default 20 seeds: 200 cases). The
hypotheses are :func:`graspviz.hypotheses.generate`'s for Alex's Psyonic hand on the
paper's cylinder and box; the participants are
:func:`graspviz.human.synthetic_recordings` (5 participants x 10 trials per seed), whose
grasp heights are drawn uniformly over where the hand fits on the object's side.
"""

from __future__ import annotations

import sys
import time

import numpy as np


def main(n_seeds: int = 20) -> None:
    from graspviz import robots
    from graspviz.experiments.figure3 import figure3_finding
    from graspviz.human import paper_object
    from graspviz.hypotheses import generate

    hand = robots.load_robot("alex_psyonic").hand
    hyps = {k: (paper_object(k), generate(paper_object(k), hand).hypotheses)
            for k in ("cylinder", "box")}
    t = time.perf_counter()
    f = figure3_finding(hyps, seeds=range(n_seeds))
    print(f"seeds 0-{n_seeds - 1}: {f.summary()} ({time.perf_counter() - t:.1f} s)")
    for kind in hyps:
        cases = [c for c in f.cases if c.kind == kind]
        above = [c for c in cases if c.human_height > 0.0]
        below = [c for c in cases if c.human_height <= 0.0]
        best = np.array([c.best_heights.mean() for c in cases])
        human = np.array([c.human_height for c in cases])
        print(f"{kind:8s}: {sum(c.between for c in cases)} of {len(cases)} cases; "
              f"{sum(c.between for c in above)} of the {len(above)} whose participant held it "
              f"above the centre of mass, {sum(c.between for c in below)} of the {len(below)} "
              f"below; correlation of the best five's mean height with the participant's "
              f"{np.corrcoef(human, best)[0, 1]:.3f}; best-five heights (fraction of centre "
              f"of mass -> top) from {best.min():+.2f} to {best.max():+.2f}")
    per_seed = [sum(c.between for c in f.cases if c.seed == s) for s in range(n_seeds)]
    print("cases of 10 per seed:", per_seed)


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 20)

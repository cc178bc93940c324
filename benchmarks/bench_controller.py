"""Engine-side cost of one slider move: ``controller.set(...)`` + ``controller.scene()``.

Target (issue 3): under 5 ms for a pose change. Prints median and p90 in milliseconds and
the ratio to the target. Run: ``python benchmarks/bench_controller.py``.
"""

from __future__ import annotations

import statistics
import time

import numpy as np

from graspviz.controller import Controller

TARGET_MS = 5.0


def _time(fn, n: int = 300) -> list[float]:
    out = []
    for i in range(n):
        t = time.perf_counter()
        fn(i)
        out.append(1000 * (time.perf_counter() - t))
    return out


def main() -> None:
    for hand, robot in (("humanlike", None), ("allegro", None), ("allegro", "panda+allegro")):
        ctrl = Controller(stages=[], hand=hand, robot=robot)
        ctrl.scene()  # warm caches (object mesh, models)
        xs = np.linspace(-0.1, 0.1, 300)
        pose = _time(lambda i, c=ctrl, xs=xs: (c.set(object_x=float(xs[i])), c.scene()))
        joint = ctrl.hand.joint_names[1]
        qs = np.linspace(ctrl.hand.lower[1], ctrl.hand.upper[1], 300)
        joints = _time(lambda i, c=ctrl, j=joint, qs=qs: (c.set_joint(j, float(qs[i])),
                                                          c.scene()))
        for what, ms in (("object pose", pose), (f"joint {joint}", joints)):
            med = statistics.median(ms)
            p90 = sorted(ms)[int(0.9 * len(ms))]
            print(f"{robot or hand:14s} {what:18s} set+scene: median {med:.3f} ms, "
                  f"p90 {p90:.3f} ms, target {TARGET_MS} ms, ratio {med / TARGET_MS:.2f}")


if __name__ == "__main__":
    main()

"""Benchmark of the memory limits of issue 23 (items 8 and 9), printed.

Run ``python benchmarks/bench_limits.py`` (``--quick`` for the small sizes only). Each
measurement runs in a fresh Python process, so its peak resident memory (``ru_maxrss``)
is its own; the process's baseline (imports and inputs, before the call) is printed
beside it, with the CPU time of the call.

1. **The assignment** (``graspviz.warping.assign``) of the source mug onto a wider mug,
   N + N surflets, dense and sparse, N = 1000, 3000, 5000, 10,000 (``MAX_POINTS``).
2. **A mesh's signed distance**: 2048 points on a sphere mesh of about 6,000 faces, and
   the medial spheres of the paper's box mesh.
"""

from __future__ import annotations

import argparse
import subprocess
import sys

ASSIGN = """
import resource, time
from graspviz import objects as O
from graspviz.warping import assign
src = O.Mug().sample_surface(__N__, seed=0)
tgt = O.Mug(radius=0.045).sample_surface(__N__, seed=1)
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
t = time.process_time()
a = assign(src, tgt, method="__METHOD__")
cpu = time.process_time() - t
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
print(f"{__N__:6d} {'__METHOD__':>6s} {peak:9.0f} {base:9.0f} {cpu:8.1f} {a.rounds:6d} "
      f"{a.cost:10.4f}")
"""

MESH = """
import resource, time
import numpy as np
from graspviz import objects as O
from graspviz.human import paper_object
from graspviz.medial import TriangleMesh, medial_spheres
v, f = O.Sphere().mesh(80)
mesh = TriangleMesh(v, f)
pts = np.random.default_rng(2).uniform(-0.05, 0.05, (2048, 3))
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
t = time.process_time()
mesh.signed_distance(pts)
cpu = time.process_time() - t
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
print(f"2048 points, {len(mesh.faces)} faces: peak {peak:.0f} MB (baseline {base:.0f} MB), "
      f"{cpu:.2f} s CPU")
box = TriangleMesh(*paper_object("box").mesh())
t = time.process_time()
s = medial_spheres(box, 0.004)
print(f"medial spheres of the paper's box mesh ({len(box.faces)} faces): {len(s)} spheres, "
      f"{time.process_time() - t:.1f} s CPU")
"""


def run(code: str) -> str:
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    return out.stdout.strip()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="N = 1000 and 3000 only")
    args = parser.parse_args()
    sizes = (1000, 3000) if args.quick else (1000, 3000, 5000, 10_000)
    print("1. assignment: peak RSS and baseline (MB), CPU s of the call")
    print(f"{'N':>6s} {'method':>6s} {'peak MB':>9s} {'base MB':>9s} {'CPU s':>8s} "
          f"{'rounds':>6s} {'cost m':>10s}")
    for n in sizes:
        for method in ("dense", "sparse"):
            print(run(ASSIGN.replace("__N__", str(n)).replace("__METHOD__", method)), flush=True)
    print("2. mesh signed distance")
    print(run(MESH))


if __name__ == "__main__":
    main()

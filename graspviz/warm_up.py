"""``python -m graspviz.warm_up``: compile graspviz's numba loops now, once per checkout.

numba compiles each kernel (:func:`graspviz._jit.njit`) on first use and caches the machine
code beside its source, one cache file per kernel and signature; later processes load it.
``scripts/setup`` and Binder's ``postBuild`` run this, so that no lesson waits for the
compiler: the force-closure simplex, the epsilon walks and their proofs
(:mod:`graspviz.quality`, 3-D and planar grasps) and Eq. 1's finger sums
(:mod:`graspviz.preshape`).

The kernels fall into :data:`PARTS`, two disjoint halves of about equal compile time,
each compiled by its own process (``--jobs 2``, the default), since numba compiles in one
thread: the polar walks and the closure test, and the proofs with Eq. 1's sums. Each part
calls the same public functions a lesson calls, so the cached signatures are the ones
lessons use. ``benchmarks/bench_warm_up.py`` times it.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import time
from collections.abc import Callable, Sequence

import numpy as np

__all__ = ["PARTS", "compiled_kernels", "warm_up", "warm_up_parallel"]


def _rings() -> list[tuple[np.ndarray, np.ndarray]]:
    """Three contacts 120 degrees apart on a unit circle (points and normals), in 3-D and
    in the plane: grasps small enough to run at once, typed as every grasp is."""
    a = 2.0 * np.pi * np.arange(3) / 3
    ring = np.stack([np.cos(a), np.sin(a), np.zeros(3)], axis=1)
    return [(ring, ring), (ring[:, :2], ring[:, :2])]


def _walks_and_closure() -> None:
    """The closure test's phase one and the polar walks (:mod:`graspviz.quality`)."""
    from graspviz.quality import contact_wrenches
    from graspviz.quality.polar import polar_walks
    from graspviz.quality.positive_span import origin_inside_hull

    for points, normals in _rings():
        W = contact_wrenches(points, normals, 0.5)[None]
        closed = origin_inside_hull(W)
        polar_walks(W, closed)


def _proofs_and_finger_sums() -> None:
    """The proofs of the walks' bounds (:func:`graspviz.quality.certificate.certify`,
    compiled on one grasp whose bound is 0, so that none is attempted) and Eq. 1's finger
    sums (:func:`graspviz.preshape.optimize_power_grasp`)."""
    from graspviz import preshape
    from graspviz.quality import contact_wrenches
    from graspviz.quality.certificate import certify
    from graspviz.quality.polar import walk_setup

    for points, normals in _rings():
        W = contact_wrenches(points, normals, 0.5)[None]
        Wn = walk_setup(W, np.ones(1, dtype=bool), 1, 1, 0.0, 0)[0]
        d = Wn.shape[2]
        certify(Wn, np.zeros(1, dtype=np.int64), np.zeros((1, d), dtype=np.int64),
                np.zeros(1))
    preshape.optimize_power_grasp(0.0255, preshape.HandParams.table1())


#: The two halves of the kernels, by name: each a function compiling (or loading) its own.
PARTS: dict[str, Callable[[], None]] = {
    "walks": _walks_and_closure,
    "proofs": _proofs_and_finger_sums,
}


def warm_up(parts: Sequence[str] | None = None) -> float:
    """Compile (or load) the kernels of ``parts`` (names of :data:`PARTS`, default all) in
    this process; returns the seconds it took."""
    names = list(PARTS) if parts is None else list(parts)
    unknown = [p for p in names if p not in PARTS]
    if unknown:
        from graspviz.errors import InputError

        raise InputError(f"warm-up parts are {list(PARTS)}, got {unknown}", "parts", unknown)
    t0 = time.perf_counter()
    for name in names:
        PARTS[name]()
    return time.perf_counter() - t0


def warm_up_parallel(jobs: int = 2) -> float:
    """Compile every part of :data:`PARTS`, ``jobs`` (1 or 2) processes at a time (each
    ``python -m graspviz.warm_up --part NAME``); returns the seconds it took. Raises
    ``RuntimeError`` with a part's output if its process fails."""
    from graspviz._checks import check_int

    jobs = check_int("jobs", jobs, 1, len(PARTS))
    t0 = time.perf_counter()
    if jobs == 1:
        warm_up()
        return time.perf_counter() - t0
    procs = {name: subprocess.Popen([sys.executable, "-m", "graspviz.warm_up", "--part", name],
                                    stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
             for name in PARTS}
    failed = []
    for name, proc in procs.items():
        out, _ = proc.communicate()
        if proc.returncode != 0:
            failed.append(f"part {name!r} exited with {proc.returncode}:\n{out}")
    if failed:
        raise RuntimeError("graspviz warm-up failed: " + "\n".join(failed))
    return time.perf_counter() - t0


def compiled_kernels() -> dict[str, tuple[int, int, int]]:
    """Every cached kernel (``njit(cache=True)``) of the graspviz modules imported so far:
    ``{"module.name": (signatures ready in this process, loaded from numba's cache,
    compiled)}``."""
    from numba.core.registry import CPUDispatcher

    out = {}
    for module_name, module in list(sys.modules.items()):
        if not module_name.startswith("graspviz") or module is None:
            continue
        for name, value in vars(module).items():
            if not (isinstance(value, CPUDispatcher) and value.__module__ == module_name):
                continue
            stats = value.stats
            if stats.cache_path is not None:
                out[f"{module_name}.{name}"] = (len(value.signatures),
                                                sum(stats.cache_hits.values()),
                                                sum(stats.cache_misses.values()))
    return out


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m graspviz.warm_up",
                                     description="compile graspviz's numba kernels")
    parser.add_argument("--part", choices=list(PARTS),
                        help="compile only this part, in this process")
    parser.add_argument("--jobs", type=int, default=2, choices=(1, 2),
                        help="processes compiling the parts at once (default 2)")
    parser.add_argument("--list", action="store_true",
                        help="then print each cached kernel of this process: its signatures, how "
                        "many were loaded from the cache and how many compiled")
    args = parser.parse_args(argv)
    if args.part:
        seconds = warm_up([args.part])
        what = f"part {args.part!r}"
    else:
        seconds = warm_up_parallel(args.jobs)
        what = f"compiled loops ({args.jobs} process{'es' if args.jobs > 1 else ''})"
    if args.list:
        for name, (n, hits, misses) in sorted(compiled_kernels().items()):
            print(f"{name}: {n} signatures, {hits} loaded, {misses} compiled")
    print(f"graspviz: {what} ready in {seconds:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())

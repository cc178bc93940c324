"""``python -m graspviz.warm_up``: its two parts compile disjoint kernels, in two processes at
once, and together every kernel the public entry points run; afterwards a fresh process
loads every one of them from numba's cache and compiles nothing."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from graspviz import warm_up
from graspviz.errors import InputError

# what a lesson runs: epsilon (and so force closure) of 3-D and planar grasps, and Eq. 1
PUBLIC_CALLS = """
import numpy as np
from graspviz import preshape, warm_up
from graspviz.quality import epsilon, force_closure
rng = np.random.default_rng(0)
p = rng.normal(size=(4, 5, 3)); p /= np.linalg.norm(p, axis=-1, keepdims=True)
epsilon(p, -p, 0.5); force_closure(p[0], -p[0], 0.5); epsilon(p[..., :2], -p[..., :2], 0.5)
preshape.optimize_power_grasp(0.03, preshape.HandParams.table1())
for name, (n, hits, misses) in sorted(warm_up.compiled_kernels().items()):
    print(f"{name}: {n} signatures, {hits} loaded, {misses} compiled")
"""


def _kernels(out: str) -> dict[str, tuple[int, int, int]]:
    """``{kernel: (signatures, loaded, compiled)}`` from ``--list``'s lines."""
    table = {}
    for line in out.splitlines():
        if ": " in line and line.endswith(" compiled"):
            name, rest = line.split(": ", 1)
            n, hits, misses = (int(w) for w in rest.replace(",", "").split()[::2])
            table[name] = (n, hits, misses)
    return table


def _run(args: list[str]) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=os.environ.copy())


def test_the_parts_compile_disjoint_kernels_that_cover_the_public_calls_then_load():
    # twice: the first run may compile (an empty cache: a kernel's callees then get
    # signatures too, in each part that calls them); the second loads, and lists the
    # entry kernels of each part alone, whatever the cache held before the test
    for _ in range(2):
        procs = {part: _run(["-m", "graspviz.warm_up", "--part", part, "--list"])
                 for part in warm_up.PARTS}
        ready = {}
        for part, proc in procs.items():
            out, err = proc.communicate(timeout=600)
            assert proc.returncode == 0, err
            assert f"part {part!r} ready in" in out
            ready[part] = {k for k, (n, _, _) in _kernels(out).items() if n > 0}
            assert ready[part], (part, out)
    walks, proofs = ready["walks"], ready["proofs"]
    assert not walks & proofs                    # each entry kernel in one part
    public = _run(["-c", PUBLIC_CALLS])
    out, err = public.communicate(timeout=600)
    assert public.returncode == 0, err
    used = _kernels(out)
    # the parts compile what the public calls run, no more and no less (numba loads a
    # cached kernel with its callees inside, so only the entry kernels have signatures)
    assert {k for k, (n, _, _) in used.items() if n > 0} == walks | proofs
    # after the warm-up the public calls load every kernel from the cache
    assert all(misses == 0 and hits == n for n, hits, misses in used.values()), used


def test_a_part_that_does_not_exist_is_named():
    with pytest.raises(InputError, match="warm-up parts are .*'nope'"):
        warm_up.warm_up(["nope"])
    with pytest.raises(InputError, match="jobs"):
        warm_up.warm_up_parallel(3)

"""Time of ``python -m graspviz.warm_up`` in a fresh process: compiling (or loading from
numba's cache) every compiled kernel of graspviz.

Run: ``python benchmarks/bench_warm_up.py``. The first run after a change of a kernel's
source compiles; the next loads the cached machine code. Both are printed when the cache
is cold; otherwise the two runs both load.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time


def _fresh_run() -> float:
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "graspviz.warm_up"], check=True,
                   capture_output=True, text=True, env=os.environ.copy())
    return time.perf_counter() - t0


def main() -> None:
    first = _fresh_run()
    second = _fresh_run()
    print(f"python -m graspviz.warm_up, fresh process, interpreter start included: first run "
          f"{first:.1f} s (compiles whatever numba's cache lacks), second run {second:.1f} s "
          f"(loads the cache)")
    print(f"load average (1, 5, 15 min): {', '.join(f'{x:.1f}' for x in os.getloadavg())} on "
          f"{os.cpu_count()} cores")


if __name__ == "__main__":
    main()

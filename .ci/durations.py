"""Sum the per-test durations of pytest JUnit XML files by test directory and by kind.

``python .ci/durations.py parallel.xml serial.xml`` prints seconds per ``tests/<dir>``
(a top-level test module counts as its own row) and the split unit / notebooks / browser.
Durations are per test (a worker's wall time), so with two workers they add up to about
twice a pass's wall time.
"""

from __future__ import annotations

import sys
import xml.etree.ElementTree as ET
from collections import defaultdict


def row(classname: str) -> str:
    parts = classname.split(".")
    if len(parts) >= 3 and not parts[1].startswith("test_"):
        return f"tests/{parts[1]}"
    return "/".join(parts[:2]) + ".py"


def kind(classname: str, name: str) -> str:
    if classname.startswith("tests.browser."):
        return "browser"
    if classname == "tests.test_notebooks" and name.startswith("test_notebook_runs"):
        return "notebooks"
    return "unit"


def main(paths: list[str]) -> None:
    by_dir: dict[str, float] = defaultdict(float)
    by_kind: dict[str, float] = defaultdict(float)
    count: dict[str, int] = defaultdict(int)
    for path in paths:
        for case in ET.parse(path).iter("testcase"):
            cls, name = case.get("classname", ""), case.get("name", "")
            t = float(case.get("time", 0))
            by_dir[row(cls)] += t
            by_kind[kind(cls, name)] += t
            count[row(cls)] += 1
    for d, t in sorted(by_dir.items(), key=lambda x: -x[1]):
        print(f"durations: {d:40s} {count[d]:5d} tests {t:8.1f} s")
    print("durations by kind: " + ", ".join(f"{k} {t:.1f} s" for k, t in sorted(by_kind.items()))
          + f"; total {sum(by_kind.values()):.1f} s")


if __name__ == "__main__":
    main(sys.argv[1:])

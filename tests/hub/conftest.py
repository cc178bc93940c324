"""tests/hub: the hub's helpers (``hubharness``) and the browser tests' (``harness``,
``student``) importable by name."""

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
for folder in (HERE, HERE.parent / "browser"):
    if str(folder) not in sys.path:
        sys.path.insert(0, str(folder))

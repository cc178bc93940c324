"""``scipy.signal`` (and ``scipy.stats``, which it imports) is imported only when a recording
is filtered: every lesson kernel and test process imports the stages, the controller and
the viewer, and none of them filters."""

from __future__ import annotations

import ast
import subprocess
import sys

import numpy as np

from graspviz.human import lowpass

HEAVY = ("scipy.signal", "scipy.stats")


def _imported_after(code: str) -> list[str]:
    out = subprocess.run(
        [sys.executable, "-c", f"import sys\n{code}\n"
         f"print([m for m in {HEAVY!r} if m in sys.modules])"],
        capture_output=True, text=True, check=True)
    return ast.literal_eval(out.stdout.strip().splitlines()[-1])


def test_what_a_lesson_kernel_imports_does_not_load_scipy_signal():
    code = ("import graspviz, graspviz.controller, graspviz.stages, graspviz.viz, "
            "graspviz.viz.lessons, graspviz.plots, graspviz.human")
    assert _imported_after(code) == []


def test_filtering_loads_it_and_filters_as_before():
    code = ("import numpy as np; from graspviz.human import lowpass; "
            "lowpass(np.zeros((40, 3)), 240.0)")
    assert _imported_after(code) == list(HEAVY)
    # a constant signal passes any low-pass filter unchanged, both ways
    x = np.full((40, 2), 0.25)
    for zero_phase in (True, False):
        assert np.allclose(lowpass(x, 240.0, zero_phase=zero_phase), x)

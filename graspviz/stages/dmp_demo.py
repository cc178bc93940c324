"""Stage "dmp_demo": one 1-D DMP (seed 001 Sec. II-C) fitted on a minimum-jerk demonstration.

Lesson 05's explorer. The demonstration is :func:`minimum_jerk_demo` (``DEMO_SAMPLES``
samples over 1 s from 0 to 1: ``y = 10 s^3 - 15 s^4 + 6 s^5``, ``s = t / T``). A
:class:`graspviz.dmp.DMP` with ``n_basis`` basis functions is fitted on it (kept per
``n_basis`` in the stage cache, ``ctx.cache``, so a new goal only rolls out again), reproduced
(its own start, goal and duration) and rolled out to the ``goal`` from the ``start`` over
``tau`` seconds. The result gives the reproduction's RMS error and the rollout's final
distance to the goal and final speed. It draws nothing in 3-D (lesson 05 plots it,
:mod:`graspviz.plots.dmp`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..dmp import DMP
from ..inputs import InputSpec
from ..pipeline import Stage, StageContext

__all__ = ["DEMO_SAMPLES", "DMPDemoResult", "DMPDemoStage", "minimum_jerk_demo"]

#: Samples of the demonstration.
DEMO_SAMPLES = 101


def minimum_jerk_demo(n: int = DEMO_SAMPLES, duration: float = 1.0, y0: float = 0.0,
                      goal: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """The lesson's demonstration: ``t (n,)`` s and ``y (n, 1)``, minimum jerk."""
    t = np.linspace(0.0, duration, n)
    s = t / duration
    return t, (y0 + (goal - y0) * (10 * s**3 - 15 * s**4 + 6 * s**5))[:, None]


@dataclass
class DMPDemoResult:
    """The fitted DMP, the demonstration ``t (n,)``, ``y (n, 1)``, its reproduction and the
    rollout; ``rms`` (the reproduction's RMS error), ``final_error`` ``|y(T) - g|`` and
    ``final_speed`` ``|y'(T)|``; the ``goal``, ``start`` and ``tau`` (s) rolled out to."""

    dmp: DMP
    t: np.ndarray
    y: np.ndarray
    reproduction: Any
    trajectory: Any
    goal: float
    start: float
    tau: float

    @property
    def rms(self) -> float:
        return float(np.sqrt(np.mean((self.reproduction.y - self.y) ** 2)))

    @property
    def final_error(self) -> float:
        return abs(float(self.trajectory.y[-1, 0]) - self.goal)

    @property
    def final_speed(self) -> float:
        return abs(float(self.trajectory.yd[-1, 0]))


class DMPDemoStage(Stage[DMPDemoResult]):
    """One DMP on the minimum-jerk demonstration (module docstring)."""

    name = "dmp_demo"
    title = "One DMP (seed 001 C)"
    option_specs = (
        InputSpec("goal", 1.0, -1.0, 2.0, doc="goal g"),
        InputSpec("start", 0.0, -1.0, 2.0, doc="start y0"),
        InputSpec("tau", 1.0, 0.25, 3.0, unit="s", doc="duration"),
        InputSpec("n_basis", 30, 1, 60, integer=True, doc="basis functions"),
    )

    def run(self, ctx: StageContext) -> DMPDemoResult:
        options = ctx.options
        t, y = minimum_jerk_demo()
        n = int(options["n_basis"])
        fitted = ctx.cache.setdefault("fitted", {})
        if n not in fitted:
            fitted[n] = DMP(1, n_basis=n).fit(t, y)
        dmp = fitted[n]
        g, y0, tau = float(options["goal"]), float(options["start"]), float(options["tau"])
        return DMPDemoResult(dmp, t, y, dmp.rollout(),
                             dmp.rollout(y0=[y0], goal=[g], tau=tau), g, y0, tau)

"""Running the stages: ``step()``, ``run_stage(name)`` and ``run()``.

:class:`StageRunner` runs a stage on the :class:`~graspviz.pipeline.StageContext` that
serves only what it declares (after the upstream stages it needs), checks the result's
type, records it and how long it took (seconds, in ``Controller.timings``), and applies
what the result does to the state: the hand shows the result's posture, and the inputs
the stage follows are derived from it (:meth:`graspviz.pipeline.Stage.follow`).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import numpy as np

from ..errors import StageError


class StageRunner:
    """How a :class:`~graspviz.controller.Controller` runs its stages (a mixin of it)."""

    results: dict[str, Any]
    timings: dict[str, float]
    _requests: dict[str, set[str]]
    _hand_q: np.ndarray | None
    progress: Callable[[str, float, str], None] | None

    def step(self) -> Any:
        """Run the next stage and return its result (``StageError`` when all have run)."""
        name = self.next_stage
        if name is None:
            raise StageError(f"all stages have run ({self.stages}); change an input or reset()")
        return self.run_stage(name)

    def run_stage(self, name: str) -> Any:
        """Run stage ``name`` (and, first, any earlier stage it needs that has not run)."""
        stage = self.stage(name)
        if not self._applies(stage):
            raise StageError(f"stage {name!r} does not apply to the current inputs "
                             f"(pipeline: {self.stages})", stage=name)
        for needed in stage.upstream:
            if needed not in self.results and self._applies(self.stage(needed)):
                self.run_stage(needed)

        def report(fraction: float, message: str = "") -> None:
            if self.progress is not None:
                self.progress(name, float(min(max(fraction, 0.0), 1.0)), message)

        report(0.0, f"{stage.title}...")
        ctx = self._context(stage, "run", options=self.options_for(name), progress=report)
        start = time.perf_counter()
        result = (stage.run(ctx, ctx.options, ctx.progress) if stage.legacy_run
                  else stage.run(ctx))
        elapsed = time.perf_counter() - start
        if stage.result_type is not None and not isinstance(result, stage.result_type):
            raise StageError(f"stage {name!r} returned a {type(result).__name__}; it declares "
                             f"results of type {stage.result_type.__name__}", stage=name)
        self.timings[name] = elapsed
        self.results[name] = result
        placed = stage.hand_state(self._context(stage, "hand_state"), result)
        if placed is not None and self.robot_model is None:
            self._hand_q = np.asarray(placed[0], dtype=float).copy()  # show the result
        if stage.follows:  # a request kept while it had no result, or none
            requested = self._requests.pop(name, set())
            derived = stage.follow(self._context(stage, "follow"), result,
                                   {n: getattr(self, n) for n in sorted(requested)})
            self._apply_derived(derived)
            self._invalidate(set(derived), set(), spare=self._needs(stage))
        report(1.0, f"{stage.title}: done in {self.timings[name]:.2f} s")
        return result

    def run(self) -> dict[str, Any]:
        """Run every remaining stage; return all results by stage name."""
        while self.next_stage is not None:
            self.step()
        return dict(self.results)


__all__ = ["StageRunner"]

"""Which stages apply, which results are current, and which are stale.

:class:`ResultTracker` reads only the stages' declarations (``inputs``, ``events``, the
upstream stages ``after``, ``applies``, ``hand_state``): a change of input drops the
results of the stages that declare it and of those after them, and nothing else
(:meth:`~ResultTracker._invalidate`); a result that is current but placed the hand in a
posture it has left since is *stale* (:meth:`~ResultTracker.stale`), which the view hides.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import InputError

if TYPE_CHECKING:  # pragma: no cover
    from ..pipeline import Stage


class ResultTracker:
    """The pipeline and its current results of a :class:`~graspviz.controller.Controller`
    (a mixin of it)."""

    _all_stages: list[Stage]
    _inputs: dict[str, Any]
    #: The current results by stage name.
    results: dict[str, Any]
    #: Seconds each current result took to compute, by stage name.
    timings: dict[str, float]

    @property
    def stages(self) -> list[str]:
        """Ordered names of the stages that apply to the current inputs."""
        return [s.name for s in self._pipeline()]

    def _pipeline(self) -> list[Stage]:
        """The stages that apply to the current inputs, in pipeline order."""
        return [s for s in self._all_stages if self._applies(s)]

    def _applies(self, stage: Stage) -> bool:
        return bool(stage.applies(self._context(stage, "applies")))

    def waiting(self) -> dict[str, str]:
        """The stages that do not apply to the current inputs, each with what it needs
        (:attr:`graspviz.pipeline.Stage.needs`), in pipeline order."""
        return {s.name: s.needs for s in self._all_stages if not self._applies(s)}

    def stage(self, name: str) -> Stage:
        """The stage object called ``name``."""
        for s in self._all_stages:
            if s.name == name:
                return s
        raise InputError(f"unknown stage {name!r}; stages are "
                         f"{[s.name for s in self._all_stages]}", "stage", name)

    @property
    def next_stage(self) -> str | None:
        """The stage ``step()`` would run, or ``None`` when all have run."""
        for s in self._pipeline():
            if s.name not in self.results:
                return s.name
        return None

    @property
    def done(self) -> list[str]:
        """Stages whose results are current."""
        return [s for s in self.stages if s in self.results]

    def stale(self) -> list[str]:
        """Stages whose result is current but put the hand in a posture it has left since
        (:meth:`graspviz.pipeline.Stage.hand_state`): the view hides what they draw
        (``scene(include_stale=False)``)."""
        out = []
        for name in self.done:
            stage = self.stage(name)
            state = stage.hand_state(self._context(stage, "hand_state"), self.results[name])
            if state is not None and not np.allclose(np.asarray(state[0], dtype=float),
                                                     self.hand_q, atol=1e-9):
                out.append(name)
        return out

    def invalidate(self, *names: str) -> list[str]:
        """Drop the results of stages reading any of ``names`` (inputs, or events a stage
        declares, such as the grasp space's ``"library"``); return their names."""
        return self._invalidate(set(names), set())

    def _invalidate(self, changed_inputs: set[str], changed_options: set[str],
                    spare: frozenset[str] = frozenset()) -> list[str]:
        """Drop the results that depend, by their stages' declarations (``inputs``,
        ``events``, ``after``), on ``changed_inputs`` or on their own ``changed_options``;
        the stages in ``spare`` keep theirs."""
        dropped: set[str] = set()
        for s in self._all_stages:  # in pipeline order, so "after" chains propagate
            hit = ({*s.inputs, *s.events} & changed_inputs or s.name in changed_options
                   or set(s.upstream) & dropped)
            if hit and s.name not in spare:
                dropped.add(s.name)
        invalidated = [n for n in self.results if n in dropped]
        for name in invalidated:
            del self.results[name]
            self.timings.pop(name, None)
        return invalidated

    def _needs(self, stage: Stage) -> frozenset[str]:
        """``stage`` and every stage its result depends on through ``after``."""
        out, todo = {stage.name}, list(stage.upstream)
        while todo:
            name = todo.pop()
            if name not in out:
                out.add(name)
                todo.extend(self.stage(name).upstream)
        return frozenset(out)

    def options_for(self, stage_name: str) -> dict[str, Any]:
        """The options a stage runs with (its defaults updated by ``options``)."""
        stage = self.stage(stage_name)
        return {**stage.options, **self._inputs["options"].get(stage_name, {})}

    def reset(self) -> None:
        """Forget every stage result (inputs stay)."""
        self.results.clear()
        self.timings.clear()


__all__ = ["ResultTracker"]

"""Stage "planar_preshape": seed 000's planar power-grasp preshape (lesson 02's explorer).

Runs :func:`graspviz.preshape.optimize_power_grasp` (Eq. 1, both basins, the lower minimum)
on the paper's planar hand model (Table 1, :meth:`graspviz.preshape.HandParams.table1`)
for the controller's cylinder: its radius is ``object_size["radius"]`` (m). Options:
the index finger's ``inclination`` (rad), the ``palm_thickness`` (m) and ``printed``
(Table 1's printed ``t3 = 25 mm`` instead of graspviz's reading).

A radius the hand cannot wrap raises :class:`graspviz.errors.CannotWrapError` naming the
largest radius it wraps. The largest wrappable radius is a bisection per hand, so the
stage keeps, per (printed, palm thickness), that radius and the largest radius already
seen to wrap (the stage cache, ``ctx.cache``): a radius at most the latter wraps without a
new check, since a smaller cylinder of the same hand wraps too (the bisection's own
assumption). The result is the :class:`graspviz.preshape.PreshapeResult`; the stage
draws nothing in 3-D (lesson 02 draws it as SVG, :mod:`graspviz.viz.preshape_view`).
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

from ..inputs import InputSpec
from ..pipeline import Stage, StageContext
from ..preshape import (
    FINGER_NAMES,
    HandParams,
    PreshapeResult,
    can_wrap,
    largest_wrappable_radius,
    optimize_power_grasp,
)

__all__ = ["FINGER_NAMES", "RADIUS_RANGE", "PlanarPreshapeStage"]

#: The radius range lesson 02 offers, metres (the engine checks what the hand wraps).
RADIUS_RANGE = (0.010, 0.060)


class PlanarPreshapeStage(Stage[PreshapeResult]):
    """The planar model's optimum for the controller's cylinder (module docstring)."""

    name = "planar_preshape"
    title = "Planar power-grasp preshape (seed 000)"
    inputs = ("object", "object_size")
    option_specs = (
        InputSpec("inclination", 0.0, -math.pi / 6, math.pi / 6, unit="rad",
                  doc="inclination of the index finger's plane"),
        InputSpec("palm_thickness", 0.025, 0.010, 0.040, unit="m",
                  doc="palm thickness t3"),
        InputSpec("printed", False, choices=(False, True),
                  doc="Table 1's printed t3 = 25 mm instead of graspviz's reading"),
    )

    def applies(self, ctx: StageContext) -> bool:
        return ctx.inputs["object"] == "cylinder"

    def params(self, options: dict[str, Any]) -> HandParams:
        """The hand of ``options``: Table 1 with the option's palm thickness (m)."""
        return replace(HandParams.table1(printed=bool(options["printed"])),
                       palm_thickness=float(options["palm_thickness"]))

    def run(self, ctx: StageContext) -> PreshapeResult:
        options = ctx.options
        radius = float(ctx.object.radius)
        params = self.params(options)
        cache = ctx.cache
        key = (bool(options["printed"]), float(options["palm_thickness"]))
        largest, wraps = cache.setdefault("largest", {}), cache.setdefault("wraps", {})
        if key in largest:
            check = radius > largest[key]
        elif radius <= wraps.get(key, 0.0):
            check = False
        else:
            check = not can_wrap(radius, params)
            if check:
                largest[key] = largest_wrappable_radius(params)
            else:
                wraps[key] = radius
        return optimize_power_grasp(radius, params, inclination=float(options["inclination"]),
                                    check_wrap=check)

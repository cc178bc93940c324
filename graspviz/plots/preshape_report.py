"""Lesson 02's printed tables (seed 000): the minima of Eq. 1, the two readings by radius,
each finger's share of Eq. 1, the Figure 3 and 4 cases, the 3-D hand against the planar
model.

Each function returns text (lines joined by ``\\n``) that a lesson cell prints, so that the
numbers a lesson shows come from the package and a test can read them. Lengths are
metres in and millimetres out (``x`` and the shares), angles radians in and degrees out.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from graspviz import preshape
from graspviz.preshape import OptimumFields, PreshapeResult

#: Table 1's cylinder radius (m), the lesson's default.
RADIUS = 0.0255


def _which(k: int) -> str:
    return "lower" if k == 0 else "other"


def minima(result: OptimumFields) -> str:
    """One line per minimum the search found (lowest first): ``x`` (mm), ``alpha`` (deg) and
    Eq. 1 there; flags a minimum on a bound or kink and names each finger that does not
    wrap. A planar :class:`~graspviz.preshape.PreshapeResult` gives Eq. 1 in metres and the
    grasp in words on a second line; a 3-D result gives Eq. 1 in millimetres."""
    planar = isinstance(result, PreshapeResult)
    lines = []
    for k, m in enumerate(result.minima or (result,)):
        names = preshape.FINGER_NAMES if planar else m.wrap.finger_names
        loose = [f for f, ok in zip(names, m.wrapped, strict=False) if not ok]
        if planar:
            lines.append(f"{_which(k)} minimum: x = {1000 * m.x:6.2f} mm, "
                         f"alpha = {math.degrees(m.alpha):6.2f} deg, f = {m.objective:.6f} m"
                         f"{'  ON A BOUND/KINK' if m.on_bound else ''}"
                         f"{'  not wrapped: ' + ', '.join(loose) if loose else ''}\n"
                         f"    {m.grasp}")
        else:
            lines.append(f"3-D {_which(k)} minimum: x = {1000 * m.x:.2f} mm, "
                         f"alpha = {math.degrees(m.alpha):.2f} deg, "
                         f"objective = {1000 * m.objective:.1f} mm"
                         f"{'  ON A BOUND/KINK' if m.on_bound else ''}"
                         f"{'; not wrapped: ' + ', '.join(loose) if loose else ''}")
    return "\n".join(lines)


def human_diagonal(result: OptimumFields) -> str:
    """Where the human diagonal grasp (``alpha < 0``) lies and how far its Eq. 1 is above the
    lower minimum's, in percent; says so if the search found no such minimum."""
    human = result.human_diagonal_minimum
    if human is None:
        return "no minimum with alpha < 0 (no human diagonal grasp found)"
    return (f"human diagonal: x = {1000 * human.x:.2f} mm, "
            f"alpha = {math.degrees(human.alpha):.2f} deg, "
            f"{100 * (human.objective / result.objective - 1):.3f} % above the lower minimum")


def readings_by_radius(radii: Sequence[float] = (0.015, 0.020, RADIUS, 0.035, 0.045),
                       models: Sequence[str] = preshape.MODELS) -> str:
    """The minima of each reading (``model``) at each cylinder radius (m); a radius the
    reading's fingers cannot wrap is said so, with the largest radius they wrap (the
    :class:`CannotWrapError` message, without the exception's name)."""
    lines = []
    for model in models:
        lines.append(f"--- {model} reading")
        for radius in radii:
            lines.append(f"r = {1000 * radius:.1f} mm")
            try:
                lines.append(minima(preshape.optimize_power_grasp(radius, model=model)))
            except preshape.CannotWrapError as exc:
                lines.append(f"    the fingers cannot wrap it: {exc}")
    return "\n".join(lines)


def finger_shares(x: float = 0.020, alphas_deg: Sequence[float] = (0, 15, 33.6, 55),
                  radius: float = RADIUS, models: Sequence[str] = preshape.MODELS) -> str:
    """Each finger's MCP+PIP+DIP distances to the axis (mm) at ``x`` (m) and each ``alpha``
    (deg), per reading, and their sum, Eq. 1 (mm)."""
    lines = []
    for model in models:
        lines.append(f"--- {model} reading, x = {1000 * x:g} mm: each finger's MCP+PIP+DIP "
                     "distances (mm)")
        for deg in alphas_deg:
            share = finger_share(x, math.radians(deg), radius, model)
            lines.append(f"alpha = {deg:5.1f} deg: index {share[0]:.1f}, "
                         f"middle {share[1]:.1f}, ring {share[2]:.1f}, "
                         f"little {share[3]:.1f}; f = {share.sum():.1f}")
    return "\n".join(lines)


def finger_share(x: float, alpha: float, radius: float = RADIUS,
                 model: str = "exact") -> np.ndarray:
    """``(4,)`` mm: per finger (index to little) the sum of its MCP, PIP and DIP distances
    to the axis at ``(x, alpha)`` (m, rad); their sum is Eq. 1 there."""
    w = preshape.wrap_hand(x, alpha, radius, model=model)
    return 1000.0 * w.distances[:, :3].sum(axis=1)


def figure4_cases(radius: float = RADIUS) -> dict[str, PreshapeResult]:
    """The optima of Figure 3 (fingers parallel) and of Figure 4's inclined fingers, both
    signs of the index's inclination at its MCP and the index's inclined CMC-MCP link, at
    ``radius`` (m); title -> result."""
    cases = {"Figure 3: fingers parallel": {},
             "index at its MCP, +20°": {"inclination": -preshape.FIGURE4_INCLINATION},
             "Figure 4: index at its MCP, −20°": {"inclination": preshape.FIGURE4_INCLINATION},
             "Figure 4: index's CMC-MCP link, +20°":
                 {"mcp_inclination": preshape.FIGURE4_MCP_INCLINATION}}
    return {title: preshape.optimize_power_grasp(radius=radius, **kwargs)
            for title, kwargs in cases.items()}


def cases(results: Mapping[str, OptimumFields]) -> str:
    """Each titled result's minima (:func:`minima`), under its title."""
    return "\n".join(f"{title}\n{minima(r)}" for title, r in results.items())


def planar_gap_3d(hand, cylinder, radius: float = RADIUS,
                  xs: np.ndarray | None = None, alphas: np.ndarray | None = None) -> np.ndarray:
    """``(len(xs) * len(alphas),)`` m: at each placement ``(x, alpha)`` (default x 0-40 mm in
    9 steps, alpha -60-60 deg in 13), ``|Eq. 1 of the 3-D hand's four fingers - Eq. 1 of the
    planar model|`` (the thumb left out, as Eq. 1 does)."""
    xs = np.linspace(0.0, 0.04, 9) if xs is None else np.asarray(xs, float)
    alphas = np.radians(np.linspace(-60, 60, 13)) if alphas is None else np.asarray(alphas,
                                                                                    float)
    gaps = []
    for x in xs:
        for alpha in alphas:
            fingers = preshape.wrap_hand_3d(hand, cylinder, x, alpha).distances[1:, :3]
            planar = preshape.wrap_hand(x, alpha, radius).distances[:, :3]
            gaps.append(abs(fingers.sum() - planar.sum()))
    return np.array(gaps)


def planar_against_3d(hand, cylinder, result_3d: OptimumFields,
                      radius: float = RADIUS) -> str:
    """The largest :func:`planar_gap_3d` (nm) and the planar and 3-D optima side by side."""
    gaps = planar_gap_3d(hand, cylinder, radius)
    flat = preshape.optimize_power_grasp(radius)
    return (f"{len(gaps)} placements: largest |Eq. 1 in 3-D - Eq. 1 planar| = "
            f"{1e9 * gaps.max():.1f} nm\n"
            f"planar optimum x = {1000 * flat.x:.2f} mm, alpha = {math.degrees(flat.alpha):.2f} "
            f"deg, {flat.n_evaluations} evaluations; 3-D: x = {1000 * result_3d.x:.2f} mm, "
            f"alpha = {math.degrees(result_3d.alpha):.2f} deg, "
            f"{result_3d.n_evaluations} evaluations")


def thumb_closure(hand, result_3d: OptimumFields) -> str:
    """Per 3-D minimum: whether the cylinder passes through the thumb at rest, and how far
    (deg) each thumb joint closed from the open hand."""
    thumb = [n for n in hand.joint_names if n.startswith("thumb")]
    lines = []
    for k, m in enumerate(result_3d.minima or (result_3d,)):
        w = m.wrap
        closed = ", ".join(
            f"{n} {math.degrees(w.q[hand.q_index(n)] - hand.q_open[hand.q_index(n)]):.1f}"
            for n in thumb)
        lines.append(f"{_which(k)} minimum (alpha = {math.degrees(m.alpha):.1f} deg): "
                     f"cylinder through the thumb at rest: {bool(w.penetrating[0])}; "
                     f"closed from open (deg): {closed}")
    return "\n".join(lines)

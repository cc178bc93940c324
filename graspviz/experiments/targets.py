"""Random target mugs for seed 001's Table I: seeded shapes and poses (graspviz's choice).

Seed 001 "repeatedly changed the position and orientation of the target object"; it says
nothing of the distribution. graspviz draws, per trial, a :class:`graspviz.objects.Mug`
with each size uniform in the span of :func:`graspviz.warping.mug_family` (radius 32-48
mm, height 75-120 mm, handle thickness 10-14 mm, handle radius 24-40 mm within what the
height allows, wall 4-5 mm, round or square handle with equal odds), standing upright on
the table plane ``z = 0`` at a uniform position in front of the robot (``x`` 0.4-0.6 m,
``y`` -0.2-0.2 m) with a uniform yaw: synthetic targets, generator
:func:`random_target_mugs`, seeded.
"""

from __future__ import annotations

import numpy as np

from .._checks import check_int, check_seed
from ..objects import Mug, pose_xyz_yaw

__all__ = ["TARGET_RANGES", "random_target_mug", "random_target_mugs"]

#: Uniform ranges of the targets (metres; yaw radians).
TARGET_RANGES = {"radius": (0.032, 0.048), "height": (0.075, 0.12),
                 "handle_thickness": (0.010, 0.014), "handle_radius": (0.024, 0.04),
                 "wall": (0.004, 0.005), "x": (0.4, 0.6), "y": (-0.2, 0.2),
                 "yaw": (-np.pi, np.pi)}


def random_target_mug(rng: np.random.Generator) -> Mug:
    """One target mug at its pose, drawn from ``rng`` (see the module docstring)."""
    u = {k: rng.uniform(*v) for k, v in TARGET_RANGES.items()}
    shape = "square" if rng.uniform() < 0.5 else "round"
    hr_max = min(TARGET_RANGES["handle_radius"][1], u["height"] / 2 - u["handle_thickness"] / 2)
    hr = TARGET_RANGES["handle_radius"][0] + (hr_max - TARGET_RANGES["handle_radius"][0]) * (
        (u["handle_radius"] - TARGET_RANGES["handle_radius"][0])
        / np.ptp(TARGET_RANGES["handle_radius"]))
    mug = Mug(radius=u["radius"], height=u["height"], handle_radius=hr,
              handle_thickness=u["handle_thickness"], wall=u["wall"], handle_shape=shape)
    lower, _ = mug.bounds()
    return mug.with_pose(pose_xyz_yaw(u["x"], u["y"], -float(lower[2]), u["yaw"]))


def random_target_mugs(n: int, seed: int = 0) -> list[Mug]:
    """``n`` target mugs (1 to 10000) from ``numpy.random.default_rng(seed)``."""
    n = check_int("n", n, 1, 10_000)
    rng = np.random.default_rng(check_seed("seed", seed))
    return [random_target_mug(rng) for _ in range(n)]

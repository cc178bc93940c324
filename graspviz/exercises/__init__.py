"""Exercise checkers for the lessons, one module per lesson; none lives in the engine.

Every checker returns an :class:`ExerciseResult` (``passed``, a one-line ``summary``
with a hint naming the mistake, per-check ``details``); none raises on a wrong answer,
so a lesson runs top to bottom and a student sees a friendly message.

========================  =================================================
module                    lesson
========================  =================================================
:mod:`.meet_the_hands`    01: forward kinematics of the index finger
:mod:`.preshaping`        02: seed 000, the optimal tilt against the radius
:mod:`.synergies`         03: seed 001 A, record your own grasp type
:mod:`.warping`           04: seed 001 B, what the normal constraint does
:mod:`.dmp`               05: seed 001 C, a DMP's forcing target yourself
:mod:`.goal`              06: seed 001 D, one step of Eq. 8 by hand
:mod:`.medial_spheres`    07: seed 002 A, the medial spheres' filter
:mod:`.human_like_selection` 08: seed 002 C, Eq. 3 (d_z) yourself
========================  =================================================

The engine never imports this package.
"""

from .dmp import FORCING_EXERCISE, check_forcing_target, check_forcing_value, forcing_exercise_demo
from .goal import EQ8_CASE, check_eq8_damping, check_eq8_step, eq8_case
from .human_like_selection import D_Z_CASES, check_d_z, check_d_z_value
from .medial_spheres import check_medial_filter
from .meet_the_hands import MEET_THE_HANDS_ANGLES, check_meet_the_hands
from .preshaping import PRESHAPE_TREND_RADII, check_preshape_trend, preshape_trend
from .result import ExerciseResult
from .synergies import check_record_exercise
from .warping import check_normal_constraint_exercise

__all__ = ["MEET_THE_HANDS_ANGLES", "PRESHAPE_TREND_RADII", "ExerciseResult",
           "check_meet_the_hands", "check_normal_constraint_exercise", "check_preshape_trend",
           "check_record_exercise", "preshape_trend"]
__all__ += ["D_Z_CASES", "check_d_z", "check_d_z_value", "check_medial_filter"]
__all__ += ["EQ8_CASE", "check_eq8_damping", "check_eq8_step", "eq8_case"]
__all__ += ["FORCING_EXERCISE", "check_forcing_target", "check_forcing_value",
            "forcing_exercise_demo"]

"""Grasp hypotheses (seed 002, Sec. III-A) and their selection and execution (Sec. III-D).

* :mod:`.hand_geometry`: the planner's view of a hand (axes, preshape, grasp centre,
  collision spheres, the closing view).
* :mod:`.approach`: approach directions and hand orientations from local symmetry.
* :mod:`.generate`: :func:`generate` (place, back off, close, test force closure).
* :mod:`.reach`: :func:`solve_ik`, the robot's inverse kinematics (arm and torso joints).
* :mod:`.selection`: :func:`select`, the first reachable hypothesis of a ranking.
* :mod:`.execution`: :func:`plan_execution` (pre-pose, grasp, close, lift).
* :mod:`.figure3`: the paper's Figure 3 as arrays (rays, orientations, wrists, colours).
"""

from .approach import MAX_SPACING, MIN_SPACING, Approach, approaches, thin
from .execution import PHASES, ExecutionPlan, plan_execution
from .figure3 import FIGURE3_COLORS, Figure3, figure3, surface_entry
from .generate import (
    BACKOFFS,
    DEFAULT_MU,
    SHIFTS,
    GraspHypothesis,
    Hypotheses,
    generate,
    place_hand,
)
from .hand_geometry import (
    PALM_LENGTH,
    PRESHAPES,
    THUMB_OPENINGS,
    HandGeometry,
    hand_geometry,
    thumb_clearance,
)
from .reach import IKResult, solve_ik
from .selection import Selection, select

__all__ = ["FIGURE3_COLORS", "Figure3", "figure3", "surface_entry"]
__all__ += ["MAX_SPACING", "MIN_SPACING"]
__all__ += ["BACKOFFS", "DEFAULT_MU", "PALM_LENGTH", "PHASES", "PRESHAPES", "SHIFTS",
           "THUMB_OPENINGS", "Approach", "ExecutionPlan", "GraspHypothesis", "HandGeometry",
           "Hypotheses", "IKResult", "Selection", "approaches", "generate", "hand_geometry",
           "place_hand", "plan_execution", "select", "solve_ik", "thin", "thumb_clearance"]

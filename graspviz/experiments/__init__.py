"""Reproductions of the seed papers' evaluations, one experiment per module.

* :mod:`graspviz.experiments.table1`: seed 001's Table I, the fingertip-to-contact
  distance after grasping per grasp space (:func:`fingertip_error_table`,
  ``graspviz table1``);
* :mod:`graspviz.experiments.targets`: the seeded random target mugs it uses;
* :mod:`graspviz.experiments.variants`: less constrained variants of a grasp space that
  explain where our Table I differs from the paper's.
"""

from .findings import table1_findings
from .table1 import (
    CONTROLS,
    END_POSTURE,
    GOAL_POSTURE,
    LATENT_RANGE_SETTINGS,
    PAPER_SECONDS,
    PAPER_TABLE1,
    TABLE1_TYPES,
    Table1,
    Table1Row,
    after_grasp_fingertips,
    fingertip_error_table,
    shipped_latent_range,
    shipped_table1,
)
from .targets import TARGET_RANGES, random_target_mug, random_target_mugs
from .variants import SPACE_VARIANTS, space_variant

__all__ = ["CONTROLS", "END_POSTURE", "GOAL_POSTURE", "PAPER_SECONDS", "PAPER_TABLE1",
           "TABLE1_TYPES", "TARGET_RANGES",
           "Table1", "Table1Row", "after_grasp_fingertips", "fingertip_error_table",
           "random_target_mug", "random_target_mugs", "SPACE_VARIANTS", "shipped_table1",
           "LATENT_RANGE_SETTINGS", "shipped_latent_range",
           "table1_findings",
           "space_variant"]

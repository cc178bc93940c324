"""Write graspviz/data/table1_unbounded_<version>.json: lesson 06's "latent range or
synergies?" comparison, precomputed.

`fingertip_error_table(n=3, seed=0, variant="unbounded", rollout=False, controls=False)`
for Table I's four grasp spaces: the first three trials of the shipped Table I
(graspviz/data/table1.json, the same seed and targets) with the goal estimated in each grasp
space without its latent range. Every student's page would compute the same figures at
load; lesson 06 reads this file
(graspviz.experiments.shipped_latent_range) and tests/experiments/test_experiments_table1.py
checks its first trial against a fresh computation.
Run after any change to goal estimation, warping, the reference grasps or the
demonstrations: python tools/make_latent_range.py
"""

from graspviz.experiments.table1 import (
    LATENT_RANGE_SETTINGS,
    SHIPPED_LATENT_RANGE,
    fingertip_error_table,
)

table = fingertip_error_table(**LATENT_RANGE_SETTINGS)
SHIPPED_LATENT_RANGE.write_text(table.to_json() + "\n")
print(f"wrote {SHIPPED_LATENT_RANGE}")

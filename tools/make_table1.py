"""Write graspviz/data/table1.json: `graspviz table1 --n 50 --no-rollout` (seed 0) as JSON.

The run takes many minutes (400 goal estimations with collisions, the controls; with the
Panda's reach and grasp, as `graspviz table1` does by default, over an hour), too long for
a lesson; lesson 06 reads this file
(graspviz.experiments.shipped_table1) and tests/experiments/test_experiments_table1.py checks
its first trial and its no-warp control against a fresh run of the same command.
Run after any change to goal estimation, warping, the reference grasps or the demonstrations:
python tools/make_table1.py
"""

import json

from graspviz.cli import table1
from graspviz.experiments.table1 import SHIPPED_TABLE1

data = table1(50, 0, rollout=False)
data.pop("text")
SHIPPED_TABLE1.write_text(json.dumps(data, indent=1) + "\n")
print(f"wrote {SHIPPED_TABLE1}")

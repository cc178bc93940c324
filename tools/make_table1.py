"""Write graspviz/data/table1.json: `graspviz table1 --n 50` (seed 0) as JSON, for lesson 06.

The run takes tens of minutes (200 goal estimations with collisions, 200 reaches of the
Panda arm, the controls), too long for a lesson; lesson 06 reads this file
(graspviz.experiments.shipped_table1) and tests/experiments/test_experiments_table1.py checks
its first trial and its no-warp control against a fresh run of the same command.
Run after any change to goal estimation, warping, the reference grasps or the demonstrations:
python tools/make_table1.py
"""

import json

from graspviz.cli import table1
from graspviz.experiments.table1 import SHIPPED_TABLE1

data = table1(50, 0)
data.pop("text")
SHIPPED_TABLE1.write_text(json.dumps(data, indent=1) + "\n")
print(f"wrote {SHIPPED_TABLE1}")

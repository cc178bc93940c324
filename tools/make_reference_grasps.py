"""Write graspviz/data/reference_grasps_model<MODEL_VERSION>.npz: the seven reference grasps
on the source mug (graspviz.warping.compute_reference_grasps: one synthetic generator
trial per grasp type, projected onto the mug, with the epsilon of every touching point).

Computing them takes seconds in every process that warps or estimates a goal (each lesson
kernel, each test worker); the file is read instead, and
tests/warping/test_warping_reference_shipped.py checks it against a fresh computation.
Run after any change to the generator, the human-like hand, the source mug or epsilon:
python tools/make_reference_grasps.py
"""

from graspviz.warping.reference import (
    compute_reference_grasps,
    save_reference_grasps,
    shipped_path,
)

path = shipped_path()
save_reference_grasps(compute_reference_grasps(), path)
print(f"wrote {path} ({path.stat().st_size} bytes)")

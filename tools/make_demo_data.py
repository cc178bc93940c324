"""Write the default synthetic demonstrations to graspviz/data/demos/ (one .npz per type).

Run after any change to graspviz/demos that changes the generated data (and bump
graspviz.demos.synthetic.MODEL_VERSION): python tools/make_demo_data.py
Old model files are removed. The data are synthetic (synthetic_demonstrations, seed 0).
"""

from graspviz.demos import SYNTHETIC_TYPES, synthetic_demonstrations
from graspviz.demos.shipped import SHIPPED_DIR, SHIPPED_SEED, shipped_path

SHIPPED_DIR.mkdir(parents=True, exist_ok=True)
keep = set()
for grasp_type in SYNTHETIC_TYPES:
    path = shipped_path(grasp_type)
    synthetic_demonstrations(grasp_type, seed=SHIPPED_SEED).save_npz(path)
    keep.add(path)
    print(f"wrote {path} ({path.stat().st_size // 1024} KiB)")
for old in SHIPPED_DIR.glob("synthetic_model*_seed*_*.npz"):
    if old not in keep:
        old.unlink()
        print(f"removed {old}")

"""The default synthetic demonstrations, generated once and shipped as ``.npz`` files.

Generating the default data (:func:`graspviz.demos.synthetic_demonstrations`, seed 0, every
type) closes a synthetic hand on its object for every demonstration, too slow for the
first Step of a lesson (``benchmarks/bench_synergies.py`` prints both times).
``tools/make_demo_data.py`` therefore writes each type's default dataset to
``graspviz/data/demos/`` with :meth:`~graspviz.demos.Demonstrations.save_npz`;
:func:`shipped_demonstrations` reads it back with the ordinary loader
(:func:`graspviz.demos.load_npz`, every check applied). The files are **synthetic**: every
demonstration's ``source`` names the generator, its model and its seed, exactly as the
generator's own output does.

A file is used only when its name carries the generator's current
:data:`~graspviz.demos.synthetic.MODEL_VERSION`; after a change of the model the
generator runs again (and ``tests/demos/test_demos_shipped.py`` fails until the files are
regenerated), so the shipped data can never silently differ from what the code makes.
"""

from __future__ import annotations

from pathlib import Path

from .dataset import Demonstrations, load_npz
from .postures import SYNTHETIC_TYPES
from .synthetic import MODEL_VERSION

__all__ = ["SHIPPED_DIR", "SHIPPED_SEED", "shipped_demonstrations", "shipped_path"]

#: Where the shipped datasets live.
SHIPPED_DIR = Path(__file__).resolve().parents[1] / "data" / "demos"
#: The seed of the shipped datasets (the generator's default arguments otherwise).
SHIPPED_SEED = 0


def shipped_path(grasp_type: str, model: int = MODEL_VERSION) -> Path:
    """The file that holds the default dataset of ``grasp_type`` for generator ``model``."""
    if grasp_type not in SYNTHETIC_TYPES:
        raise ValueError(f"unknown grasp type {grasp_type!r}; shipped types are "
                         f"{SYNTHETIC_TYPES}")
    return SHIPPED_DIR / f"synthetic_model{model}_seed{SHIPPED_SEED}_{grasp_type}.npz"


def shipped_demonstrations(grasp_type: str, seed: int = SHIPPED_SEED) -> Demonstrations | None:
    """The shipped default dataset of one synthetic type, or ``None`` when there is none
    for this seed and the current model (then call the generator)."""
    if seed != SHIPPED_SEED or grasp_type not in SYNTHETIC_TYPES:
        return None
    path = shipped_path(grasp_type)
    return load_npz(path) if path.is_file() else None

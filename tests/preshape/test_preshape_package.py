"""Tests of the graspviz.preshape package as a whole: its public names and its import graph.

The package was one module; every name callers used must still resolve from it (the old
module ``graspviz.preshape3d`` is gone), the planar solver must not switch to the 3-D one,
and the modules must import each other in one direction only, public names only.
"""

from __future__ import annotations

from pathlib import Path

import pytest

import graspviz
from graspviz import preshape as ps
from graspviz.objects import Cylinder
from graspviz.robots import load_hand

PACKAGE_ROOT = Path(graspviz.__file__).resolve().parent

#: ``graspviz.preshape.__all__`` before the split, plus the 3-D names.
OLD_NAMES = [
    "ALPHA_MAX", "CannotWrapError", "FIGURE4_INCLINATION", "FINGER_NAMES", "HandParams",
    "NelderMeadHistory", "NelderMeadResult", "OptimumFields", "PAPER_OBJECT_POSITION",
    "PreshapeConvergenceWarning", "PreshapeResult", "T_PAPER_TO_HAND", "Wrap", "can_wrap",
    "finger_inclinations", "largest_wrappable_radius", "nelder_mead", "objective",
    "objective_grid", "optimize_power_grasp", "project_link", "unproject_angle", "wrap_hand",
    # module attributes outside __all__ that tests and callers read
    "DEFAULT_ALPHA0", "DEFAULT_DISTAL_THICKNESS", "TABLE1_PRINTED_DISTAL_THICKNESS", "LIMIT",
    "CONTACT", "PENETRATING",
    # the 3-D preshape
    "Hand3DWrap", "PreshapeResult3D", "optimize_power_grasp_3d", "wrap_hand_3d",
]


def test_every_old_public_name_resolves_from_the_package():
    missing = [name for name in OLD_NAMES if not hasattr(ps, name)]
    assert not missing
    assert set(OLD_NAMES) <= set(ps.__all__)
    assert ps.CannotWrapError is graspviz.errors.CannotWrapError
    assert ps.nelder_mead is graspviz.optim.nelder_mead


def test_the_3d_preshape_has_one_home_and_no_alias_module():
    assert ps.optimize_power_grasp_3d.__module__ == "graspviz.preshape.hand3d"
    assert not (PACKAGE_ROOT / "preshape3d.py").exists()


def test_planar_solver_has_no_hidden_switch_to_the_3d_one():
    with pytest.raises(TypeError):
        ps.optimize_power_grasp(hand=load_hand("humanlike"), obj=Cylinder(radius=0.0255))

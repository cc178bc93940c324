"""Tests of the graspviz.preshape package as a whole: its public names and its import graph.

The package was one module (and ``graspviz.preshape3d`` beside it); every name callers used
must still resolve, the planar solver must not switch to the 3-D one, and the modules must
import each other in one direction only, public names only.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

import graspviz
from graspviz import preshape as ps
from graspviz import preshape3d
from graspviz.objects import Cylinder
from graspviz.robots import load_hand

PACKAGE_ROOT = Path(graspviz.__file__).resolve().parent

#: ``graspviz.preshape.__all__`` before the split, plus the 3-D names of ``preshape3d``.
OLD_NAMES = [
    "ALPHA_MAX", "CannotWrapError", "FIGURE4_INCLINATION", "FINGER_NAMES", "HandParams",
    "NelderMeadHistory", "NelderMeadResult", "OptimumFields", "PAPER_OBJECT_POSITION",
    "PreshapeConvergenceWarning", "PreshapeResult", "T_PAPER_TO_HAND", "Wrap", "can_wrap",
    "finger_inclinations", "largest_wrappable_radius", "nelder_mead", "objective",
    "objective_grid", "optimize_power_grasp", "project_link", "unproject_angle", "wrap_hand",
    # module attributes outside __all__ that tests and callers read
    "DEFAULT_ALPHA0", "DEFAULT_DISTAL_THICKNESS", "TABLE1_PRINTED_DISTAL_THICKNESS", "LIMIT",
    "CONTACT", "PENETRATING",
    # graspviz.preshape3d
    "Hand3DWrap", "PreshapeResult3D", "optimize_power_grasp_3d", "wrap_hand_3d",
]


def test_every_old_public_name_resolves_from_the_package():
    missing = [name for name in OLD_NAMES if not hasattr(ps, name)]
    assert not missing
    assert set(OLD_NAMES) <= set(ps.__all__)
    assert ps.CannotWrapError is graspviz.errors.CannotWrapError
    assert ps.nelder_mead is graspviz.optim.nelder_mead


def test_old_3d_module_path_is_an_alias_of_the_new_home():
    for name in preshape3d.__all__:
        assert getattr(preshape3d, name) is getattr(ps, name)
    assert ps.optimize_power_grasp_3d.__module__ == "graspviz.preshape.hand3d"


def test_planar_solver_has_no_hidden_switch_to_the_3d_one():
    with pytest.raises(TypeError):
        ps.optimize_power_grasp(hand=load_hand("humanlike"), obj=Cylinder(radius=0.0255))


# ---------------------------------------------------------------------------------------
# The import graph of graspviz/preshape/ and graspviz/optim/
# ---------------------------------------------------------------------------------------


def module_files() -> dict[str, Path]:
    """Dotted module name -> file, for the modules of the two packages."""
    out = {}
    for package in ("preshape", "optim"):
        for path in sorted((PACKAGE_ROOT / package).glob("*.py")):
            name = f"graspviz.{package}"
            out[name if path.stem == "__init__" else f"{name}.{path.stem}"] = path
    return out


def imports_of(name: str, path: Path, known: set[str]) -> list[tuple[str, list[str]]]:
    """``(imported module, [names])`` of every ``from ... import`` in the module."""
    package = name if path.stem == "__init__" else name.rsplit(".", 1)[0]
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
                module = f"{base}.{node.module}" if node.module else base
            else:
                module = node.module or ""
            names = [a.name for a in node.names]
            out.append((module, names))
            out.extend((f"{module}.{n}", []) for n in names if f"{module}.{n}" in known)
        elif isinstance(node, ast.Import):
            out.extend((a.name, []) for a in node.names)
    return out


def test_no_private_imports_no_import_of_the_own_package_and_no_cycles():
    files = module_files()
    known = set(files)
    graph: dict[str, set[str]] = {}
    for name, path in files.items():
        deps = set()
        for module, names in imports_of(name, path, known):
            private = [n for n in names if n.startswith("_")]
            assert not private, f"{name} imports private {private} from {module}"
            through_init = [n for n in names if f"{module}.{n}" not in known]
            if name.startswith("graspviz.preshape.") and module == "graspviz.preshape" \
                    and through_init:
                pytest.fail(f"{name} imports {through_init} from the package graspviz.preshape "
                            "(a cycle through __init__): import the sibling module instead")
            if module in known and module != name:
                deps.add(module)
        graph[name] = deps

    state: dict[str, int] = {}

    def visit(node: str, stack: list[str]) -> None:
        state[node] = 1
        for dep in graph[node]:
            if state.get(dep) == 1:
                pytest.fail("import cycle: " + " -> ".join([*stack, node, dep]))
            if dep not in state:
                visit(dep, [*stack, node])
        state[node] = 2

    for node in graph:
        if node not in state:
            visit(node, [])
    # the layering the package documents: the 2-D geometry knows no hand and no optimiser
    assert graph["graspviz.preshape.contact"] == set()
    assert graph["graspviz.optim.nelder_mead"] == set()

"""One model catalogue (:data:`graspviz.robots.catalog.MODELS`): every other list of models
is derived from it, and no module other than the catalogue spells out a list of them."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from graspviz import robots
from graspviz.controller import INPUTS, ROBOT_CHOICES, Controller
from graspviz.robots import catalog

ROOT = Path(__file__).resolve().parents[2] / "graspviz"


def test_the_names_the_package_uses_come_from_the_catalogue():
    names = [m.name for m in catalog.MODELS]
    assert len(set(names)) == len(names) and len({m.label for m in catalog.MODELS}) == len(names)
    assert robots.MODEL_NAMES == tuple(names)
    assert robots.HAND_NAMES == tuple(m.name for m in catalog.MODELS if m.robot is None)
    assert ROBOT_CHOICES == (None, *(m.robot for m in catalog.MODELS if m.robot is not None))
    assert INPUTS["hand"].choices == robots.HAND_NAMES
    assert INPUTS["robot"].choices == ROBOT_CHOICES
    for m in catalog.MODELS:  # a hand alone is its own name; a robot's name is its input
        assert m.name == (m.hand if m.robot is None else m.robot)
        assert m.hand in robots.HAND_NAMES


def test_the_panel_menu_is_the_catalogue_in_its_order():
    from graspviz.viz.sections import MODELS, MORE_MODELS

    assert list(MODELS) == ["human-like hand", "Allegro hand", "Panda + Allegro",
                            "UR5 + Allegro", "Alex (Psyonic hands)"]  # the lessons' menu
    both = {**MODELS, **MORE_MODELS}
    assert set(MODELS).isdisjoint(MORE_MODELS)
    assert [both[m.label] for m in catalog.MODELS] == [(m.hand, m.robot) for m in catalog.MODELS]


@pytest.mark.parametrize("model", catalog.MODELS, ids=lambda m: m.name)
def test_every_entry_selects_through_the_controller_inputs(model):
    ctrl = Controller(stages=[])
    ctrl.set(hand=model.hand, robot=model.robot)  # validated, nothing loaded yet
    assert (ctrl.inputs["hand"], ctrl.inputs["robot"]) == (model.hand, model.robot)
    assert ctrl.hand_model_name == model.name


def _literal_model_lists(path: Path) -> list[tuple[int, list[str]]]:
    """Tuples, lists and sets of two or more model names, and menus ``{label: (hand,
    robot)}`` naming two or more robots, in ``path`` (a table keyed by model, such as
    ``ROBOT_BASES``, is data about models, not a list of them)."""
    names = set(catalog.MODEL_NAMES)
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        items = node.elts if isinstance(node, (ast.Tuple, ast.List, ast.Set)) else []
        found = [e.value for e in items if isinstance(e, ast.Constant) and e.value in names]
        if isinstance(node, ast.Dict):
            found += [e.elts[1].value for e in node.values if isinstance(e, ast.Tuple)
                      and len(e.elts) == 2 and isinstance(e.elts[1], ast.Constant)
                      and e.elts[1].value in names]
        if len(found) >= 2:
            out.append((node.lineno, found))
    return out


def test_no_other_module_spells_out_a_list_of_models(tmp_path):
    found = {str(p.relative_to(ROOT)): hits for p in sorted(ROOT.rglob("*.py"))
             if p.name != "catalog.py" and (hits := _literal_model_lists(p))}
    assert found == {}
    # the check finds them: a copy of the old menu and of the old robot choices
    old = tmp_path / "old.py"
    old.write_text('MODELS = {"a": ("allegro", "panda+allegro"), "b": ("allegro", '
                   '"ur5+allegro")}\nROBOT_CHOICES = (None, "ur5+humanlike", "alex_psyonic")\n')
    hits = _literal_model_lists(old)
    assert {line for line, _ in hits} == {1, 2}
    assert ["panda+allegro", "ur5+allegro"] in [h for _, h in hits]  # the menu's robots
    assert ["ur5+humanlike", "alex_psyonic"] in [h for _, h in hits]

"""The package's import structure, read from the source (nothing is imported):

* no import cycles between graspviz modules (lazy, function-level imports count too;
  ``if TYPE_CHECKING:`` blocks do not, they never run);
* no module imports another module's ``_private`` name;
* the engine imports no viewer, widget or lesson code: only ``graspviz.viz`` may import
  meshcat / ipywidgets / anywidget, and engine modules never import ``graspviz.viz``,
  ``graspviz.exercises`` or ``graspviz.plots``.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1] / "graspviz"
VIEW_LIBRARIES = ("meshcat", "ipywidgets", "anywidget")
LESSON_PACKAGES = ("graspviz.viz", "graspviz.exercises", "graspviz.plots")


def _module_name(path: Path) -> str:
    parts = path.relative_to(ROOT.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module_name(p): p for p in sorted(ROOT.rglob("*.py"))}


def _is_type_checking(node: ast.If) -> bool:
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _runtime_nodes(tree: ast.AST):
    """Every node except those inside ``if TYPE_CHECKING:`` blocks."""
    stack = [tree]
    while stack:
        node = stack.pop()
        yield node
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.If) and _is_type_checking(child):
                stack.extend(child.orelse)
            else:
                stack.append(child)


def _imports(module: str) -> list[tuple[str, str | None, int]]:
    """``(imported module, imported name or None, line)`` of every runtime import."""
    path = MODULES[module]
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    out = []
    for node in _runtime_nodes(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            out += [(alias.name, None, node.lineno) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            for alias in node.names:
                sub = f"{target}.{alias.name}"
                if sub in MODULES:  # `from . import robots`: the submodule itself
                    out.append((sub, None, node.lineno))
                else:
                    out.append((target, alias.name, node.lineno))
    return out


GRAPH = {m: sorted({t for t, _, _ in _imports(m) if t in MODULES and t != m}) for m in MODULES}


def _cycles(graph: dict[str, list[str]]) -> list[list[str]]:
    """Strongly connected components with more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in graph:
        if v not in index:
            visit(v)
    return found


def test_the_walk_sees_every_package():
    for name in ("graspviz.controller", "graspviz.pipeline", "graspviz.stages",
                 "graspviz.preshape", "graspviz.synergies", "graspviz.demos",
                 "graspviz.exercises", "graspviz.viz", "graspviz.errors", "graspviz._checks"):
        assert name in MODULES, name
    assert "graspviz.stages" in GRAPH["graspviz.controller"]  # lazy imports are edges


def test_cycle_finder_finds_a_known_cycle():
    assert _cycles({"a": ["b"], "b": ["c"], "c": ["a"], "d": ["a"]}) == [["a", "b", "c"]]
    assert _cycles({"a": ["b"], "b": []}) == []


def test_no_import_cycles_between_graspviz_modules():
    assert _cycles(GRAPH) == []


def test_no_module_imports_another_modules_private_name():
    bad = [f"{m}:{line} imports {name} from {target}"
           for m in MODULES for target, name, line in _imports(m)
           if name and name.startswith("_") and not name.startswith("__")
           and target.startswith("graspviz")]
    assert bad == []


@pytest.mark.parametrize("module", [m for m in MODULES if not m.startswith(LESSON_PACKAGES)])
def test_engine_module_imports_no_view_and_no_lesson_code(module):
    targets = {t for t, _, _ in _imports(module)}
    assert not {t for t in targets if t.split(".")[0] in VIEW_LIBRARIES}
    assert not {t for t in targets if t.startswith(LESSON_PACKAGES)}


def test_geometry_and_optimiser_layers_know_no_hand_and_no_optimiser():
    # seed 000's 2-D contact geometry and the Nelder-Mead loop are the bottom layers
    allowed = {"graspviz._checks", "graspviz._jit", "graspviz.errors", "graspviz.humanlike"}
    for module in ("graspviz.preshape.contact", "graspviz.optim.nelder_mead"):
        assert set(GRAPH[module]) <= allowed, (module, GRAPH[module])


#: What a lesson panel module (``graspviz.viz.lessons.*``) may import from graspviz: the
#: controller, the view layer, the stages its controller runs (their classes and the
#: constants that go with them), the lesson plots, and two type modules (``errors`` for
#: the error types, ``scene`` for the Scene a panel draws).
LESSON_PANEL_IMPORTS = ("graspviz.controller", "graspviz.viz", "graspviz.stages",
                        "graspviz.plots", "graspviz.errors", "graspviz.scene")
LESSON_PANELS = [m for m in MODULES if m.startswith("graspviz.viz.lessons")]


def test_the_lesson_panels_are_found():
    assert {"graspviz.viz.lessons.preshaping", "graspviz.viz.lessons.medial",
            "graspviz.viz.lessons.goal"} <= set(LESSON_PANELS)


def _engine_imports(imports: list[tuple[str, str | None, int]]) -> list[str]:
    """The graspviz modules among ``imports`` that a lesson panel may not import."""
    return sorted({f"{t} (line {line})" for t, _, line in imports
                   if (t == "graspviz" or t.startswith("graspviz."))
                   and not any(t == a or t.startswith(a + ".") for a in LESSON_PANEL_IMPORTS)})


@pytest.mark.parametrize("module", LESSON_PANELS)
def test_no_lesson_panel_imports_an_engine_package_directly(module):
    bad = _engine_imports(_imports(module))
    assert bad == [], f"{module} imports engine packages directly: {bad}"


def test_the_lesson_panel_rule_catches_an_engine_import():
    imports = [("graspviz.preshape", "optimize_power_grasp", 1),
               ("graspviz.controller", "Controller", 2), ("graspviz.stages.medial", None, 3),
               ("graspviz.scenery", None, 4), ("numpy", None, 5), ("graspviz", "robots", 6)]
    assert _engine_imports(imports) == ["graspviz (line 6)", "graspviz.preshape (line 1)",
                                        "graspviz.scenery (line 4)"]


TESTS = Path(__file__).resolve().parent
#: Test folders that name no part of graspviz: the real-browser tests.
OTHER_TEST_DIRS = {"browser"}


def _test_dirs(tests: Path) -> set[str]:
    return {d.name for d in tests.iterdir()
            if d.is_dir() and not d.name.startswith((".", "_"))}


def _packages(root: Path) -> tuple[set[str], set[str]]:
    """(top-level packages, top-level modules) of the package at ``root``."""
    packages = {d.name for d in root.iterdir() if (d / "__init__.py").is_file()}
    modules = {p.stem for p in root.glob("*.py") if p.stem != "__init__"}
    return packages, modules


def _layout_problems(tests: Path, root: Path) -> list[str]:
    packages, modules = _packages(root)
    dirs = _test_dirs(tests)
    return ([f"tests/{d}/ names no package or module of graspviz"
             for d in sorted(dirs - packages - modules - OTHER_TEST_DIRS)]
            + [f"graspviz/{p}/ has no tests/{p}/" for p in sorted(packages - dirs)])


def test_tests_mirror_the_package():
    """Every ``tests/<dir>/`` names a package or module of graspviz (or is ``browser``),
    and every package of graspviz has its ``tests/<package>/``."""
    assert _layout_problems(TESTS, ROOT) == []


def test_the_layout_check_finds_a_stray_dir_and_a_missing_one(tmp_path):
    root, tests = tmp_path / "pkg", tmp_path / "tests"
    for d in (root / "alpha", root / "beta", tests / "alpha", tests / "topics", tests / "browser",
              tests / "__pycache__"):
        d.mkdir(parents=True)
    for d in ("alpha", "beta"):
        (root / d / "__init__.py").write_text("")
    (root / "cli.py").write_text("")
    (tests / "cli").mkdir()
    assert _layout_problems(tests, root) == ["tests/topics/ names no package or module of "
                                             "graspviz", "graspviz/beta/ has no tests/beta/"]

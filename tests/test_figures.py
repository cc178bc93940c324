"""docs/figures.md, which benchmarks/run_all.py writes, lists every benchmark (its numbers
are the benchmarks' business, not the tests')."""

import importlib.util
import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _run_all():
    spec = importlib.util.spec_from_file_location("run_all", REPO / "benchmarks" / "run_all.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_figures_md_has_a_section_for_every_benchmark():
    names = sorted(p.stem for p in (REPO / "benchmarks").glob("bench_*.py"))
    assert len(names) >= 10
    text = (REPO / "docs" / "figures.md").read_text()
    sections = re.findall(r"^## (\S+)$", text, flags=re.M)
    assert sections == names          # each once, in order, nothing stale
    run_all = _run_all()
    assert run_all.benchmarks() == names
    # every section says what happened: output, a skip with its reason, or a time limit
    for name, body in run_all.sections_of(text).items():
        assert f"benchmarks/{name}.py" in body or "skipped:" in body or "not run" in body, name


def test_the_section_parser_round_trips_what_run_all_writes():
    run_all = _run_all()
    a = run_all.section("bench_a", "`python benchmarks/bench_a.py`: 3 s:", "x = 1\n")
    b = run_all.section("bench_b", "skipped: too slow.", "")
    parsed = run_all.sections_of(run_all.HEADER + "\n" + a + "\n" + b)
    assert list(parsed) == ["bench_a", "bench_b"]
    assert "x = 1" in parsed["bench_a"] and "skipped: too slow." in parsed["bench_b"]


def test_no_docstring_of_graspviz_carries_a_machine_timing():
    # measured times belong in docs/figures.md: no "<number> ms" or "<number> s on/wall/CPU"
    pattern = re.compile(r"\d(\.\d+)? ?(ms|µs)\b|\d s (wall|CPU|on the)|2-core")
    owned_elsewhere = ("viz", "warping", "goal", "stages")
    bad = []
    for path in sorted((REPO / "graspviz").rglob("*.py")):
        rel = path.relative_to(REPO / "graspviz")
        if rel.parts[0] in owned_elsewhere or rel.name in ("synthetic.py", "pipeline.py",
                                                           "controller.py", "classroom.py",
                                                           "classroom_app.py",
                                                           "classroom_kernels.py",
                                                           "filtering.py"):
            continue
        for k, line in enumerate(path.read_text().splitlines(), 1):
            if pattern.search(line) and "f\"" not in line and "ms=" not in line:
                bad.append(f"{rel}:{k}: {line.strip()}")
    assert bad == []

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
                                                           "classroom.py",
                                                           "classroom_app.py",
                                                           "classroom_kernels.py",
                                                           "filtering.py"):
            continue
        for k, line in enumerate(path.read_text().splitlines(), 1):
            if pattern.search(line) and "f\"" not in line and "ms=" not in line:
                bad.append(f"{rel}:{k}: {line.strip()}")
    assert bad == []


def test_a_note_under_the_header_is_kept_by_later_runs_until_replaced():
    run_all = _run_all()
    a = run_all.section("bench_a", "`python benchmarks/bench_a.py`: 3 s:", "x = 1\n")
    text = run_all.preamble("Taken on a shared, loaded machine.") + "\n" + a
    assert run_all.note_of(text) == "Taken on a shared, loaded machine."
    assert list(run_all.sections_of(text)) == ["bench_a"]        # the note is no section
    assert run_all.note_of(run_all.preamble("") + "\n" + a) == ""
    assert run_all.preamble("") == run_all.HEADER
    assert run_all.note_of("# Some other file\n\nno header\n") == ""


def test_run_all_writes_the_note_and_keeps_it_on_a_later_run(tmp_path):
    import subprocess
    import sys

    out = tmp_path / "figures.md"
    script = str(REPO / "benchmarks" / "run_all.py")

    def write(*extra):  # --only a name that is no benchmark: nothing runs
        subprocess.run([sys.executable, script, "--write", str(out), "--only", "none", *extra],
                       check=True, capture_output=True, timeout=60)
        return out.read_text()

    run_all = _run_all()
    assert run_all.note_of(write("--note", "Shared machine.")) == "Shared machine."
    kept = write()
    assert run_all.note_of(kept) == "Shared machine."
    assert re.findall(r"^## (\S+)$", kept, flags=re.M) == run_all.benchmarks()
    assert run_all.note_of(write("--note", "")) == ""

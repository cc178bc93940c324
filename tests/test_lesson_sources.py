"""Each lesson notebook is built from its MyST Markdown source (``lessons/NN_name.md``) by
``tools/lessons.py``: the committed notebook is what ``build`` writes, ``export`` goes back
without loss, and neither the class server nor Voila sees a source."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import nbformat
import pytest

from graspviz import classroom

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
SOURCES = sorted((ROOT / "lessons").glob("*.md"))

_spec = importlib.util.spec_from_file_location("lessons_tool", ROOT / "tools" / "lessons.py")
lessons = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(lessons)


def test_every_notebook_has_one_source_and_every_source_one_notebook():
    assert len(NOTEBOOKS) >= 9  # the tour and lessons 01-08
    assert [p.stem for p in NOTEBOOKS] == [p.stem for p in SOURCES]


@pytest.mark.parametrize("source", SOURCES, ids=lambda p: p.name)
def test_committed_notebook_is_what_build_writes(source, tmp_path):
    (written,) = lessons.build([source], out=tmp_path)
    committed = ROOT / "notebooks" / (source.stem + ".ipynb")
    assert written.read_bytes() == committed.read_bytes(), (
        f"{committed.name} differs from {source.name}: run python tools/lessons.py build")


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=lambda p: p.name)
def test_export_then_build_gives_the_notebook_byte_for_byte(notebook, tmp_path):
    (md,) = lessons.export([notebook], out=tmp_path / "src")
    (back,) = lessons.build([md], out=tmp_path)
    assert back.read_bytes() == notebook.read_bytes()


def test_build_reads_the_markdown_cells_code_cells_and_latex_as_written():
    text = "\n".join([
        "---", "kernelspec:", "  name: python3", "  display_name: Python 3",
        "  language: python", "---", "",
        "# Title", "", r"$$ f(x, \alpha) = \sum_i \mathbf{p}_i $$", "",
        "```{code-cell} ipython3", "x = 1", "", "print(x)", "```", "",
        "+++", "", "**Next:** the end.", ""])
    nb = lessons.notebook_of(text)
    assert [(c.cell_type, c.source) for c in nb.cells] == [
        ("markdown", "# Title\n\n" + r"$$ f(x, \alpha) = \sum_i \mathbf{p}_i $$"),
        ("code", "x = 1\n\nprint(x)"),
        ("markdown", "**Next:** the end.")]
    assert [c.id for c in nb.cells] == ["cell-00", "cell-01", "cell-02"]
    assert all(c.metadata == {} for c in nb.cells)
    assert nb.metadata == {"kernelspec": {"name": "python3", "display_name": "Python 3",
                                          "language": "python"},
                           "language_info": {"name": "python"}}
    assert nb.cells[1].outputs == [] and nb.cells[1].execution_count is None


def test_export_drops_outputs_ids_and_metadata(tmp_path):
    nb = nbformat.v4.new_notebook(cells=[
        nbformat.v4.new_markdown_cell("# A", metadata={"tags": ["x"]}),
        nbformat.v4.new_code_cell("1 + 1", execution_count=3, outputs=[
            nbformat.v4.new_output("execute_result", data={"text/plain": "2"},
                                   execution_count=3)])],
        metadata={"widgets": {"state": {}},
                  "kernelspec": {"name": "other", "display_name": "Other"}})
    path = tmp_path / "99_x.ipynb"
    nbformat.write(nb, path)
    (md,) = lessons.export([path], out=tmp_path / "src")
    text = md.read_text()
    assert "widgets" not in text and "tags" not in text and "execute_result" not in text
    assert "jupytext_version:" not in text  # the file does not change with jupytext's version
    built = lessons.notebook_of(text)
    assert [(c.cell_type, c.source) for c in built.cells] == [("markdown", "# A"),
                                                              ("code", "1 + 1")]
    assert built.metadata["kernelspec"]["name"] == "python3"


@pytest.mark.parametrize("cell, why", [
    (nbformat.v4.new_markdown_cell("a\n+++\nb"), "'+++' line"),
    (nbformat.v4.new_markdown_cell("a  \nb "), "trailing blanks"),
    (nbformat.v4.new_code_cell("x = 1\n\n"), "trailing blank lines"),
    (nbformat.v4.new_markdown_cell("```{code-cell} ipython3\nx\n```"), "code-cell fence"),
    (nbformat.v4.new_raw_cell("raw"), "raw cell"),
])
def test_export_refuses_a_notebook_its_source_would_not_rebuild(cell, why, tmp_path):
    path = tmp_path / "98_lossy.ipynb"
    nbformat.write(nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("ok"),
                                                   cell]), path)
    with pytest.raises(ValueError, match=r"98_lossy\.ipynb: cell 1"):
        lessons.export([path], out=tmp_path / "src")
    assert not (tmp_path / "src" / "98_lossy.md").exists(), why


def test_check_command_passes_on_the_committed_lessons_and_fails_on_a_stale_one(tmp_path,
                                                                                 capsys):
    assert lessons.main(["check"]) == 0
    source = tmp_path / "00_tour.md"
    source.write_text((ROOT / "lessons" / "00_tour.md").read_text() + "\n+++\n\nmore\n")
    assert lessons.main(["check", str(source)]) == 1
    assert "00_tour.ipynb is not built from" in capsys.readouterr().err


def test_bad_file_names_are_refused_with_the_expected_form(tmp_path):
    with pytest.raises(SystemExit, match=r"not a \.md file"):
        lessons.main(["build", str(tmp_path / "nothing.md")])
    with pytest.raises(SystemExit, match=r"not a \.ipynb file"):
        lessons.main(["export", str(ROOT / "lessons" / "00_tour.md")])


def test_the_class_server_lists_notebooks_only_not_the_sources():
    assert classroom.LESSONS_DIR.resolve() == (ROOT / "notebooks").resolve()
    assert classroom.lessons() == [p.name for p in NOTEBOOKS]
    assert not list((ROOT / "notebooks").rglob("*.md"))  # no source inside the served folder

"""The lessons' sources: MyST Markdown files in ``lessons/``, built into ``notebooks/``.

Each lesson is written once, as a jupytext MyST Markdown file ``lessons/NN_name.md``
(markdown cells separated by ``+++``, code cells as ```` ```{code-cell} ````
blocks) that a teacher edits in any editor, or opens as a notebook in Jupyter (with
jupytext installed, *Open With > Notebook*). The notebook the class serves,
``notebooks/NN_name.ipynb``, is generated from it and committed with no outputs.

Usage (from the repository's root)::

    python tools/lessons.py build                    # every lessons/*.md -> notebooks/*.ipynb
    python tools/lessons.py build lessons/02_preshaping.md
    python tools/lessons.py export notebooks/06_*.ipynb   # notebook(s) -> lessons/*.md
    python tools/lessons.py check                    # exit 1 if a notebook differs from its source

``build`` is deterministic: cell ids ``cell-00``, ``cell-01``, ... in order, no cell
metadata, no outputs, and the same notebook metadata (kernelspec, language) for every
lesson, so that a notebook changes only where its source did. ``export`` is the way back
(for a notebook edited as ``.ipynb``): ``export`` then ``build`` gives the same notebook,
byte for byte (``tests/test_lesson_sources.py``).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import jupytext
import nbformat

ROOT = Path(__file__).resolve().parent.parent
SOURCES = ROOT / "lessons"
NOTEBOOKS = ROOT / "notebooks"
FORMAT = "md:myst"

#: The notebook metadata of every lesson (as Jupyter's "Python 3" kernel writes it).
KERNELSPEC = {"name": "python3", "display_name": "Python 3", "language": "python"}
NOTEBOOK_METADATA = {"kernelspec": KERNELSPEC, "language_info": {"name": "python"}}
#: The Markdown file's header: the kernel, and no jupytext version (which would change
#: the file whenever jupytext is upgraded).
SOURCE_METADATA = {"kernelspec": KERNELSPEC,
                   "jupytext": {"notebook_metadata_filter": "-jupytext.text_representation"
                                                           ".jupytext_version"}}


def notebook_of(text: str) -> nbformat.NotebookNode:
    """The lesson notebook that the MyST Markdown ``text`` describes (no outputs)."""
    parsed = jupytext.reads(text, fmt=FORMAT)
    cells = []
    for i, cell in enumerate(parsed.cells):
        if cell.cell_type == "markdown":
            new = nbformat.v4.new_markdown_cell(cell.source)
        elif cell.cell_type == "code":
            new = nbformat.v4.new_code_cell(cell.source)
        else:
            raise ValueError(f"lesson cell {i} is a {cell.cell_type!r} cell; a lesson has "
                             "only 'markdown' and 'code' cells")
        new.id = f"cell-{i:02d}"
        cells.append(new)
    return nbformat.v4.new_notebook(cells=cells, metadata=dict(NOTEBOOK_METADATA))


def notebook_text(text: str) -> str:
    """The ``.ipynb`` file's text for the MyST Markdown ``text`` (as ``build`` writes it)."""
    out = nbformat.writes(notebook_of(text))
    return out if out.endswith("\n") else out + "\n"


def source_text(nb: nbformat.NotebookNode, name: str = "notebook") -> str:
    """The MyST Markdown text of the lesson notebook ``nb`` (outputs, ids and metadata
    dropped). Raises ``ValueError`` naming ``name`` and the cell if the text would not build
    the same cells again (e.g. a markdown line ``+++``, trailing blanks or a
    ``{code-cell}`` fence inside a markdown cell)."""
    clean = nbformat.v4.new_notebook(metadata=dict(SOURCE_METADATA))
    for i, cell in enumerate(nb.cells):
        if cell.cell_type not in ("markdown", "code"):
            raise ValueError(f"{name}: cell {i} is a {cell.cell_type!r} cell; a lesson has "
                             "only 'markdown' and 'code' cells")
        maker = (nbformat.v4.new_markdown_cell if cell.cell_type == "markdown"
                 else nbformat.v4.new_code_cell)
        clean.cells.append(maker(cell.source))
    text = jupytext.writes(clean, fmt=FORMAT)
    back = notebook_of(text).cells
    for i, cell in enumerate(clean.cells):
        if i >= len(back) or (back[i].cell_type, back[i].source) != (cell.cell_type,
                                                                     cell.source):
            raise ValueError(f"{name}: cell {i} ({cell.cell_type}, {cell.source[:40]!r}...) "
                             "would not come back from its Markdown source unchanged; "
                             "edit the cell (no '+++' line, no trailing blanks, no "
                             "{code-cell} fence in markdown, no empty cell) and export again")
    if len(back) != len(clean.cells):
        raise ValueError(f"{name}: its Markdown source would build {len(back)} cells, not "
                         f"{len(clean.cells)}")
    return text


def notebook_of_source(source: Path) -> Path:
    """The notebook built from ``lessons/NN_name.md``: ``notebooks/NN_name.ipynb``."""
    return NOTEBOOKS / (Path(source).stem + ".ipynb")


def build(sources: list[Path], out: Path = NOTEBOOKS) -> list[Path]:
    """Write the notebook of each source into ``out``; returns the notebooks written."""
    written = []
    for source in sources:
        target = Path(out) / (Path(source).stem + ".ipynb")
        target.write_text(notebook_text(Path(source).read_text(encoding="utf-8")),
                          encoding="utf-8")
        written.append(target)
    return written


def export(notebooks: list[Path], out: Path = SOURCES) -> list[Path]:
    """Write the MyST source of each notebook into ``out``; returns the sources written.
    Nothing is written for a notebook whose source would not build it again."""
    Path(out).mkdir(exist_ok=True)
    written = []
    for notebook in notebooks:
        target = Path(out) / (Path(notebook).stem + ".md")
        text = source_text(nbformat.read(notebook, as_version=4), name=str(notebook))
        target.write_text(text, encoding="utf-8")
        written.append(target)
    return written


def stale(sources: list[Path]) -> list[Path]:
    """The sources whose committed notebook is not what ``build`` would write."""
    out = []
    for source in sources:
        target = notebook_of_source(source)
        built = notebook_text(Path(source).read_text(encoding="utf-8"))
        if not target.exists() or target.read_text(encoding="utf-8") != built:
            out.append(source)
    return out


def _shown(path: Path) -> str:
    """``path`` relative to the repository if it lies inside it."""
    path = Path(path).resolve()
    return str(path.relative_to(ROOT)) if path.is_relative_to(ROOT) else str(path)


def _paths(given: list[str], folder: Path, suffix: str) -> list[Path]:
    paths = [Path(p) for p in given] or sorted(folder.glob("*" + suffix))
    for p in paths:
        if p.suffix != suffix or not p.is_file():
            raise SystemExit(f"{p}: not a {suffix} file (expected e.g. "
                             f"{folder.name}/02_preshaping{suffix})")
    return paths


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for name, what in (("build", "lessons/*.md to build (default: all)"),
                       ("export", "notebooks/*.ipynb to export (default: all)"),
                       ("check", "lessons/*.md to check (default: all)")):
        sub.add_parser(name).add_argument("files", nargs="*", help=what)
    args = parser.parse_args(argv)
    if args.command == "export":
        try:
            for p in export(_paths(args.files, NOTEBOOKS, ".ipynb")):
                print(f"wrote {_shown(p)}")
        except ValueError as exc:
            print(f"export: {exc}", file=sys.stderr)
            return 1
        return 0
    sources = _paths(args.files, SOURCES, ".md")
    if args.command == "build":
        for p in build(sources):
            print(f"wrote {_shown(p)}")
        return 0
    bad = stale(sources)
    for p in bad:
        print(f"{_shown(notebook_of_source(p))} is not built from {_shown(p)}: run "
              "python tools/lessons.py build", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

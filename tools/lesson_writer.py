"""Shared by the lesson generators ``tools/make_lesson0N.py``: cell makers and the writer."""

import nbformat as nbf

md, code = nbf.v4.new_markdown_cell, nbf.v4.new_code_cell


def write(cells: list, path: str) -> None:
    """Write ``cells`` as a notebook with no outputs and stable cell ids (same file each run)."""
    for i, cell in enumerate(cells):
        cell.id = f"cell-{i:02d}"
    nb = nbf.v4.new_notebook(cells=cells, metadata={
        "kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"},
        "language_info": {"name": "python"}})
    nbf.write(nb, path)

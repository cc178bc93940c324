"""Every lesson notebook runs top to bottom in a fresh kernel, with no error."""

from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOKS = sorted((Path(__file__).resolve().parent.parent / "notebooks").glob("*.ipynb"))


@pytest.mark.notebook
@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_runs_without_error(path):
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=600, kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}})
    client.execute()  # raises CellExecutionError on the first failing cell
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    assert not [o for o in outputs if o.get("output_type") == "error"]
    # a figure left as a cell's value must be drawn, not printed as "<Figure size ...>"
    undrawn = [o for o in outputs if o.get("output_type") == "execute_result"
               and str(o["data"].get("text/plain", "")).startswith("<Figure")
               and "image/png" not in o["data"]]
    assert not undrawn, f"{len(undrawn)} figure(s) shown as text only"


def test_there_are_lessons():
    assert any(p.name == "01_meet_the_hands.ipynb" for p in NOTEBOOKS)


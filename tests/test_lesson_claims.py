"""Lessons state only what the seeds or graspviz's measurements show: claims that were in
the lessons but not in the seed texts stay out, and graspviz's own choices say so."""

from pathlib import Path

import nbformat

NOTEBOOKS = Path(__file__).resolve().parent.parent / "notebooks"


def _text(name: str) -> str:
    nb = nbformat.read(NOTEBOOKS / name, as_version=4)
    return "\n".join(c.source for c in nb.cells)


def test_lesson07_names_no_authors_or_method_the_seed_does_not():
    # seed 002's text has no author line and does not say how its medial axis is computed
    text = _text("07_medial_spheres.ipynb").lower()
    for claim in ("power crust", "matplanner", "przybylski", "vahrenkamp"):
        assert claim not in text, claim


def test_lesson05_calls_the_25_percent_threshold_graspviz_s_choice():
    text = " ".join(_text("05_dmps.ipynb").split())
    assert "the paper's plain mean over the demonstrations that move at least" not in text
    assert "That 25 % threshold (`min_fraction=0.25`) is graspviz's choice" in text
    assert "the paper gives no threshold" in text

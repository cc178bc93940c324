"""Every dotted ``graspviz.`` name the README gives exists (issue 11, item 12: the README
named ``graspviz.demos.Demonstrations.load``; it must be there and work)."""

import importlib
import re
from pathlib import Path

import pytest

README = Path(__file__).resolve().parent.parent / "README.md"
NAMES = sorted(set(re.findall(r"\bgraspviz(?:\.[A-Za-z_]\w*)+", README.read_text())))


def _resolve(dotted: str):
    parts = dotted.split(".")
    for k in range(len(parts), 0, -1):  # the longest importable module, then attributes
        try:
            obj = importlib.import_module(".".join(parts[:k]))
        except ModuleNotFoundError:
            continue
        for attr in parts[k:]:
            obj = getattr(obj, attr)
        return obj
    raise ModuleNotFoundError(dotted)


def test_readme_names_some_graspviz_objects():
    assert "graspviz.demos.Demonstrations.load" in NAMES and len(NAMES) >= 3


@pytest.mark.parametrize("dotted", NAMES)
def test_every_name_in_the_readme_exists(dotted):
    assert _resolve(dotted) is not None


def test_demonstrations_load_is_the_readme_s_loader(tmp_path):
    from graspviz import demos

    d = demos.synthetic_demonstrations("hook", n_subjects=2, n_per_subject=1, n_steps=5)
    load = _resolve("graspviz.demos.Demonstrations.load")
    for path in (d.save_npz(tmp_path / "d.npz"), d.save_csv(tmp_path / "d.csv")):
        back = load(path)
        assert isinstance(back, demos.Demonstrations)
        assert (back.q == d.q).all() and back.grasp_type == d.grasp_type

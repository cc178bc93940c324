"""The shipped default demonstrations are what the generator makes (seed 0).

Exactly on the machine that wrote them; on another CPU, OpenBLAS picks other kernels
(``DYNAMIC_ARCH``) whose round-off the generator's fits amplify: on an AMD EPYC the joint
angles came out up to 7e-8 rad from the files, which the CI machine reproduces bit for
bit. So the floating-point fields are compared to ``ATOL``, far below anything a grasp
space or a lesson can show, and the integer and text fields exactly.
"""

import numpy as np
import pytest

from graspviz import synergies
from graspviz.demos import SYNTHETIC_TYPES, synthetic_demonstrations
from graspviz.demos.shipped import SHIPPED_DIR, shipped_demonstrations, shipped_path
from graspviz.demos.synthetic import MODEL_VERSION

FIELDS = ("q", "t", "wrist", "subject", "object_size", "t_preshape")
#: Largest difference allowed between shipped and generated values (rad, m, s).
ATOL = 1e-6


@pytest.mark.parametrize("grasp_type", SYNTHETIC_TYPES)
def test_shipped_file_equals_the_generator_output(grasp_type):
    path = shipped_path(grasp_type)
    assert path.is_file(), (f"{path.name} is missing for model {MODEL_VERSION}: run "
                            f"python tools/make_demo_data.py")
    shipped = shipped_demonstrations(grasp_type)
    made = synthetic_demonstrations(grasp_type, seed=0)
    for field in FIELDS:
        a, b = np.asarray(getattr(shipped, field)), np.asarray(getattr(made, field))
        assert a.shape == b.shape and a.dtype == b.dtype, field
        if np.issubdtype(a.dtype, np.floating):
            np.testing.assert_allclose(a, b, rtol=0.0, atol=ATOL, err_msg=field)
        else:
            np.testing.assert_array_equal(a, b, err_msg=field)
    assert shipped.object_name == made.object_name
    assert shipped.grasp_type == made.grasp_type
    assert shipped.source == made.source
    assert all(s.startswith("synthetic (") and "not human recordings" in s
               for s in shipped.source)


def test_only_current_model_files_are_shipped():
    names = sorted(p.name for p in SHIPPED_DIR.glob("*.npz"))
    assert names == sorted(shipped_path(g).name for g in SYNTHETIC_TYPES)


def test_other_seeds_and_types_fall_back_to_the_generator():
    assert shipped_demonstrations("tripod", seed=1) is None
    assert shipped_demonstrations("multi") is None
    with pytest.raises(ValueError, match="unknown grasp type 'multi'"):
        shipped_path("multi")


def test_default_demonstrations_are_the_shipped_ones(monkeypatch):
    def no_generator(*args, **kwargs):
        raise AssertionError("the generator ran although the shipped data exist")

    monkeypatch.setattr(synergies.library, "synthetic_demonstrations", no_generator)
    synergies.library._default_demos.cache_clear()
    try:
        multi = synergies.default_demonstrations("multi")
    finally:
        synergies.library._default_demos.cache_clear()
    assert len(multi) == 6 * 72
    assert list(dict.fromkeys(multi.grasp_type)) == list(SYNTHETIC_TYPES)

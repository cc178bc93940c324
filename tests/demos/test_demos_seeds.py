"""Seeds of the demonstrations package are named when wrong, never silently random."""

import numpy as np
import pytest

from graspviz import demos
from graspviz.errors import InputError


@pytest.mark.parametrize("seed, match", [
    (None, "seed must be an integer >= 0, got None: graspviz never draws unseeded"),
    (-1, r"seed must be an integer in \[0, inf\), got -1"),
    (True, "seed must be an integer"),
])
def test_structured_jitter_names_a_bad_seed(seed, match):
    q = demos.rest_posture()
    with pytest.raises(InputError, match=match) as info:
        demos.structured_jitter(q, 2, seed=seed)
    assert info.value.name == "seed"


def test_structured_jitter_repeats_under_a_seed():
    q = demos.rest_posture()
    a, b = demos.structured_jitter(q, 3, seed=5), demos.structured_jitter(q, 3, seed=5)
    assert np.array_equal(a, b) and not np.array_equal(a, demos.structured_jitter(q, 3, seed=6))

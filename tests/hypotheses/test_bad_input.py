"""Bad input to grasp hypotheses (issue 23, item 11): ``spacing`` has a lower bound."""

import numpy as np
import pytest

from graspviz.errors import InputError
from graspviz.human import paper_object
from graspviz.hypotheses import MAX_SPACING, MIN_SPACING, approaches, generate
from graspviz.medial import local_symmetry, medial_spheres


@pytest.fixture(scope="module")
def box_spheres():
    s = medial_spheres(paper_object("box"), 0.004)
    kept = s.filter(min_radius=0.4 * float(s.radii.max()), min_angle=np.radians(120.0))
    return kept, local_symmetry(kept)


@pytest.mark.parametrize("spacing", [1e-9, 0.004, MIN_SPACING * (1 - 1e-9), 0.0, -1.0,
                                     MAX_SPACING * 2])
def test_spacing_outside_its_range_is_refused_with_the_range(box_spheres, spacing):
    with pytest.raises(InputError, match=r"spacing must be in \[0.01, 1\] m") as info:
        approaches(*box_spheres, spacing=spacing)
    assert info.value.name == "spacing"


def test_generate_refuses_a_tiny_spacing_before_any_work(psyonic):
    class NoObject:  # generate would call these first if it did not check spacing first
        def with_pose(self, _T):
            raise AssertionError("generate started work before checking spacing")

    with pytest.raises(InputError, match=r"spacing must be in \[0.01, 1\] m, got 1e-09"):
        generate(NoObject(), psyonic, spacing=1e-9)


def test_at_the_bound_thinning_still_works(box_spheres):
    # the bound keeps the approaches a few times the default's, not every sphere's
    spheres, symmetry = box_spheres
    at_bound = len(approaches(spheres, symmetry, spacing=MIN_SPACING))
    default = len(approaches(spheres, symmetry, spacing=0.02))
    every_sphere = 2 * 8 * len(spheres)           # 2 orientations x 8 directions, all planes
    assert default < at_bound <= 4 * default < every_sphere

"""The Demonstrations dataset (graspviz.demos.dataset): validation of shapes and values."""

import numpy as np
import pytest

from graspviz import demos
from graspviz.demos import Demonstrations


@pytest.fixture(scope="module")
def tripod():
    return demos.synthetic_demonstrations("tripod", n_subjects=3, n_per_subject=2, n_steps=20)


def test_dataset_rejects_bad_shapes_and_non_finite(tripod):
    with pytest.raises(ValueError, match="t must have shape"):
        Demonstrations(tripod.q, tripod.t[:, :-1], tripod.wrist, tripod.subject,
                       tripod.grasp_type, tripod.object_name, tripod.object_size,
                       tripod.t_preshape, tripod.source, tripod.joint_names)
    q = tripod.q.copy()
    q[1, 2, 3] = np.nan
    with pytest.raises(ValueError, match=r"non-finite value at index \(1, 2, 3\)"):
        Demonstrations(q, tripod.t, tripod.wrist, tripod.subject, tripod.grasp_type,
                       tripod.object_name, tripod.object_size, tripod.t_preshape,
                       tripod.source, tripod.joint_names)

"""The grasp library (graspviz.synergies.library): synthetic spaces per type, caching, recording."""

import time

import numpy as np
import pytest

from graspviz import demos, robots, synergies
from graspviz.synergies import GRASP_TYPES, GraspLibrary

FLEX = ("_mcp", "_pip", "_dip")


def _flexion(names):
    return [i for i, n in enumerate(names) if n.endswith(FLEX) and not n.startswith("thumb")]


@pytest.mark.parametrize("grasp_type", GRASP_TYPES)
@pytest.mark.parametrize("on", ["trajectory", "final"])
def test_synthetic_spaces_concentrate_variance_and_their_first_synergy_closes(grasp_type, on):
    space = synergies.grasp_space(grasp_type, "humanlike", on=on)
    cum = np.cumsum(space.variance_ratio_all)
    if on == "trajectory":   # opening and closing dominate a reach
        assert cum[1] > 0.80
    assert cum[4] > 0.90      # five components hold most of the variance ...
    assert cum[6] - cum[4] < 0.05  # ... two more add little
    pc1 = space.basis[_flexion(space.joint_names), 0]
    if on == "trajectory" or demos.GRASP_CLASS.get(grasp_type) == "power":
        assert np.all(pc1 > 0)  # all finger flexion joints close together
    assert any("synthetic" in n for n in space.notes)


def test_on_final_postures_the_first_synergy_of_a_precision_grasp_is_not_a_plain_closing():
    # documented in lesson 03: in a pinch, a larger object extends the index's PIP while
    # its MCP flexes further (the pads open along the grip axis), so the first component
    # of the final postures has both signs on the index's flexion joints
    space = synergies.grasp_space("pinch", "humanlike", on="final")
    names = list(space.joint_names)
    mcp, pip = space.basis[names.index("index_mcp"), 0], space.basis[names.index("index_pip"), 0]
    assert mcp * pip < 0


def test_allegro_first_synergy_also_closes_all_fingers():
    space = synergies.grasp_space("multi", "allegro")
    flex = [i for i, n in enumerate(space.joint_names)
            if n not in ("joint_0.0", "joint_4.0", "joint_8.0") and float(n[6:]) < 12]
    assert len(flex) == 9 and np.all(space.basis[flex, 0] > 0)
    assert space.joint_names == tuple(robots.load_hand("allegro").joint_names)


def test_grasp_space_is_cached_read_only_and_fast_on_second_call():
    a = synergies.grasp_space("tripod")
    t0 = time.perf_counter()
    b = synergies.grasp_space("tripod")
    assert a is b and time.perf_counter() - t0 < 0.01
    with pytest.raises(ValueError):
        a.mean[0] = 1.0


@pytest.mark.parametrize("kwargs, match", [
    ({"grasp_type": "karate"}, r"unknown grasp type 'karate'; grasp types are \('multi'"),
    ({"grasp_type": "tripod", "hand": "shadow"}, r"no human-to-robot mapping for hand 'shadow'"),
    ({"grasp_type": "tripod", "on": "start"}, "on must be one of"),
    ({"grasp_type": "tripod", "n_components": 30}, r"n_components must be in \[1, 16\]"),
])
def test_grasp_space_rejects_bad_arguments(kwargs, match):
    with pytest.raises(ValueError, match=match):
        synergies.grasp_space(**kwargs)


def test_latent_bounds_cover_the_data():
    d = synergies.default_demonstrations("lateral")
    space = synergies.grasp_space("lateral", "humanlike")
    g = space.to_latent(d.postures())
    assert np.all(g >= space.latent_lower) and np.all(g <= space.latent_upper)


def test_library_records_a_new_type_and_refits_on_the_spot():
    lib = GraspLibrary()
    q = demos.synthetic_demonstrations("tripod", n_subjects=1, n_per_subject=1).final_postures()[0]
    lib.record("my_grip", q)
    assert lib.custom_types() == ["my_grip"] and "my_grip" in lib.grasp_types
    one = lib.space("my_grip", "humanlike")
    assert one.n_components == 5 and "padded 1 recorded" in " ".join(one.notes)
    assert np.allclose(one.reconstruct(q), q, atol=np.radians(3))
    multi_before = lib.space("multi", "humanlike")
    q2 = q.copy()
    q2[demos.human_joints()[0].index("index_pip")] += 0.2
    lib.record("my_grip", q2)
    two = lib.space("my_grip", "humanlike")
    assert two is not one and lib.n_recorded("my_grip") == 2
    assert lib.space("multi", "humanlike") is not multi_before
    assert lib.space("multi", "humanlike").n_samples == multi_before.n_samples + 50
    assert lib.space("tripod", "allegro") is synergies.grasp_space("tripod", "allegro")


def test_library_reduce_mode_reduces_components_and_says_so():
    lib = GraspLibrary(few="reduce")
    q = demos.rest_posture() + 0.3
    lib.record("flat", np.clip(q, *demos.human_joints()[1:]))
    space = lib.space("flat", "humanlike")
    assert space.n_components < 5 and "reduced to" in " ".join(space.notes)


def test_library_rejects_bad_records():
    lib = GraspLibrary()
    with pytest.raises(ValueError, match="not 'multi'"):
        lib.record("multi", demos.rest_posture())
    with pytest.raises(ValueError, match="non-empty string"):
        lib.record("", demos.rest_posture())
    with pytest.raises(ValueError, match="unknown grasp type 'nothing'"):
        lib.space("nothing")

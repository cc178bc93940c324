"""Grasp types of the synthetic generator (graspviz.demos.postures): taxonomy, objects."""

import numpy as np

from graspviz import demos, humanlike
from graspviz.demos.placements import SETUPS
from graspviz.demos.postures import (
    OBJECTS,
    SYNTHETIC_TYPES,
    TAXONOMY,
    finger_links,
    object_pose,
)


def test_finger_links_are_table_1_read_from_the_hand_parameter_file():
    lengths, thickness = finger_links()
    assert lengths == (0.045, 0.025, 0.023)  # seed 000, Table 1: phalanges 45 / 25 / 23 mm
    assert thickness == (0.010, 0.0075, 0.007)  # 10 / 7.5 / 7 mm (distal: see humanlike)
    for finger in humanlike.FINGERS:
        params = humanlike.load_params()["fingers"][finger]
        assert tuple(params["lengths"]) == lengths
        assert tuple(params["thickness"]) == thickness
    assert demos.FINGERS is humanlike.FINGERS


def test_every_synthetic_type_has_a_setup_objects_a_class_and_a_taxonomy_name():
    assert tuple(SETUPS) == tuple(OBJECTS) == tuple(TAXONOMY) == SYNTHETIC_TYPES
    assert tuple(demos.GRASP_CLASS) == tuple(demos.CONTACT_FINGERS) == SYNTHETIC_TYPES
    for grasp_type, objects in OBJECTS.items():
        assert demos.GRASP_CLASS[grasp_type] in TAXONOMY[grasp_type]
        sizes = [s for n, s in objects if demos.PROPS[n].parts is None]
        assert sizes == sorted(sizes) and len(set(sizes)) == len(sizes)  # distinct sizes
        for name, _ in objects:
            assert name in demos.PROPS
    # every type grasps a part of a mug, at the sizes of Table I's target mugs
    from graspviz.experiments import TARGET_RANGES

    for grasp_type, objects in OBJECTS.items():
        parts = [(n, s) for n, s in objects if demos.PROPS[n].parts is not None]
        assert parts or grasp_type in ("hook", "sphere"), grasp_type  # not these two yet
        for name, size in parts:
            lo, hi = (TARGET_RANGES["radius"] if name != "mug handle" else
                      tuple(0.5 * v for v in TARGET_RANGES["handle_thickness"]))
            assert lo <= size <= hi, (grasp_type, name, size)


def test_object_pose_puts_the_grip_axis_along_n_and_is_a_rigid_transform():
    rng = np.random.default_rng(0)
    n = rng.normal(size=(1, 3))
    v = rng.normal(size=(1, 3))
    centre = rng.normal(size=(1, 3))
    for name, axis in (("key", 0), ("coin", 2), ("pencil", 0), ("apple", 0)):
        T = object_pose(name, centre, n, v)[0]
        R = T[:3, :3]
        assert np.allclose(R.T @ R, np.eye(3)) and np.isclose(np.linalg.det(R), 1.0)
        assert np.allclose(R[:, axis], n[0] / np.linalg.norm(n[0]))
        assert np.allclose(T[:3, 3], centre[0])
    # a cylinder gripped across its axis: the axis (local z) is v made orthogonal to n
    T = object_pose("pencil", centre, n, v)[0]
    assert abs(T[:3, 2] @ n[0]) < 1e-12 and T[:3, 2] @ v[0] > 0

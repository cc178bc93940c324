"""Posture models of the synthetic generator (graspviz.demos.postures): one source for Table 1."""

from graspviz import demos, humanlike
from graspviz.demos.postures import OBJECTS, SYNTHETIC_TYPES, TAXONOMY, TYPE_MODELS, finger_links


def test_finger_links_are_table_1_read_from_the_hand_parameter_file():
    lengths, thickness = finger_links()
    assert lengths == (0.045, 0.025, 0.023)  # seed 000, Table 1: phalanges 45 / 25 / 23 mm
    assert thickness == (0.010, 0.0075, 0.007)  # 10 / 7.5 / 7 mm (distal: see humanlike)
    for finger in humanlike.FINGERS:
        params = humanlike.load_params()["fingers"][finger]
        assert tuple(params["lengths"]) == lengths
        assert tuple(params["thickness"]) == thickness
    assert demos.FINGERS is humanlike.FINGERS


def test_every_synthetic_type_has_a_model_objects_and_a_taxonomy_name():
    assert tuple(TYPE_MODELS) == tuple(OBJECTS) == tuple(TAXONOMY) == SYNTHETIC_TYPES
    for grasp_type, (model, approach) in TYPE_MODELS.items():
        fingers, thumb = model(OBJECTS[grasp_type][0][1])
        assert tuple(fingers) == humanlike.FINGERS and len(thumb) == 4
        assert approach in ("side", "top")

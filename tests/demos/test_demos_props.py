"""The objects of the demonstrations (graspviz.demos.props, Demonstrations.object)."""

import numpy as np
import pytest

from graspviz import demos, objects


def test_every_prop_is_a_shape_whose_gripped_dimension_is_its_size():
    for name, prop in demos.PROPS.items():
        size = 0.01
        shape = demos.demo_object(name, size)
        assert isinstance(shape, objects.Shape) and shape.kind == prop.kind, name
        assert np.allclose(shape.T_object_to_world, np.eye(4))  # in its own frame
        if prop.grip == "x":
            assert shape.size_x == pytest.approx(2 * size)
        elif prop.grip == "z":
            assert shape.height == pytest.approx(2 * size)
        else:
            assert shape.radius == pytest.approx(size)


def test_object_i_is_the_named_object_at_the_recorded_size():
    d = demos.synthetic_demonstrations("pinch", n_subjects=2, n_per_subject=5)
    for i in range(d.n_demos):
        obj = d.object(i)
        assert obj.kind == demos.PROPS[d.object_name[i]].kind
        # the gripped width through the centre, from the signed distance alone
        grip = {"x": [1.0, 0, 0], "z": [0, 0, 1.0], "radial": [1.0, 0, 0]}[
            demos.PROPS[d.object_name[i]].grip]
        assert obj.signed_distance(np.array([grip]) * d.object_size[i])[0] == pytest.approx(0.0)
    assert d.object(-1).kind == d.object(d.n_demos - 1).kind


def test_object_refuses_unknown_objects_and_indices():
    rec = demos.record_posture(demos.rest_posture(), "mine", object_name="teapot",
                               object_size=0.04)
    with pytest.raises(ValueError, match="no shape is known for object 'teapot'"):
        rec.object(0)
    with pytest.raises(ValueError, match=r"i must be an integer in \[-1, 0\]"):
        rec.object(1)
    nan_size = demos.record_posture(demos.rest_posture(), "mine", object_name="apple")
    with pytest.raises(ValueError, match="object_size of 'apple' must be a positive"):
        nan_size.object(0)

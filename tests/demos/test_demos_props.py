"""The objects of the demonstrations (graspviz.demos.props, Demonstrations.object)."""

import numpy as np
import pytest

from graspviz import demos, objects


def test_every_prop_is_a_shape_whose_gripped_dimension_is_its_size():
    for name, prop in demos.PROPS.items():
        size = {"mug": 0.04, "mug top": 0.04, "mug handle": 0.006}.get(name, 0.01)
        shape = demos.demo_object(name, size)
        assert isinstance(shape, objects.Shape) and shape.kind == prop.kind, name
        assert np.allclose(shape.T_object_to_world, np.eye(4))  # in its own frame
        if name == "mug handle":
            assert shape.handle_thickness == pytest.approx(2 * size)
        elif prop.grip == "x":
            assert shape.size_x == pytest.approx(2 * size)
        elif prop.grip == "z":
            assert shape.height == pytest.approx(2 * size)
        else:
            assert shape.radius == pytest.approx(size)


@pytest.mark.parametrize("name,size", [("mug", 0.04), ("mug", 0.032), ("mug handle", 0.006),
                                       ("mug handle", 0.005)])
def test_a_mug_parts_frames_sit_on_its_axis_with_the_surface_size_away(name, size):
    from graspviz.demos.props import part_frames

    mug = demos.demo_object(name, size)
    for T in part_frames(name, mug):
        assert np.allclose(T[:3, :3].T @ T[:3, :3], np.eye(3))
        origin, x, z = T[:3, 3], T[:3, 0], T[:3, 2]
        # the surface lies `size` from the frame's axis, across it (x) either way
        for sign in (1.0, -1.0):
            d = mug.signed_distance((origin + sign * size * x)[None])[0]
            assert abs(d) < 1e-9, (name, T)
        # the axis is the part's: moving along it keeps the surface there
        d = mug.signed_distance((origin + 1e-3 * z + size * x)[None])[0]
        assert abs(d) < 1e-4
        if name == "mug handle":
            assert mug.signed_distance(origin[None])[0] == pytest.approx(-size)


def test_object_i_is_the_named_object_at_the_recorded_size():
    d = demos.synthetic_demonstrations("pinch", n_subjects=2, n_per_subject=5)
    for i in range(d.n_demos):
        obj = d.object(i)
        assert obj.kind == demos.PROPS[d.object_name[i]].kind
        if demos.PROPS[d.object_name[i]].parts is not None:   # a mug part: its handle's
            assert obj.handle_thickness == pytest.approx(2 * d.object_size[i])
            continue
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

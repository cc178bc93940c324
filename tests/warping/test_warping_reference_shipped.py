"""The shipped reference grasps (``graspviz/data/reference_grasps_model<N>.npz``, what
:func:`graspviz.warping.reference_grasps` serves) are exactly what the generator makes now,
and the file's reader keeps the hardened loader's guarantees."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from graspviz.errors import DataFileError
from graspviz.warping import reference as ref


def _assert_same(g: ref.ReferenceGrasp, s: ref.ReferenceGrasp) -> None:
    for f in dataclasses.fields(g):
        a, b = getattr(g, f.name), getattr(s, f.name)
        if isinstance(a, np.ndarray):
            assert a.shape == b.shape and a.dtype.kind == b.dtype.kind, (g.grasp_type, f.name)
            # floats to round-off (another machine's BLAS), the rest exactly
            assert (np.allclose(a, b, rtol=1e-9, atol=1e-12) if a.dtype.kind == "f"
                    else np.array_equal(a, b)), (g.grasp_type, f.name)
        elif isinstance(a, float):
            assert a == pytest.approx(b, rel=1e-9), (g.grasp_type, f.name)
        else:
            assert a == b, (g.grasp_type, f.name, a, b)


def test_the_shipped_file_is_the_current_generators_and_is_served():
    path = ref.shipped_path()
    assert path.is_file(), f"{path} is missing: run python tools/make_reference_grasps.py"
    shipped = ref.load_reference_grasps(path)
    fresh = ref.compute_reference_grasps()
    assert list(shipped) == list(fresh) == list(ref.REFERENCE_DEMOS)
    served = ref.reference_grasps()
    for t, g in fresh.items():
        _assert_same(g, shipped[t])
        _assert_same(g, served[t])


def test_a_round_trip_keeps_every_field_and_the_arrays_are_read_only(tmp_path):
    grasps = ref.reference_grasps()
    path = tmp_path / "refs.npz"
    ref.save_reference_grasps(grasps, path)
    back = ref.load_reference_grasps(path)
    for t, g in grasps.items():
        assert back[t].fingers == g.fingers and back[t].demo == g.demo
        assert np.array_equal(back[t].hold_points, g.hold_points)
        assert back[t].epsilon == g.epsilon > 0.0
        assert not back[t].contacts.flags.writeable


def test_a_file_lacking_an_array_is_refused_naming_it(tmp_path):
    path = tmp_path / "partial.npz"
    np.savez(path, **{"multi/q": np.zeros(3)})
    with pytest.raises(DataFileError, match="partial.npz.*lacks the arrays"):
        ref.load_reference_grasps(path)

"""Bad input to the quality functions (issue 23, items 5 and 14): a named InputError, and a
friction coefficient bounded where the arithmetic stays exact."""

import numpy as np
import pytest

from graspviz.errors import InputError
from graspviz.quality import MAX_MU, epsilon, force_closure

RING = np.column_stack([np.cos(np.radians([0, 120, 240])), np.sin(np.radians([0, 120, 240])),
                        np.zeros(3)])


@pytest.mark.parametrize("fn", [force_closure, epsilon])
@pytest.mark.parametrize("points, match", [
    (np.zeros((0, 3)), r"0 contacts .*K >= 1"),
    (np.zeros((2, 0, 3)), r"0 contacts .*K >= 1"),
    (np.zeros((0, 3, 3)), r"0 grasps .*G >= 1"),
])
def test_no_contacts_or_no_grasps_are_named(fn, points, match):
    with pytest.raises(InputError, match=match) as info:
        fn(points, points, 0.5)
    assert info.value.name == "points"


@pytest.mark.parametrize("fn", [force_closure, epsilon])
@pytest.mark.parametrize("valid, match", [
    ([True, False], r"valid must have shape \(3,\) .*got \(2,\)"),
    (np.ones((2, 3), dtype=bool), r"valid must have shape \(3,\) .*got \(2, 3\)"),
    ([1, 0, 1], r"valid must be booleans .*int"),
])
def test_valid_of_the_wrong_length_or_kind_is_named(fn, valid, match):
    with pytest.raises(InputError, match=match) as info:
        fn(RING, RING, 0.5, valid=valid)
    assert info.value.name == "valid"


def test_valid_per_grasp_is_checked_against_the_grasp_count():
    grasps = np.stack([RING, RING])
    assert force_closure(grasps, grasps, 0.5, valid=np.ones((2, 3), dtype=bool)).all()
    with pytest.raises(InputError, match=r"\(3,\) or \(2, 3\) .*got \(3, 3\)"):
        force_closure(grasps, grasps, 0.5, valid=np.ones((3, 3), dtype=bool))


@pytest.mark.parametrize("mu", [1e6 * (1 + 1e-9), 1e100, 1e160, 1e300])
def test_mu_beyond_the_bound_is_refused_not_overflowed(mu):
    # before the bound: force_closure gave False at 1e160 (overflow), Qhull's epsilon 0 at 1e100
    for call in (lambda: force_closure(RING, RING, mu),
                 lambda: epsilon(RING, RING, mu, method="qhull"),
                 lambda: epsilon(RING, RING, mu)):
        with pytest.raises(InputError, match=r"mu must be in \[0, 1e\+06\]"):
            call()


def test_at_the_bound_both_methods_agree_and_the_ring_closes():
    assert MAX_MU == 1e6
    assert force_closure(RING, RING, MAX_MU)
    exact = epsilon(RING, RING, MAX_MU, method="qhull")
    # three coplanar contacts with huge friction: the ball is limited by torques about the
    # plane normal, which grow with mu, so epsilon grows about like mu
    assert exact > 0.1 * MAX_MU and np.isfinite(exact)
    assert epsilon(RING, RING, MAX_MU) == pytest.approx(exact, rel=1e-9)


def test_strings_and_complex_contacts_are_refused():
    with pytest.raises(InputError, match="points must be an array of real numbers"):
        epsilon(RING.astype(str), RING, 0.5)
    with pytest.raises(InputError, match="normals must be an array of real numbers"):
        force_closure(RING, RING + 1j, 0.5)

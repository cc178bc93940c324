"""Force closure against analytic cases (hard-finger point contacts, Coulomb friction) and
against an independent reference (Qhull's facets, HiGHS's linear programme)."""

import numpy as np
import pytest
from scipy.optimize import linprog
from scipy.spatial import ConvexHull

from graspviz.quality import contact_wrenches, force_closure, origin_inside_hull


def equator(angles_deg):
    a = np.radians(angles_deg)
    p = np.column_stack([np.cos(a), np.sin(a), np.zeros_like(a)])
    return p, p.copy()  # on a unit sphere the outward normal is the point itself


@pytest.mark.parametrize("mu", [0.0, 0.3, 1.0, 5.0])
def test_two_antipodal_hard_contacts_on_a_sphere_are_never_in_closure(mu):
    p, n = equator([0, 180])
    assert not force_closure(p, n, mu)
    # the reason: no wrench has a torque about the line through the contacts (rank 5)
    W = contact_wrenches(p, n, mu)
    assert np.linalg.matrix_rank(W) == (5 if mu > 0 else 1)
    assert np.allclose(W[:, 3], 0.0)


def test_two_antipodal_soft_contacts_are_in_closure_with_friction():
    p, n = equator([0, 180])
    assert force_closure(p, n, 0.5, torsion=0.01)
    assert not force_closure(p, n, 0.0, torsion=0.01)  # no friction, no tangential force


def test_three_contacts_120_degrees_apart_close_with_friction_only():
    p, n = equator([0, 120, 240])
    assert force_closure(p, n, 0.5)
    assert not force_closure(p, n, 0.0)


def test_six_contacts_at_cube_face_centres_close_with_friction_only():
    p = np.vstack([np.eye(3), -np.eye(3)]) * 0.05
    n = np.vstack([np.eye(3), -np.eye(3)])
    assert force_closure(p, n, 0.2)
    assert not force_closure(p, n, 0.0)  # every force passes through the centre: no torque


def test_contacts_on_one_side_are_not_in_closure():
    rng = np.random.default_rng(0)
    p = np.column_stack([rng.uniform(-0.04, 0.04, (5, 2)), np.full(5, 0.05)])  # top face
    n = np.tile([0.0, 0.0, 1.0], (5, 1))
    for mu in (0.1, 1.0, 10.0):
        assert not force_closure(p, n, mu)


@pytest.mark.parametrize("mu", [0.2, 0.5, 1.0])
def test_nguyen_planar_two_contacts_on_a_square_close_exactly_when_a_below_mu(mu):
    # square of half-width 1; contacts at (1, a) and (-1, -a) on opposite sides
    for a in np.linspace(0.0, 2.0, 81):
        if abs(a - mu) < 1e-6:
            continue  # the boundary itself is not strictly inside
        p = np.array([[1.0, a], [-1.0, -a]])
        n = np.array([[1.0, 0.0], [-1.0, 0.0]])
        assert force_closure(p, n, mu, centre=np.zeros(2)) == (a < mu), a


def _reference_closure(W):
    """Strict interior by HiGHS: max t with sum(lambda) = 1, W^T lambda = 0, lambda >= t,
    plus full rank."""
    N, d = W.shape
    if np.linalg.matrix_rank(W, tol=1e-9) < d:
        return False
    c = np.zeros(N + 1)
    c[-1] = -1.0
    A_eq = np.zeros((d + 1, N + 1))
    A_eq[:d, :N] = W.T
    A_eq[d, :N] = 1.0
    b_eq = np.zeros(d + 1)
    b_eq[d] = 1.0
    A_ub = np.hstack([-np.eye(N), np.ones((N, 1))])
    res = linprog(c, A_ub=A_ub, b_ub=np.zeros(N), A_eq=A_eq, b_eq=b_eq,
                  bounds=[(0, None)] * N + [(None, None)], method="highs")
    if res.status == 2:  # infeasible: the origin is outside the hull
        return False
    assert res.status == 0, res.message
    return -res.fun > 1e-9


def test_batched_closure_agrees_with_highs_and_qhull_on_random_grasps():
    rng = np.random.default_rng(3)
    G, K = 300, 4
    p = rng.normal(size=(G, K, 3))
    p /= np.linalg.norm(p, axis=-1, keepdims=True)
    n = p + 0.4 * rng.normal(size=p.shape)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    fc = force_closure(p, n, 0.5)
    assert fc.shape == (G,) and 0.2 < fc.mean() < 0.8  # both answers occur
    W = contact_wrenches(p, n, 0.5)
    for g in range(G):
        assert fc[g] == _reference_closure(W[g]), g
        hull = ConvexHull(W[g])
        assert fc[g] == bool(np.all(hull.equations[:, -1] < -1e-9)), g


def test_a_single_grasp_gives_a_bool_and_a_batch_an_array():
    p, n = equator([0, 120, 240])
    assert force_closure(p, n, 0.5) is True
    top = np.array([[0.0, 0.0, 1.0], [0.1, 0.0, 1.0], [0.0, 0.1, 1.0]])  # one side
    out = force_closure(np.stack([p, top]), np.stack([n, np.tile([0, 0, 1.0], (3, 1))]), 0.5)
    assert out.dtype == bool and out.tolist() == [True, False]


def test_contacts_switched_off_by_valid_are_ignored():
    p, n = equator([0, 120, 240, 60])
    assert force_closure(p, n, 0.5, valid=[True, True, True, False])
    assert not force_closure(p, n, 0.5, valid=[True, False, False, True])
    assert force_closure(p[:2], n[:2], 0.5) == force_closure(
        p, n, 0.5, valid=[True, True, False, False])


def test_origin_inside_hull_of_simple_point_sets():
    square = np.array([[[1.0, 1], [1, -1], [-1, 1], [-1, -1]]])
    assert origin_inside_hull(square).tolist() == [True]
    assert origin_inside_hull(square + 1.0).tolist() == [False]   # origin is a vertex
    assert origin_inside_hull(square + 2.0).tolist() == [False]   # outside
    assert origin_inside_hull(np.array([[[1.0, 0], [-1, 0]]])).tolist() == [False]  # a line


def test_bad_input_names_the_value():
    p, n = equator([0, 120, 240])
    with pytest.raises(ValueError, match="mu must be"):
        force_closure(p, n, -0.1)
    with pytest.raises(ValueError, match="normals must have the shape"):
        force_closure(p, n[:2], 0.5)
    with pytest.raises(ValueError, match="non-zero"):
        force_closure(p, np.zeros_like(n), 0.5)
    with pytest.raises(ValueError, match="torque_scale"):
        force_closure(p, n, 0.5, torque_scale=0.0)

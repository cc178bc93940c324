"""Ferrari-Canny epsilon against closed forms and its stated properties."""

import numpy as np
import pytest

from graspviz.quality import contact_wrenches, epsilon, force_closure, friction_cone_edges


@pytest.mark.parametrize("mu", [0.1, 0.5, 1.0, 2.0])
def test_antipodal_contacts_on_a_unit_disc_match_the_closed_form(mu):
    p = np.array([[1.0, 0.0], [-1.0, 0.0]])
    assert epsilon(p, p, mu) == pytest.approx(mu / np.sqrt(2.0 + mu ** 2), rel=1e-12)


def test_disc_epsilon_at_mu_one_half_is_one_third():
    p = np.array([[1.0, 0.0], [-1.0, 0.0]])
    assert epsilon(p, p, 0.5) == pytest.approx(1.0 / 3.0, rel=1e-12)


def test_epsilon_is_positive_exactly_when_in_force_closure():
    rng = np.random.default_rng(5)
    G = 200
    p = rng.normal(size=(G, 4, 3))
    p /= np.linalg.norm(p, axis=-1, keepdims=True)
    n = p + 0.4 * rng.normal(size=p.shape)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    eps = epsilon(p, n, 0.5)
    fc = force_closure(p, n, 0.5)
    assert np.array_equal(eps > 0.0, fc)
    assert fc.any() and not fc.all()


def test_a_rank_deficient_wrench_set_gives_zero_not_an_exception():
    p = np.array([[1.0, 0, 0], [-1.0, 0, 0]])  # antipodal hard contacts: rank 5
    assert epsilon(p, p, 0.8) == 0.0
    one = np.array([[0.0, 0.0, 0.05]])
    assert epsilon(one, np.array([[0.0, 0.0, 1.0]]), 0.5) == 0.0
    assert epsilon(p, p, 0.0) == 0.0  # frictionless: rank 1


def test_epsilon_is_invariant_to_relabelling_the_contacts():
    a = np.radians([0, 100, 230, 300])
    p = np.column_stack([np.cos(a), np.sin(a), [0.3, -0.2, 0.1, 0.0]])
    n = p / np.linalg.norm(p, axis=1, keepdims=True)
    base = epsilon(p, n, 0.6)
    assert base > 0.0
    for perm in ([3, 2, 1, 0], [1, 3, 0, 2]):
        assert epsilon(p[perm], n[perm], 0.6) == pytest.approx(base, rel=1e-10)


def test_epsilon_grows_with_mu():
    a = np.radians([0, 120, 240])
    p = np.column_stack([np.cos(a), np.sin(a), np.zeros(3)])
    values = [epsilon(p, p, mu) for mu in (0.1, 0.2, 0.4, 0.8, 1.6)]
    assert values[0] > 0.0
    assert all(b > a for a, b in zip(values, values[1:], strict=False))


def test_epsilon_depends_on_the_torque_scale_as_documented():
    # with forces only bounding the ball, a larger rho shrinks the torque axes: epsilon
    # can only go down when rho grows and the torque axes limit it
    p = np.vstack([np.eye(3), -np.eye(3)]) * 0.05
    n = np.vstack([np.eye(3), -np.eye(3)])
    small, large = epsilon(p, n, 0.5, torque_scale=0.05), epsilon(p, n, 0.5, torque_scale=0.5)
    assert large < small


def test_cone_edges_have_normal_component_one_and_slope_mu():
    n = np.array([[0.0, 0.0, 1.0], [0.6, 0.0, 0.8]])
    edges = friction_cone_edges(n, 0.4, n_edges=8)
    assert edges.shape == (2, 8, 3)
    along = np.einsum("ked,kd->ke", edges, -n)
    assert np.allclose(along, 1.0)
    tangential = edges + n[:, None, :]
    assert np.allclose(np.linalg.norm(tangential, axis=-1), 0.4)


def test_wrench_torques_use_the_centre_and_scale():
    p = np.array([[0.1, 0.0, 0.0]])
    n = np.array([[1.0, 0.0, 0.0]])
    W = contact_wrenches(p, n, 0.0, centre=np.zeros(3), torque_scale=0.1)
    assert np.allclose(W[:, :3], [-1.0, 0.0, 0.0]) and np.allclose(W[:, 3:], 0.0)
    W = contact_wrenches(np.array([[0.1, 0.05, 0.0]]), n, 0.0, centre=np.zeros(3),
                         torque_scale=0.1)
    # r x f = (0.1, 0.05, 0) x (-1, 0, 0) = (0, 0, 0.05); / rho
    assert np.allclose(W[0, 3:], [0.0, 0.0, 0.5])


def test_joggled_hulls_agree_with_exact_ones():
    rng = np.random.default_rng(7)
    p = rng.normal(size=(60, 5, 3))
    p /= np.linalg.norm(p, axis=-1, keepdims=True)
    n = p + 0.3 * rng.normal(size=p.shape)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    exact = epsilon(p, n, 0.5, method="qhull")
    joggled = epsilon(p, n, 0.5, method="qhull", joggle=True)
    assert exact.max() > 0 and np.allclose(joggled, exact, atol=1e-9)

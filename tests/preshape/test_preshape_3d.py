"""Tests of graspviz.preshape.hand3d, .chains and .closing: seed 000's objective on
Pinocchio hands."""

from __future__ import annotations

import numpy as np
import pytest

from graspviz import preshape as ps
from graspviz.contact import chains as chains_module
from graspviz.contact.chains import closing_chains
from graspviz.objects import Cylinder
from graspviz.preshape.closing import (
    close_sampling,
    close_thetas,
    closed_points,
    objective_3d,
    penetrating_at_rest,
)
from graspviz.preshape.hand3d import axis_in_palm
from graspviz.robots import load_hand

FINGERS = ["index", "middle", "ring", "little"]


@pytest.fixture(scope="module")
def humanlike():
    return load_hand("humanlike")


def planar_in_object_frame(wrap: ps.Wrap) -> np.ndarray:
    """Planar joints (4, 4, 3) in the object frame (z = axis, x from the axis to the palm)."""
    e = wrap.axis_direction
    x_o = np.array([0.0, 0.0, -1.0])  # paper frame: the palm is at -z from the axis
    R = np.column_stack([x_o, np.cross(e, x_o), e])
    return (wrap.joints - wrap.axis_point) @ R


def world_to_object(points: np.ndarray, obj: Cylinder) -> np.ndarray:
    T = np.linalg.inv(obj.T_object_to_world)
    return points @ T[:3, :3].T + T[:3, 3]


@pytest.mark.parametrize("radius", [0.02, 0.0255, 0.035])
def test_humanlike_hand_agrees_with_planar_model_within_2_mm(humanlike, radius):
    rng = np.random.default_rng(3)
    obj = Cylinder(radius=radius)
    placements = [(ps.optimize_power_grasp(radius).x, ps.optimize_power_grasp(radius).alpha)]
    placements += [(rng.uniform(0.0, 0.03), rng.uniform(-0.6, 0.6)) for _ in range(4)]
    for x, alpha in placements:
        planar = ps.wrap_hand(x, alpha, radius)
        w3 = ps.wrap_hand_3d(humanlike, obj, x, alpha)
        j3 = world_to_object(w3.joints, obj)
        jp = planar_in_object_frame(planar)
        for i, f in enumerate(FINGERS):
            k = w3.finger_names.index(f)
            assert np.max(np.linalg.norm(j3[k] - jp[i], axis=1)) < 0.002, (f, x, alpha)
        # the 3-D joints come from Pinocchio at the returned q
        centres = humanlike.joint_centres(w3.q, w3.T_hand_to_world)
        for k, f in enumerate(w3.finger_names):
            np.testing.assert_allclose(centres[f][-4:], w3.joints[k], atol=1e-9)


def test_humanlike_optimum_matches_planar_optimum(humanlike):
    """Both minima: the human-like hand's four fingers are Table 1's (exact reading)."""
    res3 = ps.optimize_power_grasp_3d(humanlike, Cylinder(radius=0.0255))
    planar = ps.optimize_power_grasp(0.0255)
    assert res3.converged and len(res3.minima) == len(planar.minima) == 2
    for m3, mp in zip(res3.minima, planar.minima, strict=True):
        assert m3.objective == pytest.approx(mp.objective, rel=1e-6)
        assert m3.x == pytest.approx(mp.x, abs=2e-4)
        assert m3.alpha == pytest.approx(mp.alpha, abs=np.radians(0.05))
        assert m3.human_diagonal == mp.human_diagonal
        fingers = [m3.wrap.finger_names.index(f) for f in FINGERS]
        np.testing.assert_array_equal(m3.wrapped[fingers], mp.wrapped)
        np.testing.assert_allclose(m3.wrap.sweep[fingers], mp.wrap.sweep, atol=2e-3)


@pytest.mark.parametrize("name", ["humanlike", "allegro"])
def test_closed_hand_never_penetrates_and_touches(name):
    hand = load_hand(name)
    obj = Cylinder(radius=0.03)
    res = ps.optimize_power_grasp_3d(hand, obj, include_thumb=True)
    w = res.wrap
    assert w.joints.shape[0] == len(hand.finger_names)
    # every link centre segment at least r + t/2 from the axis (dense 3-D sampling)
    e = obj.axis
    c = obj.T_object_to_world[:3, 3]
    t = np.linspace(0, 1, 300)[:, None]
    for k in range(w.joints.shape[0]):
        for j in range(w.joints.shape[1] - 1):
            seg = w.joints[k, j] + t * (w.joints[k, j + 1] - w.joints[k, j])
            d = seg - c
            dist = np.linalg.norm(d - (d @ e)[:, None] * e, axis=1)
            assert dist.min() >= w.link_bounds[k, j] - 1e-6
    assert np.all(w.q >= hand.lower - 1e-12) and np.all(w.q <= hand.upper + 1e-12)
    assert w.contact.any()


def test_bad_object_radius_is_a_clear_error(humanlike):
    class Bad:
        radius = float("nan")
        T_object_to_world = np.eye(4)

    with pytest.raises(ValueError, match="radius"):
        ps.optimize_power_grasp_3d(humanlike, Bad())


# ---------------------------------------------------------------------------------------
# The closed-form contact of planar fingers against the general sampling path
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["humanlike", "allegro"])
def test_planar_fast_path_agrees_with_fine_sampling_on_random_placements(name):
    hand = load_hand(name)
    chains = closing_chains(hand)
    planar = [k for k, pf in enumerate(chains.planar) if pf is not None]
    # both hands' four fingers are planar chains; so is the human-like thumb
    assert [chains.names[k] for k in planar] == [
        f for f in chains.names if f != "thumb" or name == "humanlike"
    ]
    rng = np.random.default_rng(2024)
    n_contacts = 0
    for _ in range(25):
        radius = rng.uniform(0.015, 0.045)
        obj = Cylinder(radius=radius)
        x, alpha = rng.uniform(-0.01, 0.08), rng.uniform(-0.8, 0.8)
        c0, e = axis_in_palm(hand, chains, radius, x, alpha)
        fast, fast_contact = close_thetas(chains, planar, c0, e, radius)
        # the reference: sampling refined to (1/63)**6 of each joint's range (~1e-11 rad)
        ref, ref_contact = close_sampling(chains, planar, c0, e, radius, n_samples=64,
                                              n_rounds=6)
        np.testing.assert_array_equal(fast_contact, ref_contact)
        np.testing.assert_allclose(fast, ref, atol=1e-8)
        pts_fast = closed_points(chains, fast, planar)
        pts_ref = closed_points(chains, ref, planar)
        assert np.max(np.linalg.norm(pts_fast - pts_ref, axis=-1)) < 1e-6
        # the objective without building points equals the distances of the 3-D points,
        # unless the placement puts the object through a finger (then no grasp: inf)
        rel = pts_fast[:, :-1] - c0
        dist = np.linalg.norm(rel - (rel @ e)[..., None] * e, axis=-1)
        rest = chains.points[planar]
        t = np.linspace(0, 1, 400)[:, None, None, None]
        seg = rest[None, :, :-1] + t * (rest[None, :, 1:] - rest[None, :, :-1]) - c0
        gaps = np.linalg.norm(seg - (seg @ e)[..., None] * e, axis=-1).min(axis=0)
        cut = np.any(gaps < radius + 0.5 * chains.thickness[planar] - 1e-7)
        np.testing.assert_array_equal(penetrating_at_rest(chains, planar, c0, e, radius).any(),
                                      cut)
        expected = np.inf if cut else pytest.approx(dist.sum(), abs=1e-12)
        assert objective_3d(chains, planar, c0, e, radius) == expected
        # and the public wrap agrees with the all-sampling one at its default resolution
        # (3e-5 rad per joint; an early joint's error moves where the next one touches)
        w_auto = ps.wrap_hand_3d(hand, obj, x, alpha)
        w_samp = ps.wrap_hand_3d(hand, obj, x, alpha, method="sampling")
        assert np.max(np.linalg.norm(w_auto.joints - w_samp.joints, axis=-1)) < 1e-4
        n_contacts += int(fast_contact.sum())
    assert n_contacts > 50  # the placements exercise contacts, not just joint limits


def test_allegro_thumb_falls_back_to_sampling_and_optimum_matches_sampling():
    hand = load_hand("allegro")
    chains = closing_chains(hand)
    assert chains.planar[chains.names.index("thumb")] is None  # joint 13's axis differs
    obj = Cylinder(radius=0.0255)
    fast = ps.optimize_power_grasp_3d(hand, obj)
    slow = ps.optimize_power_grasp_3d(hand, obj, method="sampling")
    assert fast.objective == pytest.approx(slow.objective, abs=1e-5)
    assert fast.x == pytest.approx(slow.x, abs=2e-4)
    # the Allegro's minimum lies at alpha near 0, where Eq. 1 is nearly flat in alpha
    assert fast.alpha == pytest.approx(slow.alpha, abs=np.radians(0.5))
    with pytest.raises(ValueError, match="method"):
        ps.wrap_hand_3d(hand, obj, 0.0, 0.0, method="fast")


def test_chain_cache_is_not_fooled_by_a_reused_id_or_a_changed_hand():
    humanlike, allegro = load_hand("humanlike"), load_hand("allegro")
    stale = closing_chains(humanlike)
    # what a garbage-collected hand whose id the Allegro now has would have left behind
    chains_module._CLOSING[id(allegro)] = chains_module._CLOSING[id(humanlike)]
    chains = closing_chains(allegro)
    assert chains is not stale and chains.names == allegro.finger_names
    assert chains.points.shape[0] == 4
    # a changed q_open is a changed hand
    humanlike.q_open = humanlike.q_open.copy()
    humanlike.q_open[humanlike.q_index("index_pip")] = 0.3
    again = closing_chains(humanlike)
    assert again is not stale
    assert again.planar[again.names.index("index")] is None  # bent at q_open: not straight
    # the entry goes away with its hand
    key = id(allegro)
    del allegro, chains
    import gc

    gc.collect()
    assert key not in chains_module._CLOSING or chains_module._CLOSING[key][0]() is not None

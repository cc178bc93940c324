"""d_z by hand, the alternative criteria, scaling and ranking."""

from types import SimpleNamespace

import numpy as np
import pytest

from graspviz import objects
from graspviz.human import (
    FINGERS,
    HumanReference,
    d_z,
    euclidean_distance,
    human_reference,
    nearest_distance,
    process,
    rank,
    rank_order,
    rate,
    synthetic_recordings,
)


def test_d_z_by_hand():
    g = np.array([[0, 0, 0.05], [0, 0, 0.04], [0, 0, 0.02], [0, 0, 0.00], [0, 0, -0.02]])
    h = np.array([[9, 9, 0.06], [9, 9, 0.04], [9, 9, 0.00], [9, 9, 0.01], [9, 9, -0.02]])
    # differences in z: -0.01, 0, 0.02, -0.01, 0 -> sqrt(1e-4 + 4e-4 + 1e-4) = sqrt(6e-4)
    assert d_z(g, h) == pytest.approx(np.sqrt(6e-4), rel=1e-12)
    assert d_z(np.stack([g, h]), h).tolist() == pytest.approx([np.sqrt(6e-4), 0.0])
    # only heights count: moving every x and y changes nothing
    assert d_z(g + [0.3, -0.2, 0.0], h) == pytest.approx(d_z(g, h))


def test_euclidean_and_nearest_by_hand():
    g = np.zeros((2, 3))
    h = np.array([[0.03, 0.04, 0.0], [0.0, 0.0, 0.0]])   # 5 cm and 0
    assert euclidean_distance(g, h) == pytest.approx(0.05)
    grasps = np.array([h, h + [0.0, 0.0, 0.01]])
    assert nearest_distance(g, grasps) == pytest.approx(0.05)
    grasps = np.array([h + 1.0, np.zeros((2, 3))])
    assert nearest_distance(g, grasps) == 0.0


def _hyp(tips, names=FINGERS):
    return SimpleNamespace(fingertips=np.asarray(tips, dtype=float), finger_names=names)


def _reference(mean):
    mean = np.asarray(mean, dtype=float)
    return HumanReference(mean, mean[None], "box", np.ones(3), np.ones(3), 0, "synthetic: test")


def test_rate_matches_fingers_by_name_for_a_four_finger_hand():
    human = _reference(np.column_stack([np.zeros((5, 2)), [0.01, 0.02, 0.03, 0.04, 0.05]]))
    allegro = ("thumb", "index", "middle", "ring")
    hyp = _hyp(np.column_stack([np.zeros((4, 2)), [0.0, 0.02, 0.03, 0.04]]), allegro)
    assert rate([hyp], human)[0] == pytest.approx(0.01)   # the little finger is not compared


def test_ranking_is_a_pure_function_of_the_ratings():
    ratings = np.array([0.3, 0.1, 0.2, 0.1, 0.5])
    order = rank_order(ratings)
    assert order.tolist() == [1, 3, 2, 0, 4]               # ties keep their input order
    rng = np.random.default_rng(0)
    human = _reference(rng.normal(0, 0.02, (5, 3)))
    hyps = [_hyp(rng.normal(0, 0.02, (5, 3))) for _ in range(30)]
    ranked = rank(hyps, human)
    r = rate(hyps, human)
    assert np.array_equal(ranked.order, rank_order(r))
    assert [id(h) for h in ranked] == [id(hyps[i]) for i in rank_order(r)]
    assert np.all(np.diff(ranked.ratings) >= 0)
    # a permuted input gives the same ranked hypotheses
    perm = rng.permutation(30)
    again = rank([hyps[i] for i in perm], human)
    assert np.allclose(again.ratings, ranked.ratings)


def test_reference_scaling_about_the_centre_of_mass():
    recs = synthetic_recordings("cylinder", n_participants=1, n_trials=10, seed=0)
    grasps = [process(r) for r in recs]
    small = objects.Cylinder(radius=0.0315, height=0.122)
    ref = human_reference(grasps, small)
    assert ref.is_synthetic and "seed=0" in ref.source
    truth = np.array([r.truth.contacts for r in recs])
    touched = np.array([r.truth.touching for r in recs])
    expected = np.array([truth[touched[:, i], i].mean(axis=0) for i in range(5)])
    assert np.allclose(ref.mean, expected, atol=5e-4)
    big = objects.Cylinder(radius=0.045, height=0.2)
    scaled = ref.scaled_to(big)
    factor = np.array([0.045 / 0.0315, 0.045 / 0.0315, 0.2 / 0.122])
    assert np.allclose(scaled.mean, ref.mean * factor)
    # contacts on the small cylinder's side land on the big one's side
    assert np.allclose(np.linalg.norm(scaled.mean[:, :2], axis=1), 0.045, atol=1e-3)
    with pytest.raises(ValueError, match="cannot be scaled"):
        ref.scaled_to(objects.Box())


def test_unknown_criterion_is_refused():
    with pytest.raises(ValueError, match="criterion must be one of"):
        rate([_hyp(np.zeros((5, 3)))], _reference(np.zeros((5, 3))), "manhattan")

"""Seed 002's Figure 3 finding measured on the synthetic participants, checked against a
brute-force reranking of the hypotheses."""

import numpy as np
import pytest

from graspviz.errors import InputError
from graspviz.experiments.figure3 import figure3_finding
from graspviz.human import paper_object, process, synthetic_recordings


@pytest.fixture(scope="module")
def finding(cylinder_hypotheses, box_hypotheses):
    hyps = {"cylinder": (cylinder_hypotheses[0], cylinder_hypotheses[1].hypotheses),
            "box": (box_hypotheses[0], box_hypotheses[1].hypotheses)}
    return hyps, figure3_finding(hyps, seeds=range(5))      # what lesson 08 computes


def test_each_case_is_the_brute_force_best_five(finding):
    hyps, f = finding
    assert len(f) == 2 * 5 * 5 and f.n_best == 5
    for kind, (obj, H) in hyps.items():
        top = obj.size_z / 2 if kind == "box" else obj.height / 2
        tips = np.array([h.fingertips for h in H])                       # (N, 5, 3)
        for seed in (0, 1):
            grasps = [process(r) for r in synthetic_recordings(kind, seed=seed)]
            for p in range(5):
                # the participant's mean contact per finger over the trials it touched in
                mine = [g for g in grasps if g.participant == p]
                z = np.array([[g.contacts[i, 2] if g.touching[i] else np.nan
                               for i in range(5)] for g in mine])
                human_z = np.nanmean(z, axis=0)          # the recorded object is the rated one
                d = np.sqrt(np.nansum((tips[:, :, 2] - human_z) ** 2, axis=1))
                order = np.argsort(d, kind="stable")[:5]
                case = next(c for c in f.cases
                            if (c.kind, c.seed, c.participant) == (kind, seed, p))
                expected = tips[order, :, 2].mean(axis=1) / top
                assert np.allclose(case.best_heights, expected), (kind, seed, p)
                assert np.allclose(case.best_ratings, d[order])
                assert case.human_height == pytest.approx(np.nanmean(human_z) / top)
                assert case.between == bool(np.all((expected > 0) & (expected < 1)))


def test_the_best_follow_the_participants_own_height(finding):
    # Eq. 3 rates heights only: where the best sit is where the participant held the object.
    # Lesson 08 says so on these 50 cases: the finding only where the participant held the
    # object above its centre of mass, and a little over half of them did.
    _, f = finding
    assert not any(c.between for c in f.cases if c.human_height <= 0.0)
    assert sum(c.between for c in f.cases if c.human_height > 0.0) >= 0.8 * f.human_above
    assert 0.5 < f.human_above / len(f) < 0.7
    hb = np.array([c.best_heights.mean() for c in f.cases])
    hh = np.array([c.human_height for c in f.cases])
    assert np.corrcoef(hh, hb)[0, 1] > 0.9
    assert f.human_above < len(f)                      # not every participant holds high
    assert 0 < f.n_between < len(f)
    assert f"in {f.n_between} of {len(f)}" in f.summary()
    assert len(f.table().splitlines()) == len(f) + 1


def test_bad_inputs_are_refused(finding):
    hyps, _ = finding
    with pytest.raises(InputError, match="synthetic human grasps of"):
        figure3_finding({"sphere": hyps["box"]})
    with pytest.raises(InputError, match="fewer than n_best"):
        figure3_finding({"box": (hyps["box"][0], hyps["box"][1][:3])})
    with pytest.raises(InputError, match="at least one"):
        figure3_finding({})
    assert paper_object("box").kind == "box"

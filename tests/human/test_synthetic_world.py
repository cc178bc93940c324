"""The synthetic participants: grasp heights with no preference built in, and grasps that
pass the physical checks (on the surface, nothing inside the object or the table)."""

import numpy as np
import pytest
from scipy import stats

import graspviz.human.synthetic as synthetic
from graspviz.errors import InputError
from graspviz.human import paper_object, synthetic_recordings
from graspviz.human.synthetic import PAD_RADIUS, grasp_height_range


def test_the_height_range_is_where_the_hand_fits_on_the_side():
    # by hand: the cylinder is 122 mm high, the box 154 mm; index - 3 spacings >= bottom + 10
    low, high = grasp_height_range(paper_object("cylinder"), 0.019)
    assert (low, high) == pytest.approx((-0.061 + 0.010 + 0.057, 0.061 - 0.010))
    low, high = grasp_height_range(paper_object("box"), 0.017)
    assert (low, high) == pytest.approx((-0.077 + 0.010 + 0.051, 0.077 - 0.010))
    with pytest.raises(InputError, match="does not fit"):
        grasp_height_range(paper_object("cylinder"), 0.04)


def _participants(kind, seeds):
    """Per participant: the mean index height and finger spacing from the generator's
    truth (mean over the trials), m."""
    out = []
    for seed in seeds:
        recs = synthetic_recordings(kind, n_participants=5, n_trials=3, seed=seed)
        for p in range(5):
            c = np.array([r.truth.contacts for r in recs if r.participant == p])
            index = c[:, 1, 2].mean()
            spacing = (c[:, 1, 2] - c[:, 4, 2]).mean() / 3
            out.append((index, spacing, c[:, :, 2].mean()))
    return np.array(out)


@pytest.mark.parametrize("kind", ["cylinder", "box"])
def test_preferred_heights_spread_uniformly_over_the_range_with_no_pull_to_the_top(kind):
    obj = paper_object(kind)
    P = _participants(kind, range(20))                     # 100 participants
    frac = np.array([(i - grasp_height_range(obj, s)[0]) /
                     np.subtract(*grasp_height_range(obj, s)[::-1]) for i, s, _ in P])
    assert frac.min() > -0.1 and frac.max() < 1.1          # trial noise of 1 mm at most
    assert stats.kstest(np.clip(frac, 0, 1), "uniform").pvalue > 0.01
    # the participants' mean fingertip heights fall below the centre of mass about as often
    # as the range allows (cylinder: index 6-51 mm, mean ~25 mm lower: ~40 % below)
    below = np.mean(P[:, 2] < 0.0)
    assert 0.25 < below < 0.6, below


@pytest.mark.parametrize("kind", ["cylinder", "box"])
def test_the_grasps_touch_the_surface_and_nothing_enters_the_object_or_the_table(
        kind, monkeypatch):
    monkeypatch.setattr(synthetic, "MARKER_NOISE", 0.0)     # the same paths, noise-free
    obj = paper_object(kind)
    top = obj.bounds()[1][2]
    for seed in range(3):
        for r in synthetic_recordings(kind, seed=seed):
            truth = r.truth
            # contacts on the surface, on the side, a pad's radius from its edges
            assert np.abs(obj.signed_distance(truth.contacts)).max() < 1e-12
            z = truth.contacts[:, 2]
            assert z.min() >= -top + PAD_RADIUS - 1e-12 and z.max() <= top - PAD_RADIUS + 1e-12
            # every pad (nail marker less its offset) outside the object until contact
            c = int(truth.contact_frames.max())
            posed = obj.with_pose(r.T_object_to_world)
            m = r.fingertips[:c + 1]
            pads = posed.signed_distance(m.reshape(-1, 3)).reshape(m.shape[:2]) \
                - r.marker_offsets
            assert pads.min() > -1e-5, (r.source, pads.min())
            # touching pads end on the surface, the hovering one 12 mm off
            assert np.allclose(pads[-1][truth.touching], 0.0, atol=1e-5)
            assert np.allclose(pads[-1][~truth.touching], 0.012, atol=1e-5)
            # nothing below the table (z = 0): pads and the wrist
            assert (m[..., 2] - r.marker_offsets).min() >= -1e-9, r.source
            assert r.wrist[:, 2].min() > 0.02

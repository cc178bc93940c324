"""Processing recordings as the paper describes, on synthetic recordings with known truth."""

import numpy as np
import pytest
from scipy import signal

from graspviz import objects
from graspviz.errors import SegmentationError
from graspviz.human import Recording, process, synthetic_recordings


@pytest.fixture(scope="module", params=["cylinder", "box"])
def processed(request):
    recs = synthetic_recordings(request.param, n_participants=5, n_trials=10, seed=0)
    return recs, [process(r) for r in recs]


def test_contact_frames_within_two_frames_and_positions_within_one_millimetre(processed):
    recs, grasps = processed
    n_checked = 0
    for r, g in zip(recs, grasps, strict=True):
        truth = r.truth
        assert np.all(np.abs(g.contact_frames - truth.contact_frames) <= 2), r.source
        err = np.linalg.norm(g.contacts - truth.contacts, axis=1)
        assert np.all(err[truth.touching] < 1e-3), (r.source, err)
        n_checked += int(truth.touching.sum())
    assert n_checked > 200


def test_the_half_centimetre_criterion_finds_which_fingers_touch(processed):
    recs, grasps = processed
    assert any(not r.truth.touching.all() for r in recs)  # some little fingers hover
    for r, g in zip(recs, grasps, strict=True):
        assert np.array_equal(g.touching, r.truth.touching), r.source


def test_segmentation_brackets_the_transport(processed):
    recs, grasps = processed
    for r, g in zip(recs, grasps, strict=True):
        assert g.movement_start < g.movement_end <= g.transport_end
        assert g.transport_end - g.movement_end < g.window
        assert g.wrist_speed[g.movement_start] >= 0.1 > g.wrist_speed[g.movement_end]
        assert np.all(g.wrist_speed[g.movement_start:g.movement_end] >= 0.1)
        # the end of transport is the slowest wrist sample of its window
        w = g.wrist_speed[g.movement_end:g.movement_end + g.window]
        assert g.wrist_speed[g.transport_end] == w.min()
        # the wrist stops within a few frames of the generator's stop and contacts follow
        # (its speed is below the noise for the last few frames before it stops and the 10
        # it rests, so the minimum lands anywhere there)
        assert abs(g.transport_end - r.truth.transport_end_frame) <= 20
        assert np.all(g.contact_frames >= g.transport_end)
        assert g.is_synthetic and "seed=0" in g.source


def minimum_jerk_reach(rate: float) -> Recording:
    """A noiseless minimum-jerk reach of D = 0.3 m in T = 1 s starting at 0.3 s, sampled at
    ``rate`` (Hz), the fingertips 5 cm off the wrist."""
    t = np.arange(0, 1.6, 1 / rate)
    s = np.clip((t - 0.3) / 1.0, 0, 1)
    y = 0.3 * s ** 3 * (10 - 15 * s + 6 * s ** 2)
    wrist = np.column_stack([0 * t, y, 0 * t])
    tips = np.repeat(wrist[:, None, :], 5, axis=1) + 0.05
    return Recording(wrist, tips, objects.Sphere(radius=0.01),
                     objects.pose_xyz_yaw(0, 1.0, 0, 0), rate=rate, source="recorded: test")


def test_movement_thresholds_on_a_noiseless_minimum_jerk_reach():
    # D = 0.3 m in T = 1 s: the 0.1 m/s threshold is crossed at 0.11975 s and 0.88025 s
    rate = 240.0
    rec = minimum_jerk_reach(rate)
    g = process(rec)
    assert abs(g.movement_start / rate - (0.3 + 0.11975)) <= 1.5 / rate
    assert abs(g.movement_end / rate - (0.3 + 0.88025)) <= 1.5 / rate
    assert not g.touching.any()  # the sphere is 1 m away


def test_a_recording_without_movement_is_a_clear_error():
    n = 300
    rec = Recording(np.zeros((n, 3)), np.zeros((n, 5, 3)), objects.Box(), source="recorded: x")
    with pytest.raises(SegmentationError, match="never reaches 0.1 m/s") as info:
        process(rec)
    assert info.value.peak_speed == pytest.approx(0.0, abs=1e-12)


def test_the_one_pass_filter_segments_like_the_zero_phase_default():
    # 100 synthetic recordings (both objects, 5 participants x 10 trials). The causal filter
    # delays slow movements by its zero-frequency group delay (3.55 frames at 240 Hz) and,
    # run once, leaves the speed noisy enough to dip back under 0.1 m/s just after the
    # crossing. Uncompensated, the start came 1-8 frames late (4 of 100 beyond 5 frames);
    # started from a zero state it reported a movement of a few frames at the start.
    b, a = signal.butter(2, 15, fs=240)
    delay = float(signal.group_delay((b, a), w=[0.01], fs=240)[1][0])
    assert delay == pytest.approx(3.55, abs=0.01)
    recs = synthetic_recordings("cylinder", seed=0) + synthetic_recordings("box", seed=0)
    assert len(recs) == 100
    d_start, d_end, d_contact = [], [], []
    for r in recs:
        g0, g1 = process(r), process(r, zero_phase=False)
        d_start.append(g1.movement_start - g0.movement_start)
        d_end.append(g1.movement_end - g0.movement_end)
        # the segmentation's own invariants hold on the speed it reports
        assert g1.wrist_speed[g1.movement_start] >= 0.1 > g1.wrist_speed[g1.movement_end]
        assert np.all(g1.wrist_speed[g1.movement_start:g1.movement_end] >= 0.1), r.source
        # contacts are found in the recording's time too, and at the right places
        truth = r.truth
        d_contact.append(np.abs(g1.contact_frames - truth.contact_frames).max())
        assert np.array_equal(g1.touching, truth.touching), r.source
        err = np.linalg.norm(g1.contacts - truth.contacts, axis=1)
        assert np.all(err[truth.touching] < 1e-3), (r.source, err)
    d_start, d_end = np.array(d_start), np.array(d_end)
    assert np.all(np.abs(d_start) <= 5), d_start
    assert np.all(np.abs(d_end) <= 5), d_end
    assert abs(np.median(d_start)) <= 1 and abs(np.median(d_end)) <= 1  # no lag left
    assert max(d_contact) <= 3


def test_the_advance_keeps_a_recording_that_ends_moving_an_error():
    # the advanced samples hold the last value; a wrist still moving at the recording's
    # end must still be refused, not given an end in the held samples
    rate = 240.0
    t = np.arange(0, 1.0, 1 / rate)
    y = 0.5 * np.clip(t - 0.3, 0, None)  # 0.5 m/s from 0.3 s to the end
    wrist = np.column_stack([0 * t, y, 0 * t])
    tips = np.repeat(wrist[:, None, :], 5, axis=1) + 0.05
    rec = Recording(wrist, tips, objects.Sphere(radius=0.01),
                    objects.pose_xyz_yaw(0, 1.0, 0, 0), rate=rate, source="recorded: test")
    for zero_phase in (True, False):
        with pytest.raises(SegmentationError, match="does not slow below"):
            process(rec, zero_phase=zero_phase)


def test_the_one_pass_thresholds_on_a_noiseless_minimum_jerk_reach():
    # as the zero-phase test above: crossings at 0.3 + 0.11975 s and 0.3 + 0.88025 s; the
    # advance by round(2 x 3.55) = 7 frames leaves 0.11 frame of lag and the second pass's
    # phase at the reach's frequencies, so within 1.5 frames
    rate = 240.0
    rec = minimum_jerk_reach(rate)
    g = process(rec, zero_phase=False)
    assert abs(g.movement_start / rate - (0.3 + 0.11975)) <= 1.5 / rate
    assert abs(g.movement_end / rate - (0.3 + 0.88025)) <= 1.5 / rate

"""The paper's low-pass filter against scipy.signal reference responses."""

import numpy as np
import pytest
from scipy import signal

from graspviz.human import butterworth, group_delay, lowpass, speeds, winter_cutoff


def test_coefficients_match_the_published_butter_2_15_240():
    b, a = butterworth(240.0)
    assert np.allclose(b, [0.02995458, 0.05990916, 0.02995458], atol=1e-8)
    assert np.allclose(a, [1.0, -1.45424359, 0.57406192], atol=1e-8)


def _gain(x_filtered, x, n_skip):
    core = slice(n_skip, -n_skip)
    return np.std(x_filtered[core]) / np.std(x[core])


@pytest.mark.parametrize("f, one_pass", [(2.0, None), (15.0, 0.7071), (30.0, None)])
def test_single_pass_and_zero_phase_gains_match_freqz(f, one_pass):
    rate = 240.0
    t = np.arange(0, 20.0, 1 / rate)
    x = np.sin(2 * np.pi * f * t)
    b, a = butterworth(rate)
    _, h = signal.freqz(b, a, worN=[f], fs=rate)
    expected = abs(h[0])
    if one_pass is not None:
        assert expected == pytest.approx(one_pass, abs=1e-4)
    assert _gain(lowpass(x, rate, zero_phase=False), x, 480) == pytest.approx(expected, rel=2e-3)
    assert _gain(lowpass(x, rate), x, 480) == pytest.approx(expected ** 2, rel=2e-3)


def test_zero_phase_is_minus_3_db_near_12_hz_and_winter_puts_it_at_15():
    rate = 240.0
    freqs = np.linspace(5, 25, 2001)
    b, a = butterworth(rate)
    _, h = signal.freqz(b, a, worN=freqs, fs=rate)
    f3 = freqs[np.argmin(np.abs(np.abs(h) ** 2 - 1 / np.sqrt(2)))]
    assert f3 == pytest.approx(12.1, abs=0.1)
    assert winter_cutoff(15.0) == pytest.approx(15.0 / (np.sqrt(2) - 1) ** 0.25)
    assert winter_cutoff(15.0) == pytest.approx(18.7, abs=0.05)
    bw, aw = butterworth(rate, winter=True)
    _, hw = signal.freqz(bw, aw, worN=[15.0], fs=rate)
    # Winter's factor comes from the analogue filter; the bilinear transform's warping
    # leaves the digital pair 0.713 at 15 Hz instead of 0.707
    assert abs(hw[0]) ** 2 == pytest.approx(1 / np.sqrt(2), abs=0.01)
    t = np.arange(0, 20.0, 1 / rate)
    x = np.sin(2 * np.pi * 15.0 * t)
    assert _gain(lowpass(x, rate, winter=True), x, 480) == pytest.approx(abs(hw[0]) ** 2,
                                                                         rel=3e-3)


def test_zero_phase_equals_scipy_filtfilt_and_has_no_lag():
    rng = np.random.default_rng(0)
    x = np.cumsum(rng.normal(size=(500, 3)), axis=0)
    b, a = signal.butter(2, 15, fs=240)
    assert np.allclose(lowpass(x, 240.0), signal.filtfilt(b, a, x, axis=0))
    t = np.arange(0, 4, 1 / 240)
    bump = np.exp(-((t - 2.0) / 0.2) ** 2)
    assert np.argmax(lowpass(bump, 240.0)) == np.argmax(bump)       # zero phase
    assert np.argmax(lowpass(bump, 240.0, zero_phase=False)) > np.argmax(bump)  # lags


def test_speeds_of_a_uniform_motion():
    t = np.arange(0, 1, 1 / 240)[:, None]
    p = np.hstack([0.3 * t, 0.4 * t, 0 * t])
    assert np.allclose(speeds(p, 240.0), 0.5)


def test_cutoff_above_nyquist_is_refused():
    with pytest.raises(ValueError, match="Nyquist"):
        butterworth(240.0, cutoff=130.0)
    with pytest.raises(ValueError, match="more than"):
        lowpass(np.zeros(5), 240.0)


def test_the_one_pass_filter_starts_in_the_first_samples_steady_state():
    # a marker resting 0.3 m from the origin stays there (from a zero state the filter's
    # output would climb from 0 to 0.3 m in the first frames)
    x = np.tile([0.03, 0.3, 0.05], (200, 1))
    assert np.allclose(lowpass(x, 240.0, zero_phase=False), x, atol=1e-12)
    marker = np.tile([[0.03, 0.3, 0.05]], (200, 5, 1))                 # (T, 5, 3) too
    assert np.allclose(lowpass(marker, 240.0, zero_phase=False), marker, atol=1e-12)
    # and it is scipy's lfilter started from lfilter_zi scaled by the first sample
    rng = np.random.default_rng(1)
    y = 0.2 + np.cumsum(rng.normal(0.0, 1e-3, size=(300, 3)), axis=0)
    b, a = signal.butter(2, 15, fs=240)
    ref = np.column_stack([signal.lfilter(b, a, y[:, k], zi=signal.lfilter_zi(b, a) * y[0, k])[0]
                           for k in range(3)])
    assert np.allclose(lowpass(y, 240.0, zero_phase=False), ref)


@pytest.mark.parametrize("rate, cutoff, winter", [(240.0, 15.0, False), (240.0, 15.0, True),
                                                  (100.0, 10.0, False)])
def test_group_delay_is_scipys_at_low_frequency_and_the_lag_of_a_ramp(rate, cutoff, winter):
    b, a = butterworth(rate, cutoff, winter=winter)
    g = group_delay(rate, cutoff, winter=winter)
    assert g == pytest.approx(signal.group_delay((b, a), w=[1e-4], fs=rate)[1][0], rel=1e-6)
    # a ramp through the one-pass filter comes out the same ramp, g samples later
    x = 0.01 * np.arange(2000.0)
    y = lowpass(x, rate, cutoff, zero_phase=False, winter=winter)
    assert np.allclose(y[1000:], 0.01 * (np.arange(1000.0, 2000.0) - g), atol=1e-9)


def test_the_papers_filter_delays_by_3_55_frames():
    # sum(n b_n) / sum(b_n) - sum(n a_n) / sum(a_n), by hand from the published coefficients
    a1, a2 = -1.45424359, 0.57406192
    assert group_delay(240.0) == pytest.approx(1.0 - (a1 + 2 * a2) / (1 + a1 + a2), abs=1e-6)

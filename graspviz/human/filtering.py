"""The paper's low-pass filter and marker speeds (seed 002, Sec. III-B).

"We filter the obtained position coordinates with a second-order Butterworth filter that
employs a low-pass cut-off frequency of 15 Hz. Velocities of each finger are determined
from the data stream."

* :func:`butterworth`: the filter's coefficients, ``scipy.signal.butter(2, 15, fs=240)``
  (b = [0.02995458, 0.05990916, 0.02995458], a = [1, -1.45424359, 0.57406192]).
* :func:`lowpass`: the filter applied **zero-phase** (forward and backward,
  ``scipy.signal.filtfilt``), graspviz's default, so that speed minima are not delayed.
  Passing twice squares the response: at 15 Hz the gain is 0.5 instead of 0.7071 and the
  -3 dB point moves to about 12.1 Hz. With ``winter=True`` the filter is designed at
  ``15 / 0.802 = 18.7 Hz`` (Winter's correction for a second-order filter run twice,
  ``C = (2^(1/2) - 1)^(1/4)``), so that the two passes together are -3 dB at about 15 Hz
  (the factor is the analogue filter's; after the bilinear transform the pair's gain at
  15 Hz is 0.713 rather than 0.707).
  The paper does not say which it did; the lesson shows both. ``zero_phase=False`` runs
  the filter once, causally, started in the first sample's steady state
  (``scipy.signal.lfilter_zi``); it lags slow movements by its low-frequency group delay,
  3.6 frames (15 ms) at 240 Hz (:func:`group_delay`).
* :func:`group_delay`: that delay, frames, exactly at zero frequency,
  ``sum(n b_n) / sum(b_n) - sum(n a_n) / sum(a_n)``.
* :func:`speeds`: the magnitude of the velocity, by central differences
  (``numpy.gradient``) of the filtered positions.
"""

from __future__ import annotations

import functools

import numpy as np

from .._checks import check_int, check_real
from ..errors import InputError

__all__ = ["CUTOFF", "ORDER", "butterworth", "group_delay", "lowpass", "speeds",
           "winter_cutoff"]

#: The paper's cut-off frequency, Hz, and filter order.
CUTOFF = 15.0
ORDER = 2


def winter_cutoff(cutoff: float = CUTOFF, order: int = ORDER, passes: int = 2) -> float:
    """Design frequency (Hz) at which ``passes`` runs of a Butterworth filter of ``order``
    are together -3 dB at ``cutoff`` (Winter, *Biomechanics and Motor Control of Human
    Movement*): ``cutoff / (2^(1/passes) - 1)^(1/(2 order))``."""
    c = (2.0 ** (1.0 / passes) - 1.0) ** (1.0 / (2.0 * order))
    return cutoff / c


def butterworth(rate: float, cutoff: float = CUTOFF, order: int = ORDER,
                winter: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """``(b, a)`` of the low-pass Butterworth filter (see the module docstring).

    Parameters
    ----------
    rate : float
        Sampling rate, Hz.
    cutoff : float
        Cut-off, Hz, below the Nyquist frequency ``rate / 2``.
    winter : bool
        Design at :func:`winter_cutoff` instead (for zero-phase use).
    """
    rate = check_real("rate", rate, 1.0, None, unit="Hz")
    cutoff = check_real("cutoff", cutoff, 0.0, None, unit="Hz", low_open=True)
    order = check_int("order", order, 1, 8)
    design = winter_cutoff(cutoff, order) if winter else cutoff
    if design >= rate / 2.0:
        raise InputError(f"cutoff must be below the Nyquist frequency {rate / 2:g} Hz (design "
                         f"frequency {design:g} Hz), got {cutoff!r}", "cutoff", cutoff)
    b, a = _design(order, design, rate)
    return b.copy(), a.copy()


@functools.lru_cache(maxsize=64)
def _design(order: int, design: float, rate: float) -> tuple[np.ndarray, np.ndarray]:
    """``scipy.signal.butter`` once per ``(order, design frequency, rate)``: every recording
    of a session is filtered with the same few designs."""
    b, a = _signal().butter(order, design, fs=rate)
    return np.asarray(b, dtype=float), np.asarray(a, dtype=float)


def _signal():
    """``scipy.signal``, imported on first use: with ``scipy.stats``, which it imports, it
    is the heaviest import of graspviz, and only recordings are filtered (every lesson
    kernel and test process imports this module through the stages)."""
    from scipy import signal

    return signal


def group_delay(rate: float, cutoff: float = CUTOFF, order: int = ORDER,
                winter: bool = False) -> float:
    """Group delay, frames, of one pass of :func:`butterworth` at zero frequency.

    For ``H(z) = B(z) / A(z)`` the group delay ``-d arg H / d omega`` at ``omega = 0`` is
    ``sum(n b_n) / sum(b_n) - sum(n a_n) / sum(a_n)`` (a movement much slower than the
    cut-off is delayed by this many samples; 3.55 for the paper's filter at 240 Hz). ``k``
    passes in series delay ``k`` times as much.
    """
    b, a = butterworth(rate, cutoff, order, winter)
    n_b, n_a = np.arange(len(b)), np.arange(len(a))
    return float(n_b @ b / b.sum() - n_a @ a / a.sum())


def lowpass(x: np.ndarray, rate: float, cutoff: float = CUTOFF, order: int = ORDER,
            zero_phase: bool = True, winter: bool = False) -> np.ndarray:
    """``x`` filtered along its first axis (time), same shape.

    ``zero_phase`` (default) runs the filter forward and backward (``filtfilt``, its default
    odd padding); ``False`` runs it once, causally (``lfilter``), with its phase lag,
    started in the steady state of the first sample (``scipy.signal.lfilter_zi`` times
    ``x[0]``), as if the signal had rested there before the recording began. (Started from
    a zero state the output would climb from 0 to ``x[0]`` in the first frames: a jump of
    the markers' whole distance from the origin, seen as a large speed.)
    """
    x = np.asarray(x, dtype=float)
    b, a = butterworth(rate, cutoff, order, winter)
    if zero_phase:
        padlen = 3 * max(len(a), len(b))
        if len(x) <= padlen:
            raise InputError(f"a zero-phase filter needs more than {padlen} samples, got "
                             f"{len(x)}", "x", len(x))
        return _signal().filtfilt(b, a, x, axis=0)
    if len(x) == 0:
        return x.copy()
    signal = _signal()
    zi = signal.lfilter_zi(b, a).reshape((-1,) + (1,) * (x.ndim - 1)) * x[0]
    y, _state = signal.lfilter(b, a, x, axis=0, zi=zi)
    return y


def speeds(positions: np.ndarray, rate: float) -> np.ndarray:
    """Speeds ``(T, ...)`` m/s of ``positions (T, ..., 3)`` m sampled at ``rate`` Hz."""
    p = np.asarray(positions, dtype=float)
    v = np.gradient(p, 1.0 / rate, axis=0)
    return np.linalg.norm(v, axis=-1)

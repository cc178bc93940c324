"""From a recording to a human grasp, as seed 002 Sec. III-B describes: :func:`process`.

1. Low-pass every marker coordinate (second-order Butterworth, 15 Hz; zero phase by
   default, :mod:`graspviz.human.filtering`) and take speeds. With ``zero_phase=False``
   the filter runs once, causally, and graspviz compensates its delay (its own choice; the
   paper says neither): see :func:`process`.
2. **Movement start** and **end**: the wrist speed crosses the threshold (0.1 m/s) up and
   down again. graspviz reads this as the run of samples at or above the threshold that
   holds the peak wrist speed: the start is its first sample, the end the first sample
   after it below the threshold ("the sample at which the velocity of the wrist marker is
   lower than 0.1 m/s"). The literal "first sample above the threshold" is fooled by a
   single noisy sample at rest (0.8 mm of marker noise makes some).
3. **End of transport**: the minimum wrist speed within the next 40 frames (the movement
   end and the 39 after it).
4. **Contact time** of each finger, separately: its minimum speed within the 40 frames
   starting at the end of transport.
5. **Contact**: at that frame the finger touches if its pad (the nail marker, less the
   recording's ``marker_offsets``) is closer than 0.5 cm to the object. The contact
   position is the (filtered) marker projected onto the object's surface, which removes
   the finger's thickness along the surface normal.

Windows that would run past the recording's end stop at its last sample.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._checks import check_int, check_real
from ..contact import project_to_surface
from ..errors import SegmentationError
from .filtering import CUTOFF, group_delay, lowpass, speeds
from .recording import FINGERS, Recording

__all__ = ["CONTACT_DISTANCE", "SPEED_THRESHOLD", "WINDOW", "HumanGrasp", "process"]

#: The paper's wrist speed threshold, m/s.
SPEED_THRESHOLD = 0.1
#: The paper's search window, frames.
WINDOW = 40
#: The paper's contact distance, m.
CONTACT_DISTANCE = 0.005


@dataclass(frozen=True)
class HumanGrasp:
    """One processed human grasp (see the module docstring).

    Attributes
    ----------
    contacts : ndarray, shape (5, 3)
        Fingertip contact positions on the surface, object frame, m (:data:`FINGERS`
        order), also for fingers that do not touch (their nearest surface point).
    touching : ndarray of bool, shape (5,)
        Pad closer than ``contact_distance`` at the contact frame.
    pad_distances : ndarray, shape (5,)
        Signed distance of each pad to the object at its contact frame, m.
    contact_frames : ndarray of int, shape (5,)
        Per-finger contact frame.
    movement_start, movement_end, transport_end : int
        Frames of the threshold crossings and of the end of transport.
    wrist_speed : ndarray, shape (T,)
        Filtered wrist speed, m/s (with ``zero_phase=False`` the speed it was segmented on,
        see :func:`process`).
    finger_speeds : ndarray, shape (T, 5)
        Filtered fingertip speeds, m/s.
    rate : float
        Hz.
    threshold, contact_distance : float
        m/s and m, as used.
    window : int
        Frames, as used.
    source : str
        The recording's source (``"synthetic: ..."`` or ``"recorded: ..."``).
    participant, trial : int
    """

    contacts: np.ndarray
    touching: np.ndarray
    pad_distances: np.ndarray
    contact_frames: np.ndarray
    movement_start: int
    movement_end: int
    transport_end: int
    wrist_speed: np.ndarray
    finger_speeds: np.ndarray
    rate: float
    threshold: float
    window: int
    contact_distance: float
    source: str
    participant: int
    trial: int

    finger_names = FINGERS

    @property
    def contact_times(self) -> np.ndarray:
        """Per-finger contact times ``(5,)`` s from the first sample."""
        return self.contact_frames / self.rate

    @property
    def is_synthetic(self) -> bool:
        """True for grasps processed from synthetic recordings."""
        return self.source.startswith("synthetic")


def _advance(x: np.ndarray, frames: int) -> np.ndarray:
    """``x`` moved ``frames`` earlier along its first axis; the last ``frames`` samples
    hold ``x[-1]``."""
    if frames <= 0 or len(x) == 0:
        return x
    out = np.empty_like(x)
    k = min(frames, len(x))
    out[:len(x) - k] = x[k:]
    out[len(x) - k:] = x[-1]
    return out


def process(recording: Recording, threshold: float = SPEED_THRESHOLD, window: int = WINDOW,
            contact_distance: float = CONTACT_DISTANCE, cutoff: float = CUTOFF,
            zero_phase: bool = True, winter: bool = False) -> HumanGrasp:
    """Process one recording into a :class:`HumanGrasp` (see the module docstring).

    Parameters
    ----------
    recording : Recording
    threshold : float
        Wrist speed threshold, m/s (paper: 0.1).
    window : int
        Search window, frames (paper: 40).
    contact_distance : float
        Pad-to-object distance below which a finger touches, m (paper: 0.005).
    cutoff, zero_phase, winter
        The low-pass filter (:func:`graspviz.human.filtering.lowpass`).

    Notes
    -----
    With ``zero_phase=False`` every signal is filtered once, causally, and so lags the
    recording by the filter's zero-frequency group delay ``g``
    (:func:`graspviz.human.filtering.group_delay`, 3.55 frames for 15 Hz at 240 Hz). One
    pass also leaves the speed noisier than the default's two: its gain is ``|H|`` rather
    than ``|H|^2``, so near 0.1 m/s the speed dips back under the threshold for a few frames
    and the run that holds the peak begins (or ends) several frames off. graspviz therefore

    * segments (movement start and end, end of transport) on the wrist speed passed once
      more through the same filter, causally: its noise is attenuated by ``|H|^2`` like the
      default's, and it lags by ``2 g`` (two passes in series), so it is advanced by
      ``round(2 g)`` frames (7 at 240 Hz);
    * advances the filtered fingertip positions by ``round(g)`` frames (4), so contact frames
      and contact positions are in the recording's time as well.

    The last samples, which an advance leaves without a value, hold the last filtered value
    (as the filter's start assumes the markers rested before the first sample).
    ``wrist_speed`` is then the advanced segmenting speed.

    Raises
    ------
    SegmentationError
        When the wrist never reaches ``threshold`` or never slows below it again.
    """
    threshold = check_real("threshold", threshold, 0.0, None, unit="m/s", low_open=True)
    window = check_int("window", window, 1, 100000)
    contact_distance = check_real("contact_distance", contact_distance, 0.0, 0.1, unit="m")
    rate = recording.rate
    wrist = lowpass(recording.wrist, rate, cutoff, zero_phase=zero_phase, winter=winter)
    tips = lowpass(recording.fingertips, rate, cutoff, zero_phase=zero_phase, winter=winter)
    v_wrist = speeds(wrist, rate)
    if not zero_phase:
        lag = group_delay(rate, cutoff, winter=winter)
        again = lowpass(v_wrist, rate, cutoff, zero_phase=False, winter=winter)
        v_wrist = _advance(again, round(2.0 * lag))
        tips = _advance(tips, round(lag))
    v_tips = speeds(tips, rate)
    T = recording.n_frames
    fast = np.flatnonzero(v_wrist >= threshold)
    if fast.size == 0:
        raise SegmentationError(f"the wrist never reaches {threshold:g} m/s (its largest "
                                f"filtered speed is {v_wrist.max():.3g} m/s): no movement "
                                f"to segment in {recording.source!r}", threshold,
                                float(v_wrist.max()))
    peak = int(np.argmax(v_wrist))
    below = v_wrist < threshold
    before = np.flatnonzero(below[:peak])
    start = int(before[-1]) + 1 if before.size else 0
    after = np.flatnonzero(below[peak:])
    if after.size == 0:
        raise SegmentationError(f"the wrist does not slow below {threshold:g} m/s again after "
                                f"its peak at frame {peak}: the recording ends during the "
                                f"movement ({recording.source!r})", threshold,
                                float(v_wrist.max()))
    end = peak + int(after[0])
    eot = end + int(np.argmin(v_wrist[end:min(end + window, T)]))
    stop = min(eot + window, T)
    frames = eot + np.argmin(v_tips[eot:stop], axis=0)
    markers = tips[frames, np.arange(len(FINGERS))]
    obj = recording.obj
    pads = obj.signed_distance(markers) - recording.marker_offsets
    on_surface, _normals = project_to_surface(obj, markers)
    return HumanGrasp(
        contacts=obj.to_local(on_surface), touching=pads < contact_distance,
        pad_distances=pads, contact_frames=frames.astype(int), movement_start=start,
        movement_end=end, transport_end=eot, wrist_speed=v_wrist, finger_speeds=v_tips,
        rate=rate, threshold=threshold, window=window, contact_distance=contact_distance,
        source=recording.source, participant=recording.participant, trial=recording.trial)

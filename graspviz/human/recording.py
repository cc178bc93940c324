"""One human reach-to-grasp recording (seed 002, Sec. III-B): :class:`Recording`.

Markers on the fingernails of all five fingers and on the wrist, sampled at 240 Hz (the
paper's Polhemus Liberty), positions in metres in the recording frame (origin at the start
knob, ``y`` towards the object, ``z`` up), plus the object and its pose before it is picked
up. The nail markers sit ``marker_offsets`` (m) off the finger pads: the paper "takes the
thickness of the individual fingers into account" to get the contact positions, and
:func:`graspviz.human.process` does it by projecting each marker onto the object surface,
and by testing the pad's distance (the marker's minus the offset) against 0.5 cm.

Every recording carries a ``source``: ``"synthetic ..."`` (generator, seed, participant,
trial) for generated data, anything else (``"recorded ..."``) for real data.

Plausibility (graspviz's bounds, a choice): every marker within :data:`MAX_POSITION`
(10 m) of the origin and no marker faster than :data:`MAX_SPEED` (20 m/s between two
samples; human reaches peak near 1-2 m/s). A recording in millimetres breaks both (its
positions are 1000 times too large) and is refused with a message asking "units?".
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .._checks import check_array, check_int, check_points, check_real, check_transform, short_repr
from ..errors import InputError

__all__ = ["FINGERS", "MAX_POSITION", "MAX_SPEED", "RATE", "ContactTruth", "Recording"]

#: Finger order of every fingertip array (the paper's five fingers).
FINGERS: tuple[str, ...] = ("thumb", "index", "middle", "ring", "little")
#: The paper's sampling rate, Hz.
RATE = 240.0
#: Largest marker coordinate, m, and marker speed between two samples, m/s (plausibility).
MAX_POSITION = 10.0
MAX_SPEED = 20.0
#: Largest participant and trial number.
MAX_INDEX = 1_000_000


@dataclass(frozen=True)
class ContactTruth:
    """What a synthetic recording was generated with (for tests and lessons).

    Attributes
    ----------
    contact_frames : ndarray of int, shape (5,)
        Frame at which each finger touches the object.
    contacts : ndarray, shape (5, 3)
        Contact points on the surface, object frame, m.
    touching : ndarray of bool, shape (5,)
        Whether the finger touches at all (a finger may stay off the object).
    transport_end_frame : int
        Frame at which the wrist stops.
    """

    contact_frames: np.ndarray
    contacts: np.ndarray
    touching: np.ndarray
    transport_end_frame: int

    def __post_init__(self) -> None:
        frames = np.asarray(self.contact_frames)
        if frames.shape != (len(FINGERS),) or frames.dtype.kind not in "iu":
            raise InputError(f"contact_frames must be {len(FINGERS)} integers (one frame per "
                             f"finger), got dtype {frames.dtype}, shape {frames.shape}",
                             "contact_frames", self.contact_frames)
        contacts = check_array("contacts", self.contacts, (len(FINGERS), 3), unit="m")
        touching = np.asarray(self.touching)
        if touching.shape != (len(FINGERS),) or touching.dtype.kind != "b":
            raise InputError(f"touching must be {len(FINGERS)} booleans, got dtype "
                             f"{touching.dtype}, shape {touching.shape}", "touching",
                             self.touching)
        end = check_int("transport_end_frame", self.transport_end_frame, 0)
        object.__setattr__(self, "contact_frames", frames.astype(int))
        object.__setattr__(self, "contacts", contacts)
        object.__setattr__(self, "touching", touching.copy())
        object.__setattr__(self, "transport_end_frame", end)


@dataclass(frozen=True)
class Recording:
    """A human reach-to-grasp recording (see the module docstring).

    Attributes
    ----------
    wrist : ndarray, shape (T, 3)
        Wrist marker positions, m.
    fingertips : ndarray, shape (T, 5, 3)
        Nail markers of :data:`FINGERS`, m.
    obj : graspviz.objects.Shape
        The grasped object (its own frame: centre of mass at the origin, ``z`` up).
    T_object_to_world : ndarray, shape (4, 4)
        The object's pose in the recording frame before it is lifted.
    rate : float
        Sampling rate, Hz (240 in the paper).
    marker_offsets : ndarray, shape (5,)
        Distance from each nail marker to its finger pad, m.
    source : str
        ``"synthetic: ..."`` or ``"recorded: ..."``.
    participant, trial : int
        Who and which repetition (0-based; -1 if unknown).
    truth : ContactTruth or None
        The generator's ground truth (synthetic recordings only).
    """

    wrist: np.ndarray
    fingertips: np.ndarray
    obj: object
    T_object_to_world: np.ndarray = field(default_factory=lambda: np.eye(4))
    rate: float = RATE
    marker_offsets: np.ndarray = field(default_factory=lambda: np.zeros(5))
    source: str = "recorded"
    participant: int = -1
    trial: int = -1
    truth: ContactTruth | None = None

    def __post_init__(self) -> None:
        wrist = check_points("wrist", self.wrist, min_rows=2)
        try:
            tips = np.array(self.fingertips, dtype=float)
        except (TypeError, ValueError):
            raise InputError("fingertips must be an array of shape (T, 5, 3)", "fingertips",
                             self.fingertips) from None
        if tips.shape != (len(wrist), len(FINGERS), 3):
            raise InputError(f"fingertips must have shape ({len(wrist)}, 5, 3) (one row per "
                             f"wrist sample, fingers {FINGERS}), got {tips.shape}",
                             "fingertips", self.fingertips)
        if not np.all(np.isfinite(tips)):
            raise InputError("fingertips contain non-finite values (NaN or inf)", "fingertips")
        if not hasattr(self.obj, "signed_distance"):
            raise InputError(f"obj must be an object with a signed distance (a "
                             f"graspviz.objects.Shape), got {type(self.obj).__name__}",
                             "obj", self.obj)
        offsets = np.array(self.marker_offsets, dtype=float).reshape(-1)
        if offsets.shape != (5,) or not np.all(np.isfinite(offsets)) or np.any(offsets < 0) \
                or np.any(offsets > 0.05):
            raise InputError(f"marker_offsets must be five distances in [0, 0.05] m, got "
                             f"{self.marker_offsets!r}", "marker_offsets", self.marker_offsets)
        if not isinstance(self.source, str) or not self.source.strip():
            raise InputError("source must be a non-empty string ('synthetic: ...' or "
                             "'recorded: ...')", "source", self.source)
        rate = check_real("rate", self.rate, 1.0, 100000.0, unit="Hz")
        for name, xyz in (("wrist", wrist), ("fingertips", tips)):
            far = float(np.abs(xyz).max())
            if far > MAX_POSITION:
                raise InputError(f"{name} has a coordinate of {far:.4g} m, more than "
                                 f"{MAX_POSITION:g} m from the recording's origin: units? "
                                 "positions must be in metres (millimetres are 1000 times "
                                 "too large)", name, far)
            speed = float(np.linalg.norm(np.diff(xyz, axis=0), axis=-1).max()) * rate
            if speed > MAX_SPEED:
                raise InputError(f"{name} moves at {speed:.4g} m/s between two samples, more "
                                 f"than {MAX_SPEED:g} m/s (a human reach peaks near 1-2 m/s): "
                                 "units? positions must be in metres at the given rate (Hz)",
                                 name, speed)
        for name in ("participant", "trial"):
            object.__setattr__(self, name, check_int(name, getattr(self, name), -1, MAX_INDEX))
        if self.truth is not None:
            if not isinstance(self.truth, ContactTruth):
                raise InputError(f"truth must be a ContactTruth or None, got "
                                 f"{type(self.truth).__name__}", "truth", self.truth)
            last = len(wrist) - 1
            frames = [*self.truth.contact_frames.tolist(), self.truth.transport_end_frame]
            bad = [f for f in frames if not 0 <= f <= last]
            if bad:
                raise InputError(f"truth frames must be in [0, {last}] (the recording's "
                                 f"frames), got {short_repr(bad)}", "truth", self.truth)
        object.__setattr__(self, "wrist", wrist)
        object.__setattr__(self, "fingertips", tips)
        object.__setattr__(self, "marker_offsets", offsets)
        object.__setattr__(self, "rate", rate)
        object.__setattr__(self, "T_object_to_world",
                           check_transform("T_object_to_world", self.T_object_to_world))
        object.__setattr__(self, "obj", self.obj.with_pose(self.T_object_to_world))

    @property
    def n_frames(self) -> int:
        """Number of samples ``T``."""
        return len(self.wrist)

    @property
    def time(self) -> np.ndarray:
        """Sample times ``(T,)`` s from the first sample."""
        return np.arange(self.n_frames) / self.rate

    @property
    def is_synthetic(self) -> bool:
        """True when ``source`` starts with ``"synthetic"``."""
        return self.source.startswith("synthetic")

    def __repr__(self) -> str:
        return (f"Recording({self.obj.kind}, {self.n_frames} frames at {self.rate:g} Hz, "
                f"participant {self.participant}, trial {self.trial}, source={self.source!r})")

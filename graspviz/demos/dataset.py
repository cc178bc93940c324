"""The demonstrations dataset: reach-and-grasp trajectories of the human hand (seed 001, II-A).

A :class:`Demonstrations` dataset holds ``n_demos`` trajectories of the joint angles of
graspviz's human-like hand (:func:`graspviz.robots.load_hand` ``("humanlike")``), all of
``n_steps`` samples, with their time stamps, the wrist pose, the subject, the object and
the grasp type. Every demonstration carries a ``source`` string: ``"synthetic ..."`` for
generated data (:func:`graspviz.demos.synthetic_demonstrations`), ``"recorded ..."`` for
postures a student recorded (:func:`graspviz.demos.record_posture`). Datasets are read and
written with :func:`load_npz`, :func:`load_csv`, :func:`load` (also
:meth:`Demonstrations.load`) and the ``save_*`` methods; the file formats are in
:mod:`graspviz.demos.io`.

Every value is checked when a dataset is built, from a file or not: joint angles are
matched to the human-like hand's joints **by name** (any column order; stored in the
hand's configuration order, unknown or missing names refused) and must lie inside its
joint limits; wrist quaternions must be unit quaternions; object sizes positive, in
:data:`graspviz.objects.SIZE_RANGE`. A bad value raises
:class:`~graspviz.errors.DemoDataError` (a ``ValueError``) naming the field, the index and
the column, which the file readers turn into a :class:`~graspviz.errors.DemoFileError`
naming the file, the line and the column.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .._checks import check_array, short_repr
from ..errors import DemoDataError, InputError
from ..objects import SIZE_RANGE
from .io import read, read_csv, read_npz, write_csv, write_npz

#: The hand the demonstrations are recorded on.
HUMAN_HAND = "humanlike"
#: Subject numbers allowed (``-1`` marks the padding a grasp library adds).
SUBJECT_RANGE: tuple[int, int] = (-1, 2**31 - 1)
#: How far a wrist quaternion's norm may be from 1 (files print few digits).
QUAT_TOLERANCE = 1e-3
#: How far (radians) a joint angle may pass the hand's limits (rounding).
LIMIT_TOLERANCE = 1e-9
#: CSV column of each wrist coordinate (see :mod:`graspviz.demos.io`).
WRIST_COLUMNS = ("wrist_x", "wrist_y", "wrist_z", "wrist_qx", "wrist_qy", "wrist_qz",
                 "wrist_qw")


@functools.cache
def human_joints() -> tuple[tuple[str, ...], np.ndarray, np.ndarray]:
    """Joint names (configuration order), lower and upper limits (radians) of the human hand."""
    from ..robots import load_hand  # imported when first needed: it imports Pinocchio

    hand = load_hand(HUMAN_HAND)
    return tuple(hand.joint_names), hand.lower, hand.upper


def _strings(values: Any, n: int, what: str) -> tuple[str, ...]:
    """``n`` strings (one ``str`` is repeated); a number is never turned into a name."""
    if isinstance(values, str):
        values = [values] * n
    try:
        out = tuple(values)
    except TypeError:
        raise DemoDataError(f"{what} must be {n} strings, got {short_repr(values)}",
                            what, value=values) from None
    for i, v in enumerate(out):
        if not isinstance(v, str):
            raise DemoDataError(f"{what}[{i}] must be a string, got {short_repr(v)}", what,
                                (i,), column=what, value=v)
    if len(out) != n:
        raise DemoDataError(f"{what} must have {n} entries (one per demonstration), got "
                            f"{len(out)}", what, value=values)
    return tuple(str(v) for v in out)


def _numbers(name: str, value: Any) -> np.ndarray:
    """``value`` as a float array (NaN allowed here); booleans and strings are refused."""
    try:
        return check_array(name, value, finite=False)
    except InputError as exc:
        raise DemoDataError(str(exc), name, value=value) from None


def _first(mask: np.ndarray) -> tuple[int, ...]:
    return tuple(int(i) for i in np.argwhere(mask)[0])


def _check_joint_names(names: Any, n_joints: int) -> list[int]:
    """The columns of ``q`` in the human-like hand's joint order (names matched by name)."""
    canon = human_joints()[0]
    try:
        names = tuple(names)
    except TypeError:
        raise DemoDataError(f"joint_names must be a sequence of names, got "
                            f"{short_repr(names)}", "joint_names", value=names) from None
    for i, x in enumerate(names):
        if not isinstance(x, str):
            raise DemoDataError(f"joint_names[{i}] must be a string, got {short_repr(x)}",
                                "joint_names", (i,), value=x)
        if x in names[:i]:
            raise DemoDataError(f"joint {x!r} appears twice", "joint_names", (i,), column=x)
        if x not in canon:
            raise DemoDataError(f"{x!r} is not a joint of the human-like hand; its joints are "
                                f"{list(canon)}", "joint_names", (i,), column=x)
    missing = [x for x in canon if x not in names]
    if missing:
        raise DemoDataError(f"missing joint(s) {missing} of the human-like hand (every one "
                            f"of its {len(canon)} joints needs a column)", "joint_names")
    if len(names) != n_joints:
        raise DemoDataError(f"joint_names has {len(names)} names but q has {n_joints} joints",
                            "joint_names")
    return [names.index(x) for x in canon]

@dataclass(frozen=True)
class Demonstrations:
    """Reach-and-grasp trajectories of joint angles (seed 001, Sec. II-A).

    Attributes
    ----------
    q : ndarray, shape (n_demos, n_steps, n_joints)
        Joint angles, radians, in ``joint_names`` order, inside the hand's joint limits.
    t : ndarray, shape (n_demos, n_steps)
        Time stamps, seconds, strictly increasing per demonstration.
    wrist : ndarray, shape (n_demos, n_steps, 7)
        Wrist (hand frame) pose in the object frame: ``x y z`` metres, then the unit
        quaternion ``qx qy qz qw`` (Pinocchio's XYZQUAT).
    subject : ndarray of int, shape (n_demos,)
        In :data:`SUBJECT_RANGE` (``-1`` marks padding a grasp library adds).
    grasp_type, object_name, source : tuple of str, length n_demos
        ``source`` starts with ``"synthetic"`` or ``"recorded"``.
    object_size : ndarray, shape (n_demos,)
        Metres: the radius or half-width the hand closes on, in
        :data:`graspviz.objects.SIZE_RANGE` (``nan`` if unknown).
    t_preshape : ndarray, shape (n_demos,)
        Seconds: when the preshape is reached (``nan`` if unknown).
    joint_names : tuple of str, length n_joints
        The human-like hand's joint names in its configuration order. Given in another
        order, they are matched by name and ``q``'s columns reordered with them.
    hand : str
        The hand the angles belong to: ``"humanlike"`` (any other value is refused).
    """

    q: np.ndarray
    t: np.ndarray
    wrist: np.ndarray
    subject: np.ndarray
    grasp_type: tuple[str, ...]
    object_name: tuple[str, ...]
    object_size: np.ndarray
    t_preshape: np.ndarray
    source: tuple[str, ...]
    joint_names: tuple[str, ...]
    hand: str = HUMAN_HAND

    def __post_init__(self) -> None:
        if not isinstance(self.hand, str) or self.hand != HUMAN_HAND:
            raise DemoDataError(f"hand must be {HUMAN_HAND!r}: demonstrations are joint angles "
                                f"of the human-like hand (seed 001 maps them to robot hands "
                                f"afterwards), got {short_repr(self.hand)}", "hand",
                                value=self.hand)
        q = _numbers("q", self.q)
        if q.ndim != 3 or q.shape[1] < 1:
            raise DemoDataError(f"q must have shape (n_demos, n_steps, n_joints), got "
                                f"{q.shape}", "q")
        n, s, j = q.shape
        order = _check_joint_names(self.joint_names, j)
        names, lower, upper = human_joints()
        q = q[:, :, order]  # by name: the hand's configuration order
        t = _numbers("t", self.t)
        wrist = _numbers("wrist", self.wrist)
        subject = _numbers("subject", self.subject)
        size = _numbers("object_size", self.object_size).reshape(-1)
        t_pre = _numbers("t_preshape", self.t_preshape).reshape(-1)
        checks = {"t": (t, (n, s)), "wrist": (wrist, (n, s, 7)), "subject": (subject, (n,)),
                  "object_size": (size, (n,)), "t_preshape": (t_pre, (n,))}
        for name, (arr, shape) in checks.items():
            if arr.shape != shape:
                raise DemoDataError(f"{name} must have shape {shape}, got {arr.shape}", name)
        for name, arr in (("q", q), ("t", t), ("wrist", wrist)):
            if not np.all(np.isfinite(arr)):
                bad = _first(~np.isfinite(arr))
                column = {"q": names[bad[-1]], "t": "t",
                          "wrist": WRIST_COLUMNS[bad[-1]]}[name]
                raise DemoDataError(f"{name} contains a non-finite value at index {bad}",
                                    name, bad, column=column)
        outside = (q < lower - LIMIT_TOLERANCE) | (q > upper + LIMIT_TOLERANCE)
        if outside.any():
            d, k, i = _first(outside)
            raise DemoDataError(f"q[{d}, {k}, {i}] = {q[d, k, i]:.6g} rad: joint {names[i]} "
                                f"must be in [{lower[i]:.4g}, {upper[i]:.4g}] rad (the "
                                f"human-like hand's limits)", "q", (d, k, i), column=names[i])
        norms = np.linalg.norm(wrist[..., 3:], axis=-1)
        if np.any(np.abs(norms - 1.0) > QUAT_TOLERANCE):
            d, k = _first(np.abs(norms - 1.0) > QUAT_TOLERANCE)
            quat = ", ".join(f"{v:.6g}" for v in wrist[d, k, 3:])
            raise DemoDataError(f"wrist[{d}, {k}] quaternion (qx, qy, qz, qw) = ({quat}) has "
                                f"norm {norms[d, k]:.6g}; it must be a unit quaternion "
                                f"(norm within {QUAT_TOLERANCE:g} of 1)", "wrist", (d, k),
                                column="wrist_qx")
        if s > 1 and np.any(np.diff(t, axis=1) <= 0):
            d, k = _first(np.diff(t, axis=1) <= 0)
            raise DemoDataError(f"t must increase strictly within each demonstration (demo "
                                f"{d})", "t", (d, k + 1), column="t")
        lo, hi = SUBJECT_RANGE
        bad_subject = ~np.isfinite(subject) | (subject % 1 != 0) | (subject < lo) | (subject > hi)
        if bad_subject.any():
            (d,) = _first(bad_subject)
            raise DemoDataError(f"subject[{d}] must be an integer in [{lo}, {hi}] (-1: padding), "
                                f"got {subject[d]:.6g}", "subject", (d,), column="subject")
        lo, hi = SIZE_RANGE
        bad_size = ~np.isnan(size) & ~((size >= lo) & (size <= hi))
        if bad_size.any():
            (d,) = _first(bad_size)
            raise DemoDataError(f"object_size[{d}] must be a positive size in [{lo:g}, {hi:g}] m "
                                f"or nan (unknown), got {size[d]:.6g}", "object_size", (d,),
                                column="object_size")
        if np.any(np.isinf(t_pre)):
            (d,) = _first(np.isinf(t_pre))
            raise DemoDataError(f"t_preshape[{d}] must be a finite time (s) or nan (unknown), "
                                f"got {t_pre[d]}", "t_preshape", (d,), column="t_preshape")
        grasp_type = _strings(self.grasp_type, n, "grasp_type")
        for d, g in enumerate(grasp_type):
            if not g.strip():
                raise DemoDataError(f"grasp_type[{d}] must be a non-empty name", "grasp_type",
                                    (d,), column="grasp_type")
        sets = object.__setattr__
        sets(self, "q", q)
        sets(self, "t", t)
        sets(self, "wrist", wrist)
        sets(self, "subject", subject.astype(int))
        sets(self, "object_size", size)
        sets(self, "t_preshape", t_pre)
        sets(self, "joint_names", names)
        sets(self, "grasp_type", grasp_type)
        sets(self, "object_name", _strings(self.object_name, n, "object_name"))
        sets(self, "source", _strings(self.source, n, "source"))
        for arr in (q, t, wrist, self.subject, size, t_pre):
            arr.setflags(write=False)

    # -- sizes and views ---------------------------------------------------------------
    @property
    def n_demos(self) -> int:
        return self.q.shape[0]

    @property
    def n_steps(self) -> int:
        return self.q.shape[1]

    @property
    def n_joints(self) -> int:
        return self.q.shape[2]

    @property
    def is_synthetic(self) -> bool:
        """True if every demonstration's ``source`` starts with ``"synthetic"``."""
        return all(s.startswith("synthetic") for s in self.source)

    def __len__(self) -> int:
        return self.n_demos

    def __repr__(self) -> str:
        kinds = sorted(set(self.grasp_type))
        srcs = sorted({s.split()[0] for s in self.source})
        return (f"Demonstrations(n_demos={self.n_demos}, n_steps={self.n_steps}, "
                f"n_joints={self.n_joints}, grasp_types={kinds}, source={srcs})")

    def final_postures(self) -> np.ndarray:
        """Last sample of each demonstration, shape ``(n_demos, n_joints)`` radians."""
        return self.q[:, -1, :].copy()

    def postures(self, on: str = "trajectory") -> np.ndarray:
        """Postures to fit a grasp space on, shape ``(N, n_joints)`` radians.

        ``on="trajectory"``: every sample of every demonstration (approach, preshape and
        final grasp, as seed 001 Sec. II-C does), ``N = n_demos * n_steps``;
        ``on="final"``: the final postures, ``N = n_demos``.
        """
        if on == "trajectory":
            return self.q.reshape(-1, self.n_joints).copy()
        if on == "final":
            return self.final_postures()
        raise ValueError(f"on must be 'trajectory' or 'final', got {on!r}")

    def object(self, i: int):
        """Demonstration ``i``'s object, a :mod:`graspviz.objects` shape, in the frame its
        wrist poses are given in (the object's own frame: it sits at the identity).

        Built from ``object_name[i]`` and ``object_size[i]`` by
        :func:`graspviz.demos.props.demo_object`, so ``signed_distance`` of the fingertips
        ``hand.fingertips(q[i, -1], T_wrist)`` (``T_wrist`` from ``wrist[i, -1]``) checks
        the grasp. Raises :class:`~graspviz.errors.InputError` for an index out of range or
        an object graspviz has no shape for (e.g. a recorded posture's).
        """
        from .._checks import check_int
        from .props import demo_object

        i = check_int("i", i, -self.n_demos, self.n_demos - 1) % self.n_demos
        return demo_object(self.object_name[i], float(self.object_size[i]))

    def select(self, grasp_type: str | None = None, subject: int | None = None
               ) -> Demonstrations:
        """The demonstrations of one grasp type and/or subject (``ValueError`` if none)."""
        keep = np.ones(self.n_demos, dtype=bool)
        if grasp_type is not None:
            keep &= np.array([g == grasp_type for g in self.grasp_type], dtype=bool)
        if subject is not None:
            keep &= self.subject == subject
        if not keep.any():
            raise ValueError(f"no demonstrations with grasp_type={grasp_type!r}, "
                             f"subject={subject!r}; grasp types are {sorted(set(self.grasp_type))}"
                             f", subjects {sorted(set(self.subject.tolist()))}")
        return self._take(np.flatnonzero(keep))

    def _take(self, idx: np.ndarray) -> Demonstrations:
        return Demonstrations(
            q=self.q[idx], t=self.t[idx], wrist=self.wrist[idx], subject=self.subject[idx],
            grasp_type=[self.grasp_type[i] for i in idx],
            object_name=[self.object_name[i] for i in idx], object_size=self.object_size[idx],
            t_preshape=self.t_preshape[idx], source=[self.source[i] for i in idx],
            joint_names=self.joint_names, hand=self.hand)

    def add(self, other: Demonstrations) -> Demonstrations:
        """A new dataset with ``other``'s demonstrations appended (same joints and steps)."""
        return concatenate([self, other])

    # -- files (formats in graspviz.demos.io) --------------------------------------------
    def _field_values(self) -> dict[str, Any]:
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}

    def save_npz(self, path: str | Path) -> Path:
        """Write the dataset to ``path`` (``.npz``, no pickles); returns the path."""
        return write_npz(path, self._field_values())

    def save_csv(self, path: str | Path) -> Path:
        """Write the dataset as CSV, one row per time step (layout in :mod:`graspviz.demos.io`)."""
        return write_csv(path, self._field_values())

    @classmethod
    def load(cls, path: str | Path) -> Demonstrations:
        """Read a ``.npz`` or ``.csv`` dataset, chosen by the file's suffix (as :func:`load`).

        Raises
        ------
        DemoFileError
            If the file is missing or malformed (the message names the file, line, column).
        """
        return read(path, cls)


def concatenate(datasets: Sequence[Demonstrations]) -> Demonstrations:
    """Pool datasets with the same joints and number of steps (``ValueError`` otherwise)."""
    if not datasets:
        raise ValueError("concatenate needs at least one dataset")
    first = datasets[0]
    for d in datasets[1:]:
        if d.joint_names != first.joint_names or d.hand != first.hand:
            raise ValueError(f"cannot pool datasets of different hands or joints: "
                             f"{first.hand} {first.n_joints} joints vs {d.hand} {d.n_joints}")
        if d.n_steps != first.n_steps:
            raise ValueError(f"cannot pool datasets with different n_steps: "
                             f"{first.n_steps} and {d.n_steps} (resample one first)")
    return Demonstrations(
        q=np.concatenate([d.q for d in datasets]), t=np.concatenate([d.t for d in datasets]),
        wrist=np.concatenate([d.wrist for d in datasets]),
        subject=np.concatenate([d.subject for d in datasets]),
        grasp_type=[g for d in datasets for g in d.grasp_type],
        object_name=[g for d in datasets for g in d.object_name],
        object_size=np.concatenate([d.object_size for d in datasets]),
        t_preshape=np.concatenate([d.t_preshape for d in datasets]),
        source=[g for d in datasets for g in d.source], joint_names=first.joint_names,
        hand=first.hand)


def load_npz(path: str | Path) -> Demonstrations:
    """Read a dataset written by :meth:`Demonstrations.save_npz`.

    Raises
    ------
    DemoFileError
        If the file is missing, not an ``.npz``, lacks a key or holds arrays of the wrong
        shape or non-finite values; the message names the file and the array (as column).
    """
    return read_npz(path, Demonstrations)


def load_csv(path: str | Path) -> Demonstrations:
    """Read a dataset in the CSV layout of :mod:`graspviz.demos.io`.

    Raises :class:`DemoFileError` naming the file, the line (1-based) and the column
    (1-based, with its name) for every defect :func:`graspviz.demos.io.read_csv` lists.
    """
    return read_csv(path, Demonstrations)


def load(path: str | Path) -> Demonstrations:
    """Read a ``.npz`` or ``.csv`` dataset, chosen by the file's suffix."""
    return read(path, Demonstrations)

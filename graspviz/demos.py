"""Demonstrations of reach-and-grasp movements of the human-like hand (seed 001, Sec. II-A).

A :class:`Demonstrations` dataset holds ``n_demos`` trajectories of the joint angles of
graspviz's human-like hand (:func:`graspviz.robots.load_hand` ``("humanlike")``), all of
``n_steps`` samples, with their time stamps, the wrist pose, the subject, the object and
the grasp type. Seed 001 recorded nine subjects; no public recordings can be fetched at run
time here, so :func:`synthetic_demonstrations` generates **synthetic** ones from a
documented model of human grasping (below). Every demonstration carries a ``source``
string: ``"synthetic ..."`` for generated data, ``"recorded ..."`` for postures a student
recorded (:func:`record_posture`).

Files
-----
``.npz`` (:meth:`Demonstrations.save_npz` / :func:`load_npz`): one array per field, keys as
the field names, strings as unicode arrays, no pickles.

CSV (:meth:`Demonstrations.save_csv` / :func:`load_csv`), one row per time step::

    # graspviz demonstrations, format 1
    # hand: humanlike
    # units: radians, metres, seconds; wrist pose = x y z qx qy qz qw (Pinocchio XYZQUAT)
    demo,subject,grasp_type,object,object_size,source,t_preshape,t,wrist_x,wrist_y,\
wrist_z,wrist_qx,wrist_qy,wrist_qz,wrist_qw,<joint 1>,...,<joint n>

Lines starting with ``#`` before the header are comments (``# hand: <name>`` is read).
``demo`` is an integer; the rows of one demonstration are contiguous, in increasing ``t``,
and repeat its ``subject``, ``grasp_type``, ``object``, ``object_size`` (metres: the
radius or half-width the hand closes on), ``source`` and ``t_preshape`` (seconds, the time
the preshape is reached; ``nan`` if unknown). Every demonstration has the same number of
rows. The joint columns are the hand's joint names. Malformed files raise
:class:`DemoFileError` (a ``ValueError``) naming the file, the line and the column.

The synthetic model (:func:`synthetic_demonstrations`)
------------------------------------------------------
Grasp types follow the GRASP taxonomy of Feix et al. (2016, IEEE Trans. Human-Machine
Systems), with seed 001's names where it has them (:data:`TAXONOMY`). Angles in degrees
below; every value ends up in radians in the data.

1. **Final posture per type and object size.** ``r`` is the object's radius (power grasps)
   or half-width (precision, lateral, hook). Power grasps (``surrounding``, ``sphere``) wrap
   each finger around a circle of radius ``rho = r + t/2`` (``t`` the link thickness): a
   link of length ``a`` subtends ``theta = 2 asin(a / (2 rho))`` and a joint turns by the
   mean of its two links' angles (the MCP by half the proximal link's angle plus
   ``atan(d / rho)``, ``d = 20 mm`` from the palm contact to the MCP), so aperture and wrap
   follow the radius. Ulnar fingers flex more (diagonal power grasp: index -4, ring +4,
   little +8). Precision types (``tripod``, ``pinch``) flex the opposing fingers more for
   smaller objects (linear in ``r``), ``lateral`` curls all fingers and adducts the thumb
   more for thinner objects, ``hook`` flexes PIP/DIP around a handle with the thumb
   relaxed. The per-type formulas are in :data:`_TYPE_MODELS`'s functions.
2. **Couplings** (Santello et al. 1998; Lang and Schieber 2004): DIP = ``c_s`` PIP with a
   per-subject ratio ``c_s ~ U(0.55, 0.80)`` (the tendon coupling of the distal joints); a
   trial-wide closure ``delta ~ N(0, 3)`` added to every flexion joint (weight 0.5 on the
   thumb); finger-level noise on MCP and PIP (``sigma = 2.5``) correlated between
   neighbouring fingers (covariance ``0.7^|i - j|`` over index, middle, ring, little);
   abduction spread shrinks as the fingers flex (``spread * (1 - flexion / 180)``).
3. **Subjects** (9 by default): flexion gain ``N(1, 0.06)``, spread gain ``N(1, 0.2)``,
   thumb offsets ``N(0, 4)`` on CMC abduction and flexion, ulnar bias ``N(0, 3)``,
   movement time ``U(0.9, 1.3)`` s, preshape fraction ``N(0.75, 0.03)``. Subject ``s`` has
   the same parameters in every grasp type (same ``seed``).
4. **Trials**: an object drawn from the type's list (:data:`OBJECTS`) with its size
   scaled by ``1 + N(0, 0.05)``, movement time scaled by ``1 + N(0, 0.05)``, preshape
   fraction ``+ N(0, 0.02)``, independent joint noise ``N(0, 1)``.
5. **Time course** (minimum jerk, Flash and Hogan 1985, ``s(u) = 10u^3 - 15u^4 + 6u^5``):
   from a relaxed rest posture to the preshape, reached at ``t_preshape`` (about 75 % of
   the movement, seed 001 Sec. III-A; maximum aperture comes at 60-80 %, Jeannerod), then
   closing onto the final posture at ``T``. The preshape opens the flexion joints to
   ``max(0, 0.35 flexion - 200 r)`` (wider for larger objects) and abducts the thumb 10
   more than its final posture. Per trial, each finger's closing is shifted by
   ``N(0, 0.04)`` and stretched by ``N(1, 0.08)`` of the closing time and the closing
   profile is time-warped (``u^p``, ``p = exp(N(0, 0.15))``), so the normalised latent
   trajectories differ in shape, as in seed 001's Fig. 5.
6. **Wrist**: minimum-jerk transport from about 30 cm in front of the object to an
   approach pose next to it (side or top approach per type), so the wrist speed is
   bell-shaped with its peak ``1.875 D / T`` at ``T/2``; the orientation is slerped with
   the same profile.

All values are clipped into the human-like hand's joint limits. Same arguments, same data.
"""

from __future__ import annotations

import csv
import functools
import math
import zipfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from .errors import DemoFileError

#: Grasp types the synthetic generator models (``"multi"`` pools them).
SYNTHETIC_TYPES: tuple[str, ...] = ("tripod", "surrounding", "lateral", "pinch", "sphere",
                                    "hook")

#: Names of the synthetic types in the GRASP taxonomy (Feix et al. 2016) and Cutkosky (1989).
TAXONOMY: dict[str, str] = {
    "tripod": "Feix 'tripod' (precision, pad opposition); Cutkosky 'tripod'",
    "surrounding": "Feix 'medium wrap' / 'large diameter' (power, palm opposition); "
                   "Cutkosky 'power wrap'",
    "lateral": "Feix 'lateral' (intermediate, side opposition); Cutkosky 'lateral pinch'",
    "pinch": "Feix 'prismatic 2 finger' / 'palmar pinch' (precision, pad opposition); "
             "Cutkosky 'thumb-index finger'",
    "sphere": "Feix 'power sphere' (power, palm opposition); Cutkosky 'power sphere'",
    "hook": "Feix 'hook' (power, no thumb); Cutkosky 'hook, platform, push'",
}

#: Objects per synthetic type: (name, size in metres: radius or half-width gripped).
OBJECTS: dict[str, tuple[tuple[str, float], ...]] = {
    "tripod": (("marble", 0.008), ("chess piece", 0.012), ("bottle cap", 0.015),
               ("walnut", 0.016), ("golf ball", 0.021), ("egg", 0.022)),
    "surrounding": (("broom handle", 0.014), ("torch", 0.019), ("glass", 0.030),
                    ("bottle", 0.033), ("mug", 0.040), ("jar", 0.045)),
    "lateral": (("card", 0.0005), ("key", 0.0015), ("book cover", 0.004),
                ("plate rim", 0.008)),
    "pinch": (("coin", 0.001), ("key", 0.0015), ("pencil", 0.004), ("sugar cube", 0.008),
              ("eraser", 0.011)),
    "sphere": (("tennis ball", 0.033), ("orange", 0.037), ("apple", 0.040),
               ("softball", 0.048)),
    "hook": (("bag handle", 0.006), ("bucket handle", 0.008), ("drawer handle", 0.010),
             ("suitcase handle", 0.013)),
}

#: The hand the demonstrations are recorded on.
HUMAN_HAND = "humanlike"
FINGERS = ("index", "middle", "ring", "little")
THUMB = ("thumb_cmc_abd", "thumb_cmc_flex", "thumb_mcp", "thumb_ip")
#: Fixed leading CSV columns, in order (then one column per joint).
CSV_COLUMNS: tuple[str, ...] = (
    "demo", "subject", "grasp_type", "object", "object_size", "source", "t_preshape", "t",
    "wrist_x", "wrist_y", "wrist_z", "wrist_qx", "wrist_qy", "wrist_qz", "wrist_qw")
CSV_MAGIC = "# graspviz demonstrations, format 1"
_LINKS = (0.045, 0.025, 0.023)          # human-like finger links (robots/humanlike_hand.json)
_THICK = (0.010, 0.0075, 0.007)
PRESHAPE_FRACTION = 0.75                # seed 001, Sec. III-A
REST_DEG: dict[str, float] = {          # relaxed hand at the start of a reach
    **{f"{f}_mcp": 20.0 for f in FINGERS}, **{f"{f}_pip": 25.0 for f in FINGERS},
    **{f"{f}_dip": 15.0 for f in FINGERS}, **{f"{f}_mcp_abd": 0.0 for f in FINGERS},
    "thumb_cmc_abd": 20.0, "thumb_cmc_flex": 10.0, "thumb_mcp": 10.0, "thumb_ip": 10.0}


@functools.cache
def human_joints() -> tuple[tuple[str, ...], np.ndarray, np.ndarray]:
    """Joint names (configuration order), lower and upper limits (radians) of the human hand."""
    from .robots import load_hand

    hand = load_hand(HUMAN_HAND)
    return tuple(hand.joint_names), hand.lower, hand.upper


def _strings(values, n: int, what: str) -> tuple[str, ...]:
    if isinstance(values, str):
        values = [values] * n
    out = tuple(str(v) for v in values)
    if len(out) != n:
        raise ValueError(f"{what} must have {n} entries (one per demonstration), got {len(out)}")
    return out


@dataclass(frozen=True)
class Demonstrations:
    """Reach-and-grasp trajectories of joint angles (seed 001, Sec. II-A).

    Attributes
    ----------
    q : ndarray, shape (n_demos, n_steps, n_joints)
        Joint angles, radians, in ``joint_names`` order.
    t : ndarray, shape (n_demos, n_steps)
        Time stamps, seconds, strictly increasing per demonstration.
    wrist : ndarray, shape (n_demos, n_steps, 7)
        Wrist (hand frame) pose in the object frame: ``x y z`` metres, then the unit
        quaternion ``qx qy qz qw`` (Pinocchio's XYZQUAT).
    subject : ndarray of int, shape (n_demos,)
    grasp_type, object_name, source : tuple of str, length n_demos
        ``source`` starts with ``"synthetic"`` or ``"recorded"``.
    object_size : ndarray, shape (n_demos,)
        Metres: the radius or half-width the hand closes on (``nan`` if unknown).
    t_preshape : ndarray, shape (n_demos,)
        Seconds: when the preshape is reached (``nan`` if unknown).
    joint_names : tuple of str, length n_joints
    hand : str
        The hand the angles belong to (``"humanlike"``).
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
        q = np.array(self.q, dtype=float)
        if q.ndim != 3 or q.shape[1] < 1:
            raise ValueError(f"q must have shape (n_demos, n_steps, n_joints), got {q.shape}")
        n, s, j = q.shape
        names = tuple(str(x) for x in self.joint_names)
        if len(names) != j or len(set(names)) != j:
            raise ValueError(f"joint_names must be {j} unique names, got {len(names)}: {names}")
        t = np.array(self.t, dtype=float)
        wrist = np.array(self.wrist, dtype=float)
        subject = np.array(self.subject)
        size = np.array(self.object_size, dtype=float).reshape(-1)
        t_pre = np.array(self.t_preshape, dtype=float).reshape(-1)
        checks = {"t": (t, (n, s)), "wrist": (wrist, (n, s, 7)), "subject": (subject, (n,)),
                  "object_size": (size, (n,)), "t_preshape": (t_pre, (n,))}
        for name, (arr, shape) in checks.items():
            if arr.shape != shape:
                raise ValueError(f"{name} must have shape {shape}, got {arr.shape}")
        for name, arr in (("q", q), ("t", t), ("wrist", wrist)):
            if not np.all(np.isfinite(arr)):
                bad = tuple(int(i) for i in np.argwhere(~np.isfinite(arr))[0])
                raise ValueError(f"{name} contains a non-finite value at index {bad}")
        if s > 1 and np.any(np.diff(t, axis=1) <= 0):
            d = int(np.argwhere(np.diff(t, axis=1) <= 0)[0, 0])
            raise ValueError(f"t must increase strictly within each demonstration (demo {d})")
        if n and not np.issubdtype(subject.dtype, np.integer):
            if not np.all(np.asarray(subject, dtype=float) % 1 == 0):
                raise ValueError(f"subject must be integers, got {subject}")
        sets = object.__setattr__
        sets(self, "q", q)
        sets(self, "t", t)
        sets(self, "wrist", wrist)
        sets(self, "subject", subject.astype(int))
        sets(self, "object_size", size)
        sets(self, "t_preshape", t_pre)
        sets(self, "joint_names", names)
        sets(self, "grasp_type", _strings(self.grasp_type, n, "grasp_type"))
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

    # -- files ---------------------------------------------------------------------------
    def save_npz(self, path: str | Path) -> Path:
        """Write the dataset to ``path`` (``.npz``, no pickles); returns the path."""
        path = Path(path)
        np.savez_compressed(
            path, q=self.q, t=self.t, wrist=self.wrist, subject=self.subject,
            grasp_type=np.array(self.grasp_type, dtype=str),
            object_name=np.array(self.object_name, dtype=str), object_size=self.object_size,
            t_preshape=self.t_preshape, source=np.array(self.source, dtype=str),
            joint_names=np.array(self.joint_names, dtype=str), hand=np.array(self.hand),
            format=np.array(1))
        return path if path.suffix == ".npz" else path.with_name(path.name + ".npz")

    def save_csv(self, path: str | Path) -> Path:
        """Write the dataset as CSV, one row per time step (layout in the module doc)."""
        path = Path(path)
        with path.open("w", newline="") as fh:
            fh.write(CSV_MAGIC + "\n")
            fh.write(f"# hand: {self.hand}\n")
            fh.write("# units: radians, metres, seconds; wrist pose = x y z qx qy qz qw "
                     "(Pinocchio XYZQUAT)\n")
            writer = csv.writer(fh, lineterminator="\n")
            writer.writerow(list(CSV_COLUMNS) + list(self.joint_names))
            for d in range(self.n_demos):
                head = [d, int(self.subject[d]), self.grasp_type[d], self.object_name[d],
                        repr(float(self.object_size[d])), self.source[d],
                        repr(float(self.t_preshape[d]))]
                for k in range(self.n_steps):
                    nums = [self.t[d, k], *self.wrist[d, k], *self.q[d, k]]
                    writer.writerow(head + [repr(float(v)) for v in nums])
        return path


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


_NPZ_KEYS = ("q", "t", "wrist", "subject", "grasp_type", "object_name", "object_size",
             "t_preshape", "source", "joint_names")


def load_npz(path: str | Path) -> Demonstrations:
    """Read a dataset written by :meth:`Demonstrations.save_npz`.

    Raises
    ------
    DemoFileError
        If the file is missing, not an ``.npz``, lacks a key or holds arrays of the wrong
        shape or non-finite values; the message names the file and the array (as column).
    """
    path = Path(path)
    if not path.exists():
        raise DemoFileError(path, "no such file")
    try:
        with np.load(path, allow_pickle=False) as npz:
            arrays = {k: npz[k] for k in npz.files}
    except (zipfile.BadZipFile, OSError, ValueError, EOFError) as exc:
        raise DemoFileError(path, f"not a readable .npz file ({exc})") from exc
    missing = [k for k in _NPZ_KEYS if k not in arrays]
    if missing:
        raise DemoFileError(path, f"missing array(s) {missing}; expected {list(_NPZ_KEYS)}")
    kw = {k: arrays[k] for k in _NPZ_KEYS}
    for k in ("grasp_type", "object_name", "source", "joint_names"):
        kw[k] = [str(x) for x in np.atleast_1d(kw[k])]
    for k in ("q", "t", "wrist", "object_size", "t_preshape"):
        if not np.issubdtype(kw[k].dtype, np.number):
            raise DemoFileError(path, f"array must be numeric, got dtype {kw[k].dtype}",
                                column=k)
    hand = str(arrays["hand"]) if "hand" in arrays else HUMAN_HAND
    try:
        return Demonstrations(**kw, hand=hand)
    except ValueError as exc:
        name = str(exc).split()[0]
        raise DemoFileError(path, str(exc), column=name if name in _NPZ_KEYS else None) from exc


def load_csv(path: str | Path) -> Demonstrations:
    """Read a dataset in the CSV layout of the module docstring.

    Raises
    ------
    DemoFileError
        For a missing file, a bad header (wrong or missing columns), a row with the wrong
        number of fields, a value that is not a finite number (``t_preshape`` and
        ``object_size`` may be ``nan``), metadata that changes within a demonstration,
        non-contiguous demonstrations, time stamps that do not increase, or demonstrations
        of different lengths. The message names the file, the line (1-based) and the
        column (1-based, with its name).
    """
    path = Path(path)
    if not path.exists():
        raise DemoFileError(path, "no such file")
    hand = HUMAN_HAND
    with path.open(newline="") as fh:
        lines = fh.read().splitlines()
    lineno = 0
    while lineno < len(lines) and lines[lineno].startswith("#"):
        text = lines[lineno][1:].strip()
        if text.startswith("hand:"):
            hand = text.split(":", 1)[1].strip()
        lineno += 1
    if lineno >= len(lines):
        raise DemoFileError(path, "no header row (expected columns "
                            f"{','.join(CSV_COLUMNS)},<joint names>)", line=lineno + 1)
    header_line = lineno + 1
    rows = list(csv.reader(lines[lineno:]))
    header = [h.strip() for h in rows[0]]
    for i, name in enumerate(CSV_COLUMNS):
        if i >= len(header) or header[i] != name:
            got = header[i] if i < len(header) else "nothing"
            raise DemoFileError(path, f"header must start with {','.join(CSV_COLUMNS)}; "
                                f"expected {name!r}, got {got!r}", line=header_line,
                                column=f"{i + 1} ({name})")
    joints = header[len(CSV_COLUMNS):]
    if not joints:
        raise DemoFileError(path, "no joint columns after the fixed columns",
                            line=header_line, column=len(header) + 1)
    for i, name in enumerate(joints):
        if not name or name in joints[:i]:
            raise DemoFileError(path, f"joint column name {name!r} is empty or repeated",
                                line=header_line, column=len(CSV_COLUMNS) + i + 1)
    nan_ok = {"object_size", "t_preshape"}

    def number(value: str, line: int, col: int, kind: type = float) -> float:
        name = header[col]
        try:
            v = kind(value) if kind is int else float(value)
        except ValueError:
            what = "an integer" if kind is int else "a number"
            raise DemoFileError(path, f"{value!r} is not {what}", line=line,
                                column=f"{col + 1} ({name})") from None
        if kind is float and not math.isfinite(v) and not (name in nan_ok and math.isnan(v)):
            raise DemoFileError(path, f"{value!r} is not a finite number", line=line,
                                column=f"{col + 1} ({name})")
        return v

    demos: list[dict] = []
    ids: list[int] = []
    for k, row in enumerate(rows[1:]):
        line = header_line + 1 + k
        if not row or all(not c.strip() for c in row):
            continue
        if len(row) != len(header):
            raise DemoFileError(path, f"row has {len(row)} fields, the header has {len(header)}",
                                line=line, column=min(len(row), len(header)) + 1)
        demo = int(number(row[0], line, 0, int))
        meta = (int(number(row[1], line, 1, int)), row[2], row[3], number(row[4], line, 4),
                row[5], number(row[6], line, 6))
        values = [number(v, line, 7 + i) for i, v in enumerate(row[7:])]
        if not ids or ids[-1] != demo:
            if demo in ids:
                raise DemoFileError(path, f"rows of demo {demo} are not contiguous", line=line,
                                    column="1 (demo)")
            ids.append(demo)
            demos.append({"meta": meta, "meta_line": line, "rows": []})
        current = demos[-1]
        for j, (a, b) in enumerate(zip(meta, current["meta"], strict=True)):
            same = (a == b) or (isinstance(a, float) and math.isnan(a) and math.isnan(b))
            if not same:
                col = [1, 2, 3, 4, 5, 6][j]
                raise DemoFileError(path, f"{header[col]} changes within demo {demo} "
                                    f"({b!r} on line {current['meta_line']}, {a!r} here)",
                                    line=line, column=f"{col + 1} ({header[col]})")
        if current["rows"] and values[0] <= current["rows"][-1][0]:
            raise DemoFileError(path, f"t must increase within demo {demo}", line=line,
                                column="8 (t)")
        current["rows"].append(values)
    if not demos:
        raise DemoFileError(path, "no data rows after the header", line=header_line + 1)
    n_steps = len(demos[0]["rows"])
    for d, demo in zip(ids, demos, strict=True):
        if len(demo["rows"]) != n_steps:
            raise DemoFileError(path, f"demo {d} has {len(demo['rows'])} rows, demo {ids[0]} "
                                f"has {n_steps}; all demonstrations need the same number",
                                line=demo["meta_line"], column="1 (demo)")
    data = np.array([demo["rows"] for demo in demos], dtype=float)
    try:
        return Demonstrations(
            q=data[:, :, 8:], t=data[:, :, 0], wrist=data[:, :, 1:8],
            subject=[m["meta"][0] for m in demos], grasp_type=[m["meta"][1] for m in demos],
            object_name=[m["meta"][2] for m in demos],
            object_size=[m["meta"][3] for m in demos], source=[m["meta"][4] for m in demos],
            t_preshape=[m["meta"][5] for m in demos], joint_names=joints, hand=hand)
    except ValueError as exc:
        raise DemoFileError(path, str(exc)) from exc


def load(path: str | Path) -> Demonstrations:
    """Read a ``.npz`` or ``.csv`` dataset, chosen by the file's suffix."""
    path = Path(path)
    if path.suffix.lower() == ".npz":
        return load_npz(path)
    if path.suffix.lower() == ".csv":
        return load_csv(path)
    raise DemoFileError(path, f"unknown suffix {path.suffix!r}; use .npz or .csv")


# ---------------------------------------------------------------------------------------
# Synthetic demonstrations
# ---------------------------------------------------------------------------------------
def minimum_jerk(u: np.ndarray) -> np.ndarray:
    """Minimum-jerk profile ``s(u) = 10u^3 - 15u^4 + 6u^5`` on ``u`` clipped to [0, 1]."""
    u = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
    return u**3 * (10.0 - 15.0 * u + 6.0 * u**2)


def _wrap(r: float) -> tuple[float, float]:
    """MCP and PIP flexion (degrees) of a finger wrapped on a circle of radius ``r``."""
    theta = [2.0 * math.asin(min(1.0, a / (2.0 * (r + t / 2.0))))
             for a, t in zip(_LINKS, _THICK, strict=True)]
    mcp = theta[0] / 2.0 + math.atan(0.020 / (r + _THICK[0] / 2.0))
    pip = (theta[0] + theta[1]) / 2.0
    return math.degrees(mcp), math.degrees(pip)


# Each model maps the object size r (metres) to, per finger, (MCP, PIP, abduction) in
# degrees, and the thumb's (cmc_abd, cmc_flex, mcp, ip) in degrees. DIP follows from PIP.
_Posture = tuple[dict[str, tuple[float, float, float]], tuple[float, float, float, float]]


def _surrounding(r: float) -> _Posture:
    mcp, pip = _wrap(r)
    ulnar = {"index": -4.0, "middle": 0.0, "ring": 4.0, "little": 8.0}
    abd = {"index": 2.0, "middle": 0.0, "ring": -2.0, "little": -4.0}
    fingers = {f: (mcp + ulnar[f], pip + ulnar[f] / 2, abd[f]) for f in FINGERS}
    return fingers, (35.0 + 250.0 * r, 20.0 + 330.0 * (0.045 - r), 35.0 - 500.0 * r,
                     40.0 - 600.0 * r)


def _sphere(r: float) -> _Posture:
    mcp, pip = _wrap(r)
    spread = r / 0.04
    abd = {"index": 10.0, "middle": 0.0, "ring": -8.0, "little": -15.0}
    ulnar = {"index": -2.0, "middle": 0.0, "ring": 2.0, "little": 5.0}
    fingers = {f: (0.85 * mcp + ulnar[f], 0.85 * pip, abd[f] * spread) for f in FINGERS}
    return fingers, (55.0 + 200.0 * (r - 0.04), 25.0, 15.0 + 100.0 * (0.05 - r),
                     15.0 + 150.0 * (0.05 - r))


def _tripod(r: float) -> _Posture:
    m, p = 45.0 + 600.0 * (0.025 - r), 40.0 + 800.0 * (0.025 - r)
    fingers = {"index": (m, p, 0.0), "middle": (m + 3.0, p + 3.0, -3.0),
               "ring": (m + 15.0, p + 18.0, -5.0), "little": (m + 20.0, p + 25.0, -8.0)}
    return fingers, (50.0 + 200.0 * r, 35.0, 25.0 + 400.0 * (0.025 - r),
                     20.0 + 500.0 * (0.025 - r))


def _pinch(r: float) -> _Posture:
    m, p = 40.0 + 1000.0 * (0.012 - r), 45.0 + 1200.0 * (0.012 - r)
    fingers = {"index": (m, p, 2.0), "middle": (0.7 * m + 10.0, 0.7 * p + 10.0, -2.0),
               "ring": (0.6 * m + 18.0, 0.6 * p + 18.0, -4.0),
               "little": (0.55 * m + 22.0, 0.55 * p + 22.0, -6.0)}
    return fingers, (45.0 + 300.0 * r, 30.0, 25.0 + 300.0 * (0.012 - r), 20.0 - 500.0 * r)


def _lateral(r: float) -> _Posture:
    fingers = {"index": (55.0, 70.0, 0.0), "middle": (65.0, 80.0, -2.0),
               "ring": (70.0, 85.0, -4.0), "little": (72.0, 85.0, -6.0)}
    return fingers, (10.0 + 800.0 * r, 15.0, 20.0 - 600.0 * r, 15.0 - 500.0 * r)


def _hook(r: float) -> _Posture:
    pip = 85.0 - 1500.0 * (r - 0.006)
    fingers = {f: (20.0 + 2.0 * i, pip, 0.0) for i, f in enumerate(FINGERS)}
    return fingers, (10.0, 8.0, 5.0, 5.0)


_TYPE_MODELS: dict[str, tuple[Callable[[float], _Posture], str]] = {
    "tripod": (_tripod, "top"), "surrounding": (_surrounding, "side"),
    "lateral": (_lateral, "side"), "pinch": (_pinch, "top"), "sphere": (_sphere, "top"),
    "hook": (_hook, "side"),
}
_R_APPROACH = {  # hand frame (+x distal, palm -z) in the object frame at the end of a reach
    "side": np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]).T,
    "top": np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]).T,
}
_NEIGHBOUR_COV = 0.7 ** np.abs(np.subtract.outer(np.arange(4), np.arange(4)))
_NEIGHBOUR_L = np.linalg.cholesky(_NEIGHBOUR_COV)


@dataclass(frozen=True)
class _Subject:
    gain: float
    spread: float
    dip_ratio: float
    thumb_abd: float
    thumb_flex: float
    ulnar: float
    duration: float
    preshape_fraction: float


def _subject(seed: int, s: int) -> _Subject:
    rng = np.random.default_rng([seed, 0, s])
    return _Subject(gain=rng.normal(1.0, 0.06), spread=rng.normal(1.0, 0.2),
                    dip_ratio=rng.uniform(0.55, 0.80), thumb_abd=rng.normal(0.0, 4.0),
                    thumb_flex=rng.normal(0.0, 4.0), ulnar=rng.normal(0.0, 3.0),
                    duration=rng.uniform(0.9, 1.3),
                    preshape_fraction=float(np.clip(rng.normal(0.75, 0.03), 0.65, 0.85)))


def _posture_deg(fingers: dict[str, tuple[float, float, float]],
                 thumb: tuple[float, float, float, float], subj: _Subject,
                 rng: np.random.Generator, noise: float = 1.0) -> dict[str, float]:
    """Final posture (degrees) from a type model's output, the subject and trial noise."""
    delta = rng.normal(0.0, 3.0) * noise
    e_mcp = _NEIGHBOUR_L @ rng.normal(0.0, 2.5, 4) * noise
    e_pip = _NEIGHBOUR_L @ rng.normal(0.0, 2.5, 4) * noise
    out: dict[str, float] = {}
    for i, f in enumerate(FINGERS):
        mcp, pip, abd = fingers[f]
        ul = subj.ulnar * (i / 3.0)
        mcp = subj.gain * mcp + delta + e_mcp[i] + ul
        pip = subj.gain * pip + delta + e_pip[i] + ul
        out[f"{f}_mcp"] = mcp
        out[f"{f}_pip"] = pip
        out[f"{f}_dip"] = subj.dip_ratio * pip + rng.normal(0.0, 1.5) * noise
        out[f"{f}_mcp_abd"] = subj.spread * abd * (1.0 - max(0.0, mcp) / 180.0)
    c_abd, c_flex, t_mcp, t_ip = thumb
    out["thumb_cmc_abd"] = c_abd + subj.thumb_abd * noise
    out["thumb_cmc_flex"] = c_flex + subj.thumb_flex * noise + 0.5 * delta
    out["thumb_mcp"] = subj.gain * t_mcp + 0.5 * delta
    out["thumb_ip"] = subj.gain * t_ip + 0.5 * delta
    for k in out:
        out[k] += rng.normal(0.0, 1.0) * noise
    return out


def _vector(deg: dict[str, float]) -> np.ndarray:
    names, lower, upper = human_joints()
    q = np.radians([deg[n] for n in names])
    return np.clip(q, lower, upper)


def rest_posture() -> np.ndarray:
    """The relaxed hand a synthetic or recorded reach starts from, radians, ``(20,)``."""
    return _vector(REST_DEG)


def preshape_of(q_final: np.ndarray, size: float = 0.02) -> np.ndarray:
    """The preshape (radians, human joint order) the model opens to before ``q_final``.

    Flexion joints open to ``max(0, 0.35 flexion - 200 size)`` degrees, the thumb's CMC
    abduction goes 10 degrees beyond its final value; abduction keeps its final value.
    """
    names, lower, upper = human_joints()
    q = np.array(q_final, dtype=float)
    deg = np.degrees(q)
    for i, n in enumerate(names):
        if n == "thumb_cmc_abd":
            deg[i] += 10.0
        elif not n.endswith("_abd"):
            deg[i] = max(0.0, 0.35 * deg[i] - 200.0 * size) if deg[i] > 0 else deg[i]
    return np.clip(np.radians(deg), lower, upper)


@functools.cache
def _finger_groups() -> np.ndarray:
    """Per human joint, its finger: 0 thumb, 1 index, 2 middle, 3 ring, 4 little."""
    return np.array([next(k for k, f in enumerate(("thumb", *FINGERS)) if n.startswith(f))
                     for n in human_joints()[0]])


@functools.cache
def _approach_rotation(approach: str) -> Rotation:
    return Rotation.from_matrix(_R_APPROACH[approach])


def _trajectory(q_rest: np.ndarray, q_pre: np.ndarray, q_final: np.ndarray, duration: float,
                fraction: float, n_steps: int, rng: np.random.Generator | None = None
                ) -> tuple[np.ndarray, np.ndarray, float]:
    """Rest -> preshape (minimum jerk, ends at ``fraction * duration``) -> final posture.

    With ``rng``, each finger's closing is shifted by ``N(0, 0.04)`` and stretched by
    ``N(1, 0.08)`` of the closing time, and the whole closing profile is time-warped by
    ``u^p``, ``p = exp(N(0, 0.15))`` (peak speed earlier or later), so trajectories differ
    in shape as well as in amplitude. Without ``rng`` all joints move in step.
    """
    t = np.linspace(0.0, duration, n_steps)
    t_pre = fraction * duration
    close = duration - t_pre
    group = _finger_groups()
    lag, stretch, power = np.zeros(5), np.ones(5), 1.0
    if rng is not None:
        lag = np.clip(rng.normal(0.0, 0.04, 5), -0.1, 0.1)
        stretch = np.clip(rng.normal(1.0, 0.08, 5), 0.8, 1.2)
        power = float(np.exp(rng.normal(0.0, 0.15)))
    u1 = np.clip(t[:, None] / t_pre, 0.0, 1.0)
    u2 = (t[:, None] - t_pre - lag[group] * close) / (stretch[group] * close)
    u2 = np.clip(u2, 0.0, 1.0) ** power
    q = np.where(t[:, None] <= t_pre, q_rest + (q_pre - q_rest) * minimum_jerk(u1), q_pre)
    q = q + (q_final - q_pre) * minimum_jerk(u2)
    q[-1] = q_final
    return t, q, t_pre


def _wrist(t: np.ndarray, size: float, approach: str, rng: np.random.Generator
           ) -> np.ndarray:
    """Minimum-jerk wrist transport (bell-shaped speed) and slerped orientation, XYZQUAT."""
    R_end = _R_APPROACH[approach]
    palm_out = -R_end[:, 2]                      # palm normal (-z of the hand) in the world
    p_end = -palm_out * (size + 0.02) - R_end[:, 0] * 0.06
    p_start = np.array([0.0, -0.30, 0.05]) + rng.normal(0.0, 0.02, 3)
    s = minimum_jerk(t / t[-1])[:, None]
    pos = p_start + (p_end - p_start) * s
    r_end = _approach_rotation(approach)
    r_start = Rotation.from_rotvec(np.array([0.6, 0.0, 0.3]) + rng.normal(0.0, 0.1, 3)) * r_end
    rel = (r_start.inv() * r_end).as_rotvec()
    rots = r_start * Rotation.from_rotvec(s * rel)
    return np.hstack([pos, rots.as_quat()])     # scipy's quaternion order is x y z w


def synthetic_demonstrations(grasp_type: str, n_subjects: int = 9, n_per_subject: int = 8,
                             seed: int = 0, n_steps: int = 50) -> Demonstrations:
    """**Synthetic** reach-and-grasp demonstrations of one grasp type (or ``"multi"``).

    These are not human recordings: they come from the model in this module's docstring
    (type- and size-dependent final postures, PIP-DIP and neighbouring-finger couplings,
    subject-to-subject variation, minimum-jerk closing with the preshape at about 75 % of
    the movement, bell-shaped wrist speed). Every demonstration's ``source`` says so.

    Parameters
    ----------
    grasp_type : str
        One of :data:`SYNTHETIC_TYPES`, or ``"multi"`` for all of them pooled (each type's
        demonstrations exactly as generated alone).
    n_subjects : int
        Simulated subjects (seed 001 had nine), 1 to 100.
    n_per_subject : int
        Demonstrations per subject and grasp type, 1 to 1000.
    seed : int
        Same arguments, identical data.
    n_steps : int
        Samples per demonstration, 3 to 10000.

    Returns
    -------
    Demonstrations
        ``n_subjects * n_per_subject`` demonstrations (times the number of types for
        ``"multi"``), joints of the human-like hand, radians.
    """
    if grasp_type == "multi":
        return concatenate([synthetic_demonstrations(g, n_subjects, n_per_subject, seed,
                                                     n_steps) for g in SYNTHETIC_TYPES])
    if grasp_type not in _TYPE_MODELS:
        raise ValueError(f"unknown grasp type {grasp_type!r}; synthetic types are "
                         f"{('multi', *SYNTHETIC_TYPES)}")
    for name, value, lo, hi in (("n_subjects", n_subjects, 1, 100),
                                ("n_per_subject", n_per_subject, 1, 1000),
                                ("n_steps", n_steps, 3, 10000)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) \
                or not lo <= value <= hi:
            raise ValueError(f"{name} must be an integer in [{lo}, {hi}], got {value!r}")
    model, approach = _TYPE_MODELS[grasp_type]
    type_index = SYNTHETIC_TYPES.index(grasp_type)
    objects = OBJECTS[grasp_type]
    source = (f"synthetic (graspviz.demos.synthetic_demonstrations, model 1, "
              f"seed {seed}; not human recordings)")
    q_all, t_all, w_all, subj, names, sizes, t_pres = [], [], [], [], [], [], []
    for s in range(n_subjects):
        subject = _subject(seed, s)
        rng = np.random.default_rng([seed, 1 + type_index, s])
        for _ in range(n_per_subject):
            name, size = objects[int(rng.integers(len(objects)))]
            size *= 1.0 + rng.normal(0.0, 0.05)
            fingers, thumb = model(size)
            q_final = _vector(_posture_deg(fingers, thumb, subject, rng))
            rest = dict(REST_DEG)
            rest["thumb_cmc_abd"] += subject.thumb_abd
            q_rest = _vector({k: v + rng.normal(0.0, 2.0) for k, v in rest.items()})
            duration = subject.duration * (1.0 + rng.normal(0.0, 0.05))
            fraction = float(np.clip(subject.preshape_fraction + rng.normal(0.0, 0.02),
                                     0.6, 0.9))
            t, q, t_pre = _trajectory(q_rest, preshape_of(q_final, size), q_final, duration,
                                      fraction, n_steps, rng)
            q_all.append(q)
            t_all.append(t)
            w_all.append(_wrist(t, size, approach, rng))
            subj.append(s)
            names.append(name)
            sizes.append(size)
            t_pres.append(t_pre)
    n = len(q_all)
    return Demonstrations(q=np.array(q_all), t=np.array(t_all), wrist=np.array(w_all),
                          subject=subj, grasp_type=[grasp_type] * n, object_name=names,
                          object_size=sizes, t_preshape=t_pres, source=[source] * n,
                          joint_names=human_joints()[0])


def structured_jitter(q_final: np.ndarray, n: int, seed: int = 0) -> np.ndarray:
    """``n`` variants of a posture with the generator's trial noise, shape ``(n, n_joints)``.

    The noise is the model's, not white: a closure shared by all flexion joints,
    neighbour-correlated finger noise on MCP and PIP, DIP following PIP with the coupling
    ratio of a random subject, and per-joint noise of 1 degree (module docstring, items
    2-4). Used to pad a grasp type that has too few recorded postures to fit.
    """
    names, lower, upper = human_joints()
    q_final = _check_human_q(q_final)
    if not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"n must be a positive integer, got {n!r}")
    deg = dict(zip(names, np.degrees(q_final), strict=True))
    out = []
    for k in range(n):
        rng = np.random.default_rng([seed, 99, k])
        subj = _subject(seed + 1000, k)
        subj = _Subject(1.0, 1.0, subj.dip_ratio, subj.thumb_abd / 2, subj.thumb_flex / 2,
                        0.0, 1.0, PRESHAPE_FRACTION)
        fingers = {f: (deg[f"{f}_mcp"], deg[f"{f}_pip"], deg[f"{f}_mcp_abd"]) for f in FINGERS}
        thumb = tuple(deg[n_] for n_ in THUMB)
        v = _posture_deg(fingers, thumb, subj, rng)
        # keep the recorded DIP/PIP relation: jitter the DIP around its own value
        for f in FINGERS:
            v[f"{f}_dip"] = deg[f"{f}_dip"] + (v[f"{f}_pip"] - deg[f"{f}_pip"]) * subj.dip_ratio
            v[f"{f}_mcp_abd"] = deg[f"{f}_mcp_abd"] + rng.normal(0.0, 1.5)
        out.append(_vector(v))
    return np.array(out)


def _check_human_q(q: np.ndarray) -> np.ndarray:
    names = human_joints()[0]
    q = np.asarray(q, dtype=float)
    if q.shape != (len(names),):
        raise ValueError(f"q_human must have shape ({len(names)},) in the human-like hand's "
                         f"joint order {names}, got {q.shape}")
    if not np.all(np.isfinite(q)):
        raise ValueError(f"q_human contains non-finite values: {q}")
    return q


def record_posture(q_final: np.ndarray, grasp_type: str, subject: int = 0,
                   object_name: str = "", object_size: float = float("nan"),
                   n_steps: int = 50, duration: float = 1.0,
                   source: str = "recorded (posed by hand in graspviz)") -> Demonstrations:
    """One demonstration from a posed final posture of the human-like hand.

    A student poses the hand and presses "record": the posture becomes the end of a
    reach-and-grasp trajectory built with the synthetic model's time course (relaxed rest
    posture, :func:`preshape_of` reached at 75 % of ``duration``, minimum-jerk closing) and
    a straight side reach of the wrist. The ``source`` says it was recorded.

    Parameters
    ----------
    q_final : ndarray, shape (20,)
        Radians, in :func:`human_joints` order (the human-like hand's ``joint_names``);
        values outside the joint limits raise ``ValueError``.
    grasp_type : str
        Any non-empty name.
    """
    names, lower, upper = human_joints()
    q_final = _check_human_q(q_final)
    bad = [n for n, v, lo, hi in zip(names, q_final, lower, upper, strict=True)
           if not lo - 1e-9 <= v <= hi + 1e-9]
    if bad:
        raise ValueError(f"q_human is outside the human-like hand's joint limits at {bad}")
    if not isinstance(grasp_type, str) or not grasp_type.strip():
        raise ValueError(f"grasp_type must be a non-empty string, got {grasp_type!r}")
    if not (isinstance(n_steps, (int, np.integer)) and 3 <= n_steps <= 10000):
        raise ValueError(f"n_steps must be an integer in [3, 10000], got {n_steps!r}")
    if not (math.isfinite(duration) and duration > 0):
        raise ValueError(f"duration must be a positive number of seconds, got {duration!r}")
    size = 0.02 if not math.isfinite(object_size) else float(object_size)
    q_rest = rest_posture()
    t, q, t_pre = _trajectory(q_rest, preshape_of(q_final, size), q_final, duration,
                              PRESHAPE_FRACTION, n_steps)
    wrist = _wrist(t, size, "side", np.random.default_rng([0, 7]))
    return Demonstrations(q=q[None], t=t[None], wrist=wrist[None], subject=[subject],
                          grasp_type=[grasp_type], object_name=[object_name],
                          object_size=[object_size], t_preshape=[t_pre], source=[source],
                          joint_names=names)

"""Grasp spaces: PCA of demonstrated grasps (seed 001, Sec. II-A), and human-to-robot mapping.

A grasp space is the affine subspace of hand configurations spanned by the first principal
components of demonstrated postures (seed 001, Sec. II-A and Eq. 6):

    q = m + K g,    g = K^T (q - m)

with ``m`` the mean posture ``(n_joints,)``, ``K`` the first ``n_components`` (five, after
Santello et al. 1998 and seed 001) orthonormal eigenvectors of the posture covariance
``(n_joints, n_components)`` and ``g`` the latent (synergy) coordinates. The first
component opens and closes the hand; the second shapes it (seed 001, Fig. 3).

* :class:`GraspSpace` fits a space to postures (numpy SVD) and maps between ``q`` and ``g``.
* :func:`map_to_robot` solves the correspondence problem as seed 001 does: joint angles map
  directly for index, middle and ring, with an offset at the thumb's CMC joint. The tables
  are data (``graspviz/data/mapping_<hand>.json``); the robot's grasp space is the PCA of
  the mapped demonstrations.
* :func:`grasp_space` gives the default space per grasp type and hand, fitted on the
  **synthetic** demonstrations of :mod:`graspviz.demos` (cached).
* :class:`GraspLibrary` holds datasets and spaces per type and lets a student record new
  postures, even a brand-new grasp type (record-your-own); :func:`check_record_exercise`
  grades such a type.

Grasp types (:data:`GRASP_TYPES`): ``"multi"`` (all demonstrations pooled) and the types of
the GRASP taxonomy of Feix et al. (2016) that the generator models
(:data:`graspviz.demos.TAXONOMY`): seed 001's tripod, surrounding and lateral, plus pinch,
sphere and hook.
"""

from __future__ import annotations

import functools
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import demos as _demos
from .demos import Demonstrations

#: Grasp types with a default grasp space (``"multi"`` pools all demonstrations).
GRASP_TYPES: tuple[str, ...] = ("multi", *_demos.SYNTHETIC_TYPES)
#: Hands a grasp space can be built for (the human-like hand and those with a mapping file).
_DATA_DIR = Path(__file__).resolve().parent / "data"
DEFAULT_COMPONENTS = 5
FITTED_ON = ("trajectory", "final")


def mapped_hands() -> tuple[str, ...]:
    """Hands with a human-to-robot mapping (``data/mapping_<hand>.json``) plus the source."""
    names = sorted(p.stem.removeprefix("mapping_") for p in _DATA_DIR.glob("mapping_*.json"))
    return (_demos.HUMAN_HAND, *names)


def _hand_name(hand) -> str:
    name = hand if isinstance(hand, str) else getattr(hand, "name", None)
    valid = mapped_hands()
    if name not in valid:
        raise ValueError(f"no human-to-robot mapping for hand {name!r}; hands are {valid}")
    return name


def _check_components(n_components) -> int:
    if isinstance(n_components, bool) or not isinstance(n_components, (int, np.integer)):
        raise ValueError(f"n_components must be an integer, got {n_components!r}")
    return int(n_components)


@dataclass(frozen=True)
class GraspSpace:
    """A linear grasp space ``q = m + K g`` (seed 001, Sec. II-A).

    Attributes
    ----------
    mean : ndarray, shape (n_joints,)
        ``m``, radians.
    basis : ndarray, shape (n_joints, n_components)
        ``K``: orthonormal columns, the principal directions, largest variance first. Sign
        convention: each column's loadings sum to a positive number (for the first
        component, positive ``g[0]`` closes the hand).
    explained_variance : ndarray, shape (n_components,)
        Variance of the data along each column, rad².
    explained_variance_ratio : ndarray, shape (n_components,)
        The same as a fraction of the total variance.
    variance_ratio_all : ndarray, shape (min(N, n_joints),)
        The fraction for every principal component (for scree plots).
    latent_lower, latent_upper : ndarray, shape (n_components,)
        Range of the fitted data's latent coordinates, widened by 10 % on each side
        (slider ranges).
    joint_names : tuple of str
    lower, upper : ndarray, shape (n_joints,)
        Joint limits (radians) used by :meth:`to_joints_clipped`; ``±inf`` if unknown.
    grasp_type, hand : str
    n_samples : int
        Number of postures fitted.
    fitted_on : str
        ``"trajectory"``, ``"final"`` or ``"postures"``.
    notes : tuple of str
        What was done that a user should know (reduced components, padding, synthetic data).
    """

    mean: np.ndarray
    basis: np.ndarray
    explained_variance: np.ndarray
    explained_variance_ratio: np.ndarray
    variance_ratio_all: np.ndarray
    latent_lower: np.ndarray
    latent_upper: np.ndarray
    joint_names: tuple[str, ...]
    lower: np.ndarray
    upper: np.ndarray
    grasp_type: str = "custom"
    hand: str = ""
    n_samples: int = 0
    fitted_on: str = "postures"
    notes: tuple[str, ...] = field(default=())

    def __post_init__(self) -> None:
        for name in ("mean", "basis", "explained_variance", "explained_variance_ratio",
                     "variance_ratio_all", "latent_lower", "latent_upper", "lower", "upper"):
            arr = np.array(getattr(self, name), dtype=float)
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    def __repr__(self) -> str:
        ratio = ", ".join(f"{100 * r:.1f}" for r in self.explained_variance_ratio)
        return (f"GraspSpace({self.grasp_type!r}, hand={self.hand!r}, "
                f"n_components={self.n_components}, n_joints={self.n_joints}, "
                f"explained % = [{ratio}], n_samples={self.n_samples}, "
                f"fitted_on={self.fitted_on!r})")

    @property
    def n_components(self) -> int:
        return self.basis.shape[1]

    @property
    def n_joints(self) -> int:
        return self.basis.shape[0]

    @property
    def cumulative_variance_ratio(self) -> np.ndarray:
        """Cumulative explained variance ratio, shape ``(n_components,)``."""
        return np.cumsum(self.explained_variance_ratio)

    # -- fitting ---------------------------------------------------------------------------
    @classmethod
    def fit(cls, postures: np.ndarray, n_components: int = DEFAULT_COMPONENTS, *,
            joint_names: tuple[str, ...] | list[str] | None = None,
            lower: np.ndarray | None = None, upper: np.ndarray | None = None,
            grasp_type: str = "custom", hand: str = "", fitted_on: str = "postures",
            allow_fewer: bool = False, notes: tuple[str, ...] = ()) -> GraspSpace:
        """PCA of ``postures`` by the SVD of the centred data (seed 001, Sec. II-A).

        Parameters
        ----------
        postures : ndarray, shape (N, n_joints)
            Radians, one posture per row (e.g. :meth:`Demonstrations.postures`).
        n_components : int
            1 to ``n_joints``; the data must support it (at least ``n_components + 1``
            postures spanning that many directions).
        joint_names, lower, upper
            Names and limits of the joints (defaults: ``q0, q1, ...`` and no limits).
        allow_fewer : bool
            If the data support fewer than ``n_components`` directions (numerical rank of
            the centred data), fit that many and say so in ``notes`` instead of raising.

        Raises
        ------
        ValueError
            Wrong shapes, non-finite values, ``n_components`` out of range or more than the
            data support (unless ``allow_fewer``).
        """
        X = np.asarray(postures, dtype=float)
        if X.ndim != 2 or X.shape[0] < 2 or X.shape[1] < 1:
            raise ValueError(f"postures must have shape (N, n_joints) with N >= 2, "
                             f"got {X.shape}")
        if not np.all(np.isfinite(X)):
            bad = tuple(int(i) for i in np.argwhere(~np.isfinite(X))[0])
            raise ValueError(f"postures contain a non-finite value at index {bad}")
        N, n = X.shape
        k = _check_components(n_components)
        if not 1 <= k <= n:
            raise ValueError(f"n_components must be in [1, {n}] (the number of joints), "
                             f"got {n_components}")
        names = tuple(joint_names) if joint_names is not None else tuple(
            f"q{i}" for i in range(n))
        if len(names) != n:
            raise ValueError(f"joint_names has {len(names)} names, postures have {n} joints")
        lo = np.full(n, -np.inf) if lower is None else np.asarray(lower, dtype=float)
        hi = np.full(n, np.inf) if upper is None else np.asarray(upper, dtype=float)
        if lo.shape != (n,) or hi.shape != (n,):
            raise ValueError(f"lower and upper must have shape ({n},), got {lo.shape}, "
                             f"{hi.shape}")
        mean = X.mean(axis=0)
        Xc = X - mean
        _, s, Vt = np.linalg.svd(Xc, full_matrices=False)
        var = s**2 / max(N - 1, 1)
        total = float(var.sum())
        tol = max(N, n) * np.finfo(float).eps * (s[0] if s.size else 0.0)
        rank = int(np.sum(s > max(tol, 1e-12)))
        notes = tuple(notes)
        if k > rank:
            if not allow_fewer:
                raise ValueError(f"n_components={k} is more than the data support: {N} "
                                 f"postures spanning {rank} direction(s); allowed range "
                                 f"[1, {max(rank, 1)}] (or allow_fewer=True, or record more "
                                 "postures)")
            if rank == 0:
                raise ValueError(f"all {N} postures are identical: no direction to fit")
            notes += (f"reduced to {rank} component(s) (asked for {k}): the {N} postures "
                      f"span only {rank} direction(s)",)
            k = rank
        K = Vt[:k].T.copy()
        for j in range(k):  # sign convention: loadings sum positive (PC1: closing)
            col = K[:, j]
            ref = col.sum() if abs(col.sum()) > 1e-8 else col[np.argmax(np.abs(col))]
            if ref < 0:
                K[:, j] = -col
        G = Xc @ K
        g_lo, g_hi = G.min(axis=0), G.max(axis=0)
        pad = 0.1 * (g_hi - g_lo)
        ratio_all = var / total if total > 0 else np.zeros_like(var)
        return cls(mean=mean, basis=K, explained_variance=var[:k],
                   explained_variance_ratio=ratio_all[:k], variance_ratio_all=ratio_all,
                   latent_lower=g_lo - pad, latent_upper=g_hi + pad, joint_names=names,
                   lower=lo, upper=hi, grasp_type=grasp_type, hand=hand, n_samples=N,
                   fitted_on=fitted_on, notes=notes)

    # -- maps ------------------------------------------------------------------------------
    def _check_g(self, g: np.ndarray) -> np.ndarray:
        g = np.asarray(g, dtype=float)
        k = self.n_components
        if g.shape[-1:] != (k,) or g.ndim not in (1, 2):
            raise ValueError(f"g must have shape ({k},) or (M, {k}), got {g.shape}")
        if not np.all(np.isfinite(g)):
            raise ValueError(f"g contains non-finite values: {g}")
        return g

    def _check_q(self, q: np.ndarray) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        n = self.n_joints
        if q.shape[-1:] != (n,) or q.ndim not in (1, 2):
            raise ValueError(f"q must have shape ({n},) or (M, {n}), got {q.shape}")
        if not np.all(np.isfinite(q)):
            raise ValueError(f"q contains non-finite values: {q}")
        return q

    def to_joints(self, g: np.ndarray) -> np.ndarray:
        """``q = m + K g`` (seed 001, Sec. II-A), not clipped.

        ``g`` of shape ``(k,)`` gives ``(n_joints,)``; ``(M, k)`` gives ``(M, n_joints)``.
        """
        return self.mean + self._check_g(g) @ self.basis.T

    def to_latent(self, q: np.ndarray) -> np.ndarray:
        """``g = K^T (q - m)``, the orthogonal projection onto the space.

        ``q`` of shape ``(n_joints,)`` gives ``(k,)``; ``(M, n_joints)`` gives ``(M, k)``.
        """
        return (self._check_q(q) - self.mean) @ self.basis

    def reconstruct(self, q: np.ndarray) -> np.ndarray:
        """``m + K K^T (q - m)``: the nearest posture in the space, same shape as ``q``."""
        return self.to_joints(self.to_latent(q))

    def clip(self, q: np.ndarray) -> tuple[np.ndarray, list[str]]:
        """``q`` ``(n,)`` or ``(M, n)`` clipped into the limits, and the joints that clipped."""
        q = self._check_q(q)
        out = np.clip(q, self.lower, self.upper)
        hit = np.any((out != q).reshape(-1, self.n_joints), axis=0)
        return out, [n for n, h in zip(self.joint_names, hit, strict=True) if h]

    def to_joints_clipped(self, g: np.ndarray) -> tuple[np.ndarray, list[str]]:
        """:meth:`to_joints` clipped into the joint limits, and the names of the joints
        that had to be clipped (empty if none): clipping is reported, never hidden."""
        return self.clip(self.to_joints(g))


# ---------------------------------------------------------------------------------------
# Human to robot (the correspondence problem)
# ---------------------------------------------------------------------------------------
@functools.cache
def _mapping(hand_name: str) -> tuple[np.ndarray, np.ndarray, tuple[str, ...]]:
    """``(A, b, robot joint names)`` with ``q_robot = A q_human + b`` for a mapped hand."""
    human_names = _demos.human_joints()[0]
    if hand_name == _demos.HUMAN_HAND:
        n = len(human_names)
        return np.eye(n), np.zeros(n), human_names
    from .robots import load_hand

    path = _DATA_DIR / f"mapping_{hand_name}.json"
    try:
        table = json.loads(path.read_text())
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path}: line {exc.lineno}, column {exc.colno}: {exc.msg}") from exc
    robot_names = tuple(load_hand(hand_name).joint_names)
    joints = table["joints"]
    missing = [j for j in robot_names if j not in joints]
    extra = [j for j in joints if j not in robot_names]
    if missing or extra:
        raise ValueError(f"{path}: joints {missing} of hand {hand_name!r} have no entry; "
                         f"entries {extra} are not joints of the hand")
    A = np.zeros((len(robot_names), len(human_names)))
    b = np.zeros(len(robot_names))
    for i, name in enumerate(robot_names):
        entry = joints[name]
        src = entry.get("from")
        if src is not None:
            if src not in human_names:
                raise ValueError(f"{path}: {name} maps from {src!r}, not a joint of the "
                                 f"human-like hand ({human_names})")
            A[i, human_names.index(src)] = float(entry.get("gain", 1.0))
        b[i] = math.radians(float(entry.get("offset_deg", 0.0)))
    A.setflags(write=False)
    b.setflags(write=False)
    return A, b, robot_names


def robot_joint_names(hand) -> tuple[str, ...]:
    """Joint names of a mapped hand in its configuration order."""
    return _mapping(_hand_name(hand))[2]


def map_to_robot(q_human: np.ndarray, hand="allegro", *, return_clipped: bool = False):
    """Map human-like hand configurations to a robot hand (seed 001, Sec. II-A).

    Direct joint mapping for index, middle and ring (and little where the robot has one),
    an offset at the thumb's CMC: ``q_robot = A q_human + b`` with ``A``, ``b`` from
    ``graspviz/data/mapping_<hand>.json``; the result is clipped into the robot's limits.

    Parameters
    ----------
    q_human : ndarray, shape (20,) or (..., 20)
        Radians, in the human-like hand's ``joint_names`` order.
    hand : str or Hand
        ``"allegro"``, or ``"humanlike"`` (identity).
    return_clipped : bool
        Also return the names of the robot joints that had to be clipped (any sample).

    Returns
    -------
    q_robot : ndarray, shape (nq,) or (..., nq)
        Radians, in the robot hand's ``joint_names`` order.
    clipped : list of str
        Only with ``return_clipped``.
    """
    name = _hand_name(hand)
    A, b, robot_names = _mapping(name)
    q = np.asarray(q_human, dtype=float)
    if q.ndim < 1 or q.shape[-1] != A.shape[1]:
        raise ValueError(f"q_human must have shape (..., {A.shape[1]}) in the human-like "
                         f"hand's joint order, got {q.shape}")
    if not np.all(np.isfinite(q)):
        raise ValueError("q_human contains non-finite values")
    raw = q @ A.T + b
    lower, upper = _limits(name)
    out = np.clip(raw, lower, upper)
    if not return_clipped:
        return out
    hit = np.any((out != raw).reshape(-1, len(robot_names)), axis=0)
    return out, [n for n, h in zip(robot_names, hit, strict=True) if h]


@functools.cache
def _limits(hand_name: str) -> tuple[np.ndarray, np.ndarray]:
    if hand_name == _demos.HUMAN_HAND:
        _, lo, hi = _demos.human_joints()
        return lo, hi
    from .robots import load_hand

    hand = load_hand(hand_name)
    return hand.lower, hand.upper


def map_demonstrations(demos: Demonstrations, hand="allegro") -> tuple[np.ndarray, list[str]]:
    """All trajectories mapped to a robot hand: ``(n_demos, n_steps, nq)`` and clipped joints."""
    return map_to_robot(demos.q, hand, return_clipped=True)


def fit_space(demos: Demonstrations, hand="allegro", n_components: int = DEFAULT_COMPONENTS,
              on: str = "trajectory", grasp_type: str | None = None,
              allow_fewer: bool = False, notes: tuple[str, ...] = ()) -> GraspSpace:
    """The grasp space of ``demos`` for a hand: PCA of the mapped demonstrations.

    ``on="trajectory"`` fits every sample (approach, preshape and final grasp, as seed 001
    does), ``on="final"`` the final postures only.
    """
    if on not in FITTED_ON:
        raise ValueError(f"on must be one of {FITTED_ON}, got {on!r}")
    name = _hand_name(hand)
    postures = demos.postures(on)
    mapped, clipped = map_to_robot(postures, name, return_clipped=True)
    lower, upper = _limits(name)
    notes = tuple(notes)
    if not demos.is_synthetic:
        kinds = sorted({s.split()[0] for s in demos.source})
        notes += (f"sources: {', '.join(kinds)}",)
    else:
        notes += ("fitted on synthetic demonstrations (graspviz.demos), not human recordings",)
    if clipped:
        notes += (f"mapping to {name} clipped joints {clipped}",)
    kinds = sorted(set(demos.grasp_type))
    return GraspSpace.fit(mapped, n_components, joint_names=_mapping(name)[2], lower=lower,
                          upper=upper, grasp_type=grasp_type or "+".join(kinds), hand=name,
                          fitted_on=on, allow_fewer=allow_fewer, notes=notes)


def _check_type(grasp_type: str, extra: tuple[str, ...] = ()) -> str:
    valid = GRASP_TYPES + tuple(extra)
    if grasp_type not in valid:
        raise ValueError(f"unknown grasp type {grasp_type!r}; grasp types are {valid}")
    return grasp_type


@functools.lru_cache(maxsize=64)
def _default_space(grasp_type: str, hand: str, n_components: int, on: str,
                   seed: int) -> GraspSpace:
    demos = default_demonstrations(grasp_type, seed)
    return fit_space(demos, hand, n_components, on, grasp_type=grasp_type)


@functools.lru_cache(maxsize=16)
def _default_demos(grasp_type: str, seed: int) -> Demonstrations:
    if grasp_type == "multi":
        return _demos.concatenate([_default_demos(g, seed) for g in _demos.SYNTHETIC_TYPES])
    return _demos.synthetic_demonstrations(grasp_type, seed=seed)


def default_demonstrations(grasp_type: str, seed: int = 0) -> Demonstrations:
    """The (synthetic, cached) demonstrations behind :func:`grasp_space`."""
    _check_type(grasp_type)
    return _default_demos(grasp_type, int(seed))


def grasp_space(grasp_type: str = "multi", hand="allegro",
                n_components: int = DEFAULT_COMPONENTS, on: str = "trajectory",
                seed: int = 0) -> GraspSpace:
    """The default grasp space of a type for a hand (cached; the arrays are read-only).

    Fitted on :func:`graspviz.demos.synthetic_demonstrations` (nine synthetic subjects, so
    the space's ``notes`` say synthetic), mapped to ``hand`` by :func:`map_to_robot`.

    Parameters
    ----------
    grasp_type : str
        One of :data:`GRASP_TYPES`.
    hand : str or Hand
        ``"allegro"`` or ``"humanlike"``.
    n_components : int
        1 to the hand's number of joints (default 5, seed 001).
    on : str
        ``"trajectory"`` (default, seed 001) or ``"final"``.
    """
    _check_type(grasp_type)
    if on not in FITTED_ON:
        raise ValueError(f"on must be one of {FITTED_ON}, got {on!r}")
    return _default_space(grasp_type, _hand_name(hand), _check_components(n_components), on,
                          int(seed))


# ---------------------------------------------------------------------------------------
# Record your own
# ---------------------------------------------------------------------------------------
class GraspLibrary:
    """Demonstrations and fitted grasp spaces per grasp type, with recording.

    The built-in types start with the synthetic demonstrations of :func:`grasp_space`;
    :meth:`record` adds a posed posture of the human-like hand to a type, built-in or new
    (a brand-new name creates a custom type), and drops the fitted spaces it changes
    (that type's and ``"multi"``'s), so the next :meth:`space` call refits on the spot.
    ``"multi"`` pools every demonstration, recorded ones included.

    A type with fewer than ``min_demos`` (default ``2 * n_components``) recorded
    demonstrations and no synthetic ones is completed according to ``few``:

    * ``"jitter"`` (default): padded with copies of the recorded postures perturbed by the
      synthetic model's structured noise (:func:`graspviz.demos.structured_jitter`), so the
      space always has ``n_components`` components; its ``notes`` say how many were padded;
    * ``"reduce"``: fitted on the recorded data alone with as many components as they
      support (``notes`` say so).

    Parameters
    ----------
    seed : int
        Seed of the synthetic data and of the padding.
    few : str
        ``"jitter"`` or ``"reduce"``.
    min_demos : int or None
        Recorded demonstrations below which ``few`` applies (default ``2 * n_components``).
    """

    def __init__(self, seed: int = 0, few: str = "jitter", min_demos: int | None = None,
                 n_steps: int = 50) -> None:
        if few not in ("jitter", "reduce"):
            raise ValueError(f"few must be 'jitter' or 'reduce', got {few!r}")
        self.seed, self.few, self.min_demos, self.n_steps = int(seed), few, min_demos, n_steps
        self._recorded: dict[str, list[Demonstrations]] = {}
        self._spaces: dict[tuple, GraspSpace] = {}

    def __repr__(self) -> str:
        rec = {k: len(v) for k, v in self._recorded.items()}
        return f"GraspLibrary(seed={self.seed}, few={self.few!r}, recorded={rec})"

    @property
    def grasp_types(self) -> tuple[str, ...]:
        """Built-in types then custom types, in order of creation."""
        return GRASP_TYPES + tuple(self.custom_types())

    def custom_types(self) -> list[str]:
        """Types that exist only through recordings."""
        return [g for g in self._recorded if g not in GRASP_TYPES]

    def n_recorded(self, grasp_type: str) -> int:
        """How many demonstrations were recorded for a type."""
        return len(self._recorded.get(grasp_type, []))

    def recorded(self, grasp_type: str) -> Demonstrations | None:
        """The recorded demonstrations of a type (``None`` if none)."""
        items = self._recorded.get(grasp_type)
        return _demos.concatenate(items) if items else None

    def demonstrations(self, grasp_type: str) -> Demonstrations:
        """All demonstrations of a type: synthetic (built-in types) plus recorded."""
        _check_type(grasp_type, tuple(self.custom_types()))
        parts = []
        if grasp_type == "multi":
            parts.append(default_demonstrations("multi", self.seed))
            parts += [d for items in self._recorded.values() for d in items]
        else:
            if grasp_type in GRASP_TYPES:
                parts.append(default_demonstrations(grasp_type, self.seed))
            parts += self._recorded.get(grasp_type, [])
        return _demos.concatenate(parts)

    def record(self, grasp_type: str, q_human: np.ndarray, *, object_name: str = "",
               object_size: float = float("nan"), subject: int = -1) -> Demonstrations:
        """Add a posed final posture of the human-like hand to a grasp type.

        ``q_human`` ``(20,)`` radians in the human-like hand's joint order, inside its
        limits. A new name creates a custom type (not ``"multi"``). The posture becomes a
        reach-and-grasp trajectory (:func:`graspviz.demos.record_posture`); the spaces of
        this type and of ``"multi"`` are refitted on the next :meth:`space` call. Returns
        the new demonstration.
        """
        if not isinstance(grasp_type, str) or not grasp_type.strip():
            raise ValueError(f"grasp_type must be a non-empty string, got {grasp_type!r}")
        if grasp_type == "multi":
            raise ValueError("record into a grasp type, not 'multi' (it pools all of them)")
        demo = _demos.record_posture(q_human, grasp_type, subject=subject,
                                     object_name=object_name, object_size=object_size,
                                     n_steps=self.n_steps)
        self._recorded.setdefault(grasp_type, []).append(demo)
        self._forget_spaces(grasp_type)
        return demo

    def discard(self, grasp_type: str, last_only: bool = False) -> int:
        """Drop the recordings of a type (or only the last one); returns how many remain."""
        items = self._recorded.get(grasp_type, [])
        if last_only and items:
            items.pop()
        else:
            items.clear()
        if not items:
            self._recorded.pop(grasp_type, None)
        self._forget_spaces(grasp_type)
        return len(items)

    def _forget_spaces(self, grasp_type: str) -> None:
        for key in [k for k in self._spaces if k[0] in (grasp_type, "multi")]:
            del self._spaces[key]

    def space(self, grasp_type: str, hand="allegro", n_components: int = DEFAULT_COMPONENTS,
              on: str = "trajectory") -> GraspSpace:
        """The grasp space of a type for a hand, fitted now if the data changed."""
        _check_type(grasp_type, tuple(self.custom_types()))
        name = _hand_name(hand)
        k = _check_components(n_components)
        if on not in FITTED_ON:
            raise ValueError(f"on must be one of {FITTED_ON}, got {on!r}")
        key = (grasp_type, name, k, on)
        if key in self._spaces:
            return self._spaces[key]
        if not self._recorded.get(grasp_type) and grasp_type != "multi" or (
                grasp_type == "multi" and not self._recorded):
            space = grasp_space(grasp_type, name, k, on, self.seed)
        elif grasp_type in GRASP_TYPES:
            space = fit_space(self.demonstrations(grasp_type), name, k, on, grasp_type)
        else:
            space = self._fit_custom(grasp_type, name, k, on)
        self._spaces[key] = space
        return space

    def _fit_custom(self, grasp_type: str, hand: str, k: int, on: str) -> GraspSpace:
        recorded = self.recorded(grasp_type)
        assert recorded is not None
        n_min = self.min_demos if self.min_demos is not None else 2 * k
        n = recorded.n_demos
        if self.few == "reduce" or n >= n_min:
            return fit_space(recorded, hand, k, on, grasp_type, allow_fewer=True)
        n_pad = n_min - n
        finals = recorded.final_postures()
        per = [n_pad // n + (1 if i < n_pad % n else 0) for i in range(n)]
        pads = []
        for i, count in enumerate(per):
            if count == 0:
                continue
            for q in _demos.structured_jitter(finals[i], count, seed=self.seed + 17 * i):
                pads.append(_demos.record_posture(
                    q, grasp_type, subject=-1, n_steps=self.n_steps,
                    source="recorded + structured jitter padding (graspviz.demos)"))
        data = _demos.concatenate([recorded, *pads])
        note = (f"padded {n} recorded demonstration(s) with {n_pad} jittered cop(ies) of "
                f"them (structured noise of the synthetic model) to reach {n_min}")
        return fit_space(data, hand, k, on, grasp_type, allow_fewer=True, notes=(note,))

"""Grasp spaces: PCA of demonstrated postures, ``q = m + K g`` (seed 001, Sec. II-A and Eq. 6).

A grasp space is the affine subspace of hand configurations spanned by the first principal
components of demonstrated postures:

    q = m + K g,    g = K^T (q - m)

with ``m`` the mean posture ``(n_joints,)`` radians, ``K`` the first ``n_components``
(five, after Santello et al. 1998 and seed 001) orthonormal eigenvectors of the posture
covariance ``(n_joints, n_components)`` and ``g`` the latent (synergy) coordinates. The
first component opens and closes the hand; the second shapes it (seed 001, Fig. 3).
:class:`GraspSpace` fits a space to postures (numpy SVD) and maps between ``q`` and ``g``;
:func:`fit_space` fits the space of a dataset for a hand, on the demonstrations mapped to it
(:mod:`graspviz.synergies.mapping`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from .._checks import check_int
from ..demos import Demonstrations
from .mapping import hand_name, joint_limits, map_to_robot, robot_joint_names

if TYPE_CHECKING:  # for annotations only: graspviz.robots imports Pinocchio
    from ..robots import Hand

#: Principal components of a grasp space by default (seed 001; Santello et al. 1998).
DEFAULT_COMPONENTS = 5
#: What a dataset's space can be fitted on: every sample, or the final postures.
FITTED_ON = ("trajectory", "final")


def check_components(n_components: int) -> int:
    """``n_components`` as an ``int`` (``ValueError`` otherwise); its range depends on the data."""
    return check_int("n_components", n_components)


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
        k = check_components(n_components)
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


def fit_space(demos: Demonstrations, hand: str | Hand = "allegro",
              n_components: int = DEFAULT_COMPONENTS, on: str = "trajectory",
              grasp_type: str | None = None, allow_fewer: bool = False,
              notes: tuple[str, ...] = ()) -> GraspSpace:
    """The grasp space of ``demos`` for a hand: PCA of the mapped demonstrations.

    ``on="trajectory"`` fits every sample (approach, preshape and final grasp, as seed 001
    does), ``on="final"`` the final postures only.
    """
    if on not in FITTED_ON:
        raise ValueError(f"on must be one of {FITTED_ON}, got {on!r}")
    name = hand_name(hand)
    postures = demos.postures(on)
    mapped, clipped = map_to_robot(postures, name, return_clipped=True)
    lower, upper = joint_limits(name)
    notes = tuple(notes)
    if not demos.is_synthetic:
        kinds = sorted({s.split()[0] for s in demos.source})
        notes += (f"sources: {', '.join(kinds)}",)
    else:
        notes += ("fitted on synthetic demonstrations (graspviz.demos), not human recordings",)
    if clipped:
        notes += (f"mapping to {name} clipped joints {clipped}",)
    kinds = sorted(set(demos.grasp_type))
    return GraspSpace.fit(mapped, n_components, joint_names=robot_joint_names(name), lower=lower,
                          upper=upper, grasp_type=grasp_type or "+".join(kinds), hand=name,
                          fitted_on=on, allow_fewer=allow_fewer, notes=notes)

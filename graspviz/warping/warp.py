"""The entry point of seed 001 B: :func:`warp` a source shape onto a target shape.

``warp(source, target)`` runs the paper's three steps on surflet sets (sampled from
objects, or given): rigid alignment from surflet pairs (:mod:`.alignment`), the optimal
assignment with the normal constraint and dummy points (:mod:`.assignment`), and the
interpolation of the correspondences into a continuous map (:mod:`.interpolation`). The
:class:`Warp` it returns maps any source point (``map``) and transfers contact points
onto the target's surface with their normals (``map_contacts``). Metres; the source's
points are in the source's world frame, the target's in the target's.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.spatial import cKDTree

from .._checks import check_int, check_points, check_real
from ..contact import project_to_surface
from ..errors import InputError, WarpError
from .alignment import Alignment, align
from .assignment import METHODS, Assignment, assign
from .interpolation import DEFAULT_NEIGHBOURS, ShepardMap
from .surflets import MAX_POINTS, NORMAL_TOLERANCE, as_surflets

__all__ = ["ASSIGNMENT_METHODS", "CONTACT_SPACINGS", "CONTACT_TOLERANCE", "DENSE_LIMIT",
           "SMOOTHING_FRACTION", "Warp",
           "WarpedContacts", "coordinate_colors", "warp"]

#: ``assignment=`` choices of :func:`warp`: ``"auto"`` or one of the assignment methods.
ASSIGNMENT_METHODS = ("auto", *METHODS)
#: ``"auto"`` solves densely while ``N_s * N_t`` is at most this, which is every size
#: accepted (:data:`graspviz.warping.surflets.MAX_POINTS` squared): the dense solver took
#: the less time at every size measured (benchmarks/bench_warping.py, N = 250 to 2000;
#: benchmarks/bench_limits.py, 1000 to 5000), and its memory stays within the limit
#: (benchmarks/bench_limits.py measures both).
DENSE_LIMIT = MAX_POINTS * MAX_POINTS
#: Default smoothing of the displacements, as a fraction of the target's bounding-box
#: diagonal (0.065 x 0.167 m = 11 mm for the source mug).
SMOOTHING_FRACTION = 0.065
#: Projection steps of warped contacts onto a target object's surface.
PROJECTION_STEPS = 8
#: A projected contact farther than this from the target's surface (m) is projected again.
PROJECTION_TOLERANCE = 1e-5
#: A warped contact goes to the nearest target surflet whose normal is within this many
#: degrees of the contact's turned normal (among the ``NORMAL_MATCH_CANDIDATES`` nearest).
NORMAL_MATCH_DEGREES = 45.0
NORMAL_MATCH_CANDIDATES = 32
#: :meth:`Warp.map_contacts` refuses a contact farther than this from the source object's
#: surface (m, by its signed distance), graspviz's bound: a contact is on the surface.
CONTACT_TOLERANCE = 0.005
#: Without a source object (surflets given), the bound is ``CONTACT_TOLERANCE`` plus this
#: many sample spacings (the median distance between neighbouring source surflets) from
#: the nearest source surflet: the reference grasps' contacts on the source mug were at
#: most 2.7 spacings from the nearest of 50, 100 or 1000 surflets.
CONTACT_SPACINGS = 4.0


def coordinate_colors(points: np.ndarray, lower: Any = None, upper: Any = None
                      ) -> np.ndarray:
    """The paper's Figure 4 colouring: RGB ``(N, 3)`` = the three coordinates of ``points
    (N, 3)`` scaled to ``[0, 1]`` between ``lower`` and ``upper`` (default: their bounding
    box), so red grows with ``x``, green with ``y`` and blue with ``z``."""
    p = check_points("points", points)
    lo = p.min(axis=0) if lower is None else np.asarray(lower, dtype=float)
    hi = p.max(axis=0) if upper is None else np.asarray(upper, dtype=float)
    span = np.where(hi - lo > 0, hi - lo, 1.0)
    return np.clip((p - lo) / span, 0.0, 1.0)


@dataclass(frozen=True)
class WarpedContacts:
    """Contacts transferred by :meth:`Warp.map_contacts`.

    Attributes
    ----------
    source : ndarray, shape (K, 3)
        The contacts on the source, metres.
    mapped : ndarray, shape (K, 3)
        Their images under the continuous map, before projection.
    points : ndarray, shape (K, 3)
        The images projected onto the target surface: the warped contacts.
    normals : ndarray, shape (K, 3)
        Outward unit normals of the target there.
    names : tuple of str
        The fingers the contacts belong to, when the input named them.
    """

    source: np.ndarray
    mapped: np.ndarray
    points: np.ndarray
    normals: np.ndarray
    names: tuple[str, ...] = ()

    @property
    def projection_distance(self) -> np.ndarray:
        """How far projection moved each mapped contact, ``(K,)`` metres."""
        return np.linalg.norm(self.points - self.mapped, axis=1)


@dataclass
class Warp:
    """A warp from a source shape to a target shape (see :func:`warp`).

    Attributes
    ----------
    source_points, source_normals : ndarray, shape (N_s, 3)
        The source surflets, source frame.
    target_points, target_normals : ndarray, shape (N_t, 3)
        The target surflets, target frame.
    T_source_to_target : ndarray, shape (4, 4)
        Step 1: the rigid alignment.
    pairs : ndarray of int, shape (M, 2)
        Step 2: correspondences ``(source index, target index)``.
    unassigned_source, unassigned_target : ndarray of int
        Points the dummies absorbed.
    alignment, assignment : Alignment, Assignment
        The two steps' full results.
    neighbours : int
        Correspondences per point of step 3's interpolation.
    smoothing : float
        Width (m) of the Gaussian smoothing of the correspondences' displacements before
        the interpolation (:mod:`graspviz.warping.interpolation`); 0: none.
    target : object or None
        The target object when one was given (``map_contacts`` projects onto its surface),
        else ``None`` (projection onto the nearest surflet's tangent plane).
    source_object : object or None
        The source object when one was given (``map_contacts`` checks that contacts lie on
        its surface), else ``None`` (checked against the source surflets).
    timings : dict of str to float
        Seconds per step: ``"alignment"``, ``"assignment"``, ``"interpolation"``.
    """

    source_points: np.ndarray
    source_normals: np.ndarray
    target_points: np.ndarray
    target_normals: np.ndarray
    T_source_to_target: np.ndarray
    pairs: np.ndarray
    unassigned_source: np.ndarray
    unassigned_target: np.ndarray
    alignment: Alignment
    assignment: Assignment
    neighbours: int = DEFAULT_NEIGHBOURS
    smoothing: float = 0.0
    target: Any = None
    timings: dict[str, float] = field(default_factory=dict)
    source_object: Any = None
    _map: ShepardMap | None = field(default=None, init=False, repr=False)
    _target_tree: cKDTree | None = field(default=None, init=False, repr=False)

    # -- step 3 ---------------------------------------------------------------------------
    def aligned(self, points: np.ndarray) -> np.ndarray:
        """Source points ``(K, 3)`` moved by ``T_source_to_target`` (step 1 only)."""
        T = self.T_source_to_target
        return check_points("points", points) @ T[:3, :3].T + T[:3, 3]

    @property
    def interpolator(self) -> ShepardMap:
        """Step 3's map of the aligned source frame (built once)."""
        if self._map is None:
            start = time.perf_counter()
            if len(self.pairs) == 0:
                raise WarpError("the assignment left every point unassigned: there is no "
                                "correspondence to interpolate", "pairs", self.pairs,
                                "at least one correspondence")
            x = self.aligned(self.source_points[self.pairs[:, 0]])
            y = self.target_points[self.pairs[:, 1]]
            self._map = ShepardMap(x, y - x, self.neighbours, self.smoothing)
            self.timings["interpolation"] = time.perf_counter() - start
        return self._map

    def map(self, points: np.ndarray) -> np.ndarray:
        """The continuous warp of source points ``(K, 3)``: target-frame points ``(K, 3)``.

        Aligned by ``T_source_to_target``, then displaced by the modified Shepard
        interpolation of the correspondences (:mod:`graspviz.warping.interpolation`):
        a correspondence's source point maps exactly to its target partner.
        """
        try:
            p = self.aligned(points)
        except InputError as exc:
            raise WarpError(str(exc), "points", points, "(K, 3) finite metres") from None
        return self.interpolator(p)

    def map_contacts(self, contacts: Any, normals: Any = None) -> WarpedContacts:
        """Warp contact points onto the target's surface and give its normals there.

        Parameters
        ----------
        contacts : ndarray, shape (K, 3), or a grasp
            Contact points in the source frame (metres), or anything with ``contacts``
            (and ``normals``) attributes: a :class:`graspviz.warping.ReferenceGrasp`, a
            :class:`graspviz.contact.ClosedHand`; its ``fingers`` / ``finger_names`` then
            name the result.
        normals : ndarray, shape (K, 3), optional
            The source surface's outward unit normals at the contacts (taken from the grasp
            when it has them; length 1 within
            :data:`graspviz.warping.surflets.NORMAL_TOLERANCE`).

        Raises
        ------
        WarpError
            Contacts that are not finite ``(K, 3)`` metres, normals of another shape or not
            of unit length, and a contact off the source surface: farther than
            :data:`CONTACT_TOLERANCE` from the source object's surface, or (surflets given)
            than ``CONTACT_TOLERANCE + CONTACT_SPACINGS`` sample spacings from the nearest
            source surflet.

        Each contact is mapped by :meth:`map`, then put on the target surface. With
        normals (graspviz's choice, so that a contact keeps to its part of the shape):
        the contact's normal is turned by the alignment's rotation, the nearest target
        surflet whose normal is within ``NORMAL_MATCH_DEGREES`` of it is found, the
        mapped point is moved onto that surflet's tangent plane and from there onto the
        target object's surface along its distance gradient. Without normals: straight
        onto the nearest surface. A target given as surflets stops at the tangent plane
        and gets that surflet's normal.
        """
        names: tuple[str, ...] = ()
        if hasattr(contacts, "contacts"):
            names = tuple(getattr(contacts, "fingers", getattr(contacts, "finger_names", ())))
            if normals is None:
                normals = getattr(contacts, "normals", None)
            contacts = contacts.contacts
        try:
            source = check_points("contacts", contacts)
            if normals is not None:
                normals = check_points("normals", normals)
                if normals.shape != source.shape:
                    raise InputError(f"normals {normals.shape} must match the contacts "
                                     f"{source.shape}", "normals", normals)
        except InputError as exc:
            raise WarpError(str(exc), exc.name or "contacts", exc.value,
                            "(K, 3) finite metres, one normal per contact") from None
        if normals is not None:
            length = np.linalg.norm(normals, axis=1)
            off = np.abs(length - 1.0) > NORMAL_TOLERANCE
            if off.any():
                i = int(np.argmax(np.abs(length - 1.0)))
                raise WarpError(f"normals must be unit vectors: {int(off.sum())} are not, the "
                                f"worst, of contact {i}, has length {length[i]:.6g}",
                                "normals", float(length[i]),
                                f"length 1 +- {NORMAL_TOLERANCE:g}")
        self._check_on_source(source)
        mapped = self.map(source)
        on_object = self.target is not None and hasattr(self.target, "signed_distance")
        if on_object:
            points, out_normals = self._onto_object(mapped)
        else:
            points, out_normals = self._onto_surflets(mapped, None)
        if normals is not None:
            # a contact whose nearest surface faces elsewhere goes to the nearest part that
            # faces its way (a handle contact mapped near the body stays on the handle)
            turned = normals @ self.T_source_to_target[:3, :3].T
            cos_match = np.cos(np.radians(NORMAL_MATCH_DEGREES))
            off = np.sum(out_normals * turned, axis=1) < cos_match
            if off.any():
                p2, n2 = self._onto_surflets(mapped[off], turned[off])
                if on_object:
                    p2, n2 = self._onto_object(p2)
                points[off], out_normals[off] = p2, n2
        return WarpedContacts(source, mapped, points, out_normals, names)

    def _check_on_source(self, contacts: np.ndarray) -> None:
        """Raise a :class:`WarpError` for a contact off the source surface (see
        :meth:`map_contacts`)."""
        if self.source_object is not None and hasattr(self.source_object, "signed_distance"):
            dist = np.abs(self.source_object.signed_distance(contacts))
            limit, what = CONTACT_TOLERANCE, "the source object's surface"
            allowed = f"|signed distance| <= {CONTACT_TOLERANCE:g} m"
        else:
            tree = cKDTree(self.source_points)
            dist = tree.query(contacts)[0]
            spacing = float(np.median(tree.query(self.source_points, k=2)[0][:, 1]))
            limit = CONTACT_TOLERANCE + CONTACT_SPACINGS * spacing
            what = "the nearest source surflet"
            allowed = (f"<= {limit:.4g} m ({CONTACT_TOLERANCE:g} m + {CONTACT_SPACINGS:g} "
                       f"sample spacings of {spacing:.3g} m)")
        far = dist > limit
        if far.any():
            i = int(np.argmax(dist))
            raise WarpError(f"contacts must lie on the source surface: {int(far.sum())} do not, "
                            f"contact {i} is {dist[i]:.4g} m from {what}", "contacts",
                            contacts[i], allowed)

    def _onto_object(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``points (K, 3)`` projected onto the target object's surface along its distance
        gradient, and its normals there. Where that does not converge (a crease of the
        distance field), from the nearest target surflet's tangent plane instead, and at
        worst the nearest surflet itself (which lies on the surface)."""
        p, n = project_to_surface(self.target, points, PROJECTION_STEPS)
        off = np.abs(self.target.signed_distance(p)) > PROJECTION_TOLERANCE
        if off.any():
            q, _m = self._onto_surflets(points[off], None)
            q, m = project_to_surface(self.target, q, PROJECTION_STEPS)
            still = np.abs(self.target.signed_distance(q)) > PROJECTION_TOLERANCE
            if still.any():
                _d, j = self._target_tree.query(points[off][still])
                q[still], m[still] = self.target_points[j], self.target_normals[j]
            p[off], n[off] = q, m
        return p, n

    def _onto_surflets(self, points: np.ndarray, normals: np.ndarray | None
                       ) -> tuple[np.ndarray, np.ndarray]:
        """``points (K, 3)`` moved onto the tangent plane of their nearest target surflet
        (with ``normals``: the nearest whose normal is within ``NORMAL_MATCH_DEGREES`` of
        theirs, among ``NORMAL_MATCH_CANDIDATES``), and that surflet's normal."""
        if self._target_tree is None:
            self._target_tree = cKDTree(self.target_points)
        k = min(NORMAL_MATCH_CANDIDATES, len(self.target_points))
        _d, j = self._target_tree.query(points, k=k)
        j = j.reshape(len(points), k)
        pick = np.zeros(len(points), dtype=int)
        if normals is not None:
            cos = np.einsum("kc,kjc->kj", normals, self.target_normals[j])
            ok = cos >= np.cos(np.radians(NORMAL_MATCH_DEGREES))
            pick = np.where(ok.any(axis=1), np.argmax(ok, axis=1), 0)  # nearest that agrees
        jj = j[np.arange(len(points)), pick]
        q, m = self.target_points[jj], self.target_normals[jj]
        return points - np.sum((points - q) * m, axis=1)[:, None] * m, m.copy()

    # -- views of the result ---------------------------------------------------------------
    @property
    def correspondences(self) -> tuple[np.ndarray, np.ndarray]:
        """``(source points (M, 3), target points (M, 3))`` of the pairs."""
        return self.source_points[self.pairs[:, 0]], self.target_points[self.pairs[:, 1]]

    def source_colors(self) -> np.ndarray:
        """Figure 4: each source point coloured by its source coordinates, ``(N_s, 3)``."""
        return coordinate_colors(self.source_points)

    def target_colors(self, unassigned: Any = (0.6, 0.6, 0.6)) -> np.ndarray:
        """Figure 4 on the target: each assigned target point in its source partner's
        colour, unassigned ones in ``unassigned`` (grey), ``(N_t, 3)``."""
        out = np.tile(np.asarray(unassigned, dtype=float), (len(self.target_points), 1))
        out[self.pairs[:, 1]] = self.source_colors()[self.pairs[:, 0]]
        return out

    @property
    def pair_angles(self) -> np.ndarray:
        """Angle between the normals of each pair, ``(M,)`` radians (aligned frame)."""
        n = self.source_normals[self.pairs[:, 0]] @ self.T_source_to_target[:3, :3].T
        m = self.target_normals[self.pairs[:, 1]]
        return np.arccos(np.clip(np.sum(n * m, axis=1), -1.0, 1.0))

    def __repr__(self) -> str:
        return (f"Warp({len(self.source_points)} -> {len(self.target_points)} surflets, "
                f"{len(self.pairs)} pairs, {len(self.unassigned_source)} + "
                f"{len(self.unassigned_target)} unassigned, {self.assignment.method})")


def warp(source: Any, target: Any, n_points: int = 1000, seed: int = 0,
         normal_constraint: bool = True, assignment: str = "auto",
         dummy_cost: float | None = None, neighbours: int = DEFAULT_NEIGHBOURS,
         smoothing: float | None = None, n_pairs: int = 2000, icp_iterations: int = 20
         ) -> Warp:
    """Warp ``source`` onto ``target`` (seed 001 B): align, assign, interpolate.

    Parameters
    ----------
    source, target : graspviz.objects.Shape or (points (N, 3), normals (N, 3))
        Objects (``n_points`` surflets are sampled from each, world frame; the source
        with ``seed``, the target with ``seed + 1``) or surflet sets (metres, outward unit
        normals), at least :data:`graspviz.warping.surflets.MIN_SURFLETS` each.
    n_points : int
        Surflets sampled per object, at most :data:`graspviz.warping.surflets.MAX_POINTS`.
    seed : int
        Seed of the sampling and of the alignment's pair sampling.
    normal_constraint : bool
        The paper's Eq. 5 (no pair with normals more than 90 degrees apart); ``False``
        shows what happens without it.
    assignment : {"auto", "dense", "sparse"}
        Solver of the (same) assignment problem; ``"auto"`` is dense up to
        :data:`DENSE_LIMIT` pairs (every size accepted), sparse beyond.
    dummy_cost : float, optional
        The dummy points' cost ``L`` in metres (default: larger than every distance).
    neighbours : int
        Correspondences per point of the interpolation.
    smoothing : float, optional
        Width (m) of the Gaussian smoothing of the correspondences' displacements before
        the interpolation; default ``SMOOTHING_FRACTION`` of the target's size (11 mm for
        the source mug), 0 for none (the map then reproduces every correspondence
        exactly). Why smooth: :mod:`graspviz.warping.interpolation`.
    n_pairs, icp_iterations : int
        Alignment settings (:func:`graspviz.warping.alignment.align`).

    Memory: the dense assignment's ``N_s x N_t`` float64 matrix dominates (800 MB at
    10,000 points each); sets of more than :data:`graspviz.warping.surflets.MAX_POINTS`
    surflets are refused before any work.

    Raises
    ------
    WarpError
        For bad inputs: the message names the value and the allowed range.
    """
    if assignment not in ASSIGNMENT_METHODS:
        raise WarpError(f"assignment must be one of {list(ASSIGNMENT_METHODS)}, got "
                        f"{assignment!r}", "assignment", assignment,
                        ", ".join(ASSIGNMENT_METHODS))
    try:
        seed = check_int("seed", seed, 0, 2**32 - 1)
        neighbours = check_int("neighbours", neighbours, 2, 1000)
        if smoothing is not None:
            smoothing = check_real("smoothing", smoothing, 0.0, 1.0, unit="m")
    except InputError as exc:
        raise WarpError(str(exc), exc.name or "", exc.value) from None
    src = as_surflets("source", source, n_points, seed)
    tgt = as_surflets("target", target, n_points, seed + 1)
    if smoothing is None:
        smoothing = SMOOTHING_FRACTION * float(np.linalg.norm(np.ptp(tgt[0], axis=0)))
    timings = {}
    start = time.perf_counter()
    try:
        alignment = align(src, tgt, seed=seed, n_pairs=n_pairs, icp_iterations=icp_iterations)
    except WarpError:
        raise
    except InputError as exc:
        raise WarpError(str(exc), exc.name or "", exc.value) from None
    timings["alignment"] = time.perf_counter() - start
    T = alignment.T_source_to_target
    aligned = (src[0] @ T[:3, :3].T + T[:3, 3], src[1] @ T[:3, :3].T)
    method = assignment
    if method == "auto":
        method = "dense" if len(src[0]) * len(tgt[0]) <= DENSE_LIMIT else "sparse"
    start = time.perf_counter()
    result = assign(aligned, tgt, dummy_cost=dummy_cost, normal_constraint=normal_constraint,
                    method=method)
    timings["assignment"] = time.perf_counter() - start
    out = Warp(src[0], src[1], tgt[0], tgt[1], T, result.pairs, result.unassigned_source,
               result.unassigned_target, alignment, result, neighbours, smoothing,
               target if hasattr(target, "signed_distance") else None, timings,
               source if hasattr(source, "signed_distance") else None)
    if len(out.pairs):
        _ = out.interpolator  # build step 3 now, so its time is part of the warp's
    return out

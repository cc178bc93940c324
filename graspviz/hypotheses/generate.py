"""Grasp hypotheses from the grid of medial spheres (seed 002, Sec. III-A): :func:`generate`.

For every approach of :func:`graspviz.hypotheses.approaches` (from the filtered medial
spheres' local symmetry):

1. the hand is turned so its palm normal points along the approach and its lateral axis
   along the orientation (:meth:`HandGeometry.rotation`), its grasp centre on the medial
   centre;
2. it is moved back along the approach, in steps of ``step`` metres, until every
   collision sphere of the preshaped hand clears the object by ``margin`` (the paper's
   "placed back until collision-free");
3. its fingers are closed until contact (:func:`graspviz.contact.close_hand`, joint by
   joint, proximal to distal; the placements the next approaches will need are closed
   together by :func:`graspviz.contact.close_hands`, which gives each the closing it gets
   alone);
4. the touching fingers' contacts (the surface point nearest each distal link, with the
   outward normal there) are tested for force closure and rated by epsilon
   (:mod:`graspviz.quality`: ``mu`` = 0.5 by default, 8 cone edges, torques about the
   centre of mass scaled by half the diagonal of the object's bounding box in its own
   frame, ``rho = |high - low| / 2``). That is the largest radius about the centre of mass
   for a box, and more than it for other shapes: 75.5 mm for the paper's cylinder, whose
   farthest points (the rims) are 68.7 mm from it. An epsilon below ``MIN_EPSILON``
   (1e-6) counts as not in closure.

The paper keeps the hypotheses in force closure (``require_force_closure=True``). Poses are
object-frame: ``T_hand_to_object`` places the palm frame; a hypothesis' world pose is
``T_object_to_world @ T_hand_to_object``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from .._checks import check_int, check_real
from ..contact import close_hands
from ..errors import InputError
from ..medial import local_symmetry, medial_spheres
from ..quality import epsilon, force_closure
from ..quality.wrenches import MAX_MU
from .approach import MAX_SPACING, MIN_SPACING, Approach, approaches
from .hand_geometry import HandGeometry, hand_geometry, thumb_clearance

__all__ = ["DEFAULT_MU", "GraspHypothesis", "Hypotheses", "generate", "place_hand"]

#: Default friction coefficient of the force-closure test.
DEFAULT_MU = 0.5
#: Farthest the hand is moved back along an approach, m.
MAX_BACKOFF = 0.25
#: Shifts of the object along the hand's fingers tried per approach, m (first that closes).
SHIFTS = (0.0, 0.02)
#: Extra back-offs tried per shift, m.
BACKOFFS = (0.0, 0.02)
#: Grasps with a smaller epsilon are on the boundary of force closure (round-off decides
#: whether they are in it) and count as not in closure.
MIN_EPSILON = 1e-6
#: How much more than the distance it moves a clearance must exceed the margin to prove a
#: pose free unmeasured, m (round-off of the distances).
_PROVEN_SLACK = 1e-9
#: Approaches whose next placements are closed together (:func:`close_hands`).
CLOSING_BATCH = 48


@dataclass(frozen=True)
class GraspHypothesis:
    """One planned grasp (object frame; see the module docstring).

    Attributes
    ----------
    T_hand_to_object : ndarray, shape (4, 4)
        The palm frame's pose; its translation is the wrist position of the paper's
        Figure 3.
    q : ndarray, shape (nq,)
        Hand joint angles after closing, rad.
    q_preshape : ndarray, shape (nq,)
        The preshape it closed from (the thumb possibly opened), rad.
    approach : ndarray, shape (3,)
        Unit approach direction (hand towards object).
    orientation : ndarray, shape (3,)
        Unit hand orientation (the lateral axis the fingers wrap around).
    centre : ndarray, shape (3,)
        The medial sphere centre it aims at, m.
    fingertips : ndarray, shape (F, 3)
        Fingertip positions after closing, m (``finger_names`` order).
    finger_names : tuple of str
    touching : ndarray of bool, shape (F,)
    contacts : ndarray, shape (K, 3)
        Contact points of the touching fingers, m.
    normals : ndarray, shape (K, 3)
        Outward surface normals there.
    force_closure : bool
    epsilon : float
        Ferrari-Canny epsilon (0 when not in force closure).
    kind : str
        ``"axis"``, ``"plane"`` or ``"point"``: the local symmetry it comes from.
    backoff : float
        How far the hand was moved back from the medial centre, m.
    tcp : ndarray, shape (3,)
        The hand's point on the approach line, ``centre - backoff * approach`` (its grasp
        centre, shifted along the fingers by the placement), m: the purple spheres of the
        paper's Figure 3 ("the final wrist positions ... located at the approach
        directions").
    """

    T_hand_to_object: np.ndarray
    q: np.ndarray
    q_preshape: np.ndarray
    approach: np.ndarray
    orientation: np.ndarray
    centre: np.ndarray
    fingertips: np.ndarray
    finger_names: tuple[str, ...]
    touching: np.ndarray
    contacts: np.ndarray
    normals: np.ndarray
    force_closure: bool
    epsilon: float
    kind: str
    backoff: float
    tcp: np.ndarray

    @property
    def wrist(self) -> np.ndarray:
        """The palm frame's origin ``(3,)``, object frame, m (the paper's wrist position)."""
        return self.T_hand_to_object[:3, 3].copy()

    def T_hand_to_world(self, T_object_to_world: np.ndarray) -> np.ndarray:
        """The palm frame's pose ``(4, 4)`` for an object pose."""
        return np.asarray(T_object_to_world, dtype=float) @ self.T_hand_to_object


@dataclass(frozen=True)
class Hypotheses:
    """What :func:`generate` made, with its intermediate steps (for lessons and plots).

    Attributes
    ----------
    hypotheses : list of GraspHypothesis
        The kept hypotheses (in force closure unless asked otherwise), in approach order.
    tried : int
        Approaches tried.
    rejected : dict of str to int
        Why the others were dropped: ``"no_free_pose"``, ``"no_contact"``,
        ``"no_force_closure"``.
    spheres, symmetry
        The filtered medial spheres and their local symmetry.
    """

    hypotheses: list
    tried: int
    rejected: dict
    spheres: object = field(repr=False)
    symmetry: object = field(repr=False)

    def __len__(self) -> int:
        return len(self.hypotheses)

    def __iter__(self):
        return iter(self.hypotheses)

    def __getitem__(self, k):
        return self.hypotheses[k]


def place_hand(geom: HandGeometry, obj, approach: Approach, shift: float = 0.0,
               step: float = 0.002, margin: float = 0.001, with_thumb: bool = False
               ) -> tuple[np.ndarray, float] | None:
    """``(T_hand_to_object (4, 4), backoff m)``: the hand at the first collision-free pose
    along ``approach`` (see the module docstring), its grasp centre ``shift`` metres along
    its distal axis from the medial centre, or ``None`` if none within
    :data:`MAX_BACKOFF`. The thumb's spheres count only ``with_thumb``. ``obj`` in its own
    frame."""
    R = geom.rotation(approach.direction, approach.orientation)
    base = approach.centre - R @ (geom.grasp_centre + shift * geom.distal)
    t = np.arange(0.0, MAX_BACKOFF + 1e-12, step)
    keep = np.ones(len(geom.radii), dtype=bool) if with_thumb else ~geom.is_thumb
    spheres = base + geom.spheres[keep] @ R.T                          # (P, 3)
    radii = geom.radii[keep]
    # the first pose free from there on (a pose free only between two touching ones is
    # not): one past the farthest pose that is not free. Walked from the farthest pose in
    # (sphere tracing): a signed distance is 1-Lipschitz and the hand moves |t - t'| between
    # poses t and t', so a pose whose clearance exceeds the margin by c proves every pose
    # less than c nearer free without measuring it
    s = len(t) - 1
    while s >= 0:
        clear = float(np.min(obj.signed_distance(spheres - t[s] * approach.direction) - radii))
        if clear < margin:
            break
        s = int(np.searchsorted(t, t[s] - (clear - margin) + _PROVEN_SLACK, side="left")) - 1 \
            if clear - margin > step else s - 1
    k = s + 1
    if k >= len(t):
        return None
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = base - t[k] * approach.direction
    return T, float(t[k])


def _placement(geom: HandGeometry, obj, app: Approach, pair: tuple[float, float],
               placed_at: dict, margin: float = 0.001) -> tuple | None:
    """The candidate ``(T_hand_to_object, backoff, q_start)`` of one ``(shift, extra)`` pair
    along an approach: the hand placed (:func:`place_hand`, kept per shift in
    ``placed_at``), moved back ``extra`` more, with the most opposed thumb that clears the
    object; ``None`` if there is no such pose."""
    shift, extra = pair
    if shift not in placed_at:
        placed_at[shift] = place_hand(geom, obj, app, shift=shift, margin=margin)
    placed = placed_at[shift]
    if placed is None:
        return None
    T = placed[0].copy()
    T[:3, 3] -= extra * app.direction
    for q in geom.thumb_options:
        if thumb_clearance(geom, obj, q, T) >= margin:
            return T, placed[1] + extra, q
    return None


def generate(obj, hand, resolution: float = 0.004, min_radius: float | None = None,
             min_angle: float = np.radians(120.0), spacing: float = 0.02,
             n_directions: int = 8, mu: float = DEFAULT_MU, require_force_closure: bool = True,
             min_contacts: int = 2, shifts: tuple[float, ...] = SHIFTS,
             backoffs: tuple[float, ...] = BACKOFFS,
             progress: Callable[[float, str], None] | None = None) -> Hypotheses:
    """Grasp hypotheses of ``hand`` on ``obj`` (see the module docstring).

    Parameters
    ----------
    obj : graspviz.objects.Shape or graspviz.medial.TriangleMesh
        Its pose is ignored: hypotheses are in the object frame.
    hand : graspviz.robots.Hand
    resolution : float
        Medial sphere grid, m.
    min_radius : float, optional
        Spheres smaller than this are dropped, m (default: 40 % of the largest).
    min_angle : float
        Spheres with a smaller object angle are dropped, rad (default 120 deg).
    spacing, n_directions
        Approach centres per cell of ``spacing`` m (in ``[MIN_SPACING, MAX_SPACING]``,
        :mod:`.approach`), directions per centre.
    mu : float
        Friction coefficient of the force-closure test, in ``[0, MAX_MU]``
        (:data:`graspviz.quality.MAX_MU`).
    require_force_closure : bool
        Keep only hypotheses in force closure (the paper).
    min_contacts : int
        Fewer touching fingers than this and a placement is dropped.
    shifts, backoffs : tuple of float
        Placements tried per approach (m): the object shifted along the fingers, then the
        hand moved back further; for each, the most opposed thumb that clears the object.
        The first placement that closes in force closure is kept; placements are tried in
        the order of how many earlier approaches they closed (ties in the given order).
    progress : callable, optional
        ``progress(fraction, message)``.

    Returns
    -------
    Hypotheses
        A list-like of :class:`GraspHypothesis` with the steps that made it.
    """
    mu = check_real("mu", mu, 0.0, MAX_MU)
    # checked before the medial spheres are computed, so a bad value fails at once
    spacing = check_real("spacing", spacing, MIN_SPACING, MAX_SPACING, unit="m")
    min_contacts = check_int("min_contacts", min_contacts, 1, 10)
    local = obj.with_pose(np.eye(4))
    spheres = medial_spheres(local, resolution)
    if len(spheres) == 0:
        raise InputError(f"no medial spheres at resolution {resolution} m: the object is "
                         f"thinner than the grid; use a finer resolution", "resolution",
                         resolution)
    r_min = 0.4 * float(spheres.radii.max()) if min_radius is None else min_radius
    kept = spheres.filter(min_radius=r_min, min_angle=min_angle)
    symmetry = local_symmetry(kept)
    todo = approaches(kept, symmetry, spacing=spacing, n_directions=n_directions)
    geom = hand_geometry(hand)
    low, high = (np.asarray(b, dtype=float) for b in local.bounds())
    rho = 0.5 * float(np.linalg.norm(high - low))
    out: list[GraspHypothesis] = []
    rejected = {"no_free_pose": 0, "no_contact": 0, "no_force_closure": 0}
    pairs = [(s, b) for s in shifts for b in backoffs]
    wins = dict.fromkeys(pairs, 0)
    placed_at: list[dict] = [{} for _ in todo]
    candidates: dict[tuple[int, tuple], tuple | None] = {}
    closings: dict[tuple[int, tuple], object] = {}
    rated: dict[tuple[int, tuple], tuple] = {}

    def candidate(k: int, pair: tuple) -> tuple | None:
        if (k, pair) not in candidates:
            candidates[k, pair] = _placement(geom, local, todo[k], pair, placed_at[k])
        return candidates[k, pair]

    def rating(k: int, pair: tuple) -> tuple:
        """``(enough contacts, in force closure, epsilon, contacts, normals)`` of a closing."""
        if (k, pair) not in rated:
            closed = closings[k, pair]
            touching = np.asarray(closed.touching, dtype=bool)
            pts, nrm = closed.contacts[touching], closed.normals[touching]
            fc = eps = None
            if touching.sum() >= min_contacts:
                fc = bool(force_closure(pts, nrm, mu, centre=np.zeros(3), torque_scale=rho))
                eps = float(epsilon(pts, nrm, mu, centre=np.zeros(3), torque_scale=rho)) \
                    if fc else 0.0
                if eps < MIN_EPSILON:  # on the boundary of closure, to round-off: not in it
                    fc, eps = False, 0.0
            rated[k, pair] = (fc is not None, fc, eps, pts, nrm)
        return rated[k, pair]

    def keeps(k: int, pair: tuple) -> bool:
        enough, fc = rating(k, pair)[:2]
        return enough and (fc or not require_force_closure)

    def needed(k: int, order: list) -> tuple | None:
        """The first placement of approach ``k`` tried in ``order`` that is not closed yet,
        unless one closed already is kept before it."""
        for pair in order:
            if candidate(k, pair) is None:
                continue
            if (k, pair) not in closings:
                return pair
            if keeps(k, pair):
                return None
        return None

    for k, app in enumerate(todo):
        if progress is not None and k % 20 == 0:
            progress(k / max(len(todo), 1), f"hypothesis {k}/{len(todo)}")
        found, why = None, "no_free_pose"
        # placements that worked for earlier approaches of this object go first
        order = sorted(pairs, key=lambda pair: -wins[pair])
        for pair in order:
            placed = candidate(k, pair)
            if placed is None:
                continue
            if (k, pair) not in closings:
                # close this one together with what the next approaches will need if the
                # order stays: each closing is the same alone or in a batch
                batch = [(j, p) for j in range(k, min(k + CLOSING_BATCH, len(todo)))
                         if (p := needed(j, order)) is not None]
                closed = close_hands(geom.closing, local,
                                     [candidate(j, p)[::2] for j, p in batch])
                closings.update(zip(batch, closed, strict=True))
            T, backoff, q_start = placed
            enough, fc, eps, pts, nrm = rating(k, pair)
            if not enough:
                why = "no_contact" if why == "no_free_pose" else why
                continue
            if not fc:
                why = "no_force_closure"
                if require_force_closure:
                    continue
            closed = closings[k, pair]
            found = GraspHypothesis(
                T_hand_to_object=T, q=closed.q, q_preshape=q_start, approach=app.direction,
                orientation=app.orientation, centre=app.centre, fingertips=closed.fingertips,
                finger_names=tuple(closed.finger_names),
                touching=np.asarray(closed.touching, dtype=bool), contacts=pts,
                normals=nrm, force_closure=fc, epsilon=eps, kind=app.kind, backoff=backoff,
                tcp=app.centre - backoff * app.direction)
            wins[pair] += 1
            break
        if found is None:
            rejected[why] += 1
        else:
            out.append(found)
    return Hypotheses(out, len(todo), rejected, kept, symmetry)

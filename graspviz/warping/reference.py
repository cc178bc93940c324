"""Known grasps on the source mug, one per grasp type: the contacts warping transfers.

Seed 001 warps the contact points of *human* grasps on a known mug. graspviz has no
recordings; its human grasps are the synthetic demonstrations
(:func:`graspviz.demos.synthetic_demonstrations`), and the reference grasp of each type is
**a demonstration of that type on the source mug by the same generator**: the final
posture (before the marker noise) of one synthetic subject's trial on a part of
:data:`graspviz.warping.category.SOURCE_MUG` (:data:`REFERENCE_DEMOS`), made by
:func:`graspviz.demos.synthetic.final_postures` exactly as the generator makes every
trial, so it passes the generator's checks (:func:`graspviz.demos.feasible.grasp_faults`:
pads on the surface, no link and no palm inside the mug, no finger inside another, no joint
at a limit). ``"multi"`` pools every type; its reference is a surrounding grasp of another
subject.

The contacts (``contacts``, one per finger) are what warping transfers: per finger of
the type on its part (:func:`graspviz.demos.contact_fingers`; the hook's: the index and
middle) its fingertip frame projected onto the
mug's surface (lateral: the thumb's pad and the index finger's side, the point of its
links that touch nearest the thumb's tip). The grasp also holds the mug with the other
links and the palm that touch it: ``hold_points`` are all of them (every sample of a
link's centre line, 25 per link, whose capsule is within :data:`TOUCH` of the surface,
and every point of a 16 x 16 grid on the palm's face within :data:`TOUCH`: a link that
lies along the surface touches it along a segment, not at one point), and ``epsilon``
is the Ferrari-Canny epsilon of those contacts at mu = :data:`MU` (hard fingers,
:func:`graspviz.quality.epsilon`); ``tip_epsilon`` that of the fingertip contacts alone.

===============  ====================================================================
grasp type       the grasp (generator type on a mug part, :data:`REFERENCE_DEMOS`)
===============  ====================================================================
``multi``        a surrounding grasp of the body (subject 1)
``tripod``       thumb against index and middle across the handle's tube
``surrounding``  the body across the palm, the fingers around it (subject 0)
``lateral``      the handle's tube between the thumb's pad and the side of the index's
                 proximal phalanx, straight across it; the index lies along the tube
``pinch``        thumb against index across the handle's tube
``sphere``       the body in the sphere's spherical closing (subject 3; the body's radius,
                 40 mm, is among the sphere's object radii, 36-52 mm)
``hook``         the index and middle through the handle, the backs of their proximal
                 phalanges on the inner side of its tube, their pads and the palm on the
                 body (subject 0; :func:`graspviz.demos.placements._through_handle`)
===============  ====================================================================

Every reference is in force closure at mu = 0.5 (``epsilon`` > 0), and every reference's
posture lies inside its grasp space's latent range (``tests/warping``).

The hook holds the mug as people carry one by its handle: the two fingers that fit in the
handle's opening pass through it (the ring and little fingers, 20 and 38 mm from the
middle, do not: the ring curls onto the body below the handle, the little stays open
under the mug), the backs of their proximal
phalanges push the tube outwards and their pads push the body inwards, an opposing pair
on one rigid object. The four fingers alone are not in force closure: nothing of them
pushes the mug away from the wrist (along the palm's ``+x``; a linear program on their
contact wrenches finds that direction unresisted, ``tests/warping``). The palm's face,
resting on the body beside the handle, does: with it the hold is in force closure.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..objects import Mug
from .category import SOURCE_MUG

__all__ = ["MU", "REFERENCE_DEMOS", "TOUCH", "ReferenceGrasp", "compute_reference_grasps",
           "load_reference_grasps", "reference_grasps", "save_reference_grasps",
           "shipped_path"]

_DATA = Path(__file__).resolve().parents[1] / "data"

#: Per grasp type: the generator's type, the mug part it grasps (a prop of
#: :data:`graspviz.demos.PROPS`) and the synthetic subject whose trial it is.
REFERENCE_DEMOS: dict[str, tuple[str, str, int]] = {
    "multi": ("surrounding", "mug", 1),
    "tripod": ("tripod", "mug handle", 0),
    "surrounding": ("surrounding", "mug", 0),
    "lateral": ("lateral", "mug handle", 0),
    "pinch": ("pinch", "mug handle", 0),
    "sphere": ("sphere", "mug", 3),
    "hook": ("hook", "mug handle", 0),
}
#: Friction coefficient of ``epsilon``.
MU = 0.5
#: A link or the palm closer than this to the surface (m) touches it.
TOUCH = 1.0e-3


@dataclass(frozen=True)
class ReferenceGrasp:
    """One known grasp on the source mug (see the module docstring).

    Attributes
    ----------
    grasp_type : str
    object : graspviz.objects.Mug
        The source mug, at the identity pose.
    hand : str
        ``"humanlike"``.
    q : ndarray, shape (nq,)
        The hand's configuration, rad.
    T_hand_to_world : ndarray, shape (4, 4)
        The palm pose, mug frame.
    fingers : tuple of str
        The fingers with a contact, in the order of the arrays.
    contacts, normals : ndarray, shape (F, 3)
        Contacts on the mug's surface (m) and the mug's outward normals there.
    fingertips : ndarray, shape (F, 3)
        Fingertip frame positions, m.
    tip_clearance : ndarray, shape (F,)
        Gap between each contact finger's pad (its fingertip frame less half the distal
        link's thickness; lateral's index: its side) and the mug, m.
    on_handle : ndarray of bool, shape (F,)
        Contacts on the handle.
    hold_points, hold_normals : ndarray, shape (H, 3)
        Every contact of the grasp (links and palm within :data:`TOUCH`), m.
    epsilon, tip_epsilon : float
        Ferrari-Canny epsilon at mu = :data:`MU` of ``hold_points`` and of ``contacts``.
    demo : tuple
        ``(generator type, mug part, subject)`` of the demonstration.
    """

    grasp_type: str
    object: Mug
    hand: str
    q: np.ndarray
    T_hand_to_world: np.ndarray
    fingers: tuple[str, ...]
    contacts: np.ndarray
    normals: np.ndarray
    fingertips: np.ndarray
    tip_clearance: np.ndarray
    on_handle: np.ndarray
    hold_points: np.ndarray
    hold_normals: np.ndarray
    epsilon: float
    tip_epsilon: float
    demo: tuple


def _normals(obj, p: np.ndarray, h: float = 1e-6) -> np.ndarray:
    g = np.column_stack([(obj.signed_distance(p + h * e) - obj.signed_distance(p - h * e))
                         / (2 * h) for e in np.eye(3)])
    return g / np.linalg.norm(g, axis=1, keepdims=True)


def project(obj, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The surface points nearest ``points (K, 3)`` (m) and the outward normals there: the
    nearest of 200000 surface samples (seed 0, about 0.5 mm apart on the source mug), then
    steps along the signed distance's gradient while they bring the point closer to the
    surface."""
    from scipy.spatial import cKDTree

    surface, _ = obj.sample_surface(200_000, seed=0)
    p = surface[cKDTree(surface).query(np.asarray(points, dtype=float))[1]]
    for _ in range(4):
        step = p - obj.signed_distance(p)[:, None] * _normals(obj, p)
        better = np.abs(obj.signed_distance(step)) < np.abs(obj.signed_distance(p))
        p = np.where(better[:, None], step, p)
    return p, _normals(obj, p)


def link_samples(hand, q: np.ndarray, T: np.ndarray, finger: str, n: int = 25
                 ) -> tuple[np.ndarray, np.ndarray]:
    """Points ``(K, n, 3)`` along each link's centre line of ``finger`` (world frame, m)
    and the links' half thicknesses ``(K,)`` (the capsules of the hand's links)."""
    c = hand.joint_centres(q, T)[finger]
    half = 0.5 * np.asarray(hand.link_thickness[finger][-(len(c) - 1):])
    u = np.linspace(0.0, 1.0, n)[None, :, None]
    return c[:-1, None] + (c[1:] - c[:-1])[:, None] * u, half


def _demo(grasp_type: str):
    from ..demos.postures import SYNTHETIC_TYPES
    from ..demos.props import demo_object
    from ..demos.synthetic import draw_subject, final_postures, trial_parameters

    gen, part, subject = REFERENCE_DEMOS[grasp_type]
    size = {"mug": SOURCE_MUG.radius, "mug top": SOURCE_MUG.radius,
            "mug handle": SOURCE_MUG.handle_thickness / 2}[part]
    obj = demo_object(part, size)
    assert (obj.radius, obj.height, obj.handle_radius, obj.handle_thickness, obj.wall) == (
        SOURCE_MUG.radius, SOURCE_MUG.height, SOURCE_MUG.handle_radius,
        SOURCE_MUG.handle_thickness, SOURCE_MUG.wall)
    rng = np.random.default_rng([0, 1 + SYNTHETIC_TYPES.index(gen), 7919, subject])
    q, T, _ = final_postures(gen, [part], np.array([size]),
                             trial_parameters([draw_subject(0, subject)], np.array([0])), rng)
    return gen, part, subject, q[0], np.linalg.inv(T[0])


def _grasp(hand, grasp_type: str) -> ReferenceGrasp:
    from .. import quality
    from ..demos.feasible import palm_points
    from ..demos.postures import contact_fingers

    gen, part, subject, q, T = _demo(grasp_type)
    mug = SOURCE_MUG
    fingers = ("thumb", "index") if gen == "lateral" else contact_fingers(gen, part)
    tips = hand.fingertips(q, T)
    names = list(hand.finger_names)
    near, gap = [], []
    for f in fingers:
        tip = tips[names.index(f)]
        if gen == "lateral" and f == "index":   # its side, opposite the thumb's pad
            pts, half = link_samples(hand, q, T, f)
            clear = mug.signed_distance(pts.reshape(-1, 3)).reshape(pts.shape[:2]) \
                - half[:, None]
            d = np.linalg.norm(pts - tips[names.index("thumb")], axis=-1)
            d[clear > TOUCH] = np.inf        # of the points that touch, nearest the thumb
            k, j = np.unravel_index(np.argmin(d), d.shape)
            near.append(pts[k, j])
            gap.append(float(mug.signed_distance(pts[k, j][None])[0]) - half[k])
        else:
            near.append(tip)
            gap.append(float(mug.signed_distance(tip[None])[0])
                       - 0.5 * hand.link_thickness[f][-1])
    contacts, normals = project(mug, np.array(near))
    hold = []
    for f in hand.finger_names:
        pts, half = link_samples(hand, q, T, f)
        clear = mug.signed_distance(pts.reshape(-1, 3)).reshape(pts.shape[:2]) - half[:, None]
        hold.extend(pts[clear < TOUCH])     # a link along the surface touches along it
    palm = palm_points(hand, T)
    hold.extend(palm[mug.signed_distance(palm) < TOUCH])
    hold_points, hold_normals = project(mug, np.array(hold))
    arrays = [q, T, contacts, normals, tips, hold_points, hold_normals]
    for a in arrays:
        a.flags.writeable = False
    index = [names.index(f) for f in fingers]
    return ReferenceGrasp(
        grasp_type=grasp_type, object=mug, hand="humanlike", q=q, T_hand_to_world=T,
        fingers=tuple(fingers), contacts=contacts, normals=normals,
        fingertips=tips[index], tip_clearance=np.array(gap),
        on_handle=mug.on_handle(contacts), hold_points=hold_points,
        hold_normals=hold_normals,
        epsilon=float(quality.epsilon(hold_points, hold_normals, MU)),
        tip_epsilon=float(quality.epsilon(contacts, normals, MU)), demo=(gen, part, subject))


def compute_reference_grasps() -> dict[str, ReferenceGrasp]:
    """The seven reference grasps made anew by the generator (what
    the file of :func:`shipped_path` holds; ``tools/make_reference_grasps.py`` writes it)."""
    from ..robots import load_hand

    hand = load_hand("humanlike")
    return {t: _grasp(hand, t) for t in REFERENCE_DEMOS}


def shipped_path(model: int | None = None) -> Path:
    """The file of the reference grasps made by generator ``model`` (default: the
    current :data:`graspviz.demos.synthetic.MODEL_VERSION`)."""
    from ..demos.synthetic import MODEL_VERSION

    return _DATA / f"reference_grasps_model{MODEL_VERSION if model is None else model}.npz"


#: The arrays of one grasp in the shipped file, each stored as ``"<type>/<field>"``.
_ARRAYS = ("q", "T_hand_to_world", "contacts", "normals", "fingertips", "tip_clearance",
           "on_handle", "hold_points", "hold_normals", "epsilon", "tip_epsilon", "fingers",
           "demo_part", "demo_type", "demo_subject")


def save_reference_grasps(grasps: dict[str, ReferenceGrasp], path: Path) -> None:
    """Write ``grasps`` to the ``.npz`` at ``path`` (plain arrays and strings, no pickle)."""
    out = {}
    for t, g in grasps.items():
        gen, part, subject = g.demo
        fields = dict(q=g.q, T_hand_to_world=g.T_hand_to_world, contacts=g.contacts,
                      normals=g.normals, fingertips=g.fingertips,
                      tip_clearance=g.tip_clearance, on_handle=g.on_handle,
                      hold_points=g.hold_points, hold_normals=g.hold_normals,
                      epsilon=np.float64(g.epsilon), tip_epsilon=np.float64(g.tip_epsilon),
                      fingers=np.array(g.fingers, dtype=str), demo_type=np.array(gen),
                      demo_part=np.array(part), demo_subject=np.int64(subject))
        out.update({f"{t}/{k}": np.asarray(v) for k, v in fields.items()})
    np.savez_compressed(path, **out)


def load_reference_grasps(path: Path) -> dict[str, ReferenceGrasp]:
    """The reference grasps that ``path`` holds (read with :func:`graspviz._files.read_npz`:
    its size limits, no pickle; a missing array is a :class:`graspviz.errors.DataFileError`
    naming the file)."""
    from .._files import read_npz
    from ..errors import DataFileError

    keys = [f"{t}/{k}" for t in REFERENCE_DEMOS for k in _ARRAYS]
    data = read_npz(path, keys, DataFileError)
    missing = [k for k in keys if k not in data]
    if missing:
        raise DataFileError(path, f"lacks the arrays {missing[:4]}")
    grasps = {}
    for t in REFERENCE_DEMOS:
        a = {k: data[f"{t}/{k}"] for k in _ARRAYS}
        for v in a.values():
            v.flags.writeable = False
        grasps[t] = ReferenceGrasp(
            grasp_type=t, object=SOURCE_MUG, hand="humanlike", q=a["q"],
            T_hand_to_world=a["T_hand_to_world"], fingers=tuple(str(f) for f in a["fingers"]),
            contacts=a["contacts"], normals=a["normals"], fingertips=a["fingertips"],
            tip_clearance=a["tip_clearance"], on_handle=a["on_handle"].astype(bool),
            hold_points=a["hold_points"], hold_normals=a["hold_normals"],
            epsilon=float(a["epsilon"]), tip_epsilon=float(a["tip_epsilon"]),
            demo=(str(a["demo_type"]), str(a["demo_part"]), int(a["demo_subject"])))
    return grasps


@functools.lru_cache(maxsize=1)
def _all() -> dict[str, ReferenceGrasp]:
    # the shipped file when it is the current generator's (its name carries the model),
    # else the generator: the same grasps either way (tests/warping compares them)
    path = shipped_path()
    return load_reference_grasps(path) if path.is_file() else compute_reference_grasps()


def reference_grasps(grasp_type: str | None = None):
    """The reference grasps on the source mug: a dict ``{grasp type: ReferenceGrasp}`` in
    the order of :data:`graspviz.synergies.GRASP_TYPES`, or one grasp for ``grasp_type``.

    Read once per session from the file of :func:`shipped_path` (the generator's seven trials
    on the mug, :func:`compute_reference_grasps`, written by
    ``tools/make_reference_grasps.py``), or computed when no file holds the current
    generator model's.
    """
    grasps = _all()
    if grasp_type is None:
        return dict(grasps)
    if grasp_type not in grasps:
        raise InputError(f"no reference grasp of type {grasp_type!r}; types are "
                         f"{list(grasps)}", "grasp_type", grasp_type)
    return grasps[grasp_type]

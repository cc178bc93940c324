"""The labelled synthetic demonstrations generator (seed 001, Sec. II-A data).

Seed 001 recorded nine subjects; no public recordings can be fetched at run time here, so
:func:`synthetic_demonstrations` generates **synthetic** ones: subjects, their trials, the
grasp each trial ends in (made with graspviz's own kinematics on a real object, see
:mod:`graspviz.demos.postures`), the time course of the reach (:func:`minimum_jerk`,
:func:`reach_trajectory`) and the wrist's transport onto the grasp
(:func:`wrist_transport`). Every demonstration's ``source`` says ``"synthetic
(graspviz.demos.synthetic_demonstrations, model <MODEL_VERSION>, seed <seed>; not human
recordings)"`` (the model's number is :data:`MODEL_VERSION`),
and :meth:`graspviz.demos.Demonstrations.object` gives the object it grasps.

The synthetic model (:func:`synthetic_demonstrations`, :data:`MODEL_VERSION`)
----------------------------------------------------------------------------
Grasp types follow the GRASP taxonomy of Feix et al. (2016, IEEE Trans. Human-Machine
Systems), with seed 001's names where it has them (:data:`~graspviz.demos.TAXONOMY`;
power, intermediate and precision types in :data:`~graspviz.demos.GRASP_CLASS`). Angles
in degrees below; every value ends up in radians in the data.

1. **Objects.** Each type has four to nine objects (:data:`~graspviz.demos.OBJECTS`,
   shapes in :mod:`graspviz.demos.props`), among them parts of a mug (the body for
   surrounding, the handle for tripod, lateral, pinch and hook: the hook's index and
   middle through it, :func:`graspviz.demos.placements._through_handle`). Subject ``s``'s trial
   ``k`` grasps object ``(k + s) mod n_objects``, so every subject grasps every object when
   ``n_per_subject`` is at least the number of objects (as in Santello et al. 1998,
   where each subject grasped every object).
2. **Subjects** (9 by default; the same in every grasp type for one ``seed``): curl gain of
   the fingers that do not touch the object ``N(1, 0.04)`` (within 0.92-1.08), abduction
   spread ``N(1, 0.2)``, DIP/PIP coupling ``U(0.60, 0.78)`` (Lang and Schieber 2004), PIP
   closing rate relative to the MCP ``U(1.0, 1.5)``, thumb CMC abduction and flexion
   offsets ``N(0, 4)``, ulnar bias ``N(0, 1.5)``, where the object sits in the palm
   (``N(0, 3) mm`` along the fingers, a tilt ``N(0, 4)`` of a power grasp's axis), the
   grip point of precision grasps (``N(0, 1) mm`` per axis), the gap between the index and
   middle pads of a tripod ``U(14, 17) mm``, movement time ``U(0.9, 1.3)`` s, preshape
   fraction ``N(0.75, 0.03)``.
3. **Trials**: placement ``N(0, 2) mm`` and ``N(0, 3)`` degrees, abductions ``N(0, 1)``,
   curls ``N(0, 1)``, closing rates ``x exp(N(0, 0.05))``, the precision grip point
   ``N(0, 0.8) mm`` per axis and grip axis ``N(0, 2)`` degrees, movement time ``x (1 +
   N(0, 0.05))``, preshape fraction ``+ N(0, 0.02)``.
4. **Final posture** from the object (:mod:`graspviz.demos.placements`): power types close
   the hand on it until contact (:func:`graspviz.demos.power.close_power`), precision and
   lateral types place the pads on it by inverse kinematics
   (:func:`graspviz.demos.precision.place_pads`); the fingers off the object of precision
   and lateral grasps open with the grip (:data:`graspviz.demos.placements.OPENING_DEG_PER_MM`,
   a choice of this model). A trial whose grasp fails the feasibility checks
   (:func:`graspviz.demos.feasible.grasp_faults`: a pad off the object, a link or the
   palm inside it, fingers inside each other, a joint at a limit) is drawn again
   (:func:`final_postures`).
   Then **marker noise** ``N(0, 0.3)`` on every joint (:data:`MARKER_NOISE_DEG`),
   clipped into the joint limits.
5. **Time course** (minimum jerk, Flash and Hogan 1985, ``s(u) = 10u^3 - 15u^4 + 6u^5``):
   from a relaxed rest posture to the preshape, reached at ``t_preshape`` (about 75 % of
   the movement, seed 001 Sec. III-A; maximum aperture comes at 60-80 %, Jeannerod), then
   closing onto the final posture at ``T``. The preshape (:func:`preshape_of`) opens the
   flexion joints to ``max(2, 0.35 flexion - 200 r)`` (wider for larger objects) and
   abducts the thumb 10 more than its final posture. Per trial, each finger's closing is
   shifted by ``N(0, 0.04)`` and stretched by ``N(1, 0.08)`` of the closing time and the
   closing profile is time-warped (``u^p``, ``p = exp(N(0, 0.15))``), so the normalised
   latent trajectories differ in shape, as in seed 001's Fig. 5.
6. **Wrist**: minimum-jerk transport from about 25 cm behind and above the grasp (in the
   hand's own frame) to the grasp's wrist pose, so the wrist speed is bell-shaped with its
   peak ``1.875 D / T`` at ``T/2``; the orientation is slerped with the same profile. The
   wrist poses are in the object's frame: at the last sample, ``hand.fingertips(q[-1],
   T_wrist)`` meets ``Demonstrations.object(i)``.

Same arguments, same data.
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from .._checks import check_int
from ..errors import GraspvizError
from ..humanlike import FINGERS
from .dataset import Demonstrations, concatenate, human_joints
from .feasible import grasp_faults
from .placements import SETUPS
from .postures import OBJECTS, SYNTHETIC_TYPES
from .power import PowerSetup, close_power
from .precision import place_pads
from .props import PROPS, demo_object, part_frames

PRESHAPE_FRACTION = 0.75                # seed 001, Sec. III-A
#: Standard deviation of the marker noise added to every final joint angle, degrees.
MARKER_NOISE_DEG = 0.3
#: The model's number in every synthetic ``source`` string.
MODEL_VERSION = 6
REST_DEG: dict[str, float] = {          # relaxed hand at the start of a reach
    **{f"{f}_mcp": 20.0 for f in FINGERS}, **{f"{f}_pip": 25.0 for f in FINGERS},
    **{f"{f}_dip": 15.0 for f in FINGERS}, **{f"{f}_mcp_abd": 0.0 for f in FINGERS},
    "thumb_cmc_abd": 20.0, "thumb_cmc_flex": 10.0, "thumb_mcp": 10.0, "thumb_ip": 10.0}


def minimum_jerk(u: np.ndarray) -> np.ndarray:
    """Minimum-jerk profile ``s(u) = 10u^3 - 15u^4 + 6u^5`` on ``u`` clipped to [0, 1]."""
    u = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
    return u**3 * (10.0 - 15.0 * u + 6.0 * u**2)


@dataclass(frozen=True)
class Subject:
    """One synthetic subject's parameters (item 2 of the model above).

    ``gain`` scales the curl of fingers off the object, ``spread`` the abductions,
    ``dip_ratio`` is the DIP/PIP coupling, ``pip_rate`` the PIP's closing rate relative to
    the MCP; ``thumb_abd``, ``thumb_flex``, ``ulnar`` and ``tilt`` are degrees, ``reach``
    (where the object sits along the hand) and ``pad_gap`` metres, ``grip`` the offset
    ``(3,)`` of the precision grip point in metres, ``duration`` the movement time in
    seconds and ``preshape_fraction`` the share of it spent reaching the preshape.
    """

    gain: float
    spread: float
    dip_ratio: float
    pip_rate: float
    thumb_abd: float
    thumb_flex: float
    ulnar: float
    reach: float
    tilt: float
    grip: tuple[float, float, float]
    pad_gap: float
    duration: float
    preshape_fraction: float


def draw_subject(seed: int, s: int) -> Subject:
    """Subject ``s`` of a seeded population (the same in every grasp type)."""
    rng = np.random.default_rng([seed, 0, s])
    return Subject(gain=float(np.clip(rng.normal(1.0, 0.04), 0.92, 1.08)),
                   spread=rng.normal(1.0, 0.2), dip_ratio=rng.uniform(0.60, 0.78),
                   pip_rate=rng.uniform(1.0, 1.5),
                   thumb_abd=rng.normal(0.0, 4.0), thumb_flex=rng.normal(0.0, 4.0),
                   ulnar=rng.normal(0.0, 1.5), reach=rng.normal(0.0, 0.003),
                   tilt=rng.normal(0.0, 4.0), grip=tuple(rng.normal(0.0, 0.001, 3)),
                   pad_gap=rng.uniform(0.014, 0.017), duration=rng.uniform(0.9, 1.3),
                   preshape_fraction=float(np.clip(rng.normal(0.75, 0.03), 0.65, 0.85)))


def joint_vector(deg: dict[str, float]) -> np.ndarray:
    """Degrees per human joint name -> radians in :func:`human_joints` order, clipped."""
    names, lower, upper = human_joints()
    q = np.radians([deg[n] for n in names])
    return np.clip(q, lower, upper)


def rest_posture() -> np.ndarray:
    """The relaxed hand a synthetic or recorded reach starts from, radians, ``(20,)``."""
    return joint_vector(REST_DEG)


def preshape_of(q_final: np.ndarray, size: float = 0.02) -> np.ndarray:
    """The preshape (radians, human joint order) the model opens to before ``q_final``.

    Flexion joints open to ``max(2, 0.35 flexion - 200 size)`` degrees (never exactly at
    their lower limit of 0), the thumb's CMC abduction goes 10 degrees beyond its final
    value (at most 2 degrees below its upper limit); abduction keeps its final value.
    """
    names, lower, upper = human_joints()
    q = np.array(q_final, dtype=float)
    deg = np.degrees(q)
    for i, n in enumerate(names):
        if n == "thumb_cmc_abd":
            deg[i] = min(deg[i] + 10.0, np.degrees(upper[i]) - 2.0)
        elif not n.endswith("_abd"):
            deg[i] = max(2.0, 0.35 * deg[i] - 200.0 * size) if deg[i] > 2.0 else deg[i]
    return np.clip(np.radians(deg), lower, upper)


@functools.cache
def _finger_groups() -> np.ndarray:
    """Per human joint, its finger: 0 thumb, 1 index, 2 middle, 3 ring, 4 little."""
    return np.array([next(k for k, f in enumerate(("thumb", *FINGERS)) if n.startswith(f))
                     for n in human_joints()[0]])


def reach_trajectory(q_rest: np.ndarray, q_pre: np.ndarray, q_final: np.ndarray,
                     duration: float, fraction: float, n_steps: int,
                     rng: np.random.Generator | None = None
                     ) -> tuple[np.ndarray, np.ndarray, float]:
    """Rest -> preshape (minimum jerk, ends at ``fraction * duration``) -> final posture.

    Postures in radians, ``(n_joints,)``; ``duration`` in seconds. Returns the time stamps
    ``t`` ``(n_steps,)`` s, the joint angles ``(n_steps, n_joints)`` rad and ``t_preshape``.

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


def wrist_transport(t: np.ndarray, T_end: np.ndarray, rng: np.random.Generator
                    ) -> np.ndarray:
    """Minimum-jerk wrist transport (bell-shaped speed) onto ``T_end``, as XYZQUAT.

    ``t`` ``(n_steps,)`` seconds; ``T_end`` ``(4, 4)`` the wrist (palm frame) pose at the
    grasp, in the object frame. The reach starts about 25 cm behind (``-x``) and above
    (``+z``, the back of the hand) the grasp, in the hand's own frame, turned by about
    0.67 rad; returns the poses ``(n_steps, 7)``: metres, unit quaternion ``qx qy qz qw``.
    """
    R_end, p_end = T_end[:3, :3], T_end[:3, 3]
    p_start = p_end + R_end @ (np.array([-0.08, 0.0, 0.24]) + rng.normal(0.0, 0.02, 3))
    s = minimum_jerk(t / t[-1])[:, None]
    pos = p_start + (p_end - p_start) * s
    r_end = Rotation.from_matrix(R_end)
    r_start = r_end * Rotation.from_rotvec(np.array([0.6, 0.0, 0.3]) + rng.normal(0.0, 0.1, 3))
    rel = (r_start.inv() * r_end).as_rotvec()
    rots = r_start * Rotation.from_rotvec(s * rel)
    return np.hstack([pos, rots.as_quat()])     # scipy's quaternion order is x y z w


def trial_parameters(subjects: list[Subject], who: np.ndarray) -> dict[str, np.ndarray]:
    """Per trial, the parameters of its subject: ``{field: (N,) or (N, 3)}``."""
    fields = Subject.__dataclass_fields__
    return {f: np.array([getattr(subjects[s], f) for s in who], dtype=float) for f in fields}


#: A trial whose grasp has a fault (:func:`graspviz.demos.feasible.grasp_faults`) is drawn
#: again, in at most this many rounds of :data:`REDRAW_BATCH` fresh draws each.
MAX_REDRAWS = 8
REDRAW_BATCH = 4


def on_parts(setup, names: list[str], candidate: np.ndarray):
    """``setup`` with each mug part's object posed so that the part's frame
    (:func:`graspviz.demos.props.part_frames`, candidate ``candidate[i]`` modulo their
    number) sits where the setup placed the gripped cylinder; trials the setup placed
    whole (``setup.whole``) stay as they are."""
    if all(PROPS[n].parts is None for n in names):
        return setup
    T = setup.T_object_in_palm.copy()
    whole = getattr(setup, "whole", None)
    for i, (name, obj) in enumerate(zip(names, setup.objects, strict=True)):
        if whole is not None and whole[i]:
            continue
        frames = part_frames(name, obj)
        T[i] = T[i] @ np.linalg.inv(frames[candidate[i] % len(frames)])
    return dataclasses.replace(setup, T_object_in_palm=T)


def final_postures(grasp_type: str, names: list[str], sizes: np.ndarray,
                   params: dict[str, np.ndarray], rng: np.random.Generator
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The grasps (item 4 of the model): final postures ``(N, 20)`` rad (before the
    marker noise), the objects' poses in the palm frame ``(N, 4, 4)`` and how many times
    each trial was drawn again ``(N,)``.

    A trial whose grasp has a fault (:func:`graspviz.demos.feasible.grasp_faults`: a pad
    off the object, a link or the palm inside it, two fingers overlapping, a joint at a
    limit) is drawn again with new trial noise (:data:`REDRAW_BATCH` draws at a time, the first
    without a fault kept); :class:`~graspviz.errors.GraspvizError` if one still fails after
    :data:`MAX_REDRAWS` rounds. The third value counts the draws after the first.
    """
    from ..robots import load_hand  # imported when first needed: it imports Pinocchio

    hand = load_hand("humanlike")
    shapes: dict[tuple[str, float], object] = {}
    objs = [shapes.setdefault((n, float(s)), demo_object(n, float(s)))
            for n, s in zip(names, sizes, strict=True)]
    sizes = np.asarray(sizes, dtype=float)
    N = len(sizes)
    q = np.empty((N, hand.nq))
    T = np.empty((N, 4, 4))
    redraws = np.zeros(N, dtype=int)
    rows = np.arange(N)
    copies = 1
    for attempt in range(MAX_REDRAWS + 1):
        # trials drawn again come in REDRAW_BATCH fresh copies at once; the first copy
        # without a fault is kept (one batched solve instead of several small ones)
        take = np.repeat(rows, copies)
        sub = {k: v[take] for k, v in params.items()}
        sub_names = [names[i] for i in take]
        sub_objs = [objs[i] for i in take]
        setup = SETUPS[grasp_type](hand, sizes[take], sub_names, sub_objs, sub, rng)
        # a mug part's copies try its candidate frames in turn (the first copy the first)
        setup = on_parts(setup, sub_names, np.arange(len(take)) % copies)
        if isinstance(setup, PowerSetup):
            q_r, T_r = close_power(hand, setup), setup.T_object_in_palm
        else:
            q_r, T_r, _ = place_pads(hand, setup)
        bad = (grasp_faults(hand, grasp_type, q_r, T_r, sub_objs, object_names=sub_names)
               > 0).reshape(-1, copies)
        first = np.where(bad.all(axis=1), copies - 1, bad.argmin(axis=1))
        pick = np.arange(len(rows)) * copies + first
        q[rows], T[rows] = q_r[pick], T_r[pick]
        redraws[rows] += np.where(bad.all(axis=1), copies, first) if attempt else 0
        failed = bad.all(axis=1)
        if not failed.any():
            return q, T, redraws
        rows, copies = rows[failed], REDRAW_BATCH
    raise GraspvizError(f"synthetic {grasp_type} grasps of {[names[i] for i in rows]} still "
                        f"fail the feasibility checks after {MAX_REDRAWS} rounds of "
                        f"{REDRAW_BATCH} draws")


def synthetic_demonstrations(grasp_type: str, n_subjects: int = 9, n_per_subject: int = 8,
                             seed: int = 0, n_steps: int = 50) -> Demonstrations:
    """**Synthetic** reach-and-grasp demonstrations of one grasp type (or ``"multi"``).

    These are not human recordings: they come from the model in this module's docstring
    (grasps made on real objects with graspviz's kinematics, subject-to-subject and
    trial-to-trial variation, marker noise, minimum-jerk closing with the preshape at
    about 75 % of the movement, bell-shaped wrist speed). Every ``source`` says so, with
    the generator, the model and the seed. ``Demonstrations.object(i)`` is the object
    demonstration ``i`` grasps, in the frame of its wrist poses.

    Parameters
    ----------
    grasp_type : str
        One of :data:`SYNTHETIC_TYPES` or ``"multi"`` (all of them pooled).
    n_subjects : int
        1 to 100 (seed 001 recorded nine).
    n_per_subject : int
        Demonstrations per subject and type, 1 to 1000.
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
    if grasp_type not in SETUPS:
        raise ValueError(f"unknown grasp type {grasp_type!r}; synthetic types are "
                         f"{('multi', *SYNTHETIC_TYPES)}")
    n_subjects = check_int("n_subjects", n_subjects, 1, 100)
    n_per_subject = check_int("n_per_subject", n_per_subject, 1, 1000)
    n_steps = check_int("n_steps", n_steps, 3, 10000)
    type_index = SYNTHETIC_TYPES.index(grasp_type)
    objects = OBJECTS[grasp_type]
    subjects = [draw_subject(seed, s) for s in range(n_subjects)]
    who = np.repeat(np.arange(n_subjects), n_per_subject)
    pick = (np.tile(np.arange(n_per_subject), n_subjects) + who) % len(objects)
    names = [objects[k][0] for k in pick]
    sizes = np.array([objects[k][1] for k in pick])
    rng = np.random.default_rng([seed, 1 + type_index])
    q_finals, T_objects, _ = final_postures(grasp_type, names, sizes,
                                            trial_parameters(subjects, who), rng)
    _, lower, upper = human_joints()
    q_finals = np.clip(q_finals + np.radians(rng.normal(0.0, MARKER_NOISE_DEG, q_finals.shape)),
                       lower, upper)
    source = (f"synthetic (graspviz.demos.synthetic_demonstrations, model {MODEL_VERSION}, "
              f"seed {seed}; not human recordings)")
    q_all, t_all, w_all, t_pres = [], [], [], []
    for i, s in enumerate(who):
        subject = subjects[s]
        trial = np.random.default_rng([seed, 1 + type_index, int(s), i])
        rest = dict(REST_DEG)
        rest["thumb_cmc_abd"] += subject.thumb_abd
        q_rest = np.clip(joint_vector({k: v + trial.normal(0.0, 2.0) for k, v in rest.items()}),
                         lower, upper)  # a relaxed hand is inside its joint limits too
        duration = subject.duration * (1.0 + trial.normal(0.0, 0.05))
        fraction = float(np.clip(subject.preshape_fraction + trial.normal(0.0, 0.02),
                                 0.6, 0.9))
        t, q, t_pre = reach_trajectory(q_rest, preshape_of(q_finals[i], sizes[i]),
                                       q_finals[i], duration, fraction, n_steps, trial)
        q_all.append(q)
        t_all.append(t)
        w_all.append(wrist_transport(t, np.linalg.inv(T_objects[i]), trial))
        t_pres.append(t_pre)
    n = len(q_all)
    return Demonstrations(q=np.array(q_all), t=np.array(t_all), wrist=np.array(w_all),
                          subject=who, grasp_type=[grasp_type] * n, object_name=names,
                          object_size=sizes, t_preshape=t_pres, source=[source] * n,
                          joint_names=human_joints()[0])

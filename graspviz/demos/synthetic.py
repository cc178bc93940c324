"""The labelled synthetic demonstrations generator (seed 001, Sec. II-A data).

Seed 001 recorded nine subjects; no public recordings can be fetched at run time here, so
:func:`synthetic_demonstrations` generates **synthetic** ones from a documented model of
human grasping (below): subjects, their trials, the time course of each reach
(:func:`minimum_jerk`, :func:`reach_trajectory`) and the wrist's transport
(:func:`wrist_transport`); the per-type final postures are in
:mod:`graspviz.demos.postures`. Every demonstration's ``source`` says
``"synthetic (graspviz.demos.synthetic_demonstrations, model 1, seed <seed>; not human
recordings)"``.

The synthetic model (:func:`synthetic_demonstrations`)
------------------------------------------------------
Grasp types follow the GRASP taxonomy of Feix et al. (2016, IEEE Trans. Human-Machine
Systems), with seed 001's names where it has them
(:data:`~graspviz.demos.postures.TAXONOMY`). Angles in degrees below; every value ends up
in radians in the data.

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
   relaxed. The per-type formulas are in :data:`~graspviz.demos.postures.TYPE_MODELS`'s
   functions.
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
4. **Trials**: an object drawn from the type's list
   (:data:`~graspviz.demos.postures.OBJECTS`) with its size scaled by ``1 + N(0, 0.05)``,
   movement time scaled by ``1 + N(0, 0.05)``, preshape fraction ``+ N(0, 0.02)``,
   independent joint noise ``N(0, 1)``.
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

import functools
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from .._checks import check_int
from ..humanlike import FINGERS
from .dataset import Demonstrations, concatenate, human_joints
from .postures import OBJECTS, SYNTHETIC_TYPES, TYPE_MODELS

PRESHAPE_FRACTION = 0.75                # seed 001, Sec. III-A
REST_DEG: dict[str, float] = {          # relaxed hand at the start of a reach
    **{f"{f}_mcp": 20.0 for f in FINGERS}, **{f"{f}_pip": 25.0 for f in FINGERS},
    **{f"{f}_dip": 15.0 for f in FINGERS}, **{f"{f}_mcp_abd": 0.0 for f in FINGERS},
    "thumb_cmc_abd": 20.0, "thumb_cmc_flex": 10.0, "thumb_mcp": 10.0, "thumb_ip": 10.0}


def minimum_jerk(u: np.ndarray) -> np.ndarray:
    """Minimum-jerk profile ``s(u) = 10u^3 - 15u^4 + 6u^5`` on ``u`` clipped to [0, 1]."""
    u = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
    return u**3 * (10.0 - 15.0 * u + 6.0 * u**2)


_R_APPROACH = {  # hand frame (+x distal, palm -z) in the object frame at the end of a reach
    "side": np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]).T,
    "top": np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]).T,
}
_NEIGHBOUR_COV = 0.7 ** np.abs(np.subtract.outer(np.arange(4), np.arange(4)))
_NEIGHBOUR_L = np.linalg.cholesky(_NEIGHBOUR_COV)


@dataclass(frozen=True)
class Subject:
    """One synthetic subject's parameters (item 3 of the model above).

    ``gain`` and ``spread`` scale flexion and abduction, ``dip_ratio`` is the DIP/PIP
    coupling ``c_s``, ``thumb_abd``, ``thumb_flex`` and ``ulnar`` are offsets in degrees,
    ``duration`` the movement time in seconds and ``preshape_fraction`` the share of it
    spent reaching the preshape.
    """

    gain: float
    spread: float
    dip_ratio: float
    thumb_abd: float
    thumb_flex: float
    ulnar: float
    duration: float
    preshape_fraction: float


def draw_subject(seed: int, s: int) -> Subject:
    """Subject ``s`` of a seeded population (the same in every grasp type)."""
    rng = np.random.default_rng([seed, 0, s])
    return Subject(gain=rng.normal(1.0, 0.06), spread=rng.normal(1.0, 0.2),
                   dip_ratio=rng.uniform(0.55, 0.80), thumb_abd=rng.normal(0.0, 4.0),
                   thumb_flex=rng.normal(0.0, 4.0), ulnar=rng.normal(0.0, 3.0),
                   duration=rng.uniform(0.9, 1.3),
                   preshape_fraction=float(np.clip(rng.normal(0.75, 0.03), 0.65, 0.85)))


def final_posture_deg(fingers: dict[str, tuple[float, float, float]],
                      thumb: tuple[float, float, float, float], subj: Subject,
                      rng: np.random.Generator, noise: float = 1.0) -> dict[str, float]:
    """Final posture (degrees) from a type model's output, the subject and trial noise.

    ``fingers`` and ``thumb`` as a :data:`~graspviz.demos.postures.Posture`; the couplings
    and noise of item 2 above. Returns degrees per human joint name.
    """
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


def wrist_transport(t: np.ndarray, size: float, approach: str, rng: np.random.Generator
                    ) -> np.ndarray:
    """Minimum-jerk wrist transport (bell-shaped speed) and slerped orientation, XYZQUAT.

    ``t`` ``(n_steps,)`` seconds, ``size`` metres, ``approach`` ``"side"`` or ``"top"``;
    returns the wrist pose in the object frame, ``(n_steps, 7)``: metres, unit quaternion.
    """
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
        One of :data:`~graspviz.demos.SYNTHETIC_TYPES`, or ``"multi"`` for all of them
        pooled (each type's demonstrations exactly as generated alone).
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
    if grasp_type not in TYPE_MODELS:
        raise ValueError(f"unknown grasp type {grasp_type!r}; synthetic types are "
                         f"{('multi', *SYNTHETIC_TYPES)}")
    n_subjects = check_int("n_subjects", n_subjects, 1, 100)
    n_per_subject = check_int("n_per_subject", n_per_subject, 1, 1000)
    n_steps = check_int("n_steps", n_steps, 3, 10000)
    model, approach = TYPE_MODELS[grasp_type]
    type_index = SYNTHETIC_TYPES.index(grasp_type)
    objects = OBJECTS[grasp_type]
    source = (f"synthetic (graspviz.demos.synthetic_demonstrations, model 1, "
              f"seed {seed}; not human recordings)")
    q_all, t_all, w_all, subj, names, sizes, t_pres = [], [], [], [], [], [], []
    for s in range(n_subjects):
        subject = draw_subject(seed, s)
        rng = np.random.default_rng([seed, 1 + type_index, s])
        for _ in range(n_per_subject):
            name, size = objects[int(rng.integers(len(objects)))]
            size *= 1.0 + rng.normal(0.0, 0.05)
            fingers, thumb = model(size)
            q_final = joint_vector(final_posture_deg(fingers, thumb, subject, rng))
            rest = dict(REST_DEG)
            rest["thumb_cmc_abd"] += subject.thumb_abd
            q_rest = joint_vector({k: v + rng.normal(0.0, 2.0) for k, v in rest.items()})
            duration = subject.duration * (1.0 + rng.normal(0.0, 0.05))
            fraction = float(np.clip(subject.preshape_fraction + rng.normal(0.0, 0.02),
                                     0.6, 0.9))
            t, q, t_pre = reach_trajectory(q_rest, preshape_of(q_final, size), q_final,
                                           duration, fraction, n_steps, rng)
            q_all.append(q)
            t_all.append(t)
            w_all.append(wrist_transport(t, size, approach, rng))
            subj.append(s)
            names.append(name)
            sizes.append(size)
            t_pres.append(t_pre)
    n = len(q_all)
    return Demonstrations(q=np.array(q_all), t=np.array(t_all), wrist=np.array(w_all),
                          subject=subj, grasp_type=[grasp_type] * n, object_name=names,
                          object_size=sizes, t_preshape=t_pres, source=[source] * n,
                          joint_names=human_joints()[0])



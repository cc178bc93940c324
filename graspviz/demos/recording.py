"""Recording postures: a posed hand becomes a labelled demonstration (seed 001, Sec. II-A).

A student poses the human-like hand and presses "record": :func:`record_posture` turns the
final posture into a reach-and-grasp trajectory with the synthetic model's time course
(:mod:`graspviz.demos.synthetic`) and labels it ``"recorded ..."``.
:func:`structured_jitter` makes variants of a posture with the generator's trial noise, to
pad a recorded grasp type that has too few postures to fit a grasp space. Angles in
radians, in the human-like hand's joint order (:func:`graspviz.demos.human_joints`).
"""

from __future__ import annotations

import math

import numpy as np

from .._checks import check_int, check_real, check_seed
from ..humanlike import FINGERS
from .dataset import Demonstrations, human_joints
from .postures import THUMB
from .synthetic import (
    PRESHAPE_FRACTION,
    Subject,
    draw_subject,
    final_posture_deg,
    joint_vector,
    preshape_of,
    reach_trajectory,
    rest_posture,
    wrist_transport,
)


def structured_jitter(q_final: np.ndarray, n: int, seed: int = 0) -> np.ndarray:
    """``n`` variants of a posture with the generator's trial noise, shape ``(n, n_joints)``.

    The noise is the model's, not white: a closure shared by all flexion joints,
    neighbour-correlated finger noise on MCP and PIP, DIP following PIP with the coupling
    ratio of a random subject, and per-joint noise of 1 degree (:mod:`graspviz.demos.synthetic`,
    items 2-4). Used to pad a grasp type that has too few recorded postures to fit.
    ``seed`` is an ``int >= 0`` (``None`` is refused: the padding always repeats).
    """
    names, lower, upper = human_joints()
    q_final = _check_human_q(q_final)
    n = check_int("n", n, low=1)
    seed = check_seed("seed", seed)
    deg = dict(zip(names, np.degrees(q_final), strict=True))
    out = []
    for k in range(n):
        rng = np.random.default_rng([seed, 99, k])
        subj = draw_subject(seed + 1000, k)
        subj = Subject(1.0, 1.0, subj.dip_ratio, subj.thumb_abd / 2, subj.thumb_flex / 2,
                       0.0, 1.0, PRESHAPE_FRACTION)
        fingers = {f: (deg[f"{f}_mcp"], deg[f"{f}_pip"], deg[f"{f}_mcp_abd"]) for f in FINGERS}
        thumb = tuple(deg[n_] for n_ in THUMB)
        v = final_posture_deg(fingers, thumb, subj, rng)
        # keep the recorded DIP/PIP relation: jitter the DIP around its own value
        for f in FINGERS:
            v[f"{f}_dip"] = deg[f"{f}_dip"] + (v[f"{f}_pip"] - deg[f"{f}_pip"]) * subj.dip_ratio
            v[f"{f}_mcp_abd"] = deg[f"{f}_mcp_abd"] + rng.normal(0.0, 1.5)
        out.append(joint_vector(v))
    return np.array(out)


def _check_human_q(q: np.ndarray) -> np.ndarray:
    """``q`` as a finite float array of shape ``(20,)`` (human-like hand, radians)."""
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
    subject : int
        Who posed it (``-1`` for padding the library adds).
    object_name : str
    object_size : float
        Metres: the radius or half-width grasped (``nan`` if unknown: the preshape then
        opens as for 20 mm).
    n_steps : int
        Samples of the trajectory, 3 to 10000.
    duration : float
        Seconds, positive.
    source : str
        Stored as the demonstration's ``source`` (starts with ``"recorded"``).
    """
    names, lower, upper = human_joints()
    q_final = _check_human_q(q_final)
    bad = [n for n, v, lo, hi in zip(names, q_final, lower, upper, strict=True)
           if not lo - 1e-9 <= v <= hi + 1e-9]
    if bad:
        raise ValueError(f"q_human is outside the human-like hand's joint limits at {bad}")
    if not isinstance(grasp_type, str) or not grasp_type.strip():
        raise ValueError(f"grasp_type must be a non-empty string, got {grasp_type!r}")
    n_steps = check_int("n_steps", n_steps, 3, 10000)
    duration = check_real("duration", duration, low=0.0, unit="s", low_open=True)
    size = 0.02 if not math.isfinite(object_size) else float(object_size)
    q_rest = rest_posture()
    t, q, t_pre = reach_trajectory(q_rest, preshape_of(q_final, size), q_final, duration,
                                   PRESHAPE_FRACTION, n_steps)
    wrist = wrist_transport(t, size, "side", np.random.default_rng([0, 7]))
    return Demonstrations(q=q[None], t=t[None], wrist=wrist[None], subject=[subject],
                          grasp_type=[grasp_type], object_name=[object_name],
                          object_size=[object_size], t_preshape=[t_pre], source=[source],
                          joint_names=names)

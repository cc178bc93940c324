"""Recording postures: a posed hand becomes a labelled demonstration (seed 001, Sec. II-A).

A student poses the human-like hand and presses "record": :func:`record_posture` turns the
final posture into a reach-and-grasp trajectory with the synthetic model's time course
(:mod:`graspviz.demos.synthetic`) and labels it ``"recorded ..."``.
:func:`structured_jitter` makes variants of a posture with structured (coupled) noise, to
pad a recorded grasp type that has too few postures to fit a grasp space. Angles in
radians, in the human-like hand's joint order (:func:`graspviz.demos.human_joints`).
"""

from __future__ import annotations

import math

import numpy as np

from .._checks import check_int, check_real, check_seed
from ..humanlike import FINGERS
from .dataset import Demonstrations, human_joints
from .synthetic import (
    PRESHAPE_FRACTION,
    draw_subject,
    joint_vector,
    preshape_of,
    reach_trajectory,
    rest_posture,
    wrist_transport,
)

_NEIGHBOUR_L = np.linalg.cholesky(0.7 ** np.abs(np.subtract.outer(np.arange(4), np.arange(4))))


def structured_jitter(q_final: np.ndarray, n: int, seed: int = 0) -> np.ndarray:
    """``n`` variants of a posture with structured trial noise, shape ``(n, n_joints)``.

    The noise is not white: a closure ``N(0, 3)`` degrees shared by all flexion joints
    (half of it on the thumb's), finger noise ``N(0, 2.5)`` on MCP and PIP correlated
    between neighbouring fingers (covariance ``0.7^|i - j|``), each DIP moving with its
    PIP by the coupling ratio of a random synthetic subject
    (:func:`graspviz.demos.synthetic.draw_subject`), ``N(0, 1.5)`` on the abductions and
    the thumb's CMC, and ``N(0, 1)`` on every joint. Used to pad a grasp type that has
    too few recorded postures to fit. Clipped into the joint limits. ``seed`` is an
    ``int >= 0`` (``None`` is refused: the padding always repeats).
    """
    names, lower, upper = human_joints()
    q_final = _check_human_q(q_final)
    n = check_int("n", n, low=1)
    seed = check_seed("seed", seed)
    base = dict(zip(names, np.degrees(q_final), strict=True))
    out = []
    for k in range(n):
        rng = np.random.default_rng([seed, 99, k])
        ratio = draw_subject(seed + 1000, k).dip_ratio
        delta = rng.normal(0.0, 3.0)
        e_mcp = _NEIGHBOUR_L @ rng.normal(0.0, 2.5, 4)
        e_pip = _NEIGHBOUR_L @ rng.normal(0.0, 2.5, 4)
        v = dict(base)
        for i, f in enumerate(FINGERS):
            v[f"{f}_mcp"] += delta + e_mcp[i]
            v[f"{f}_pip"] += delta + e_pip[i]
            v[f"{f}_dip"] += ratio * (delta + e_pip[i])
            v[f"{f}_mcp_abd"] += rng.normal(0.0, 1.5)
        v["thumb_cmc_abd"] += rng.normal(0.0, 1.5)
        for j in ("thumb_cmc_flex", "thumb_mcp", "thumb_ip"):
            v[j] += 0.5 * delta
        for j in v:
            v[j] += rng.normal(0.0, 1.0)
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
    a straight reach of the wrist onto a side grasp (its object is unknown, so
    :meth:`Demonstrations.object` raises for it unless ``object_name`` is a known prop).
    The ``source`` says it was recorded.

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
    T_end = np.eye(4)   # a side grasp: fingers along x, the palm (-z) facing the object
    T_end[:3, :3] = [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]]
    T_end[:3, 3] = T_end[:3, 2] * (size + 0.02) - T_end[:3, 0] * 0.06
    wrist = wrist_transport(t, T_end, np.random.default_rng([0, 7]))
    return Demonstrations(q=q[None], t=t[None], wrist=wrist[None], subject=[subject],
                          grasp_type=[grasp_type], object_name=[object_name],
                          object_size=[object_size], t_preshape=[t_pre], source=[source],
                          joint_names=names)

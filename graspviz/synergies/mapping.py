"""Human-to-robot mapping of hand configurations, the correspondence problem (seed 001, II-A).

Seed 001 maps the demonstrated human joint angles to a robot hand directly for index,
middle and ring (and little where the robot has one), with an offset at the thumb's CMC
joint: ``q_robot = A q_human + b`` (radians), then clipped into the robot's joint limits.
The tables are data, ``graspviz/data/mapping_<hand>.json`` (per robot joint: ``from``, the
human joint, ``gain`` and ``offset_deg``); :func:`mapped_hands` lists the hands that have
one, plus the human-like hand itself (identity). The robot's grasp space is the PCA of the
mapped demonstrations (:func:`graspviz.synergies.fit_space`).
"""

from __future__ import annotations

import functools
import math
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .._files import read_json
from ..demos import HUMAN_HAND, Demonstrations, human_joints
from ..errors import DataFileError

if TYPE_CHECKING:  # for annotations only: graspviz.robots imports Pinocchio
    from ..robots import Hand

#: Where the mapping tables live (``mapping_<hand>.json``).
DATA_DIR = Path(__file__).resolve().parent.parent / "data"


@functools.cache  # one directory listing per process, not one per scene() of the App
def mapped_hands() -> tuple[str, ...]:
    """Hands with a human-to-robot mapping (``data/mapping_<hand>.json``) plus the source
    (the package's data directory, listed once per process)."""
    names = sorted(p.stem.removeprefix("mapping_") for p in DATA_DIR.glob("mapping_*.json"))
    return (HUMAN_HAND, *names)


def hand_name(hand: str | Hand) -> str:
    """The name of a mapped hand (a name or a :class:`~graspviz.robots.Hand`).

    Raises ``ValueError`` naming the valid hands (:func:`mapped_hands`) if it has no mapping.
    """
    name = hand if isinstance(hand, str) else getattr(hand, "name", None)
    valid = mapped_hands()
    if name not in valid:
        raise ValueError(f"no human-to-robot mapping for hand {name!r}; hands are {valid}")
    return name



@functools.cache
def _mapping(hand_name: str) -> tuple[np.ndarray, np.ndarray, tuple[str, ...]]:
    """``(A, b, robot joint names)`` with ``q_robot = A q_human + b`` for a mapped hand."""
    human_names = human_joints()[0]
    if hand_name == HUMAN_HAND:
        n = len(human_names)
        return np.eye(n), np.zeros(n), human_names
    from ..robots import load_hand  # imported when first needed: it imports Pinocchio

    path = DATA_DIR / f"mapping_{hand_name}.json"
    table = read_json(path, DataFileError)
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


def robot_joint_names(hand: str | Hand) -> tuple[str, ...]:
    """Joint names of a mapped hand in its configuration order."""
    return _mapping(hand_name(hand))[2]


def map_to_robot(q_human: np.ndarray, hand: str | Hand = "allegro", *,
                 return_clipped: bool = False) -> np.ndarray | tuple[np.ndarray, list[str]]:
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
    name = hand_name(hand)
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


def joint_limits(hand: str | Hand) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper joint limits (radians, ``(nq,)`` each) of a mapped hand."""
    return _limits(hand_name(hand))


@functools.cache
def _limits(hand_name: str) -> tuple[np.ndarray, np.ndarray]:
    if hand_name == HUMAN_HAND:
        _, lo, hi = human_joints()
        return lo, hi
    from ..robots import load_hand

    hand = load_hand(hand_name)
    return hand.lower, hand.upper


def map_demonstrations(demos: Demonstrations, hand: str | Hand = "allegro"
                       ) -> tuple[np.ndarray, list[str]]:
    """All trajectories mapped to a robot hand: ``(n_demos, n_steps, nq)`` and clipped joints."""
    return map_to_robot(demos.q, hand, return_clipped=True)


"""Selecting the first reachable grasp (seed 002, Sec. III-D and IV-C): :func:`select`.

"As now the object pose is known, the grasps which are originally in the object coordinate
frame can be transformed to the robot's platform coordinate system. We order the grasps with
respect to their d_z rating, the hypothesis with the smallest rating first. For each grasp we
check reachability using inverse kinematics ... As soon as we find a grasp which is actually
reachable, we select it for execution."

:func:`select` walks the ranked hypotheses in order. A hypothesis is skipped when

* ``"below the support"``: some collision sphere of the preshaped hand would be below the
  supporting surface (``support_height``, world ``z``; default: the object's lowest point,
  as if it stood on a table), the paper's "obstacles in the scene"; or
* ``"unreachable"``: :func:`graspviz.hypotheses.solve_ik` finds no arm configuration (arm and
  torso joints within their limits) putting the palm frame at the grasp pose within 1 mm
  and 0.01 rad, from three starts.

The first hypothesis that passes is selected, with its arm configuration and an execution
plan (:func:`graspviz.hypotheses.plan_execution`). When none passes, the result says so
(``selected is None``) and lists why each was skipped: that is a result, not an error.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from .._checks import check_int, check_real, check_transform, short_repr
from ..errors import InputError
from .execution import ExecutionPlan, plan_execution
from .generate import GraspHypothesis
from .hand_geometry import hand_geometry
from .reach import IKResult, solve_ik

__all__ = ["Selection", "select"]


@dataclass(frozen=True)
class Selection:
    """Outcome of :func:`select`.

    Attributes
    ----------
    selected : GraspHypothesis or None
        The first reachable hypothesis, or ``None``.
    rank : int
        Its position in the ranking (0: the most human-like), -1 if none.
    q : ndarray, shape (nq,) or None
        The robot's configuration at the grasp pose (hand at its preshape), rad.
    ik : IKResult or None
    plan : ExecutionPlan or None
    tried : int
        Hypotheses examined.
    skipped : list of (int, str)
        ``(rank, reason)`` of those passed over, in order.
    seconds : float
        Wall time of the selection, s.
    T_hand_to_world : ndarray, shape (4, 4) or None
        The selected grasp's palm pose.
    support_height : float or None
        World ``z`` of the supporting surface the hands were checked against, m (``None``:
        no support test).
    """

    selected: object | None
    rank: int
    q: np.ndarray | None
    ik: IKResult | None
    plan: ExecutionPlan | None
    tried: int
    skipped: list = field(default_factory=list)
    seconds: float = 0.0
    T_hand_to_world: np.ndarray | None = None
    support_height: float | None = None

    @property
    def found(self) -> bool:
        """Whether a reachable hypothesis was found."""
        return self.selected is not None

    @property
    def seconds_per_try(self) -> float:
        """Mean time per examined hypothesis, s."""
        return self.seconds / max(self.tried, 1)

    @property
    def summary(self) -> str:
        """One line for a lesson or a label."""
        if self.found:
            return (f"selected hypothesis ranked {self.rank + 1} after skipping "
                    f"{len(self.skipped)} ({self.tried} tried)")
        reasons = sorted({r for _, r in self.skipped})
        return (f"no hypothesis is reachable: all {self.tried} tried were skipped "
                f"({', '.join(reasons) or 'none to try'})")


def _below_support(geom, T_hand_to_world: np.ndarray, support: float) -> bool:
    pts = geom.spheres @ T_hand_to_world[:3, :3].T + T_hand_to_world[:3, 3]
    return bool(np.min(pts[:, 2] - geom.radii) < support)


def _hypotheses(ranked) -> list[GraspHypothesis]:
    """``ranked`` as a list of hypotheses (``InputError`` naming the first other item)."""
    if isinstance(ranked, str | bytes | dict) or not hasattr(ranked, "__iter__"):
        raise InputError(f"ranked must be a sequence of GraspHypothesis (or a "
                         f"graspviz.human.Ranking), got {short_repr(ranked)}", "ranked", ranked)
    hypotheses = list(ranked)
    for k, item in enumerate(hypotheses):
        if not isinstance(item, GraspHypothesis):
            raise InputError(f"ranked[{k}] must be a GraspHypothesis "
                             f"(graspviz.hypotheses.generate), got {short_repr(item)}",
                             "ranked", item)
    return hypotheses


def select(ranked: Sequence, robot, T_object_to_world: np.ndarray,
           T_base_to_world: np.ndarray | None = None, support_height: float | None = None,
           obj=None, max_tries: int | None = None, plan: bool = True, **ik_options
           ) -> Selection:
    """The first reachable hypothesis of ``ranked`` (see the module docstring).

    Parameters
    ----------
    ranked : sequence of GraspHypothesis (or a graspviz.human.Ranking)
        Most human-like first; hypotheses are in the object frame.
    robot : graspviz.robots.Robot
    T_object_to_world : ndarray, shape (4, 4)
    T_base_to_world : ndarray, shape (4, 4), optional
        The robot's root in the world (default identity).
    support_height : float, optional
        World ``z`` of the supporting surface, m, a finite real number (default:
        ``obj``'s lowest point if ``obj`` is given, else no support test; NaN is refused,
        not taken as "no support").
    obj : graspviz.objects.Shape, optional
        The object (for the default support and the execution's lift).
    max_tries : int, optional
        Examine at most this many hypotheses.
    plan : bool
        Also plan the execution of the selected grasp.
    **ik_options
        Passed to :func:`solve_ik`.

    Raises
    ------
    InputError
        ``ranked`` is not a sequence of :class:`GraspHypothesis` (the item is named), or
        ``support_height`` is not a finite number (NaN, inf, a string), or ``max_tries``
        not an integer >= 0, or a transform is not a proper one.
    """
    start = time.perf_counter()
    T_obj = check_transform("T_object_to_world", T_object_to_world)
    T_base = np.eye(4) if T_base_to_world is None else check_transform("T_base_to_world",
                                                                       T_base_to_world)
    if support_height is not None:
        support_height = check_real("support_height", support_height, unit="m")
    elif obj is not None:
        low, high = obj.with_pose(T_obj).bounds()
        corners = np.array([[x, y, z] for x in (low[0], high[0]) for y in (low[1], high[1])
                            for z in (low[2], high[2])])
        support_height = float(np.min((corners @ T_obj[:3, :3].T + T_obj[:3, 3])[:, 2]))
    hypotheses = _hypotheses(ranked)
    limit = len(hypotheses) if max_tries is None else check_int("max_tries", max_tries, 0)
    geom = hand_geometry(robot.hand)
    base_inv = np.linalg.inv(T_base)
    skipped: list[tuple[int, str]] = []
    tried = 0
    for k, hyp in enumerate(hypotheses[:limit]):
        tried += 1
        T_hand = T_obj @ hyp.T_hand_to_object
        if support_height is not None and _below_support(geom, T_hand, support_height):
            skipped.append((k, "below the support"))
            continue
        q_start = robot.with_hand_q(robot.q_home, hyp.q_preshape)
        ik = solve_ik(robot, base_inv @ T_hand, q_start=q_start, **ik_options)
        if not ik.reached:
            skipped.append((k, "unreachable"))
            continue
        execution = plan_execution(robot, hyp, ik.q, T_obj, T_base, **ik_options) \
            if plan else None
        return Selection(hyp, k, ik.q, ik, execution, tried, skipped,
                         time.perf_counter() - start, T_hand, support_height)
    return Selection(None, -1, None, None, None, tried, skipped, time.perf_counter() - start,
                     support_height=support_height)

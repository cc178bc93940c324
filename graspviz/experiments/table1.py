"""Seed 001's Table I on graspviz's robot: fingertip-to-contact distance after grasping.

Seed 001 (Sec. III-A, Table I) "repeatedly changed the position and orientation of the
target object and measured the distance between the warped contact points on the object
and the fingertip positions" after the reach and grasp, per grasp space: Multi 0.007 m,
Tripod 0.013, Surrounding 0.0157, Lateral 0.014 (:data:`PAPER_TABLE1`), with the
estimation taking "about one to five seconds" (:data:`PAPER_SECONDS`).

:func:`fingertip_error_table` repeats it: per trial a random target mug
(:func:`graspviz.experiments.targets.random_target_mug`, seeded), one warp from the source
mug of the reference grasps onto it (:func:`graspviz.warping.warp`, as the warp stage
does), and per grasp type the reference grasp's contacts mapped onto the target
(:meth:`Warp.map_contacts`), the Allegro hand's fingers matched to them by name (the
little finger's contact dropped: :mod:`graspviz.goal.fingers`), the goal estimated in
that type's grasp space (:func:`graspviz.goal.estimate_goal`) and the fingertips after
the grasp compared with the contacts. The fingertips after the grasp come from
:func:`after_grasp_fingertips`: the whole reach and grasp is run
(:func:`graspviz.dmp.reach_and_grasp`: a Panda arm with the hand; the wrist's DMPs end at the goal's
palm pose, the latent DMPs at its latent goal, the arm follows by differential inverse
kinematics; the arm's base is placed beside each goal where it reaches it:
:data:`BASE_YAWS`) and the fingertips are taken at the grasp, before the lift.
``rollout=False`` takes the goal posture's fingertips instead (where the DMPs end if the
arm tracks the wrist exactly); the two differ by the arm's tracking error.

graspviz's additions (``collisions=True``, ``controls=True``, the defaults): the goals are
estimated with the target mug as an obstacle (:mod:`graspviz.goal.collisions`: the
Allegro links' capsules, 19.6 mm thick, kept out of the mug and out of each other by a
penalty; each fingertip aimed half a link out along the mug's normal, where its pad
touches the contact, and the distance measured to that point; a fit whose every start
ends with a link more than 1 mm inside is run again with a stiffer penalty,
:data:`graspviz.goal.collisions.DEFAULT_PENETRATION_LIMIT`), every row reports the
deepest penetration, and two control rows of goal postures (:data:`CONTROLS`) tell what
the grasp space costs without a warp and what the hand's reach costs without a grasp
space. The all-joints control starts from the grasp space's goal (its palm pose and its
joint angles) and descends the same objective (fingertips and collision penalty, without
the stiffer rerun), so its objective ends at or below the grasp space's in every trial
(``Table1Row.objective``).
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .. import __version__
from .._checks import check_int, check_seed
from .._files import read_json
from ..errors import DataFileError, InputError
from .targets import TARGET_RANGES, random_target_mug
from .variants import space_variant

__all__ = ["BASE_DISTANCE", "BASE_YAWS", "CONTROLS", "END_POSTURE", "GOAL_POSTURE",
           "LATENT_RANGE_SETTINGS", "PAPER_SECONDS", "PAPER_TABLE1",
           "SHIPPED_LATENT_RANGE", "SHIPPED_TABLE1", "TABLE1_ARM", "TABLE1_TYPES", "Table1",
           "Table1Row", "after_grasp_fingertips", "fingertip_error_table",
           "shipped_latent_range", "shipped_table1"]

#: ``graspviz table1 --n 50 --no-rollout`` (seed 0) as JSON, by ``tools/make_table1.py``.
SHIPPED_TABLE1 = Path(__file__).resolve().parents[1] / "data" / "table1.json"


#: Lesson 06's comparison of the rows above the paper without their latent range:
#: :func:`fingertip_error_table`'s arguments (the first three trials of the shipped table,
#: goal postures, the ``"unbounded"`` space variant, every grasp space of Table I).
LATENT_RANGE_SETTINGS: dict[str, Any] = {"n": 3, "seed": 0, "variant": "unbounded",
                                         "rollout": False, "controls": False}
#: That table as JSON, by ``tools/make_latent_range.py``; the file is named by the version
#: of graspviz that computed it.
SHIPPED_LATENT_RANGE = (Path(__file__).resolve().parents[1] / "data"
                        / f"table1_unbounded_{__version__}.json")


def shipped_table1() -> dict:
    """The shipped ``graspviz table1 --n 50 --no-rollout --json`` output
    (:data:`SHIPPED_TABLE1`): what lesson 06 shows; a test checks it against a fresh run of
    its first trial."""
    return read_json(SHIPPED_TABLE1, DataFileError)

def shipped_latent_range() -> dict:
    """The shipped :data:`LATENT_RANGE_SETTINGS` table (:data:`SHIPPED_LATENT_RANGE`, the
    ``--json`` form of :class:`Table1`): what lesson 06 shows beside the shipped Table I; a
    test checks it against a fresh run of its first trial."""
    return read_json(SHIPPED_LATENT_RANGE, DataFileError)


#: Seed 001's Table I: mean distance between warped contacts and fingertips, metres.
PAPER_TABLE1 = {"multi": 0.007, "tripod": 0.013, "surrounding": 0.0157, "lateral": 0.014}
#: Seed 001's time per estimation, seconds ("about one to five seconds").
PAPER_SECONDS = (1.0, 5.0)
#: The grasp spaces of Table I.
TABLE1_TYPES = tuple(PAPER_TABLE1)
#: Where the fingertips after grasping come from (see :func:`after_grasp_fingertips`).
END_POSTURE = ("the reach and grasp (graspviz.dmp.reach_and_grasp, Panda + hand), "
               "fingertips at the grasp before the lift")
#: The same with ``rollout=False``.
GOAL_POSTURE = "the goal posture (no rollout: where the DMPs end if the arm tracks exactly)"
#: The arm of the reach and grasp.
TABLE1_ARM = "panda"
#: The control rows of :func:`fingertip_error_table` (goal postures, no rollout).
CONTROLS = {
    "no warp": "the fit to the source mug's own reference contacts (no warp, one fit per "
               "grasp space): what the grasp space and the hand cost without any transfer",
    "all joints": "the same warped contacts with every joint free within its limits "
                  "(graspviz.experiments.space_variant 'joints'), the same collision "
                  "penalty, started from the grasp space's goal (so its objective ends at "
                  "or below the grasp space's): what the hand's own reach costs, without a "
                  "grasp space",
}


#: Where the arm stands for the reach and grasp: its base this far (m) from the wrist goal,
#: on the first of these sides (yaw of the base, radians) from which it reaches the goal.
BASE_DISTANCE = 0.5
BASE_YAWS = (0.0, np.pi / 2, np.pi, -np.pi / 2)


def _base_pose(T_goal: np.ndarray, yaw: float) -> np.ndarray:
    T = np.eye(4)
    c, s_ = np.cos(yaw), np.sin(yaw)
    T[:3, :3] = [[c, -s_, 0.0], [s_, c, 0.0], [0.0, 0.0, 1.0]]
    T[:2, 3] = T_goal[:2, 3] - BASE_DISTANCE * np.array([c, s_])
    return T


def after_grasp_fingertips(hand: Any, goal: Any, robot: Any = None,
                           latent_dmp: Any = None) -> tuple[np.ndarray, bool]:
    """The fingertips ``(F, 3)`` metres (``goal.fingers``' order) after the grasp, and
    whether the arm reached the wrist goal.

    With ``robot`` (an arm with ``hand``) and a fitted ``latent_dmp`` of the goal's grasp
    space: the reach and grasp towards ``goal`` (:func:`graspviz.dmp.reach_and_grasp`),
    fingertips at the grasp, before the lift. The arm's base stands on the table
    :data:`BASE_DISTANCE` from the wrist goal, on the first side of :data:`BASE_YAWS`
    from which the arm reaches it (a robot is placed where it can reach, graspviz's
    choice); if it reaches from none, the closest try is kept and ``False`` returned.
    Without ``robot``: the goal posture's fingertips (and ``True``).
    """
    index = [list(hand.finger_names).index(f) for f in goal.fingers]
    if robot is None or latent_dmp is None:
        return hand.fingertips(goal.q, goal.T_hand_to_world)[index], True
    from ..dmp import reach_and_grasp

    T_goal = np.asarray(goal.T_hand_to_world)
    best = None
    for yaw in BASE_YAWS:
        res = reach_and_grasp(robot, latent_dmp, T_goal, goal.g,
                              T_base_to_world=_base_pose(T_goal, yaw))
        if res.reached:
            return res.fingertips[index], True
        if best is None or res.position_error < best.position_error:
            best = res
    return best.fingertips[index], False


@dataclass(frozen=True)
class Table1Row:
    """One grasp space's line of Table I.

    Attributes
    ----------
    grasp_type : str
    paper : float or None
        The paper's mean distance, metres (``None``: not in the paper's table).
    errors : ndarray, shape (n,)
        Per trial, the mean fingertip-to-contact distance after grasping, metres.
    finger_errors : ndarray, shape (n, F)
        Per trial and finger, metres.
    seconds, cpu_seconds : ndarray, shape (n,)
        Wall-clock and CPU time of each goal estimation.
    iterations : ndarray of int, shape (n,)
        Iterations of the start that was kept.
    converged : ndarray of bool, shape (n,)
    fingers : tuple of str
    penetration : ndarray, shape (n,), optional
        Per trial, the deepest point of the robot hand's link capsules inside the target
        mug or inside another finger at the goal posture, metres
        (:func:`graspviz.goal.collisions.penetration`).
    objective : ndarray, shape (n,), optional
        Per trial, the objective the goal estimation minimised
        (:attr:`graspviz.goal.GoalResult.objective`).
    """

    grasp_type: str
    paper: float | None
    errors: np.ndarray
    finger_errors: np.ndarray
    seconds: np.ndarray
    cpu_seconds: np.ndarray
    iterations: np.ndarray
    converged: np.ndarray
    fingers: tuple[str, ...]
    penetration: np.ndarray | None = None
    objective: np.ndarray | None = None

    @property
    def mean(self) -> float:
        """Mean over trials, metres."""
        return float(np.mean(self.errors))

    @property
    def std(self) -> float:
        """Standard deviation over trials, metres."""
        return float(np.std(self.errors))

    def as_dict(self) -> dict:
        q = np.percentile(self.errors, [5, 50, 95])
        return {"grasp_type": self.grasp_type, "paper_m": self.paper, "mean_m": self.mean,
                "std_m": self.std, "p5_m": float(q[0]), "median_m": float(q[1]),
                "p95_m": float(q[2]), "max_m": float(np.max(self.errors)),
                "per_finger_mean_m": dict(zip(self.fingers,
                                              map(float, self.finger_errors.mean(axis=0)),
                                              strict=True)),
                "at_or_below_paper": None if self.paper is None else self.mean <= self.paper,
                "median_seconds": float(np.median(self.seconds)),
                "median_cpu_seconds": float(np.median(self.cpu_seconds)),
                "median_iterations": float(np.median(self.iterations)),
                "converged_fraction": float(np.mean(self.converged)),
                "max_penetration_m": None if self.penetration is None
                else float(np.max(self.penetration)),
                "mean_penetration_m": None if self.penetration is None
                else float(np.mean(self.penetration)),
                "errors_m": [float(e) for e in self.errors],
                "penetration_m": None if self.penetration is None
                else [float(e) for e in self.penetration],
                "objective": None if self.objective is None
                else [float(e) for e in self.objective]}


@dataclass(frozen=True)
class Table1:
    """Table I as graspviz measures it (see :func:`fingertip_error_table`)."""

    rows: dict[str, Table1Row]
    n: int
    seed: int
    hand: str
    n_points: int
    seconds: float
    cpu_seconds: float
    warp_seconds: float
    end_posture: str = END_POSTURE
    notes: tuple[str, ...] = field(default=())
    controls: dict[str, dict[str, Table1Row]] = field(default_factory=dict)

    def as_dict(self) -> dict:
        """Plain data (``graspviz table1 --json``)."""
        return {"table": "seed 001 Table I: mean distance between warped contacts and "
                         "fingertips after grasping", "n_trials": self.n, "seed": self.seed,
                "hand": self.hand, "n_points": self.n_points,
                "targets": "synthetic: graspviz.experiments.random_target_mugs(n, seed), "
                           f"ranges {dict((k, list(v)) for k, v in TARGET_RANGES.items())}",
                "end_posture": self.end_posture,
                "paper_seconds_per_estimation": list(PAPER_SECONDS),
                "total_seconds": self.seconds, "total_cpu_seconds": self.cpu_seconds,
                "warp_seconds": self.warp_seconds, "notes": list(self.notes),
                "rows": [r.as_dict() for r in self.rows.values()],
                "controls": {name: [r.as_dict() for r in rows.values()]
                             for name, rows in self.controls.items()},
                "control_notes": dict(CONTROLS)}

    def to_json(self) -> str:
        return json.dumps(self.as_dict(), indent=2)

    def format(self) -> str:
        """The table as text, ours beside the paper's."""
        lines = [f"Seed 001 Table I on the {self.hand} hand: {self.n} random target mugs "
                 f"(seed {self.seed}), fingertips after grasping vs warped contacts",
                 f"{'grasp type':12s} {'paper m':>8s} {'ours m':>8s} {'std':>7s} "
                 f"{'p95':>7s} {'ours/paper':>10s} {'s/estim.':>9s} {'CPU s':>7s} "
                 f"{'vs 1-5 s':>12s} {'pen. mm':>8s}"]
        for r in self.rows.values():
            d = r.as_dict()
            ratio = "" if r.paper is None else f"{r.mean / r.paper:10.2f}"
            paper = "-" if r.paper is None else f"{r.paper:.4f}"
            t = d["median_seconds"]
            speed = f"{PAPER_SECONDS[0] / t:.0f}-{PAPER_SECONDS[1] / t:.0f}x"
            pen = "-" if r.penetration is None else f"{1e3 * d['max_penetration_m']:8.2f}"
            lines.append(f"{r.grasp_type:12s} {paper:>8s} {r.mean:8.4f} {r.std:7.4f} "
                         f"{d['p95_m']:7.4f} {ratio:>10s} {t:9.4f} "
                         f"{d['median_cpu_seconds']:7.4f} {speed:>12s} {pen:>8s}")
        for name, rows in self.controls.items():
            lines.append(f"control {name!r}: {CONTROLS[name]}")
            for r in rows.values():
                pen = "-" if r.penetration is None else \
                    f"{1e3 * float(np.max(r.penetration)):.2f}"
                lines.append(f"  {r.grasp_type:12s} ours {r.mean:8.4f} m (std {r.std:.4f}), "
                             f"largest penetration {pen} mm")
        lines.append(f"end posture: {self.end_posture}")
        lines.append(f"total {self.seconds:.1f} s ({self.cpu_seconds:.1f} CPU s), of which "
                     f"warping {self.warp_seconds:.1f} s; the paper: "
                     f"{PAPER_SECONDS[0]:g}-{PAPER_SECONDS[1]:g} s per estimation")
        lines += [f"note: {n}" for n in self.notes]
        return "\n".join(lines)


def fingertip_error_table(n: int = 50, seed: int = 0,
                          grasp_types: Sequence[str] = TABLE1_TYPES, hand: str = "allegro",
                          n_points: int = 500,
                          estimate: dict[str, Any] | None = None, variant: str = "grasp",
                          progress: Callable[[float, str], None] | None = None,
                          rollout: bool = True, collisions: bool = True,
                          controls: bool = True) -> Table1:
    """Seed 001's Table I for ``n`` random target mugs (see the module docstring).

    Parameters
    ----------
    n : int
        Trials (random target mugs), 1 to 10000; the paper's table needs many (>= 50).
    seed : int
        Seed of the targets (trial ``i`` warps with seed ``seed + i``).
    grasp_types : sequence of str
        Grasp spaces (default Table I's four; any of :data:`graspviz.synergies.GRASP_TYPES`).
    hand : str
        The robot hand (``"allegro"``).
    n_points : int
        Surflets per mug of each warp.
    estimate : dict, optional
        Keyword arguments of :func:`graspviz.goal.estimate_goal` (``weights``,
        ``precisions``, ``max_iter``, ...).
    variant : str
        ``"grasp"`` (Table I), ``"unbounded"`` or ``"joints"``: the space the goal is
        estimated in (:func:`graspviz.experiments.variants.space_variant`).
    progress : callable, optional
        ``progress(fraction, message)``.
    rollout : bool
        Run the reach and grasp (Panda + hand) and measure at the grasp (Table I's
        setting); ``False``: the goal posture's fingertips. Only with ``variant="grasp"``
        (the other variants have no latent DMPs); ignored otherwise, and the table's
        ``end_posture`` says which was measured.
    collisions : bool
        Estimate the goals with the target mug as an obstacle
        (:func:`graspviz.goal.estimate_goal` ``obstacle=``: the links' capsules kept out
        of the mug and of each other by a penalty, each fingertip aimed half its link's
        thickness out along the mug's normal, so that its pad touches the contact); the
        distance is then from each fingertip frame to that point (its pad's centre, half
        a link from the contact). ``False``: the fingertip frames to the contacts
        themselves, as before (the pads then sit half a link inside the mug). Every row
        reports the deepest penetration.
    controls : bool
        Add the control rows of :data:`CONTROLS` (``Table1.controls``).
    """
    from ..goal import contacts_for_hand, estimate_goal
    from ..goal.collisions import pad_targets, penetration
    from ..robots import load_hand
    from ..synergies import GRASP_TYPES, grasp_space
    from ..warping import SOURCE_MUG, reference_grasps, warp

    n = check_int("n", n, 1, 10_000)
    seed = check_seed("seed", seed)
    n_points = check_int("n_points", n_points, 50, 4000)
    types = tuple(grasp_types)
    notes = []
    missing = [t for t in TABLE1_TYPES if t not in GRASP_TYPES]
    if missing:
        notes.append(f"grasp types of the paper's table without a grasp space here: {missing}")
    bad = [t for t in types if t not in GRASP_TYPES]
    if bad or not types:
        raise InputError(f"grasp_types {bad or types} are not grasp types; grasp types are "
                         f"{list(GRASP_TYPES)}", "grasp_types", grasp_types)
    robot_hand = load_hand(hand)
    spaces = {t: space_variant(grasp_space(t, hand), variant) for t in types}
    if variant != "grasp":
        notes.append(f"space variant {variant!r} (not Table I's setting): "
                     + spaces[types[0]].notes[-1])
    refs = {t: reference_grasps(t) for t in types}
    robot, dmps = None, {}
    if rollout and variant == "grasp":
        from ..dmp import LatentDMP, reach_demonstrations
        from ..robots import load_robot

        robot = load_robot(TABLE1_ARM, hand)
        dmps = {t: LatentDMP(spaces[t]).fit(reach_demonstrations(t, hand)) for t in types}
    missed = 0
    estimate = dict(estimate or {})
    rng = np.random.default_rng(seed)
    keys = ("err", "fing", "sec", "cpu", "it", "conv", "pen", "obj")
    data = {t: {k: [] for k in keys} for t in types}
    joints = {t: {k: [] for k in keys} for t in types}
    joint_spaces = {t: space_variant(spaces[t], "joints") for t in types} if controls else {}

    def fit(space, contacts, names, obstacle, rec, robot_=None, dmp=None, y0=None):
        t0, c0 = time.perf_counter(), time.process_time()
        # the all-joints fit from the grasp space's goal: no escalation of the penalty
        # (it would change the objective it descends), so it ends at or below it
        kw = estimate if y0 is None else {**estimate, "y0": y0, "penetration_limit": 1.0}
        goal = estimate_goal(robot_hand, space, contacts, fingers=names,
                             obstacle=obstacle if collisions else None, **kw)
        sec, cpu = time.perf_counter() - t0, time.process_time() - c0
        tips, arm_reached = after_grasp_fingertips(robot_hand, goal, robot_, dmp)
        aim = pad_targets(robot_hand, obstacle, contacts, names) if collisions else contacts
        d = np.linalg.norm(tips - aim, axis=1)
        pen = penetration(robot_hand, goal.q, goal.T_hand_to_world, obstacle)
        rec["err"].append(float(d.mean()))
        rec["fing"].append(d)
        rec["sec"].append(sec)
        rec["cpu"].append(cpu)
        rec["it"].append(goal.iterations)
        rec["conv"].append(goal.converged)
        rec["pen"].append(max(pen.values()))
        rec["obj"].append(goal.objective)
        rec.setdefault("goal", []).append(goal)
        return arm_reached

    def joints_start(joint_space, goal):
        # the grasp space's goal as a start of the all-joints fit: the same palm pose and
        # the same joint angles (K = I, latent = q - m); the damped least squares only
        # takes steps that lower the objective, so it ends at or below the grasp's
        y = np.asarray(goal.history[-1], dtype=float)
        g = np.clip(np.asarray(goal.q) - joint_space.mean, joint_space.latent_lower,
                    joint_space.latent_upper)
        return np.concatenate([y[:6], g])

    fingers = {}
    start, cpu_start = time.perf_counter(), time.process_time()
    warp_seconds = 0.0
    for i in range(n):
        target = random_target_mug(rng)
        t0 = time.perf_counter()
        w = warp(SOURCE_MUG, target, n_points=n_points, seed=seed + i)
        warp_seconds += time.perf_counter() - t0
        for t in types:
            contacts, names = contacts_for_hand(robot_hand, w.map_contacts(refs[t]))
            missed += not fit(spaces[t], contacts, names, target, data[t], robot, dmps.get(t))
            if controls:
                fit(joint_spaces[t], contacts, names, target, joints[t],
                    y0=joints_start(joint_spaces[t], data[t]["goal"][-1]))
            fingers[t] = names
        if progress is not None:
            progress((i + 1) / n, f"trial {i + 1}/{n}")
    if robot is not None:
        notes.append(f"the arm reached the wrist goal in {n * len(types) - missed} of "
                     f"{n * len(types)} reaches (base {BASE_DISTANCE} m from the goal, "
                     f"first side that reaches)")
    def rows_of(records, names_of):
        return {t: Table1Row(t, PAPER_TABLE1.get(t), np.array(d["err"]),
                             np.array(d["fing"]), np.array(d["sec"]), np.array(d["cpu"]),
                             np.array(d["it"]), np.array(d["conv"]), names_of[t],
                             np.array(d["pen"]), np.array(d["obj"]))
                for t, d in records.items()}

    control_rows = {}
    if controls:
        own = {t: {k: [] for k in keys} for t in types}
        own_names = {}
        for t in types:
            contacts, names = contacts_for_hand(robot_hand, refs[t])
            fit(spaces[t], contacts, names, SOURCE_MUG, own[t])
            own_names[t] = names
        control_rows = {"no warp": rows_of(own, own_names),
                        "all joints": rows_of(joints, fingers)}
    if collisions:
        notes.append("goals estimated with the target mug as an obstacle (link capsules "
                     "kept out of it and of each other by a penalty); distances from each "
                     "fingertip frame to the point half a link out from its contact")
    return Table1(rows_of(data, fingers), n, seed, hand, n_points,
                  time.perf_counter() - start, time.process_time() - cpu_start, warp_seconds,
                  end_posture=END_POSTURE if robot is not None else GOAL_POSTURE,
                  notes=tuple(notes), controls=control_rows)

"""Goal estimation by seed 001's Eq. 8: wrist pose and grasp-space posture from contacts.

Seed 001 (Sec. II-D) estimates the goal of its latent-space DMPs, the wrist pose ``T(v)``
(six virtual joints) and the latent coordinates ``g``, so that the fingertips
``phi_W(y) = T(v) phi_H(m + K g)`` reach the warped contacts ``x_C``, one per finger:
over-constrained inverse kinematics (4 fingers: 12 task variables, 6 + 5 = 11 unknowns),
solved by repeating

    dy = (J^T C J + W)^-1 J^T C (x_C - phi_W(y))                          (Eq. 8)

from a hand pointing downwards (:mod:`graspviz.goal.start`) until convergence.
:func:`estimate_goal` runs it with :func:`graspviz.optim.damped_least_squares` (its
weighted form), the Jacobian of :mod:`graspviz.goal.kinematics` and the SE(3) step there.

graspviz's readings and choices (each in the lesson, 06_goal_estimation):

* ``C = diag(precisions)``: a precision per task variable, 1/m² (an inverse variance;
  default ``DEFAULT_PRECISION`` = (1 cm)^-2). The paper calls ``C`` an *inverse*
  precision in Eq. 7, where ``C^-1`` weights the squared error, but then weights with ``C``
  in Eq. 8; for Eq. 8 to be the Gauss-Newton step of Eq. 7 the two must be inverses of each
  other, so graspviz weights Eq. 8 by the precisions.
* ``W = diag(weights)`` damps the *step* (Levenberg-Marquardt), as Eq. 8 does; the
  ``+ y^T W y`` of Eq. 7 (a term that would pull ``y`` to zero, with the wrong sign for a
  maximisation) is not used. Default ``DEFAULT_WEIGHTS``: translation, rotation, latent.
* Latent coordinates are kept inside the grasp space's range (``latent_lower``,
  ``latent_upper``: the fitted data's range widened by 10 %) by projecting each iterate
  (the optimiser's bounds); joint limits by clipping ``q = m + K g`` (see
  :mod:`graspviz.goal.kinematics`); the result reports the clipped joints.
* The step: Eq. 8's ``W`` is scaled by a factor adapted per step as in
  Levenberg-Marquardt (``adaptive=True``, default; see
  :func:`graspviz.optim.damped_least_squares`): with the fixed ``W`` of the paper the
  first steps from a start 10-20 cm away often overshoot and some runs diverge; the
  lesson shows both.
* Restarts: if the mean error stays above ``restart_error`` (default 1 mm), the
  estimation is repeated from the downward hand turned about the vertical by pi, pi/2 and
  -pi/2 (still pointing downwards), up to ``restarts`` more starts, and the best result is
  kept (``GoalResult.starts`` says how many were tried).
* Convergence: the step's largest component below ``tol`` (metres, radians, latent
  units); over-constrained contacts need not be reached exactly, so convergence does not
  mean a small error. ``GoalResult.reached`` says whether every fingertip ended within
  ``reach_tol`` of its contact (default ``DEFAULT_REACH_TOL`` = 5 mm, a choice: about a
  third of the Allegro fingertip's radius); ``converged`` alone only says that the
  iteration stopped moving (an unreachable contact, 0.5 m off, converges at 81 mm).
* Ranges (graspviz's bounds, so that the step cannot vanish or overflow): precisions in
  ``(0, MAX_PRECISION]`` = ``(0, 1e12]`` 1/m²; the damping-to-precision ratio
  ``max(W) / min(C)`` at most ``MAX_DAMPING_RATIO`` (1e4; at 1e8 the first step is below
  ``tol`` and nothing moves) and, with ``adaptive=True``, ``min(W) / max(C)`` at least
  ``MIN_DAMPING_RATIO`` (1e-12; with ``W = 0`` or precisions of 1e14 the adapted step
  never decreases the error and the run stops at its start); contacts and the start's
  position within ``MAX_COORDINATE`` (10 m) of the origin, the start's rotation vector
  within ``[-10, 10]`` rad and its latent part within the space's range.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .._checks import check_array, check_int, check_points, check_real, short_repr
from ..errors import InputError
from ..optim import damped_least_squares
from .fingers import match_fingers
from .kinematics import LatentHand, vector_to_pose
from .start import downward_start

__all__ = ["DEFAULT_PRECISION", "DEFAULT_REACH_TOL", "DEFAULT_RESTART_ERROR", "DEFAULT_WEIGHTS",
           "MAX_COORDINATE", "MAX_DAMPING_RATIO", "MAX_PRECISION", "MIN_DAMPING_RATIO",
           "RESTART_YAWS", "GoalResult", "estimate_goal"]

#: Precision of each task variable, 1/m²: a fingertip standard deviation of 1 cm.
DEFAULT_PRECISION = 1e4
#: Step damping ``W`` per unknown kind: translation (1/m² per m²), rotation, latent.
DEFAULT_WEIGHTS = {"translation": 1.0, "rotation": 1.0, "latent": 1.0}
#: Restarts: yaws of the further starts (rad), and the mean error (m) that triggers them.
RESTART_YAWS = (np.pi, np.pi / 2, -np.pi / 2)
DEFAULT_RESTART_ERROR = 1e-3
#: Default iteration limit and step tolerance.
DEFAULT_MAX_ITER = 100
DEFAULT_TOL = 1e-7
#: A goal is reached when every fingertip is within this of its contact, m.
DEFAULT_REACH_TOL = 5e-3
#: Largest precision, 1/m² (a fingertip standard deviation of 1 micrometre).
MAX_PRECISION = 1e12
#: Bounds of the damping-to-precision ratio: ``max(W) / min(C)`` and, adaptive,
#: ``min(W) / max(C)`` (see the module docstring).
MAX_DAMPING_RATIO = 1e4
MIN_DAMPING_RATIO = 1e-12
#: Largest coordinate of a contact or of the start's position, m.
MAX_COORDINATE = 10.0
#: Largest rotation-vector component of a start, rad.
MAX_ROTATION = 10.0


@dataclass(frozen=True)
class GoalResult:
    """The goal of a reach and grasp, estimated by :func:`estimate_goal`.

    Attributes
    ----------
    T_hand_to_world : ndarray, shape (4, 4)
        The palm pose (the wrist goal).
    g : ndarray, shape (k,)
        Latent coordinates (the latent DMPs' goal), within the space's range.
    q : ndarray, shape (nq,)
        ``clip(m + K g)``, radians.
    fingertips : ndarray, shape (F, 3)
        The task fingertips at the goal, metres, world frame, in the contacts' order.
    contacts : ndarray, shape (F, 3)
        The contacts, metres.
    fingers : tuple of str
        The finger of each contact row.
    errors : ndarray, shape (F,)
        Fingertip-to-contact distances, metres.
    iterations : int
    converged : bool
        The step fell below ``tol`` within ``max_iter`` (not: the contacts were reached).
    reached : bool
        Every fingertip within ``reach_tol`` of its contact (``max_error <= reach_tol``).
    reach_tol : float
        The tolerance of ``reached``, m.
    history : ndarray, shape (iterations + 1, 6 + k)
        Every iterate ``y`` (palm origin, rotation vector, ``g``), the start first.
    history_fingertips : ndarray, shape (iterations + 1, F, 3)
        The fingertips at every iterate (for the animation).
    history_errors : ndarray, shape (iterations + 1,)
        Mean fingertip error at every iterate, metres.
    clipped : tuple of str
        Joints clipped into their limits at the goal.
    at_latent_bound : tuple of int
        Latent coordinates at the space's range bound at the goal.
    grasp_type, hand : str
    starts : int
        Starts tried (1 plus the restarts used).
    objective : float
        The minimised sum ``sum C r^2`` at the goal: the weighted squared fingertip
        residuals (m, times 1/m²) plus, with an obstacle, the collision penalty's weighted
        squared depths (dimensionless).
    """

    T_hand_to_world: np.ndarray
    g: np.ndarray
    q: np.ndarray
    fingertips: np.ndarray
    contacts: np.ndarray
    fingers: tuple[str, ...]
    errors: np.ndarray
    iterations: int
    converged: bool
    history: np.ndarray = field(repr=False)
    history_fingertips: np.ndarray = field(repr=False)
    history_errors: np.ndarray = field(repr=False)
    clipped: tuple[str, ...] = ()
    at_latent_bound: tuple[int, ...] = ()
    grasp_type: str = ""
    hand: str = ""
    starts: int = 1
    reached: bool = False
    reach_tol: float = DEFAULT_REACH_TOL
    objective: float = float("nan")

    @property
    def mean_error(self) -> float:
        """Mean fingertip-to-contact distance, metres."""
        return float(np.mean(self.errors))

    @property
    def max_error(self) -> float:
        """Largest fingertip-to-contact distance, metres."""
        return float(np.max(self.errors))

    def __repr__(self) -> str:
        return (f"GoalResult({self.grasp_type!r}, hand={self.hand!r}, mean_error="
                f"{1000 * self.mean_error:.3f} mm, max_error={1000 * self.max_error:.3f} mm, "
                f"iterations={self.iterations}, converged={self.converged}, "
                f"reached={self.reached})")


def _space(space: Any, hand: Any):
    if isinstance(space, str):
        from ..synergies import GRASP_TYPES, grasp_space
        if space not in GRASP_TYPES:
            raise InputError(f"unknown grasp type {space!r}; grasp types are "
                             f"{list(GRASP_TYPES)}", "space", space)
        return grasp_space(space, hand.name)
    if not hasattr(space, "basis") or not hasattr(space, "mean"):
        raise InputError(f"space must be a GraspSpace or a grasp type name, got "
                         f"{type(space).__name__}", "space", space)
    if tuple(space.joint_names) != tuple(hand.joint_names):
        raise InputError(f"the grasp space is for joints {list(space.joint_names)[:3]}... "
                         f"(hand {space.hand!r}), not the joints of hand {hand.name!r}",
                         "space", space)
    return space


def _per_task(name: str, value: Any, F: int) -> np.ndarray:
    """Precisions: a number, ``(F,)`` per contact or ``(3F,)`` per task variable; in
    ``(0, MAX_PRECISION]``."""
    a = check_array(name, value)  # refuses booleans and strings, NaN and inf
    if a.shape not in ((), (F,), (3 * F,)):
        raise InputError(f"{name} must be a number, shape ({F},) or ({3 * F},), got "
                         f"{short_repr(value)}", name, value)
    if np.any(a <= 0) or np.any(a > MAX_PRECISION):
        raise InputError(f"{name} must be in (0, {MAX_PRECISION:g}] (1/m², inverse "
                         f"variances), got {short_repr(a)}", name, value)
    if a.shape == ():
        return np.full(3 * F, float(a))
    return np.repeat(a, 3) if a.shape == (F,) else a


def _weights(value: Any, k: int) -> np.ndarray:
    """W: None, a number, a dict by kind, or ``(6 + k,)``; >= 0."""
    n = 6 + k
    if value is None:
        value = DEFAULT_WEIGHTS
    if isinstance(value, dict):
        unknown = set(value) - set(DEFAULT_WEIGHTS)
        if unknown:
            raise InputError(f"weights has unknown keys {sorted(unknown)}; keys are "
                             f"{list(DEFAULT_WEIGHTS)}", "weights", value)
        kinds = {**DEFAULT_WEIGHTS, **value}
        w = np.concatenate([np.full(3, check_real("weights['translation']",
                                                  kinds["translation"], 0.0)),
                            np.full(3, check_real("weights['rotation']", kinds["rotation"], 0.0)),
                            np.full(k, check_real("weights['latent']", kinds["latent"], 0.0))])
        return w
    a = check_array("weights", value)  # refuses booleans and strings, NaN and inf
    if a.shape not in ((), (n,)):
        raise InputError(f"weights must be a number, a dict or shape ({n},) (3 translation, "
                         f"3 rotation, {k} latent), got {short_repr(value)}", "weights", value)
    if np.any(a < 0):
        raise InputError(f"weights must be >= 0, got {a}", "weights", value)
    return np.full(n, float(a)) if a.shape == () else a


def estimate_goal(hand: Any, space: Any, contacts: Any, weights: Any = None,
                  precisions: Any = DEFAULT_PRECISION, max_iter: int = DEFAULT_MAX_ITER,
                  tol: float = DEFAULT_TOL, fingers: Sequence[str] | None = None,
                  y0: np.ndarray | None = None, adaptive: bool = True, restarts: int = 3,
                  restart_error: float = DEFAULT_RESTART_ERROR,
                  reach_tol: float = DEFAULT_REACH_TOL, obstacle: Any = None,
                  collision_precision: float | None = None,
                  penetration_limit: float | None = None) -> GoalResult:
    """Estimate the wrist pose and latent posture that put the fingertips on ``contacts``.

    Parameters
    ----------
    hand : graspviz.robots.Hand
    space : graspviz.synergies.GraspSpace or str
        A grasp space fitted for ``hand``, or a grasp type (its default space).
    contacts : ndarray, shape (F, 3)
        Metres, world frame, one per finger, each coordinate within
        :data:`MAX_COORDINATE` (10 m).
    weights : None, float, dict or ndarray (6 + k,)
        The damping ``W`` (see the module docstring; default :data:`DEFAULT_WEIGHTS`;
        a dict may give ``translation``, ``rotation``, ``latent``), ``>= 0``, with
        ``max(W) / min(C) <= MAX_DAMPING_RATIO`` and, adaptive,
        ``min(W) / max(C) >= MIN_DAMPING_RATIO``.
    precisions : float or ndarray (F,) or (3F,)
        ``C``, 1/m², in ``(0, MAX_PRECISION]``.
    max_iter : int
        1 to 100000.
    tol : float
        Step tolerance, ``>= 0``.
    fingers : sequence of str, optional
        The finger of each contact row (default: the hand's ``finger_names``, then ``F``
        must equal their number). See :mod:`graspviz.goal.fingers`.
    y0 : ndarray (6 + k,), optional
        Start instead of :func:`graspviz.goal.downward_start` (no restarts then): position
        within :data:`MAX_COORDINATE` m, rotation vector within ``[-10, 10]`` rad, latent
        coordinates within the space's range.
    adaptive : bool
        Adapt the damping per step (default) or keep ``W`` fixed as printed in Eq. 8.
    restarts : int
        0 to 3 further downward starts when the error stays above ``restart_error`` (m).
    reach_tol : float
        m, ``> 0``: the result is ``reached`` when ``max_error <= reach_tol``.
    obstacle : graspviz.objects.Shape, optional
        The object (world frame). Given, each fingertip frame is aimed half its link's
        thickness out along the object's normal, so that the pad touches the contact
        (``errors`` are then measured to those points), and every start is fitted with a
        penalty that keeps the hand's link capsules out of the object and out of each
        other (:mod:`graspviz.goal.collisions`).
    collision_precision : float, optional
        The penalty's precision, 1/m² (default
        :data:`graspviz.goal.collisions.DEFAULT_COLLISION_PRECISION`); with ``obstacle``.
    penetration_limit : float, optional
        m, ``> 0``; with ``obstacle``: if every start ends with a link capsule deeper than
        this inside the object or another finger (:func:`graspviz.goal.collisions.penetration`),
        every start is run again with the penalty's precision
        :data:`~graspviz.goal.collisions.ESCALATION` times higher, at most
        :data:`~graspviz.goal.collisions.MAX_ESCALATIONS` times; the first fit within the
        limit is kept, else the shallowest (default
        :data:`graspviz.goal.collisions.DEFAULT_PENETRATION_LIMIT`; ``GoalResult.starts``
        counts every run). ``GoalResult.objective`` is at the precisions of the kept fit.

    Raises
    ------
    InputError
        Wrong shapes or types, non-finite values, values out of the ranges above
        (precisions, weights, their ratio, contacts, the start), unknown grasp type or
        fingers, a space of another hand, a result that is not finite.
    """
    space = _space(space, hand)
    x_c = check_points("contacts", contacts)
    if np.abs(x_c).max() > MAX_COORDINATE:
        raise InputError(f"contacts must lie within [-{MAX_COORDINATE:g}, {MAX_COORDINATE:g}] m "
                         f"on each axis, got a coordinate of {np.abs(x_c).max():.3g} m",
                         "contacts", contacts)
    if not isinstance(adaptive, bool | np.bool_):
        raise InputError(f"adaptive must be True or False, got {short_repr(adaptive)}",
                         "adaptive", adaptive)
    adaptive = bool(adaptive)
    reach_tol = check_real("reach_tol", reach_tol, 0.0, 1.0, unit="m", low_open=True)
    F = len(x_c)
    if fingers is None:
        if F != len(hand.finger_names):
            raise InputError(f"{F} contacts for a hand with {len(hand.finger_names)} fingers "
                             f"{list(hand.finger_names)}: give one contact per finger, or "
                             "name the finger of each contact (fingers=...)", "contacts",
                             contacts)
        fingers = tuple(hand.finger_names)
    fingers = tuple(fingers)
    if len(fingers) != F:
        raise InputError(f"fingers names {len(fingers)} fingers for {F} contacts",
                         "fingers", fingers)
    unknown = [f for f in fingers if f not in hand.finger_names]
    if unknown:
        raise InputError(f"fingers {unknown} are not fingers of hand {hand.name!r} "
                         f"({list(hand.finger_names)})", "fingers", fingers)
    _, tips = match_fingers(hand.finger_names, fingers)
    c = _per_task("precisions", precisions, F)
    k = space.n_components
    w = _weights(weights, k)
    ratio = float(w.max() / c.min())
    if ratio > MAX_DAMPING_RATIO:
        raise InputError(f"weights / precisions = {ratio:.3g} (largest W over smallest C) is "
                         f"more than {MAX_DAMPING_RATIO:g}: the step of Eq. 8 vanishes and "
                         "nothing moves; lower the damping or raise the precisions", "weights",
                         weights)
    if adaptive and float(w.min() / c.max()) < MIN_DAMPING_RATIO:
        raise InputError(f"weights / precisions = {float(w.min() / c.max()):.3g} (smallest W "
                         f"over largest C) is less than {MIN_DAMPING_RATIO:g}: adaptive damping "
                         "scales W, so with W (nearly) 0 it cannot damp an overshooting step; "
                         "raise the damping, lower the precisions or pass adaptive=False",
                         "weights", weights)
    max_iter = check_int("max_iter", max_iter, 1, 100_000)
    tol = check_real("tol", tol, 0.0)
    lh = LatentHand(hand, space, tips)
    lo = np.concatenate([np.full(6, -np.inf), space.latent_lower])
    hi = np.concatenate([np.full(6, np.inf), space.latent_upper])
    restarts = check_int("restarts", restarts, 0, len(RESTART_YAWS))
    restart_error = check_real("restart_error", restart_error, 0.0, None, unit="m")
    thumb = fingers.index("thumb") if "thumb" in fingers else None
    if y0 is None:
        starts = [None, *RESTART_YAWS[:restarts]]  # made when needed
    else:
        start = check_array("y0", y0, (6 + k,))
        if np.abs(start[:3]).max() > MAX_COORDINATE or np.abs(start[3:6]).max() > MAX_ROTATION:
            raise InputError(f"y0 must have its position within [-{MAX_COORDINATE:g}, "
                             f"{MAX_COORDINATE:g}] m and its rotation vector within "
                             f"[-{MAX_ROTATION:g}, {MAX_ROTATION:g}] rad, got "
                             f"{short_repr(start)}", "y0", y0)
        out = (start[6:] < space.latent_lower) | (start[6:] > space.latent_upper)
        if out.any():
            i = int(np.flatnonzero(out)[0])
            raise InputError(f"y0's latent coordinate {i} = {start[6 + i]:.6g} is outside the "
                             f"space's range [{space.latent_lower[i]:.6g}, "
                             f"{space.latent_upper[i]:.6g}]", "y0", y0)
        starts = [start]
    aim = x_c
    penalty = None
    limit = np.inf
    if obstacle is not None:
        from .collisions import (
            DEFAULT_COLLISION_PRECISION,
            DEFAULT_PENETRATION_LIMIT,
            ESCALATION,
            MAX_ESCALATIONS,
            HandCollisions,
            pad_targets,
        )

        limit = check_real("penetration_limit", DEFAULT_PENETRATION_LIMIT
                           if penetration_limit is None else penetration_limit, 0.0,
                           unit="m", low_open=True)

        aim = pad_targets(hand, obstacle, x_c, fingers)
        penalty = HandCollisions(lh, obstacle)
        c_pen = check_real("collision_precision", DEFAULT_COLLISION_PRECISION
                           if collision_precision is None else collision_precision, 0.0)
        n_rows = len(penalty.depths(np.zeros(6 + k)))
        c = np.concatenate([c, np.full(n_rows, c_pen)])
    target = aim.reshape(-1)
    seen: dict[bytes, np.ndarray] = {}  # fingertips per iterate, for the history

    def residual(y):
        tips_w, J = lh.fingertips_and_jacobian(y)
        seen[y.tobytes()] = tips_w
        return tips_w.reshape(-1) - target, J

    def penalised(y):
        r, J = residual(y)
        d, Jd = penalty.residual_and_jacobian(y)
        return np.concatenate([r, d]), np.vstack([J, Jd])

    res, tried, best, c_kept = None, 0, None, c
    # with an obstacle: if every start ends with a link deeper than the limit, all starts
    # again with the penalty ESCALATION times more precise (at most twice); kept: the
    # first fit within the limit, else the shallowest
    for level in range(1 if penalty is None else 1 + MAX_ESCALATIONS):
        c_run = c.copy()
        if level:
            c_run[3 * F:] *= ESCALATION ** level
        for start in starts:
            if y0 is None:
                start = downward_start(lh, x_c, thumb, yaw=0.0 if start is None else start)
            run = damped_least_squares(residual if penalty is None else penalised, start,
                                       lower=lo, upper=hi, tol=0.0,
                                       max_iterations=max_iter, integrate=lh.integrate,
                                       precisions=c_run, damping_weights=w, step_tol=tol,
                                       record=True, adaptive=adaptive)
            tried += 1
            deep = 0.0 if penalty is None else _deepest(hand, lh, obstacle, run.x)
            key = (deep > limit, level if deep > limit else 0,
                   deep if deep > limit else 0.0, run.residual_norm)
            if res is None or key < best:
                res, best, c_kept = run, key, c_run
            if not best[0] and np.mean(np.linalg.norm(
                    res.residual[:3 * F].reshape(-1, 3), axis=1)) <= restart_error:
                break
        if not best[0]:
            break
    path = res.path
    y = res.x
    tips_hist = np.array([seen[p.tobytes()] if p.tobytes() in seen else lh.fingertips(p)
                          for p in path])
    err_hist = np.linalg.norm(tips_hist - aim, axis=2)
    if not (np.all(np.isfinite(err_hist)) and np.all(np.isfinite(path))):
        raise InputError("goal estimation produced non-finite values (an overflow): check the "
                         "contacts, the start and the damping", "contacts", contacts)
    q, free = lh.posture(y[6:])
    names = tuple(n for n, f in zip(hand.joint_names, free, strict=True) if not f)
    bound = tuple(int(i) for i in np.flatnonzero(
        np.isclose(y[6:], space.latent_lower) | np.isclose(y[6:], space.latent_upper)))
    for a in (path, tips_hist):
        a.setflags(write=False)
    return GoalResult(T_hand_to_world=vector_to_pose(y), g=y[6:].copy(), q=q,
                      fingertips=tips_hist[-1].copy(), contacts=x_c.copy(), fingers=fingers,
                      errors=err_hist[-1].copy(), iterations=res.iterations,
                      converged=bool(res.converged), history=path,
                      history_fingertips=tips_hist, history_errors=err_hist.mean(axis=1),
                      clipped=names, at_latent_bound=bound,
                      grasp_type=getattr(space, "grasp_type", ""), hand=hand.name,
                      starts=tried, reached=bool(err_hist[-1].max() <= reach_tol),
                      reach_tol=reach_tol,
                      objective=_objective(residual, penalty, y, c_kept, F))


def _objective(residual, penalty, y: np.ndarray, c: np.ndarray, F: int) -> float:
    """``sum C r^2`` at ``y`` with the fit's own precisions and penalty rows."""
    r = residual(y)[0]
    total = float(np.sum(c[:3 * F] * r ** 2))
    if penalty is not None:
        total += float(np.sum(c[3 * F:] * penalty.depths(y) ** 2))
    return total


def _deepest(hand, lh, obstacle, y: np.ndarray) -> float:
    """The deepest penetration (m) at ``y``: :func:`graspviz.goal.collisions.penetration`."""
    from .collisions import FINE_SAMPLES, penetration

    return max(penetration(hand, lh.posture(y[6:])[0], vector_to_pose(y), obstacle,
                           n=FINE_SAMPLES).values())
